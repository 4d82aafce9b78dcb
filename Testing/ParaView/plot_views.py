"""Bar chart of bench_views.py's CSV: frame time per view at each rank count,
as a ratio to RenderView on the same ranks (docs/benchmarks/paraview-views.md).

Usage: /usr/bin/python3 plot_views.py VIEWS.csv OUTPUT.png   (needs python3-matplotlib)
"""
import csv
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
ranks = sorted({int(r['ranks']) for r in rows})
views = []
for r in rows:
    if r['view'] not in views:
        views.append(r['view'])
time = {(int(r['ranks']), r['view']): float(r['ms_median']) for r in rows}

fig, ax = plt.subplots(figsize=(8, 4))
width = 0.8 / len(views)
for i, view in enumerate(views):
    ratios = [time[(n, view)] / time[(n, 'RenderView')] for n in ranks]
    bars = ax.bar([k + i * width for k in range(len(ranks))], ratios, width, label=view)
    ax.bar_label(bars, fmt='%.2f', fontsize=7)
ax.set_xticks([k + 0.4 - width / 2 for k in range(len(ranks))])
ax.set_xticklabels(['np %d' % n for n in ranks])
ax.set_ylabel('frame time / RenderView (same ranks)')
ax.set_title('ParaView 5.11, 1280x720, llvmpipe, 2 cores (median of 15 frames)')
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
