"""The crease scene (a floor meeting a wall) of TestPostFXFromPython.py and test_install.py."""
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL backend)
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer)


def plane(origin, point1, point2):
    source = vtkPlaneSource()
    source.SetOrigin(origin)
    source.SetPoint1(point1)
    source.SetPoint2(point2)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    return actor


def crease_renderer():
    """The floor and the wall, seen from above the floor, towards the crease."""
    renderer = vtkRenderer()
    renderer.AddActor(plane((-5, 0, -5), (5, 0, -5), (-5, 0, 5)))
    renderer.AddActor(plane((-5, 0, -2), (5, 0, -2), (-5, 6, -2)))
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 4, 8)
    camera.SetFocalPoint(0, 0, -2)
    renderer.ResetCameraClippingRange()
    return renderer


def render_offscreen(renderer):
    """A 200x200 offscreen window without multisampling, rendered once."""
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(200, 200)
    window.AddRenderer(renderer)
    window.Render()
    return window


def floor_and_crease(occlusion):
    """The open floor's mean occlusion and the most occluded row's, over columns 60-139."""
    values = occlusion.GetPointData().GetScalars()
    width = occlusion.GetDimensions()[0]
    rows = [sum(values.GetValue(y * width + x) for x in range(60, 140)) / 80.0
            for y in range(200)]
    return sum(rows[5:25]) / 20.0, max(rows)
