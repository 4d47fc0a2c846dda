#!/usr/bin/python3
"""Jet-front table and front views of the free-jet comparison (Figs. 12-13).

usage: plot_free_jet.py OUT_DIR RUN [RUN ...]   (RUN: a folder under OUT_DIR written by rsph run)
Prints the Markdown table of jet-front distances (jet_front.csv of each run) and writes
OUT_DIR/free_jet_slices.png: the slab -9 m < y < 9 m seen from the front at the paper's times
1.5 s and 3.0 s where the runs have snapshots there, else at the last two output times; jet gas
(Origin 1) red, ambient blue; the view ends at 1.5 times the highest jet gas.
"""
import csv
import glob
import os
import sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, runs = sys.argv[1], sys.argv[2:]
if not runs:
    sys.exit(__doc__)
fronts = {}
for r in runs:
    with open(os.path.join(out, r, "jet_front.csv")) as f:
        fronts[r] = list(csv.DictReader(f))
times = [row["time"] for row in fronts[runs[0]]][1:]
print("| t [s] | " + " | ".join(runs) + " | momentum estimate |")
print("|---" * (len(runs) + 2) + "|")
for k, t in enumerate(times, start=1):
    cells = [f"{float(fronts[r][k]['jet_front']):.1f}" for r in runs]
    print(f"| {float(t):g} | " + " | ".join(cells) + f" | {float(fronts[runs[0]][k]['momentum_estimate']):.1f} |")

def snapshot_time(path):
    with h5py.File(path, "r") as f:
        return float(f["Header"].attrs["Time"])


snaps = sorted(glob.glob(os.path.join(out, runs[0], "snapshot_*.h5")))
paper = [s for s in snaps if any(abs(snapshot_time(s) - t) < 1e-9 for t in (1.5, 3.0))]
shown = paper if len(paper) == 2 else snaps[-2:]
panels = {}  # (snapshot, run) -> (x, origin, time)
for snap in shown:
    for r in runs:
        with h5py.File(os.path.join(out, r, os.path.basename(snap)), "r") as f:
            panels[snap, r] = (f["PartType0/Coordinates"][:], f["PartType0/Origin"][:], float(f["Header"].attrs["Time"]))
# Show the box up to 1.5 times the highest jet gas (in steps of 50 m), not the empty top of a tall box.
top = max(x[:, 2].max() for x, _, _ in panels.values())
jet_top = max((x[o == 1, 2].max() for x, o, _ in panels.values() if (o == 1).any()), default=top)
z_hi = min(top, 50.0 * (int(1.5 * jet_top / 50.0) + 1))
fig, axes = plt.subplots(len(shown), len(runs), figsize=(3.2 * len(runs), 1.0 + 4.5 * len(shown) * min(1.0, z_hi / 200.0)),
                         squeeze=False)
for row, snap in enumerate(shown):
    for col, r in enumerate(runs):
        ax = axes[row][col]
        x, o, t = panels[snap, r]
        slab = (x[:, 1] > -9.0) & (x[:, 1] < 9.0) & (x[:, 2] <= z_hi)
        for origin, colour in ((0, "tab:blue"), (1, "tab:red")):
            s = slab & (o == origin)
            ax.scatter(x[s, 0], x[s, 2], s=2, c=colour, linewidths=0)
        ax.set_aspect("equal")
        ax.set_ylim(-0.02 * z_hi, z_hi)
        ax.set_title(f"{r}, t = {t:g} s", fontsize=9)
        ax.set_xlabel("x [m]")
        if col == 0:
            ax.set_ylabel("z [m]")
fig.tight_layout()
path = os.path.join(out, "free_jet_slices.png")
fig.savefig(path, dpi=90)
print(f"wrote {path}")
