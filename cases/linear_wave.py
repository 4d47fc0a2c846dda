#!/usr/bin/python3
"""Linear waves (rsph run cases/sound_wave.yaml, cases/shear_wave.yaml): the wave's amplitude at
every snapshot, A(t) = sqrt(a_s^2 + a_c^2) with a_s, a_c the projections of the wave's velocity
component (v_x of the sound wave, v_y of the shear wave) onto sin(k x) and cos(k x), k = 2 pi,
weighted by the particle volumes m / rho; a least-squares fit of ln A(t) = ln A_0 - Gamma t over
every snapshot gives the decay rate Gamma and the effective viscosity nu_eff = Gamma / k^2, also
given in units of c h (c = 1, h the mean smoothing length at t = 0).
Usage: linear_wave.py RUN... [--plot OUT.png]  (one JSON line per run)"""
import math
import pathlib

import numpy as np

import snapshots

K = 2.0 * math.pi


def amplitude(s, component):
    vol = s["m"] / s["rho"]
    x = s["x"][:, 0]
    v = s["v"][:, component]
    norm = (vol * np.sin(K * x) ** 2).sum()
    a_s = (vol * v * np.sin(K * x)).sum() / norm
    a_c = (vol * v * np.cos(K * x)).sum() / norm
    return math.hypot(a_s, a_c)


def measure(run):
    failed = snapshots.failure_record(run)
    if failed:
        return failed
    par = snapshots.summary(run)["parameters"]
    component = 0 if par["mode"] == "sound" else 1
    ser = snapshots.series(run)
    t = np.array([s["time"] for s in ser])
    a = np.array([amplitude(s, component) for s in ser])
    slope, intercept = np.polyfit(t, np.log(a), 1)
    gamma = -slope
    h = float(ser[0]["h"].mean())
    nu = gamma / K**2
    return {"run": pathlib.Path(run).name, "label": snapshots.label(run), "mode": par["mode"], "n": par["n"], "time": float(t[-1]),
            "amplitude_ratio": float(a[-1] / a[0]), "decay_rate": float(gamma), "nu_eff": float(nu),
            "nu_eff_over_ch": float(nu / h), "h": h, "t": t.tolist(), "a": a.tolist()}


def draw(ax, ok):
    for _, m in ok:
        ax.semilogy(m["t"], np.array(m["a"]) / m["a"][0], ".-", ms=3, lw=0.8,
                    label=f"{m['label']} n={m['n']}: nu_eff/(c h) = {m['nu_eff_over_ch']:.2e}")
    ax.set_xlabel("t")
    ax.set_ylabel("A(t) / A(0)")
    ax.set_title(f"{ok[0][1]['mode']} wave, k = 2 pi")


if __name__ == "__main__":
    snapshots.main(__doc__, measure, draw)
