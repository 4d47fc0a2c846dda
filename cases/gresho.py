#!/usr/bin/python3
"""The Gresho-Chan vortex (rsph run cases/gresho.yaml): L1(v_phi) against the exact steady
v_phi(r) at the last snapshot, over every particle, and the kinetic energy lost since t = 0.
Usage: gresho.py RUN... [--plot OUT.png]
  prints one JSON line per run (a run that failed: its failure); the figure shows the runs that finished.
  ctest checks the coarse runs with cases/multid_check.py."""
import pathlib

import numpy as np

import snapshots


def exact_vphi(r):
    return np.where(r < 0.2, 5.0 * r, np.where(r < 0.4, 2.0 - 5.0 * r, 0.0))


def vphi(s):
    r, d = snapshots.radius(s, (0.5, 0.5))
    v = s["v"][:, :2]
    return r, (d[:, 0] * v[:, 1] - d[:, 1] * v[:, 0]) / np.maximum(r, 1e-300)


def measure(run):
    failed = snapshots.failure_record(run)
    if failed:
        return failed
    ser = snapshots.series(run)
    first, last = ser[0], ser[-1]
    r, vp = vphi(last)
    ke = lambda s: 0.5 * float((s["m"] * (s["v"] ** 2).sum(axis=1)).sum())
    return {"run": pathlib.Path(run).name, "label": snapshots.label(run), "n": snapshots.summary(run)["parameters"]["n"],
            "time": last["time"], "l1_vphi": float(np.abs(vp - exact_vphi(r)).mean()),
            "kinetic_loss": 1.0 - ke(last) / ke(first)}


def draw(ax, ok):
    rr = np.linspace(0, 0.5, 400)
    ax.plot(rr, exact_vphi(rr), "k-", lw=1.5, label="exact")
    for run, m in ok:
        r, vp = vphi(snapshots.series(run)[-1])
        rc, vb = snapshots.binned(r, vp)
        ax.plot(rc, vb, ".-", ms=3, lw=0.8, label=f"{m['label']} n={m['n']} (L1 {m['l1_vphi']:.4f})")
    ax.set_xlabel("r")
    ax.set_ylabel("v_phi")
    ax.set_title(f"Gresho-Chan vortex, t = {ok[0][1]['time']:g}")


if __name__ == "__main__":
    snapshots.main(__doc__, measure, draw)
