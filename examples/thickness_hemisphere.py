"""Cortical thickness of a hemisphere from its pial and white surfaces, compared with
FreeSurfer's, with a plot.

    python examples/thickness_hemisphere.py [--out DIR]

Uses the fsaverage5 left hemisphere shipped in tests/data (TetGen must be installed:
`apt-get install tetgen`). Writes DIR/thickness.png and DIR/lh.thickness.vtu.
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import spdeshape as sd

here = pathlib.Path(__file__).resolve().parent
data = here.parent / "tests" / "data" / "fsaverage5"
parser = argparse.ArgumentParser()
parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."))
out = parser.parse_args().out
out.mkdir(parents=True, exist_ok=True)

# The gray-matter tet mesh between the two surfaces (medial wall found automatically).
pial = sd.read(data / "pial_left.gii.gz")
white = sd.read(data / "white_left.gii.gz")
gm, report = sd.gm_mesh(pial, white)
print(gm, f"({report['input_vertices']} vertices per surface)")

# Thickness along the heat-flow streamlines, one value per surface vertex.
t = sd.thickness(gm)
ours = t["per_input"]
freesurfer = next(iter(sd.read(data / "thick_left.gii.gz").values()))
cortex = (ours > 0) & (freesurfer > 0)
r = np.corrcoef(ours[cortex], freesurfer[cortex])[0, 1]
print(f"mean thickness {ours[cortex].mean():.3f} mm (FreeSurfer {freesurfer[cortex].mean():.3f} mm), r = {r:.3f}")

# The surface coloured by thickness, for ParaView or `spdeshape view`.
pial.point_fields["thickness"] = ours
sd.write(out / "lh.thickness.vtu", pial)

fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4.2))
a.hist([ours[cortex], freesurfer[cortex]], bins=60, range=(0, 5), label=["spdeshape (streamlines)", "FreeSurfer"])
a.set_xlabel("thickness (mm)")
a.set_ylabel("vertices")
a.legend()
b.scatter(freesurfer[cortex], ours[cortex], s=1, alpha=0.3)
b.plot([0, 5], [0, 5], "k--", lw=1)
b.set_xlabel("FreeSurfer (mm)")
b.set_ylabel("spdeshape (mm)")
b.set_title(f"fsaverage5 left hemisphere, r = {r:.3f}")
fig.tight_layout()
fig.savefig(out / "thickness.png", dpi=120)
print(f"wrote {out / 'thickness.png'}")
