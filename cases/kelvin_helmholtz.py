#!/usr/bin/python3
"""Kelvin-Helmholtz (rsph run cases/kelvin_helmholtz.yaml): the mode amplitude M(t) at every
snapshot exactly as McNally, Lyra & Passy (2012, eqs. 6-9) define it, with the particle volumes
V_i = m_i / rho_i as the cells:
  s_i = v_y,i sin(4 pi x_i) g(y_i),  c_i = v_y,i cos(4 pi x_i) g(y_i),  d_i = g(y_i),
  g(y) = exp(-4 pi |y - 1/4|) for y < 1/2, exp(-4 pi |(1 - y) - 1/4|) otherwise,
  M = 2 sqrt[(sum s_i V_i / sum d_i V_i)^2 + (sum c_i V_i / sum d_i V_i)^2].
Usage: kelvin_helmholtz.py RUN... [--plot OUT.png]
  one JSON line per run (M at t = 0.5, 1, 1.5, 2 where there are snapshots, the growth rate fitted
  to ln M over 0.2 <= t <= 0.8; a run that failed: its failure)."""
import math
import pathlib

import numpy as np

import snapshots


def mode_amplitude(s):
    x, y = s["x"][:, 0], s["x"][:, 1]
    vy = s["v"][:, 1]
    vol = s["m"] / s["rho"]
    g = np.where(y < 0.5, np.exp(-4 * math.pi * np.abs(y - 0.25)), np.exp(-4 * math.pi * np.abs((1 - y) - 0.25)))
    d = (g * vol).sum()
    ss = (vy * np.sin(4 * math.pi * x) * g * vol).sum() / d
    cc = (vy * np.cos(4 * math.pi * x) * g * vol).sum() / d
    return 2.0 * math.hypot(ss, cc)


def measure(run):
    failed = snapshots.failure_record(run)
    if failed:
        return failed
    ser = snapshots.series(run)
    t = np.array([s["time"] for s in ser])
    m = np.array([mode_amplitude(s) for s in ser])
    out = {"run": pathlib.Path(run).name, "label": snapshots.label(run), "n": snapshots.summary(run)["parameters"]["n"]}
    for tt in (0.5, 1.0, 1.5, 2.0):
        k = np.flatnonzero(np.isclose(t, tt))
        if k.size:
            out[f"M({tt:g})"] = float(m[k[0]])
    w = (t >= 0.2 - 1e-9) & (t <= 0.8 + 1e-9)
    if w.sum() >= 2:
        out["growth_rate"] = float(np.polyfit(t[w], np.log(m[w]), 1)[0])
    out["t"], out["M"] = t.tolist(), m.tolist()
    return out


def draw(ax, ok):
    for _, m in ok:
        ax.semilogy(m["t"], m["M"], ".-", ms=3, lw=0.8, label=f"{m['label']} n={m['n']}")
    ax.set_xlabel("t")
    ax.set_ylabel("M(t)")
    ax.set_title("Kelvin-Helmholtz mode amplitude (McNally et al. 2012)")


if __name__ == "__main__":
    snapshots.main(__doc__, measure, draw)
