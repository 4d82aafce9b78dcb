"""The distribution vtk-postfx, installed by pip beside pip's vtk: import and render."""
import importlib.metadata
import pathlib
import sysconfig

import postfx
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL backend)
from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer)
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass


def test_installed_from_the_wheel():
    site = pathlib.Path(sysconfig.get_paths()["platlib"]).resolve()
    assert pathlib.Path(postfx.__file__).resolve().parent == site / "postfx"
    requires = importlib.metadata.requires("vtk-postfx")
    vtk_pin = [r for r in requires if r.startswith("vtk==")]
    assert vtk_pin == ["vtk==" + vtkVersion.GetVTKVersion()], (requires, vtkVersion.GetVTKVersion())


def test_classes_of_the_cxx_modules():
    for name in ("vtkPostFXPass", "vtkPostFXSSAOPass", "vtkPostFXBloomPass",
                 "vtkPostFXImageError", "vtkPostFXReferenceAO",
                 "vtkPostFXScreenSpaceReferenceAO"):
        assert hasattr(postfx, name), name


def test_one_vtk_runtime():
    """PostFX objects go into vtk's methods and vtk's into PostFX's, unchanged."""
    renderer = vtkRenderer()
    chain = postfx.vtkPostFXPass()
    renderer.SetPass(chain)
    assert renderer.GetPass() is chain
    steps = vtkRenderStepsPass()
    chain.SetScenePass(steps)
    assert chain.GetScenePass() is steps
    reference = postfx.vtkPostFXReferenceAO()
    reference.SetRenderer(renderer)
    assert reference.GetRenderer() is renderer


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


def test_render_occludes_the_crease():
    """A floor meeting a wall: the crease is occluded, the open floor is not."""
    renderer = vtkRenderer()
    renderer.AddActor(plane((-5, 0, -5), (5, 0, -5), (-5, 0, 5)))
    renderer.AddActor(plane((-5, 0, -2), (5, 0, -2), (-5, 6, -2)))
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 4, 8)
    camera.SetFocalPoint(0, 0, -2)
    renderer.ResetCameraClippingRange()
    chain = postfx.vtkPostFXPass()
    chain.BloomOff()
    chain.GetSSAOPass().SetRadius(1.0)
    renderer.SetPass(chain)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(200, 200)
    window.AddRenderer(renderer)
    window.Render()
    occlusion = vtkImageData()
    assert chain.GetSSAOPass().ReadOcclusion(occlusion)
    values = occlusion.GetPointData().GetScalars()
    width = occlusion.GetDimensions()[0]
    rows = [sum(values.GetValue(y * width + x) for x in range(60, 140)) / 80.0
            for y in range(200)]
    open_floor = sum(rows[5:25]) / 20.0
    print("open floor %.4f, most occluded row %.4f" % (open_floor, max(rows)))
    assert open_floor < 0.01 and max(rows) > 0.05
    renderer.SetPass(None)
    chain.ReleaseGraphicsResources(window)
    window.Finalize()
