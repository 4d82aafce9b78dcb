"""AO in every subplot of a 2x2 PyVista layout (the picture in docs/python.md).

    python pyvista_subplots.py [--screenshot FILE]
"""
import sys

import pyvista as pv
from postfx.pyvista import enable_postfx

meshes = [pv.ParametricTorus(ringradius=0.7, crosssectionradius=0.3).translate((0, 0, -0.2)),
          pv.Sphere(radius=0.5), pv.Cube(), pv.Cylinder(radius=0.4, height=1.0, direction=(0, 0, 1))]
shot = sys.argv[2] if sys.argv[1:2] == ["--screenshot"] else None
pl = pv.Plotter(shape=(2, 2), off_screen=shot is not None, window_size=(800, 800))
for i, mesh in enumerate(meshes):
    pl.subplot(i // 2, i % 2)
    pl.add_mesh(mesh, color="white")
    pl.add_mesh(pv.Plane(i_size=3, j_size=3, center=(0, 0, -0.5)), color="white")
    pl.camera_position = [(3, -3, 2.5), (0, 0, -0.2), (0, 0, 1)]
enable_postfx(pl)  # Horizon AO, radius 5% of each renderer's visible diagonal, FXAA
pl.show(screenshot=shot)
