#!/usr/bin/python3
"""The 2D Noh implosion (rsph run cases/noh.yaml) against its exact solution at the last
snapshot: rho = 16 inside the shock at r_s = t/3, rho = 1 + t/r outside it. Measured from the
particles binned in radius (width 0.01): the post-shock density (mean over 0.05 <= r < 0.8 r_s),
the shock radius (where the binned density falls through 10, between post- and pre-shock 16 and
1 + t/r_s = 4), the wall heating (the density of the particles within 0.02 of the centre, which
stays below 16), and L1(rho) over every particle with r < 0.4.
Usage: noh.py RUN... [--plot OUT.png]  (one JSON line per run)"""
import pathlib

import numpy as np

import snapshots


def exact_rho(r, t):
    return np.where(r < t / 3.0, 16.0, 1.0 + t / np.maximum(r, 1e-300))


def measure(run):
    failed = snapshots.failure_record(run)
    if failed:
        return failed
    s = snapshots.series(run)[-1]
    t = s["time"]
    r, _ = snapshots.radius(s, (0.0, 0.0))
    rs = t / 3.0
    post = s["rho"][(r >= 0.05) & (r < 0.8 * rs)]
    rc, rho_b = snapshots.binned(r, s["rho"])
    shock = float("nan")
    for j in range(len(rc) - 1, 0, -1):  # from outside in: the first bin above 10
        if rho_b[j - 1] >= 10.0 > rho_b[j]:
            shock = float(rc[j - 1] + (rho_b[j - 1] - 10.0) / (rho_b[j - 1] - rho_b[j]) * (rc[j] - rc[j - 1]))
            break
    w = r < 0.4
    return {"run": pathlib.Path(run).name, "label": snapshots.label(run), "n": snapshots.summary(run)["parameters"]["n"], "time": t,
            "post_shock_rho": float(post.mean()) if post.size else float("nan"), "shock_radius": shock,
            "shock_radius_exact": rs, "centre_rho": float(s["rho"][r < 0.02].mean()),
            "l1_rho": float(np.abs(s["rho"][w] - exact_rho(r[w], t)).mean())}


def draw(ax, ok):
    rr = np.linspace(1e-3, 0.5, 500)
    ax.plot(rr, exact_rho(rr, ok[0][1]["time"]), "k-", lw=1.5, label="exact")
    for run, m in ok:
        s = snapshots.series(run)[-1]
        r, _ = snapshots.radius(s, (0.0, 0.0))
        rc, rb = snapshots.binned(r, s["rho"])
        ax.plot(rc, rb, ".-", ms=3, lw=0.8, label=f"{m['label']} n={m['n']}")
    ax.set_xlabel("r")
    ax.set_ylabel("rho")
    ax.set_title(f"2D Noh, t = {ok[0][1]['time']:g}")


if __name__ == "__main__":
    snapshots.main(__doc__, measure, draw)
