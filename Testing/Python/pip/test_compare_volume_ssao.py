"""VTK's vtkSSAOPass on volumes (VTK >= 9.4) beside PostFX, against
vtkPostFXVolumeReferenceAO (Surface), on the four sample volumes of issue #20.
Error and frame time (interleaved rounds) are printed
(docs/benchmarks/volume-accuracy.md); asserted: the reference covers the volume
and PostFX's AO errs less than no AO at all."""
import pathlib

import numpy as np
import pytest

from postfx import vtkPostFXSSAOPass, vtkPostFXVolumeReferenceAO
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkImageReader, vtkMetaImageReader
from vtkmodules.vtkIOLegacy import vtkDataSetReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume)
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass, vtkSSAOPass
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkSmartVolumeMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL factories)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

from conftest import frame_ms

DATA = pathlib.Path(__file__).resolve().parents[2] / "Data" / "volumes"
SIZE = (320, 240)
RAYS = 256
FRAMES = 5
ROUNDS = 3
THRESHOLD = 0.5  # PostFX's default VolumeOpacityThreshold; vtkSSAOPass is set to it too
# The presets of Examples/PostFXVolumeScene.cxx: (fraction of the range, opacity).
PRESETS = {
    "bone": [(0.28, 0.0), (0.34, 0.9), (1.0, 1.0)],
    "skin": [(0.08, 0.0), (0.14, 0.6), (1.0, 0.8)],
    "ramp": [(0.1, 0.0), (1.0, 0.8)],
}


def read(name):
    if name == "headsq":
        reader = vtkImageReader()
        reader.SetFilePrefix(str(DATA / "headsq" / "quarter"))
        reader.SetDataExtent(0, 63, 0, 63, 1, 93)
        reader.SetDataByteOrderToLittleEndian()
        reader.SetDataScalarTypeToUnsignedShort()
        reader.SetDataSpacing(3.2, 3.2, 1.5)
        reader.SetDataMask(0x7FFF)
        reader.FileLowerLeftOn()
    elif name.endswith(".mhd"):
        reader = vtkMetaImageReader()
        reader.SetFileName(str(DATA / name))
    elif name.endswith(".vti"):
        reader = vtkXMLImageDataReader()
        reader.SetFileName(str(DATA / name))
    else:
        reader = vtkDataSetReader()
        reader.SetFileName(str(DATA / name))
    reader.Update()
    image = vtkImageData()
    image.ShallowCopy(reader.GetOutput())
    return image


def scene(image, preset, up_sign):
    """The volume as postfx-volume-bench shows it: preset, shading, camera."""
    low, high = image.GetScalarRange()
    opacity = vtkPiecewiseFunction()
    for fraction, alpha in PRESETS[preset]:
        opacity.AddPoint(low + fraction * (high - low), alpha)
    color = vtkColorTransferFunction()
    color.AddRGBPoint(low, 0.9, 0.85, 0.8)
    color.AddRGBPoint(high, 1.0, 1.0, 1.0)
    volume = vtkVolume()
    volume.GetProperty().SetScalarOpacity(opacity)
    volume.GetProperty().SetColor(color)
    volume.GetProperty().SetInterpolationTypeToLinear()
    volume.GetProperty().ShadeOn()
    volume.GetProperty().SetAmbient(0.25)
    volume.GetProperty().SetDiffuse(0.75)
    spacing = min(abs(s) for s in image.GetSpacing())
    volume.GetProperty().SetScalarOpacityUnitDistance(spacing)
    mapper = vtkSmartVolumeMapper()
    mapper.SetInputData(image)
    mapper.SetRequestedRenderModeToGPU()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.5 * spacing)
    volume.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    b = volume.GetBounds()
    size = float(np.linalg.norm([b[1] - b[0], b[3] - b[2], b[5] - b[4]]))
    center = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0] + 0.7 * size, center[1] - 1.9 * size, center[2] + 0.6 * up_sign * size)
    camera.SetViewUp(0, 0, up_sign)
    camera.SetViewAngle(35)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*SIZE)
    window.AddRenderer(renderer)
    return window, renderer, volume, 0.08 * size, 0.5 * spacing


def luminance(window):
    window.Render()
    from vtkmodules.vtkCommonCore import vtkFloatArray
    pixels = vtkFloatArray()
    window.GetRGBAPixelData(0, 0, SIZE[0] - 1, SIZE[1] - 1, 0, pixels)
    rgba = vtk_to_numpy(pixels).reshape(SIZE[1], SIZE[0], 4)
    return rgba[..., :3] @ np.array([0.2126, 0.7152, 0.0722])


@pytest.mark.parametrize("name,preset,up_sign", [
    ("headsq", "bone", -1), ("HeadMRVolume.mhd", "skin", 1),
    ("carotid.vtk", "bone", 1), ("hydrogen.vti", "ramp", 1)])
def test_volume_ao_beside_vtk_ssao(name, preset, up_sign):
    image = read(name)
    window, renderer, volume, radius, step = scene(image, preset, up_sign)
    steps = vtkRenderStepsPass()
    renderer.SetPass(steps)
    plain = luminance(window)

    reference = vtkPostFXVolumeReferenceAO()
    reference.SetInputData(image)
    reference.SetVolumeProperty(volume.GetProperty())
    reference.SetCamera(renderer.GetActiveCamera())
    reference.SetImageSize(*SIZE)
    reference.SetRadius(radius)
    reference.SetRaysPerPixel(RAYS)
    reference.SetOpacityThreshold(THRESHOLD)
    reference.SetSampleDistance(step)
    reference.Update()
    out = reference.GetOutput()
    ref = vtk_to_numpy(out.GetPointData().GetArray("Occlusion")).reshape(SIZE[1], SIZE[0])
    covered = vtk_to_numpy(out.GetPointData().GetArray("Covered")).reshape(SIZE[1], SIZE[0])
    # vtkSSAOPass's occlusion is only readable where there is light to darken.
    mask = (covered > 0) & (plain > 0.02)
    assert mask.sum() > 1000, "the reference should cover the volume"

    def rmse(occlusion):
        return float(np.sqrt(np.mean((occlusion[mask] - ref[mask]) ** 2)))

    # Every configuration's error first, then their frame times, interleaved
    # over ROUNDS rounds (a slow spell of the machine hits them all alike).
    passes = [("no AO", steps, np.zeros_like(plain))]
    has_volume_ssao = vtkVersion.GetVTKMajorVersion() * 100 + vtkVersion.GetVTKMinorVersion() >= 904
    if has_volume_ssao:
        for kernel in (32, 128):
            ssao = vtkSSAOPass()
            ssao.SetDelegatePass(steps)
            ssao.SetRadius(radius)
            ssao.SetKernelSize(kernel)
            ssao.SetVolumeOpacityThreshold(THRESHOLD)
            renderer.SetPass(ssao)
            occlusion = np.clip(1.0 - luminance(window) / np.maximum(plain, 1e-6), 0.0, 1.0)
            passes.append(("vtkSSAOPass, kernel %d" % kernel, ssao, occlusion))
    for method, quality, rays in ((vtkPostFXSSAOPass.Hemisphere, vtkPostFXSSAOPass.High, 0),
                                  (vtkPostFXSSAOPass.Horizon, vtkPostFXSSAOPass.Medium, 0),
                                  (vtkPostFXSSAOPass.Horizon, vtkPostFXSSAOPass.High, 0),
                                  (vtkPostFXSSAOPass.Horizon, vtkPostFXSSAOPass.Low, 8)):
        ao = vtkPostFXSSAOPass()
        ao.SetDelegatePass(steps)
        ao.SetMethod(method)
        ao.SetQuality(quality)
        ao.SetRadius(radius)
        ao.SetVolumeOpacityThreshold(THRESHOLD)
        ao.SetVolumeOcclusionRays(rays)
        ao.ReuseUnchangedOcclusionOff()
        renderer.SetPass(ao)
        window.Render()
        image_ao = vtkImageData()
        assert ao.ReadOcclusion(image_ao)
        occlusion = vtk_to_numpy(image_ao.GetPointData().GetScalars()).reshape(SIZE[1], SIZE[0])
        label = "PostFX %s %s" % (vtkPostFXSSAOPass.GetMethodName(method),
                                  ("Low", "Medium", "High", "Ultra")[quality])
        passes.append((label + (", volume occlusion %d rays" % rays if rays else ""), ao, occlusion))
    times = {label: [] for label, _, _ in passes}
    for _ in range(ROUNDS):
        for label, render_pass, _ in passes:
            renderer.SetPass(render_pass)
            times[label].append(frame_ms(window, FRAMES))
    renderer.SetPass(None)
    for label, render_pass, _ in passes[1:]:
        render_pass.ReleaseGraphicsResources(window)
    rows = [(label, rmse(occlusion), float(np.median(times[label])))
            for label, _, occlusion in passes]

    print("\n%s (%s), vtk %s, %dx%d, R = %.3g, threshold %.2f, %d reference rays, %d px"
          % (name, preset, vtkVersion.GetVTKVersion(), SIZE[0], SIZE[1], radius, THRESHOLD,
             RAYS, int(mask.sum())))
    if not has_volume_ssao:
        print("(this VTK's vtkSSAOPass gives volumes no AO: VTK >= 9.4 does)")
    print("| method | RMSE vs surface reference | frame ms (median of %d rounds of %d) |"
          % (ROUNDS, FRAMES))
    print("|---|---|---|")
    for label, error, ms in rows:
        print("| %s | %.4f | %.1f |" % (label, error, ms))
    best = min(error for label, error, _ in rows if label.startswith("PostFX"))
    assert best < rows[0][1], "PostFX's AO should be closer to the reference than no AO"
    renderer.SetPass(None)
    window.Finalize()
