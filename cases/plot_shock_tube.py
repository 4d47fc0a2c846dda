#!/usr/bin/python3
"""Shock-tube results against the exact Riemann solution, in the manner of Figs. 2-4 of the paper.

usage: plot_shock_tube.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--title TEXT] [--no-zoom]

Each RUN_DIR is an `rsph run` output folder: its last snapshot is plotted against x/t_f, with
the exact solution from the first folder's exact.csv. The second row zooms on the two largest
jumps of the exact density (for Test 1: the shock and the contact).
"""
import csv
import glob
import json
import os
import sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load_run(d):
    snaps = sorted(glob.glob(os.path.join(d, "snapshot_*.h5")))
    if not snaps:
        sys.exit(f"plot_shock_tube: no snapshots in {d}")
    with h5py.File(snaps[-1], "r") as f:
        t = float(f["Header"].attrs["Time"])
        g = f["PartType0"]
        x = g["Coordinates"][:, 0]
        data = dict(x=x, rho=g["Densities"][:], v=g["Velocities"][:, 0], p=g["Pressures"][:],
                    e=g["InternalEnergies"][:])
    order = np.argsort(data["x"])
    return t, {k: v[order] for k, v in data.items()}


def load_exact(d):
    with open(os.path.join(d, "exact.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main(argv):
    out, title, zoom, runs = None, None, True, []
    it = iter(argv)
    for a in it:
        if a == "--title":
            title = next(it)
        elif a == "--no-zoom":
            zoom = False
        elif out is None:
            out = a
        else:
            label, _, d = a.rpartition("=")
            runs.append((label, d))
    if out is None or not runs:
        sys.exit(__doc__)
    loaded = [(label, *load_run(d)) for label, d in runs]
    t = loaded[0][1]
    ex = load_exact(runs[0][1])
    fields = [("rho", "density"), ("v", "velocity"), ("p", "pressure"), ("e", "internal energy")]
    nrow = 2 if zoom else 1
    fig, axes = plt.subplots(nrow, 4, figsize=(18, 4.2 * nrow), squeeze=False)
    styles = ["o", "s", "^", "v", "D", "x"]

    jumps = np.abs(np.diff(ex["rho"]))
    big = sorted(np.argsort(jumps)[-2:])
    centres = [0.5 * (ex["x"][i] + ex["x"][i + 1]) / t for i in big]

    def draw(ax, key, xlim=None):
        ax.plot(ex["x"] / t, ex[key], "k-", lw=1.2, label="exact", zorder=5)
        for k, (label, _, d) in enumerate(loaded):
            ax.plot(d["x"] / t, d[key], styles[k % len(styles)], ms=3.5, mfc="none", label=label, alpha=0.85)
        if xlim:
            ax.set_xlim(*xlim)
            sel = (ex["x"] / t > xlim[0]) & (ex["x"] / t < xlim[1])
            vals = np.concatenate([ex[key][sel]] + [d[key][(d["x"] / t > xlim[0]) & (d["x"] / t < xlim[1])]
                                                    for _, _, d in loaded])
            if vals.size:
                lo, hi = vals.min(), vals.max()
                pad = 0.08 * (hi - lo + 1e-12)
                ax.set_ylim(lo - pad, hi + pad)
        ax.set_xlabel("x / t_f")
        ax.grid(alpha=0.3)

    for j, (key, name) in enumerate(fields):
        draw(axes[0][j], key)
        axes[0][j].set_title(name)
    axes[0][0].legend(fontsize=8)
    if zoom:
        w = 0.12 * (ex["x"][-1] - ex["x"][0]) / t
        plan = [("rho", centres[-1], "density at x/t = %.2f"), ("v", centres[-1], "velocity at x/t = %.2f"),
                ("p", centres[0], "pressure at x/t = %.2f"), ("e", centres[0], "internal energy at x/t = %.2f")]
        for j, (key, c, label) in enumerate(plan):
            draw(axes[1][j], key, (c - w, c + w))
            axes[1][j].set_title("zoom: " + label % c)
    fig.suptitle(title or f"t_f = {t:g}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
