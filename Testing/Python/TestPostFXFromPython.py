"""PostFX from Python: build the chain, render the crease scene offscreen, read
the occlusion back and check that the crease is darker than the open floor."""
import sys

from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer)

from postfx import vtkPostFXBloomPass, vtkPostFXSSAOPass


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


def main():
    renderer = vtkRenderer()
    renderer.AddActor(plane((-5, 0, -5), (5, 0, -5), (-5, 0, 5)))
    renderer.AddActor(plane((-5, 0, -2), (5, 0, -2), (-5, 6, -2)))
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 4, 8)
    camera.SetFocalPoint(0, 0, -2)
    renderer.ResetCameraClippingRange()

    steps = vtkRenderStepsPass()
    ao = vtkPostFXSSAOPass()
    ao.SetDelegatePass(steps)
    ao.SetRadius(1.0)
    ao.SetMethod(vtkPostFXSSAOPass.Crytek)
    bloom = vtkPostFXBloomPass()
    bloom.SetDelegatePass(ao)
    renderer.SetPass(bloom)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(200, 200)
    window.AddRenderer(renderer)
    window.Render()

    occlusion = vtkImageData()
    if not ao.ReadOcclusion(occlusion):
        print("FAILED: no occlusion read back")
        return 1
    values = occlusion.GetPointData().GetScalars()
    width = occlusion.GetDimensions()[0]
    row_mean = [sum(values.GetValue(y * width + x) for x in range(60, 140)) / 80.0
                for y in range(200)]
    open_floor = sum(row_mean[5:25]) / 20.0
    darkest = max(row_mean)
    print(f"open floor {open_floor:.4f}, most occluded row {darkest:.4f}")
    renderer.SetPass(None)
    bloom.ReleaseGraphicsResources(window)
    if not (open_floor < 0.01 and darkest > 0.05):
        print("FAILED: the crease is not darker than the open floor")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
