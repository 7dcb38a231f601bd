"""Landmarks on the Stanford bunny by the PPD Gaussian process, beside mesh saliency, with
a plot.

    python examples/landmarks_bunny.py [--out DIR] [-n 100]

Uses tests/data/cgal/bunny00.ply.gz (CGAL's bunny, 37,706 vertices). Writes DIR/bunny.png
and DIR/bunny.landmarks.vtu (the PPD prior variance and the landmark order as fields).
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import spdeshape as sd

here = pathlib.Path(__file__).resolve().parent
parser = argparse.ArgumentParser()
parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
parser.add_argument("-n", type=int, default=100)
args = parser.parse_args()
args.out.mkdir(parents=True, exist_ok=True)

bunny = sd.read(here.parent / "tests" / "data" / "cgal" / "bunny00.ply.gz")
print(bunny)

ppd = sd.landmarks(bunny, "ppd", args.n)
sal = sd.landmarks(bunny, "saliency", args.n)
lm = ppd["landmarks"]
print(f"{len(lm)} PPD landmarks, posterior variance {ppd['variances'][0]:.3g} -> {ppd['variances'][-1]:.3g}")

# Geodesic distance from the first landmark, to colour the surface.
dist = sd.geodesic(bunny, int(lm[0]))

order = np.full(bunny.n_vertices, -1.0)
order[lm] = np.arange(len(lm))
bunny.point_fields["ppd_prior"] = ppd["prior"]
bunny.point_fields["landmark_order"] = order
bunny.point_fields["distance_to_first"] = dist
sd.write(args.out / "bunny.landmarks.vtu", bunny)

v = bunny.vertices
fig = plt.figure(figsize=(11, 5))
for i, (name, sel) in enumerate([("PPD", lm), ("mesh saliency", sal["landmarks"])]):
    ax = fig.add_subplot(1, 2, i + 1, projection="3d")
    ax.scatter(v[::7, 0], v[::7, 2], v[::7, 1], c=dist[::7], s=0.5, cmap="viridis", alpha=0.4)
    ax.scatter(v[sel, 0], v[sel, 2], v[sel, 1], c=np.arange(len(sel)), cmap="autumn", s=18, depthshade=False)
    ax.set_title(f"{name}: {len(sel)} landmarks")
    ax.set_axis_off()
    ax.view_init(elev=10, azim=-60)
fig.tight_layout()
fig.savefig(args.out / "bunny.png", dpi=110)
print(f"wrote {args.out / 'bunny.png'}")
