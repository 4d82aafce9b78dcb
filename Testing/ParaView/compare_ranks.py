"""Checks the images render_ranks.py wrote: PostFX's AO must not depend on the
number of ranks, and must change the image.

Usage (run with /usr/bin/python3):
  compare_ranks.py OUTPUT_DIR N [N ...]       the checks below
  compare_ranks.py --baseline BASELINE IMAGE  the regression image: >= 45 dB
  compare_ranks.py --against REFERENCE IMAGE  the same image: >= 55 dB
  compare_ranks.py --volume OUTPUT_DIR        volume_scene.py's images: on 1 rank
      AO changes the image (the meshes), on 2 ranks it does not (skipped)

For each N: PSNR of np<N>-postfx.png against np1-postfx.png >= 55 dB, and
the same for AO off. AO on vs off over the same ranks must differ visibly
(PSNR < 40 dB and at least 2% of the pixels darker by 4 levels or more).
ParaView's own UseAmbientOcclusion is measured the same way and printed (its
seam along the partition boundaries), not asserted. Exit 1 on a failed check.
"""
import math
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3].astype(numpy.float64)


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

for n in counts:
    for variant in ('postfx', 'postfx-off', 'plain', 'paraview'):
        p = psnr(image(n, variant), image(1, variant))
        print('np %d vs np 1, %-10s: PSNR %5.1f dB, %.2f%% of pixels differ'
              % (n, variant, p, 100 * differing(image(n, variant), image(1, variant))))
        if variant.startswith('postfx'):
            check(p >= 55, 'np %d: %s agrees with np 1 to >= 55 dB' % (n, variant))
sys.exit(0 if ok else 1)
