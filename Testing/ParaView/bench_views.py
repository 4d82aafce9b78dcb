"""Frame time of PostFXRenderView against RenderView, with and without ParaView's
own AO, on the rank-independence scene (render_scene.py) at 1280x720.

Usage: scripts/pvbatch.sh [-np N] bench_views.py OUTPUT.csv   (appends rows)

Each view renders 3 warm-up frames, then 15 timed frames; the camera turns by
0.5 degree before every frame, so that AO is recomputed each time (PostFX
reuses an unchanged frame's occlusion). A frame is Render() as pvbatch runs it:
every rank draws its piece, IceT composites, the image-processing pass runs
on the result; timed on rank 0 around Render() and the render window's
WaitForCompletion (glFinish). Columns: ranks,view,ms_median,ms_min.
"""
import os
import statistics
import sys
import time

from paraview.simple import *
from paraview import servermanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_scene

output = sys.argv[1]
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
source = render_scene.build()


def frames(view):
    view.ViewSize = [1280, 720]
    times = []
    for i in range(18):
        view.GetActiveCamera().Azimuth(0.5)
        start = time.perf_counter()
        Render(view)
        view.GetRenderWindow().WaitForCompletion()
        if i >= 3:
            times.append(1000 * (time.perf_counter() - start))
    return statistics.median(times), min(times)


rows = []
for name, make in [
        ('RenderView', lambda: CreateView('RenderView')),
        ('RenderView UseAmbientOcclusion', lambda: CreateView('RenderView', UseAmbientOcclusion=1)),
        ('PostFXRenderView AO off', lambda: CreateView('PostFXRenderView', PostFXAmbientOcclusion=0)),
        ('PostFXRenderView Horizon High', lambda: CreateView('PostFXRenderView'))]:
    view = render_scene.setup(make(), source)
    median, minimum = frames(view)
    rows.append('%d,%s,%.2f,%.2f' % (ranks, name, median, minimum))
    Delete(view)

new = not os.path.exists(output)
with open(output, 'a') as f:
    if new:
        f.write('ranks,view,ms_median,ms_min\n')
    f.write('\n'.join(rows) + '\n')
print('\n'.join(rows))
