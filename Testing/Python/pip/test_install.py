"""The distribution vtk-postfx, installed by pip beside pip's vtk: import and render."""
import importlib.metadata
import pathlib
import sysconfig

import postfx
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL backend)
from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkRenderingCore import vtkRenderer
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass

from crease_scene import crease_renderer, floor_and_crease, render_offscreen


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


def test_render_occludes_the_crease():
    """A floor meeting a wall: the crease is occluded, the open floor is not."""
    renderer = crease_renderer()
    chain = postfx.vtkPostFXPass()
    chain.BloomOff()
    chain.GetSSAOPass().SetRadius(1.0)
    renderer.SetPass(chain)
    window = render_offscreen(renderer)
    occlusion = vtkImageData()
    assert chain.GetSSAOPass().ReadOcclusion(occlusion)
    open_floor, darkest = floor_and_crease(occlusion)
    print("open floor %.4f, most occluded row %.4f" % (open_floor, darkest))
    assert open_floor < 0.01 and darkest > 0.05
    renderer.SetPass(None)
    chain.ReleaseGraphicsResources(window)
    window.Finalize()
