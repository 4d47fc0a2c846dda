#!/usr/bin/python3
"""Jet-front table and front views of the free-jet comparison (Figs. 12-13).

usage: plot_free_jet.py OUT_DIR RUN [RUN ...]   (RUN: a folder under OUT_DIR written by rsph run,
                                                or recorded from one by free_jet_record.py)
Prints the Markdown table of jet-front distances (jet_front.csv of each run) and writes
OUT_DIR/free_jet_slices.png: the slab -9 m < y < 9 m seen from the front at the paper's times
1.5 s and 3.0 s where every run has them, else at the last two output times they share; jet gas
(Origin 1) red, ambient blue, the jet-front distance of that time as a dashed line; the view ends
at 1.5 times the highest jet gas.
"""
import glob
import io
import json
import os
import sys

import h5py
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import jet_fronts  # noqa: E402

out, runs = sys.argv[1], sys.argv[2:]
if not runs:
    sys.exit(__doc__)
fronts = jet_fronts.read(out, runs)
print("\n".join(jet_fronts.markdown(fronts, runs)))

for r in runs:  # where each run comes from: runs assembled one by one may come from several builds
    try:
        with open(os.path.join(out, r, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        continue
    print(f"{r}: t = {s['time']:g} s, {s['steps']} steps, {s.get('wall_seconds_total', s['wall_seconds']):,.0f} s of "
          f"wall time on {s['threads']} threads, {s.get('particles', {}).get('max', '?')} particles at most, "
          f"build {s.get('build_id', '?')}")


def slabs(d):
    """time -> loader of (x, z, origin) in the slab -9 m < y < 9 m, from snapshots or slab_*.npz."""
    found = {}
    for path in glob.glob(os.path.join(d, "snapshot_*.h5")):
        with h5py.File(path, "r") as f:
            t = float(f["Header"].attrs["Time"])

        def load(path=path):
            with h5py.File(path, "r") as f:
                x, o = f["PartType0/Coordinates"][:], f["PartType0/Origin"][:]
            keep = (x[:, 1] > -9.0) & (x[:, 1] < 9.0)
            return x[keep, 0], x[keep, 2], o[keep]
        found[t] = load
    for path in glob.glob(os.path.join(d, "slab_*.npz")):
        def load(path=path):
            with np.load(path) as f:
                return f["x"], f["z"], f["origin"]
        with np.load(path) as f:
            found.setdefault(float(f["time"]), load)
    return found


def label(run):
    """The comparison's run names as the paper writes them (sph_a0.3 -> SPH alpha = 0.3)."""
    if run.startswith("sph_a"):
        return f"SPH $\\alpha$ = {run[5:]}"
    return {"gsph": "GSPH", "rsph": "RSPH"}.get(run, run)


def front_at(run, t):
    rows = [row for row in fronts[run] if abs(float(row["time"]) - t) < 1e-9]
    return float(rows[0]["jet_front"]) if rows else None


frames = {r: slabs(os.path.join(out, r)) for r in runs}
common = sorted(set.intersection(*(set(f) for f in frames.values())))
paper = [t for t in common if any(abs(t - p) < 1e-9 for p in (1.5, 3.0))]
shown = paper if len(paper) == 2 else common[-2:]
if not shown:
    sys.exit("plot_free_jet.py: the runs share no snapshot time: no figure")
panels = {(t, r): frames[r][t]() + (t,) for t in shown for r in runs}  # -> (x, z, origin, time)
# Show the box up to 1.5 times the highest jet gas (in steps of 50 m), not the empty top of a tall box.
top = max(z.max() for _, z, _, _ in panels.values())
jet_top = max((z[o == 1].max() for _, z, o, _ in panels.values() if (o == 1).any()), default=top)
z_hi = min(top, 50.0 * (int(1.5 * jet_top / 50.0) + 1))
fig, axes = plt.subplots(len(shown), len(runs), figsize=(3.2 * len(runs), 1.0 + 4.5 * len(shown) * min(1.0, z_hi / 200.0)),
                         squeeze=False)
for row, time in enumerate(shown):
    for col, r in enumerate(runs):
        ax = axes[row][col]
        x, z, o, t = panels[time, r]
        below = z <= z_hi
        for origin, colour in ((0, "tab:blue"), (1, "tab:red")):
            s = below & (o == origin)
            ax.scatter(x[s], z[s], s=2, c=colour, linewidths=0)
        ax.set_aspect("equal")
        ax.set_ylim(-0.02 * z_hi, z_hi)
        front = front_at(r, t)
        if front is not None:  # the front is measured from the nozzle, at z = 0
            ax.axhline(front, color="k", linestyle="--", linewidth=0.8)
        ax.set_title(f"{label(r)}, t = {t:g} s" + (f"\nfront {front:.1f} m" if front is not None else ""),
                     fontsize=9)
        ax.set_xlabel("x [m]")
        if col == 0:
            ax.set_ylabel("z [m]")
fig.tight_layout()
path = os.path.join(out, "free_jet_slices.png")
buf = io.BytesIO()
fig.savefig(buf, dpi=90)
# The figure has a few flat colours and their antialiased blends: mapped onto a fixed palette of
# those (not an adaptive one, which can drop the few red pixels of a young jet) it is a quarter of
# the RGBA file.
ramp = np.linspace(0.0, 1.0, 16)[:, None]
white, black = np.ones(3), np.zeros(3)
red, blue = (np.array(matplotlib.colors.to_rgb(c)) for c in ("tab:red", "tab:blue"))
pairs = ((black, white), (red, white), (blue, white), (red, blue), (black, red), (black, blue))
palette = np.vstack([a + ramp * (b - a) for a, b in pairs])
pal = Image.new("P", (1, 1))
pal.putpalette([int(round(255 * v)) for v in palette.ravel()])
Image.open(buf).convert("RGB").quantize(palette=pal, dither=Image.Dither.NONE).save(path, optimize=True)
print(f"wrote {path}")
