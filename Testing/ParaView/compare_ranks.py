"""Checks the images render_ranks.py wrote: PostFX's AO must not depend on the
number of ranks, and must change the image.

Usage (run with /usr/bin/python3):
  compare_ranks.py OUTPUT_DIR N [N ...]       the checks below
  compare_ranks.py --baseline BASELINE IMAGE  the regression image: >= 45 dB
  compare_ranks.py --against REFERENCE IMAGE  the same image: >= 55 dB
  compare_ranks.py --volume OUTPUT_DIR        volume_scene.py's images: on 1 rank
      AO changes the image (the meshes), on 2 ranks it does not (skipped)
  compare_ranks.py --background OUTPUT_DIR N [N ...]  render_background.py's
      images: the background the same to the bit on N ranks as on 1 (below)

For each N: PSNR of np<N>-postfx.png against np1-postfx.png >= 55 dB, and
the same for AO off and for temporal AO after an orbit (which on 1 rank must
differ from the same frame without history, and stay above 35 dB of it). AO on vs off over the same ranks must differ visibly
(PSNR < 40 dB and at least 2% of the pixels darker by 4 levels or more).
ParaView's own UseAmbientOcclusion is measured the same way and printed (its
seam along the partition boundaries), not asserted.

--background: the geometry mask is np1-bg-mask.png's alpha (AO and FXAA off:
255 where geometry covers the pixel, 0 elsewhere), and must be the same on N
ranks (the geometry does not depend on them). "Outside" is every pixel that
neither geometry nor FXAA reaches: not covered, and no covered pixel among its
8 neighbours (FXAA changes a pixel only where its 3x3 neighbourhood has
contrast, so it blends geometry one pixel out at most). Outside, each case's
image on N ranks must equal np 1's to the bit (all channels, alpha included
for the transparent screenshot), and np 1's must be the expected background:
each channel round(c * 255) of the color (c as a float, as glClearColor gets
it), alpha 0 for the transparent screenshot. The geometry and the one-pixel
ring FXAA blends into must agree with np 1 to >= 55 dB.
Exit 1 on a failed check.
"""
import math
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def read(path, channels=3):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    pixels = pixels.reshape(height, width, -1)
    if pixels.shape[2] < channels:
        sys.exit('FAILED: %s has %d channels, not %d' % (path, pixels.shape[2], channels))
    return pixels[:, :, :channels].astype(numpy.float64)


def psnr(a, b):
    mse = numpy.mean((a - b) ** 2)
    return math.inf if mse == 0 else 10 * math.log10(255.0 ** 2 / mse)


def differing(a, b, levels=1):
    return numpy.mean(numpy.any(numpy.abs(a - b) >= levels, axis=2))


if sys.argv[1] in ('--baseline', '--against'):
    bound = 45 if sys.argv[1] == '--baseline' else 55
    p = psnr(read(sys.argv[3]), read(sys.argv[2]))
    print('%s against %s: PSNR %.1f dB (needs >= %d)' % (sys.argv[3], sys.argv[2], p, bound))
    sys.exit(0 if p >= bound else 1)
if sys.argv[1] == '--volume':
    d = sys.argv[2]
    one = psnr(read(d + '/np1-volume-ao.png'), read(d + '/np1-volume-off.png'))
    two = psnr(read(d + '/np2-volume-ao.png'), read(d + '/np2-volume-off.png'))
    print('mesh + volume, AO on vs off: 1 rank %.1f dB, 2 ranks %.1f dB' % (one, two))
    sys.exit(0 if one < 45 and two == math.inf else 1)

def background_check(folder, counts):
    """--background (see the module's documentation). Returns whether all passed."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from render_background import BACKGROUNDS
    ok = True
    path = lambda n, case: os.path.join(folder, 'np%d-bg-%s.png' % (n, case))
    mask = read(path(1, 'mask'), 4)[:, :, 3]
    covered = mask != 0
    if not numpy.all((mask == 0) | (mask == 255)) or covered.mean() < 0.05 or covered.mean() > 0.95:
        print('FAILED: np 1: the geometry mask is not a clean silhouette')
        return False
    reached = numpy.pad(covered, 1)
    reached = numpy.logical_or.reduce([reached[1 + dy:reached.shape[0] - 1 + dy,
                                               1 + dx:reached.shape[1] - 1 + dx]
                                       for dy in (-1, 0, 1) for dx in (-1, 0, 1)])
    outside = ~reached
    print('background: %.1f%% of the pixels covered, %.1f%% outside (not covered, not '
          'within FXAA\'s one pixel)' % (100 * covered.mean(), 100 * outside.mean()))
    for n in counts:
        same = numpy.array_equal(read(path(n, 'mask'), 4), read(path(1, 'mask'), 4))
        print('np %d: geometry mask %s np 1\'s' % (n, 'equals' if same else 'DIFFERS from'))
        ok = ok and same
    cases = [(case, 3, [int(math.floor(float(numpy.float32(c)) * 255 + 0.5))
                        for c in (palette if use_palette else view)])
             for case, (view, palette, use_palette) in BACKGROUNDS.items()]
    cases.append(('transparent', 4, None))
    for case, channels, expected in cases:
        one = read(path(1, case), channels)
        values = numpy.unique(one[outside].reshape(-1, channels), axis=0)
        wanted = numpy.array([expected]) if expected else None
        if expected is None:
            good = numpy.all(one[outside][:, 3] == 0)
            want = 'alpha 0'
        else:
            good = values.shape[0] == 1 and numpy.array_equal(values, wanted)
            want = str(tuple(expected))
        print('np 1, %-11s: outside %s (needs %s)'
              % (case, ', '.join(str(tuple(int(x) for x in v)) for v in values[:3])
                 + (' and %d more' % (len(values) - 3) if len(values) > 3 else ''), want))
        ok = ok and good
        for n in counts:
            other = read(path(n, case), channels)
            changed = numpy.any(other != one, axis=2)
            inside = ~outside
            mse = numpy.mean((other[inside] - one[inside]) ** 2)
            geometry = math.inf if mse == 0 else 10 * math.log10(255.0 ** 2 / mse)
            print('np %d vs np 1, %-11s: %d pixel(s) differ outside, %d in the geometry '
                  'and its FXAA ring (PSNR there %.1f dB), whole image %.1f dB'
                  % (n, case, changed[outside].sum(), changed[inside].sum(), geometry,
                     psnr(other[:, :, :3], one[:, :, :3])))
            if changed[outside].any():
                print('FAILED: np %d: %s: the background differs from np 1\'s' % (n, case))
                ok = False
            if geometry < 55:
                print('FAILED: np %d: %s: the geometry agrees with np 1 to < 55 dB' % (n, case))
                ok = False
    return ok


if sys.argv[1] == '--background':
    sys.exit(0 if background_check(sys.argv[2], [int(n) for n in sys.argv[3:]]) else 1)

folder, counts = sys.argv[1], [int(n) for n in sys.argv[2:]]
image = lambda n, variant: read(os.path.join(folder, 'np%d-%s.png' % (n, variant)))
ok = True


def check(condition, message):
    global ok
    if not condition:
        print('FAILED: ' + message)
        ok = False


for n in [1] + counts:
    on, off = image(n, 'postfx'), image(n, 'postfx-off')
    darker = numpy.mean(numpy.all(off - on >= 4, axis=2))
    print('np %d: PostFX AO on vs off: PSNR %.1f dB, %.1f%% of pixels darker by >= 4 levels'
          % (n, psnr(on, off), 100 * darker))
    check(psnr(on, off) < 40 and darker >= 0.02, 'np %d: AO visibly changes the image' % n)

# Temporal AO: the history is used (the image differs from the frame alone)
# and follows the camera (no smear: close to the frame alone).
temporal, moved = image(1, 'postfx-temporal'), image(1, 'postfx-moved')
print('np 1: temporal vs the frame alone: PSNR %.1f dB, %.2f%% of pixels differ'
      % (psnr(temporal, moved), 100 * differing(temporal, moved)))
check(differing(temporal, moved) > 0.001, 'np 1: temporal AO uses its history')
check(psnr(temporal, moved) > 35, 'np 1: temporal AO follows the camera')

for n in counts:
    for variant in ('postfx', 'postfx-off', 'postfx-temporal', 'plain', 'paraview'):
        p = psnr(image(n, variant), image(1, variant))
        print('np %d vs np 1, %-10s: PSNR %5.1f dB, %.2f%% of pixels differ'
              % (n, variant, p, 100 * differing(image(n, variant), image(1, variant))))
        if variant.startswith('postfx'):
            check(p >= 55, 'np %d: %s agrees with np 1 to >= 55 dB' % (n, variant))
sys.exit(0 if ok else 1)
