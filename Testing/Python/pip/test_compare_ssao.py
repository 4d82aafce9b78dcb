"""PyVista's enable_ssao beside enable_postfx: error against vtkPostFXReferenceAO
and frame time, on one scene and camera in one run. Printed, not asserted."""
import numpy as np
import pytest

pv = pytest.importorskip("pyvista")
from postfx import vtkPostFXReferenceAO  # noqa: E402
from postfx.pyvista import RADIUS_FRACTION, disable_postfx, enable_postfx, visible_diagonal  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer  # noqa: E402

from conftest import frame_ms, ground_scene, meshes  # noqa: E402

SIZE = (512, 384)
FRAMES = 10


def luminance(plotter):
    """Rendered luminance in [0, 1], row 0 at the bottom (as GL and the reference)."""
    plotter.render()
    rgb = plotter.screenshot(return_img=True).astype(np.float64) / 255.0
    return np.flipud(rgb @ np.array([0.2126, 0.7152, 0.0722]))


def reference_renderer(plotter):
    """The plotter's meshes and camera in a renderer that vtkPostFXReferenceAO
    traces: it takes vtkPolyDataMapper actors, PyVista adds vtkDataSetMapper ones."""
    renderer = vtkRenderer()
    for actor in plotter.renderer.GetActors():
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(actor.GetMapper().GetInput())
        copy = vtkActor()
        copy.SetMapper(mapper)
        copy.SetUserMatrix(actor.GetMatrix())
        renderer.AddActor(copy)
    renderer.SetActiveCamera(plotter.renderer.GetActiveCamera())
    return renderer


def rmse(occlusion, reference, mask):
    return float(np.sqrt(np.mean((occlusion[mask] - reference[mask]) ** 2)))


def test_enable_ssao_beside_enable_postfx():
    pl = pv.Plotter(off_screen=True, window_size=SIZE)
    ground_scene(pl, meshes()[0])
    plain = luminance(pl)
    radius = RADIUS_FRACTION * visible_diagonal(pl.renderer)

    reference = vtkPostFXReferenceAO()
    reference.SetRenderer(reference_renderer(pl))
    reference.SetImageSize(*SIZE)
    reference.SetRadius(radius)
    reference.SetRaysPerPixel(256)
    reference.Update()
    out = reference.GetOutput()
    ref = vtk_to_numpy(out.GetPointData().GetArray("Occlusion")).reshape(SIZE[1], SIZE[0])
    covered = vtk_to_numpy(out.GetPointData().GetArray("Covered")).reshape(SIZE[1], SIZE[0])
    mask = (covered > 0) & (plain > 0.02)
    rows = []

    def measure(name, occlusion):
        ms = frame_ms(pl.render_window, FRAMES)
        rows.append((name, rmse(occlusion, ref, mask), ms))

    measure("no AO", np.zeros_like(plain))
    for label, kwargs in (("enable_ssao() defaults (radius 0.5, kernel 256)", {}),
                          ("enable_ssao(radius=R)", {"radius": radius})):
        pl.enable_ssao(**kwargs)
        # vtkSSAOPass has no AO output: read it as 1 - composite/plain.
        shaded = luminance(pl)
        occlusion = np.clip(1.0 - shaded / np.maximum(plain, 1e-6), 0.0, 1.0)
        measure("PyVista " + label, occlusion)
        pl.disable_ssao()

    for quality in ("medium", "high"):
        (ao,) = enable_postfx(pl, quality=quality, fxaa=False)
        ao.ReuseUnchangedOcclusionOff()  # time the AO itself, not its reuse
        luminance(pl)
        image = vtkImageData()
        assert ao.ReadOcclusion(image)
        occlusion = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(SIZE[1], SIZE[0])
        measure("enable_postfx(quality=%r) radius=None" % quality, occlusion)
        disable_postfx(pl)

    print("\nvtk %s, pyvista %s, %dx%d, R = %.3f (%.0f%% of the visible diagonal),"
          " %d reference rays/pixel, %d px compared"
          % (pv.vtk_version_info, pv.__version__, SIZE[0], SIZE[1], radius,
             100 * RADIUS_FRACTION, 256, int(mask.sum())))
    print("| method | RMSE vs reference AO | frame ms (median of %d) |" % FRAMES)
    print("|---|---|---|")
    for name, error, ms in rows:
        print("| %s | %.3f | %.1f |" % (name, error, ms))
    pl.close()


def test_subplots_enable_ssao_beside_enable_postfx():
    """Mean darkening per subplot of a 2x2 layout (pyvista#4939: vtkSSAOPass before
    VTK 9.6 in renderers not at the window's origin). Printed, not asserted."""
    pl = pv.Plotter(shape=(2, 2), off_screen=True, window_size=(600, 600))
    for i, mesh in enumerate(meshes()):
        pl.subplot(i // 2, i % 2)
        ground_scene(pl, mesh)
    # Row 0 of luminance() is the bottom: subplot (1, 0) is the one at the origin.
    plain = luminance(pl)

    def darkening():
        image = luminance(pl)
        h, w = image.shape
        cells = {(1 - r, c): (plain - image)[r * h // 2:(r + 1) * h // 2, c * w // 2:(c + 1) * w // 2]
                 for r in range(2) for c in range(2)}
        return " ".join("%s %.4f" % (key, cells[key].mean()) for key in sorted(cells))

    for renderer in pl.renderers:
        renderer.enable_ssao(radius=0.2)
    ssao = darkening()
    for renderer in pl.renderers:
        renderer.disable_ssao()
    enable_postfx(pl, radius=0.2, fxaa=False)
    ours = darkening()
    print("\nmean darkening (luminance, 0-1) per subplot (row, col), vtk %s:" % (pv.vtk_version_info,))
    print("  enable_ssao(radius=0.2):   ", ssao)
    print("  enable_postfx(radius=0.2): ", ours)
    pl.close()
