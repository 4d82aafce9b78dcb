"""PostFX from Python: build the chain, render the crease scene offscreen, read
the occlusion back and check that the crease is darker than the open floor."""
import os
import sys

from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass
from vtkmodules.vtkCommonDataModel import vtkImageData

from postfx import vtkPostFXBloomPass, vtkPostFXSSAOPass

# The scene is the pip tests' too; only vtk's modules are imported from there.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "pip"))
from crease_scene import crease_renderer, floor_and_crease, render_offscreen  # noqa: E402


def main():
    renderer = crease_renderer()

    steps = vtkRenderStepsPass()
    ao = vtkPostFXSSAOPass()
    ao.SetDelegatePass(steps)
    ao.SetRadius(1.0)
    ao.SetMethod(vtkPostFXSSAOPass.Crytek)
    bloom = vtkPostFXBloomPass()
    bloom.SetDelegatePass(ao)
    renderer.SetPass(bloom)

    window = render_offscreen(renderer)

    occlusion = vtkImageData()
    if not ao.ReadOcclusion(occlusion):
        print("FAILED: no occlusion read back")
        return 1
    open_floor, darkest = floor_and_crease(occlusion)
    print(f"open floor {open_floor:.4f}, most occluded row {darkest:.4f}")
    # Temporal AO's settings are wrapped, with their clamp.
    ao.TemporalOn()
    ao.SetTemporalFeedback(5.0)
    window.Render()
    if not ao.GetTemporal() or ao.GetTemporalFeedback() != 0.98:
        print("FAILED: temporal AO settings: %s, %s" % (ao.GetTemporal(), ao.GetTemporalFeedback()))
        return 1
    renderer.SetPass(None)
    bloom.ReleaseGraphicsResources(window)
    if not (open_floor < 0.01 and darkest > 0.05):
        print("FAILED: the crease is not darker than the open floor")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
