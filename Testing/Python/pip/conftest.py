"""Shared helpers of the pip/PyVista tests: scenes, GL object counts, images."""
import ctypes
import ctypes.util
import os
import pathlib
import time

import numpy as np
import pytest

BASELINES = pathlib.Path(__file__).parent / "baselines"
# POSTFX_UPDATE_BASELINES=1 writes the images instead of comparing them.
UPDATE = os.environ.get("POSTFX_UPDATE_BASELINES") == "1"


def ground_scene(plotter, mesh):
    """A mesh on a ground plane, lit by PyVista's default lights, fixed camera."""
    plotter.add_mesh(mesh, color="white")
    plotter.add_mesh(pyvista_module().Plane(i_size=3, j_size=3, center=(0, 0, -0.5)),
                     color="white")
    plotter.camera_position = [(3, -3, 2.5), (0, 0, -0.2), (0, 0, 1)]


def pyvista_module():
    import pyvista
    return pyvista


def meshes():
    """Four different meshes, one per subplot of a 2x2 layout."""
    pv = pyvista_module()
    return [
        pv.ParametricTorus(ringradius=0.7, crosssectionradius=0.3).translate((0, 0, -0.2)),
        pv.Sphere(radius=0.5),
        pv.Cube(),
        pv.Cylinder(radius=0.4, height=1.0, direction=(0, 0, 1)),
    ]


def grid_plotter(window_size):
    """An offscreen 2x2 plotter, one of meshes() on the ground in each subplot."""
    pl = pyvista_module().Plotter(shape=(2, 2), off_screen=True, window_size=window_size)
    for i, mesh in enumerate(meshes()):
        pl.subplot(i // 2, i % 2)
        ground_scene(pl, mesh)
    return pl


def screenshot(plotter):
    """Render now and read the window back as float RGB, row 0 at the top."""
    plotter.render()
    return plotter.screenshot(return_img=True).astype(np.float64)


def compare_with_baseline(name, image):
    """Root-mean-square difference (8-bit levels) against baselines/NAME.png."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
    path = BASELINES / (name + ".png")
    if UPDATE:
        data = vtkImageData()
        h, w = image.shape[:2]
        data.SetDimensions(w, h, 1)
        pixels = np.flipud(image).reshape(-1, 3).round().astype(np.uint8)
        data.GetPointData().SetScalars(numpy_to_vtk(pixels))
        writer = vtkPNGWriter()
        writer.SetFileName(str(path))
        writer.SetInputData(data)
        writer.Write()
        return 0.0
    if not path.exists():
        pytest.fail("no baseline %s: run with POSTFX_UPDATE_BASELINES=1" % path)
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    w, h, _ = reader.GetOutput().GetDimensions()
    base = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    base = np.flipud(base.reshape(h, w, 3)).astype(np.float64)
    assert base.shape == image.shape, "size %s, baseline %s" % (image.shape, base.shape)
    return float(np.sqrt(np.mean((base - image) ** 2)))


class GLObjects:
    """Counts of live OpenGL names (textures, framebuffers, renderbuffers, buffers).

    glIsTexture(n) and friends are true for a name that exists; names are
    handed out from 1 upwards and reused after deletion, so a growing count over
    [1, limit) means objects that were never deleted.
    """

    KINDS = ("Texture", "Framebuffer", "Renderbuffer", "Buffer")

    def __init__(self, limit=8192):
        self.limit = limit
        lib = ctypes.CDLL(ctypes.util.find_library("GL") or "libGL.so.1")
        get = lib.glXGetProcAddressARB
        get.restype = ctypes.c_void_p
        get.argtypes = [ctypes.c_char_p]
        prototype = ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)
        self.functions = {}
        for kind in self.KINDS:
            address = get(("glIs" + kind).encode())
            assert address, "no glIs%s" % kind
            self.functions[kind] = prototype(address)

    def count(self, render_window):
        render_window.MakeCurrent()
        return {kind: sum(1 for n in range(1, self.limit) if fn(n))
                for kind, fn in self.functions.items()}


@pytest.fixture
def gl_objects():
    return GLObjects()


def frame_ms(window, frames):
    """Median wall-clock time of a frame of a vtkRenderWindow, each ended by glFinish."""
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        times.append(time.perf_counter() - start)
    return 1000.0 * float(np.median(times))
