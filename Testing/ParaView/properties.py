"""PostFXRenderView's properties: each round-trips (proxy and the server-side
view's PrintSelf agree), bad values clamp with a warning (counted by the
caller from stderr), and names work from Python (view.PostFXAOMethod =
'Horizon'). Run with pvbatch (scripts/pvbatch.sh); the caller checks the
last line, "properties: 0 failure(s)": pvbatch 5.11 crashes at exit after a
sys.exit() in the script, with any view (measured with a plain RenderView)."""

from paraview.simple import *
from paraview import servermanager

view = CreateView('PostFXRenderView')
sphere = Sphere()
Show(sphere, view)
Render(view)
failures = []


def server_value(name):
    # The view object itself (builtin session); its PrintSelf lists the settings.
    for line in str(view.GetClientSideObject()).splitlines():
        if line.strip().startswith(name + ':'):
            return line.split(':', 1)[1].split('(')[0].strip()
    return None


def expect(name, shown):
    value = server_value(name)
    if value != shown:
        failures.append('%s: server has %r, expected %r' % (name, value, shown))


defaults = {'PostFXAmbientOcclusion': 1, 'PostFXAOMethod': 'Horizon', 'PostFXAOQuality': 'High',
            'PostFXAORadius': 0.0, 'PostFXAOTemporal': 0, 'PostFXBloom': 0}
for name, value in defaults.items():
    if getattr(view, name) != value:
        failures.append('default %s = %r, expected %r' % (name, getattr(view, name), value))

# Valid values: the proxy returns what was set, the view holds it.
for name, value, shown in [
        ('PostFXAmbientOcclusion', 0, '0'), ('PostFXAmbientOcclusion', 1, '1'),
        ('PostFXAOMethod', 'Crytek', 'Crytek'), ('PostFXAOMethod', 'DepthOnly', 'DepthOnly'),
        ('PostFXAOMethod', 'Hemisphere', 'Hemisphere'), ('PostFXAOMethod', 'Horizon', 'Horizon'),
        ('PostFXAOQuality', 'Low', '0'), ('PostFXAOQuality', 'Ultra', '3'),
        ('PostFXAORadius', 0.25, '0.25'), ('PostFXAOIntensity', 2.5, '2.5'),
        ('PostFXAOTemporal', 1, '1'), ('PostFXAOTemporal', 0, '0'),
        ('PostFXBloom', 1, '1'), ('PostFXBloomThreshold', 0.75, '0.75'),
        ('PostFXBloomStrength', 3.0, '3')]:
    setattr(view, name, value)
    Render(view)
    if getattr(view, name) != value:
        failures.append('%s: proxy returned %r after %r' % (name, getattr(view, name), value))
    expect(name, shown)

# Out of range, past the GUI's domains: clamped by the view, with a warning each.
for name, value, shown in [('PostFXAOIntensity', -5.0, '0'), ('PostFXAORadius', -1.0, '0'),
                           ('PostFXBloomStrength', 1e9, '100'), ('PostFXAOMethod', 7, 'Horizon'),
                           ('PostFXAOQuality', -2, '0'), ('PostFXBloomThreshold', -1.0, '0')]:
    servermanager.vtkSMPropertyHelper(view.SMProxy, name).Set(value)
    view.SMProxy.UpdateVTKObjects()
    expect(name, shown)
Render(view)

# The automatic radius follows the data: 0.05 x the bounds diagonal.
view.PostFXAORadius = 0
Render(view)
in_use = float(str(view.GetClientSideObject()).split('(in use ')[1].split(')')[0])
b = sphere.GetDataInformation().GetBounds()
diagonal = sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)) ** 0.5
if abs(in_use - 0.05 * diagonal) > 1e-6 * diagonal:
    failures.append('automatic radius %g, expected %g' % (in_use, 0.05 * diagonal))

for failure in failures:
    print('FAILED: ' + failure)
Delete(view)
print('properties: %d failure(s)' % len(failures))
