"""The rank-independence scene of the ParaView tests (render_ranks.py,
client_server.py): a voxel-block surface (Wavelet > Threshold > ExtractSurface:
flat faces meeting in concave and convex creases), redistributed across the
ranks (distribute()), so that partition boundaries cut creases."""
from paraview.simple import *
from paraview import servermanager

SIZE = [480, 360]


def build():
    wavelet = Wavelet(WholeExtent=[-12, 12, -12, 12, -6, 6])
    blocks = Threshold(Input=wavelet, Scalars=['POINTS', 'RTData'],
                       LowerThreshold=150, UpperThreshold=400)
    surface = ExtractSurface(Input=blocks)
    distributed = distribute(surface)
    distributed.UpdatePipeline()
    return distributed


def distribute(source):
    """Spatial pieces of `source` across the ranks. ParaView 5.11's
    RedistributeDataSet sends them as XML with raw appended data, which its VTK
    9.2 cannot parse under an expat with reparse deferral (Debian 12's
    2.5.0-1+deb12u2, the CVE-2023-52425 fix: "not well-formed (invalid
    token)" on every rank); D3 sends VTK's legacy format."""
    manager = servermanager.vtkSMProxyManager
    if (manager.GetVersionMajor(), manager.GetVersionMinor()) < (5, 12):
        return D3(Input=source)
    return RedistributeDataSet(Input=source)


def setup(view, source):
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.Background = [0.32, 0.34, 0.43]
    display = Show(source, view)
    ColorBy(display, None)
    display.DiffuseColor = [0.85, 0.82, 0.78]
    display.Specular = 0.0
    # After Show, which resets the camera of a view's first data.
    view.CameraPosition = [26, -30, 34]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.CameraViewAngle = 30
    return view
