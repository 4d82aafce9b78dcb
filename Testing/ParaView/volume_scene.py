"""A mesh and a volume in one PostFXRenderView (pvbatch, 1 or N ranks).

Usage: scripts/pvbatch.sh [-np N] volume_scene.py OUTPUT_DIR
Writes np<N>-volume-ao.png (AO on) and np<N>-volume-off.png (AO off). What
the docs promise (checked by run_paraview_tests.sh): on one rank the meshes
get AO, the volume none, no warning; on N ranks ParaView composites in order
(no depth), so AO is skipped with one warning and the image is the AO-off
image, volume included."""
import os
import sys

from paraview.simple import *
from paraview import servermanager

output = sys.argv[1]
os.makedirs(output, exist_ok=True)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
view = CreateView('PostFXRenderView')
view.ViewSize = [320, 240]
view.OrientationAxesVisibility = 0
wavelet = Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
volume = Show(wavelet, view)
volume.SetRepresentationType('Volume')
floor = Show(Box(XLength=60, YLength=60, ZLength=2, Center=[0, 0, -11]), view)
ball = Show(Sphere(Radius=5, Center=[16, -16, -5], ThetaResolution=48, PhiResolution=48), view)
view.CameraPosition = [30, -40, 30]
view.CameraFocalPoint = [0, 0, -5]
view.CameraViewUp = [0, 0, 1]
for name, ao in (('volume-ao', 1), ('volume-off', 0)):
    view.PostFXAmbientOcclusion = ao
    Render(view)
    Render(view)  # a second frame: the warning must not repeat
    SaveScreenshot(os.path.join(output, 'np%d-%s.png' % (ranks, name)), view,
                   ImageResolution=view.ViewSize)
