"""Enabling and disabling 100 times leaves the GL objects (GPU memory) flat."""
import os

import pytest

pv = pytest.importorskip("pyvista")
from postfx.pyvista import disable_postfx, enable_postfx  # noqa: E402

from conftest import grid_plotter, screenshot  # noqa: E402

CYCLES = 100


def rss_mib():
    """Resident memory now: llvmpipe keeps textures in the process's memory."""
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2.0 ** 20


def toggle(name, plotter, gl_objects, enable, disable):
    """GL object counts while enabled, after one enable/render/disable cycle and
    after CYCLES, with the resident memory after the first and the last."""
    window = plotter.render_window
    screenshot(plotter)
    enable()
    screenshot(plotter)
    enabled = gl_objects.count(window)
    disable()
    screenshot(plotter)
    first, first_rss = gl_objects.count(window), rss_mib()
    for _ in range(CYCLES - 1):
        enable()
        screenshot(plotter)
        disable()
        screenshot(plotter)
    last, last_rss = gl_objects.count(window), rss_mib()
    print("\n%s x%d on 4 renderers: GL objects enabled %s, after 1 cycle %s, after %d %s;"
          " resident memory %.1f -> %.1f MiB" % (name, CYCLES, enabled, first, CYCLES, last,
                                                 first_rss, last_rss))
    return enabled, first, last


@pytest.fixture
def grid():
    pl = grid_plotter((300, 300))
    yield pl
    pl.close()


def test_toggle_postfx_keeps_gl_objects_flat(grid, gl_objects):
    enabled, first, last = toggle("enable_postfx/disable_postfx", grid, gl_objects,
                                  lambda: enable_postfx(grid, bloom=True),
                                  lambda: disable_postfx(grid))
    # The counts see PostFX's targets: more textures while it is on.
    assert enabled["Texture"] > first["Texture"]
    assert last == first


def test_toggle_pyvista_ssao_printed(grid, gl_objects):
    """PyVista's own enable_ssao toggled the same way (pyvista#8685): printed only."""
    def enable():
        for renderer in grid.renderers:
            renderer.enable_ssao()

    def disable():
        for renderer in grid.renderers:
            renderer.disable_ssao()
    toggle("enable_ssao/disable_ssao", grid, gl_objects, enable, disable)
