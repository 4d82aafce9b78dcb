"""postfx.pyvista: screenshots against baselines, every subplot, errors, toggling."""
import subprocess
import sys

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")
from postfx.pyvista import RADIUS_FRACTION, disable_postfx, enable_postfx, visible_diagonal  # noqa: E402

from conftest import (compare_with_baseline, grid_plotter, ground_scene, meshes,  # noqa: E402
                      screenshot)

# RMS difference to a baseline, in 8-bit levels: llvmpipe is deterministic,
# this leaves room for another Mesa's rounding, not for a lost effect.
BASELINE_RMS = 2.0
# Mean darkening of a subplot by the AO, in 8-bit levels (measured: 1.6 to 7.4).
MIN_DARKENING = 0.5


def quadrants(image):
    h, w = image.shape[:2]
    return [image[r * h // 2:(r + 1) * h // 2, c * w // 2:(c + 1) * w // 2]
            for r in range(2) for c in range(2)]


@pytest.fixture
def single():
    pl = pv.Plotter(off_screen=True, window_size=(400, 300))
    ground_scene(pl, meshes()[0])
    yield pl
    pl.close()


@pytest.fixture
def grid():
    pl = grid_plotter((600, 600))
    yield pl
    pl.close()


def test_single_plot(single):
    plain = screenshot(single)
    enable_postfx(single)
    image = screenshot(single)
    darkening = (plain - image).mean()
    rms = compare_with_baseline("pyvista-single", image)
    print("darkening %.2f, RMS to baseline %.3f" % (darkening, rms))
    assert darkening > MIN_DARKENING
    assert rms <= BASELINE_RMS


def test_subplots_2x2(grid):
    """AO in every renderer, the three not at the window's origin included."""
    plain = screenshot(grid)
    enable_postfx(grid)
    image = screenshot(grid)
    darkening = [(p - q).mean() for p, q in zip(quadrants(plain), quadrants(image))]
    rms = compare_with_baseline("pyvista-2x2", image)
    print("darkening per subplot %s, RMS to baseline %.3f"
          % (["%.2f" % d for d in darkening], rms))
    assert min(darkening) > MIN_DARKENING
    assert rms <= BASELINE_RMS
    disable_postfx(grid)
    assert np.abs(screenshot(grid) - plain).max() == 0, "disable_postfx leaves the plain image"


def test_radius_follows_visible_bounds(single):
    (ao,) = enable_postfx(single)
    screenshot(single)
    diagonal = visible_diagonal(single.renderer)
    assert ao.GetRadius() == pytest.approx(RADIUS_FRACTION * diagonal)
    single.add_mesh(pv.Sphere(radius=0.3, center=(4, 4, 0)))
    screenshot(single)
    assert visible_diagonal(single.renderer) > diagonal
    assert ao.GetRadius() == pytest.approx(RADIUS_FRACTION * visible_diagonal(single.renderer))
    (fixed,) = enable_postfx(single, radius=0.25)
    screenshot(single)
    assert fixed.GetRadius() == 0.25


def test_chain_order_with_pyvista_passes(single):
    """AO first among PyVista's post passes: SSAA's delegate chain holds it."""
    enable_postfx(single, bloom=True)
    single.renderer.enable_anti_aliasing("ssaa")
    single.render()
    chain = []
    current = single.renderer.GetPass()
    while current is not None and hasattr(current, "GetDelegatePass"):
        chain.append(current.GetClassName())
        current = current.GetDelegatePass()
    assert chain[:3] == ["vtkSSAAPass", "vtkPostFXBloomPass", "vtkPostFXSSAOPass"], chain
    disable_postfx(single)
    assert [single.renderer.GetPass().GetClassName()] == ["vtkSSAAPass"]


def test_temporal(single):
    """temporal=True keeps a history while the camera moves; it follows the camera."""
    (ao,) = enable_postfx(single, temporal=True)
    assert ao.GetTemporal()
    for _ in range(5):
        single.camera.azimuth += 1.0
        screenshot(single)
    moving = screenshot(single)
    (ao,) = enable_postfx(single)
    assert not ao.GetTemporal()
    alone = screenshot(single)
    difference = np.abs(moving - alone).mean()
    print("temporal vs the frame alone: mean difference %.3f levels" % difference)
    assert 0.0 < difference < 1.0


def test_volume_occlusion(single):
    """volume_occlusion=N turns the traced volume occlusion on; meshes render as before."""
    (ao,) = enable_postfx(single)
    assert ao.GetVolumeOcclusionRays() == 0
    before = screenshot(single)
    (ao,) = enable_postfx(single, volume_occlusion=8)
    assert ao.GetVolumeOcclusionRays() == 8
    after = screenshot(single)
    # A mesh scene: its pixels take the method's occlusion either way.
    assert np.abs(after.astype(float) - before.astype(float)).max() <= 1.0


def test_bad_arguments(single):
    with pytest.raises(ValueError, match="ao="):
        enable_postfx(single, ao="gtao")
    with pytest.raises(ValueError, match="quality="):
        enable_postfx(single, quality="best")
    with pytest.raises(ValueError, match="radius="):
        enable_postfx(single, radius=-1)
    with pytest.raises(ValueError, match="volume_occlusion="):
        enable_postfx(single, volume_occlusion=2.5)
    with pytest.raises(ValueError, match="volume_occlusion="):
        enable_postfx(single, volume_occlusion=65)
    with pytest.raises(TypeError, match="Plotter"):
        enable_postfx("plotter")


def test_enable_ssao_is_an_error(single):
    single.enable_ssao()
    with pytest.raises(RuntimeError, match="disable_ssao"):
        enable_postfx(single)
    single.disable_ssao()
    enable_postfx(single)
    single.enable_ssao()
    with pytest.warns(RuntimeWarning, match="enable_ssao"):
        screenshot(single)


def test_import_needs_pyvista():
    code = ("import sys; sys.modules['pyvista'] = None\n"
            "try:\n import postfx.pyvista\nexcept ImportError as e:\n print(e)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert "pip install pyvista" in out.stdout, out.stdout + out.stderr
