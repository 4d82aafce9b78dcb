"""Renders the rank-independence scene with pvbatch (serial or under mpiexec).

Usage: scripts/pvbatch.sh [-np N] render_ranks.py OUTPUT_DIR

The scene of render_scene.py. Writes, for N ranks, OUTPUT_DIR/np<N>-<variant>.png:
  postfx     PostFXRenderView, AO on (Horizon, automatic radius)
  postfx-off PostFXRenderView, AO off (the plain image)
  postfx-temporal  AO on with PostFXAOTemporal, after an orbit of 6 frames
  postfx-moved     AO on without it, at the orbit's last camera
  paraview   RenderView with ParaView's own UseAmbientOcclusion
  plain      RenderView without AO
and np<N>-ranks.txt with the number of ranks and pieces that had data.
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_scene

output = sys.argv[1]
os.makedirs(output, exist_ok=True)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
size = render_scene.SIZE

distributed = render_scene.build()
setup = lambda view: render_scene.setup(view, distributed)


def save(view, name):
    Render(view)
    SaveScreenshot(os.path.join(output, 'np%d-%s.png' % (ranks, name)), view,
                   ImageResolution=size)


postfx = setup(CreateView('PostFXRenderView'))
save(postfx, 'postfx')
postfx.PostFXAmbientOcclusion = 0
save(postfx, 'postfx-off')
postfx.PostFXAmbientOcclusion = 1
postfx.PostFXAOTemporal = 1
for frame in range(6):
    postfx.GetActiveCamera().Azimuth(1.0)
    Render(postfx)
save(postfx, 'postfx-temporal')
postfx.PostFXAOTemporal = 0
save(postfx, 'postfx-moved')
Delete(postfx)

paraview_view = setup(CreateView('RenderView'))
save(paraview_view, 'plain')
paraview_view.UseAmbientOcclusion = 1
save(paraview_view, 'paraview')

with open(os.path.join(output, 'np%d-ranks.txt' % ranks), 'w') as f:
    f.write('%d\n' % ranks)
print('render_ranks: %d rank(s), images in %s' % (ranks, output))
