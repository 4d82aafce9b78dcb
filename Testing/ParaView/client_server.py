"""pvpython client of `mpiexec -np 2 pvserver`: renders render_ranks.py's scene in
a PostFXRenderView on the server and saves it.

Usage (see run_paraview_tests.sh): pvpython client_server.py PORT PLUGIN OUTPUT.png
"""
import sys

from paraview.simple import *

port, plugin, output = int(sys.argv[1]), sys.argv[2], sys.argv[3]
Connect('localhost', port)
LoadPlugin(plugin, remote=False, ns=globals())
LoadPlugin(plugin, remote=True, ns=globals())

import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_scene
view = render_scene.setup(CreateView('PostFXRenderView'), render_scene.build())
Render(view)
SaveScreenshot(output, view, ImageResolution=render_scene.SIZE)
print('client_server: saved', output)
