#!/usr/bin/python3
"""The 3D Sedov-Taylor blast (rsph run cases/sedov.yaml) against the similarity solution at the
last snapshot: shock radius R = xi_0 (E t^2 / rho_0)^(1/5), xi_0 = 1.1517 for gamma = 5/3, and
the profile rho(r / R) of Landau & Lifshitz (Fluid Mechanics, Sec. 106), peaking at the strong
shock's (gamma + 1)/(gamma - 1) = 4. Measured from the particles binned in radius (width 0.01):
the shock radius (the bin of the highest density) and that peak density.
Usage: sedov.py RUN... [--plot OUT.png]  (one JSON line per run; a run that failed: its failure)"""
import pathlib

import numpy as np

import snapshots

XI0 = 1.1517  # gamma = 5/3, 3D


def similarity_profile(gamma, samples=400):
    """(r / R, rho / rho_0) of the 3D blast, from the parametric solution in V."""
    nu1 = -(13 * gamma**2 - 7 * gamma + 12) / ((3 * gamma - 1) * (2 * gamma + 1))
    nu2 = 5 * (gamma - 1) / (2 * gamma + 1)
    nu3 = 3 / (2 * gamma + 1)
    nu4 = -nu1 / (2 - gamma)
    nu5 = 2 / (gamma - 2)
    v = np.linspace(1 / gamma + 1e-9, 2 / (gamma + 1), samples)
    a = (gamma + 1) / (7 - gamma) * (5 - (3 * gamma - 1) * v)
    b = (gamma + 1) / (gamma - 1) * (gamma * v - 1)
    c = (gamma + 1) / (gamma - 1) * (1 - v)
    xi = (((gamma + 1) * v / 2) ** -2 * a**nu1 * b**nu2) ** 0.2
    rho = (gamma + 1) / (gamma - 1) * b**nu3 * a**nu4 * c**nu5
    return xi, rho


def measure(run):
    failed = snapshots.failure_record(run)
    if failed:
        return failed
    summ = snapshots.summary(run)
    par = summ["parameters"]
    s = snapshots.series(run)[-1]
    t = s["time"]
    r, _ = snapshots.radius(s, (0.0, 0.0, 0.0))
    rc, rb = snapshots.binned(r, s["rho"])
    k = int(np.argmax(rb))
    exact = XI0 * (par["energy"] * t**2 / 1.0) ** 0.2
    return {"run": pathlib.Path(run).name, "label": snapshots.label(run), "n": par["n"], "time": t, "shock_radius": float(rc[k]),
            "shock_radius_exact": exact, "peak_rho": float(rb[k])}


def draw(ax, ok):
    xi, rho = similarity_profile(5.0 / 3.0)
    R = ok[0][1]["shock_radius_exact"]
    ax.plot(np.r_[xi, 1.0, 1.0, 1.5] * R, np.r_[rho, 4.0, 1.0, 1.0], "k-", lw=1.5, label="similarity solution")
    for run, m in ok:
        s = snapshots.series(run)[-1]
        r, _ = snapshots.radius(s, (0.0, 0.0, 0.0))
        rc, rb = snapshots.binned(r, s["rho"])
        ax.plot(rc, rb, ".-", ms=3, lw=0.8, label=f"{m['label']} n={m['n']}")
    ax.set_xlabel("r")
    ax.set_ylabel("rho")
    ax.set_xlim(0, 0.5)
    ax.set_title(f"3D Sedov-Taylor, t = {ok[0][1]['time']:g}")


if __name__ == "__main__":
    snapshots.main(__doc__, measure, draw)
