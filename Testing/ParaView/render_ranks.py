"""Renders the rank-independence scene with pvbatch (serial or under mpiexec).

Usage: scripts/pvbatch.sh [-np N] render_ranks.py OUTPUT_DIR

A voxel-block surface (Wavelet > Threshold > ExtractSurface: flat faces
meeting in concave and convex creases on a floor of blocks), redistributed
across the ranks with RedistributeDataSet, so the partition boundaries cut
through creases. Writes, for N ranks, OUTPUT_DIR/np<N>-<variant>.png:
  postfx     PostFXRenderView, AO on (Horizon, automatic radius)
  postfx-off PostFXRenderView, AO off (the plain image)
  paraview   RenderView with ParaView's own UseAmbientOcclusion
  plain      RenderView without AO
and np<N>-ranks.txt with the number of ranks and pieces that had data.
"""
import os
import sys

from paraview.simple import *
from paraview import servermanager

output = sys.argv[1]
os.makedirs(output, exist_ok=True)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
size = [480, 360]

wavelet = Wavelet(WholeExtent=[-12, 12, -12, 12, -6, 6])
blocks = Threshold(Input=wavelet, Scalars=['POINTS', 'RTData'],
                   LowerThreshold=150, UpperThreshold=400)
surface = ExtractSurface(Input=blocks)
distributed = RedistributeDataSet(Input=surface)
distributed.UpdatePipeline()


def setup(view):
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = [0.32, 0.34, 0.43]
    display = Show(distributed, view)
    ColorBy(display, None)
    display.DiffuseColor = [0.85, 0.82, 0.78]
    display.Specular = 0.0
    # After Show, which resets the camera of a view's first data.
    view.CameraPosition = [26, -30, 34]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30
    return view


def save(view, name):
    Render(view)
    SaveScreenshot(os.path.join(output, 'np%d-%s.png' % (ranks, name)), view,
                   ImageResolution=size)


postfx = setup(CreateView('PostFXRenderView'))
save(postfx, 'postfx')
postfx.PostFXAmbientOcclusion = 0
save(postfx, 'postfx-off')
Delete(postfx)

paraview_view = setup(CreateView('RenderView'))
save(paraview_view, 'plain')
paraview_view.UseAmbientOcclusion = 1
save(paraview_view, 'paraview')

with open(os.path.join(output, 'np%d-ranks.txt' % ranks), 'w') as f:
    f.write('%d\n' % ranks)
print('render_ranks: %d rank(s), images in %s' % (ranks, output))
