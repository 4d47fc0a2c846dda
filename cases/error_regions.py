#!/usr/bin/python3
"""Where a shock-tube run's L1(rho) error (eq. 34) comes from, wave by wave.

usage: error_regions.py [--check] [--fan] RUN_DIR [RUN_DIR ...]

Each RUN_DIR is an `rsph run` output folder of a shock tube (far-field ends, no periodic wrap).
Its final snapshot is compared with the exact Riemann solution of the states in its summary.json
(Toro, ch. 4; computed here, independently of the engine's solver). The particles are split into
windows of half-width 0.02 / 0.17 * t around each wave edge (rarefaction head and tail, shock,
contact) and the regions between them; each window's share of
L1 = (1/N) sum |rho_a - rho_exact(x_a)| is printed, and between consecutive folders (give them
from coarse to fine, each half the previous particle mass) the observed order of each share.
The fixed windows hold the smeared jumps at every resolution, so a jump smeared over a fixed
number of particles shows order 1 there.
--fan: also print, per folder, the mean deviation from the exact left rarefaction inside its fan
(the particles between the head and tail windows): of rho, of v, and of the entropy p/rho^gamma
relative to the left state's (mean |.|), and the order of the mean |rho - rho_exact| there.
--check: also require that the shares add up to the L1(rho) the engine wrote into summary.json
(relative 1e-9), an independent check of its exact solution and of eq. (34); exit 1 if not.
"""
import glob
import json
import math
import os
import sys

import h5py
import numpy as np


class Exact:
    """Exact solution of the Riemann problem (rho, u, p) left | right, gamma."""

    def __init__(self, L, R, g):
        self.L, self.R, self.g = L, R, g
        self.cL, self.cR = (math.sqrt(g * s[2] / s[0]) for s in (L, R))
        p = max(1e-12, 0.5 * (L[2] + R[2]))
        for _ in range(100):  # Newton on f_L(p) + f_R(p) + u_R - u_L = 0
            fl, dl = self._f(p, L, self.cL)
            fr, dr = self._f(p, R, self.cR)
            step = (fl + fr + R[1] - L[1]) / (dl + dr)
            p = max(1e-12, p - step)
            if abs(step) < 1e-14 * p:
                break
        self.ps = p
        self.us = 0.5 * (L[1] + R[1]) + 0.5 * (self._f(p, R, self.cR)[0] - self._f(p, L, self.cL)[0])

    def _f(self, p, s, c):
        rho, _, pk = s
        g = self.g
        if p > pk:  # shock
            A, B = 2 / ((g + 1) * rho), (g - 1) / (g + 1) * pk
            q = math.sqrt(A / (p + B))
            return (p - pk) * q, q * (1 - 0.5 * (p - pk) / (p + B))
        return 2 * c / (g - 1) * ((p / pk) ** ((g - 1) / (2 * g)) - 1), (p / pk) ** (-(g + 1) / (2 * g)) / (rho * c)

    def side(self, s, c, sign):
        """Wave edges (speeds) and sampler of the left (sign -1) or right (+1) wave."""
        g, ps, us = self.g, self.ps, self.us
        rho, u, pk = s
        if ps > pk:  # shock
            S = u + sign * c * math.sqrt((g + 1) / (2 * g) * ps / pk + (g - 1) / (2 * g))
            rs = rho * (ps / pk + (g - 1) / (g + 1)) / ((g - 1) / (g + 1) * ps / pk + 1)
            return [S], lambda xi: np.where(sign * (xi - S) > 0, rho, rs)
        rs = rho * (ps / pk) ** (1 / g)
        cs = c * (ps / pk) ** ((g - 1) / (2 * g))
        head, tail = u + sign * c, us + sign * cs

        def sample(xi):
            fan_c = 2 / (g + 1) * c - sign * (g - 1) / (g + 1) * (u - xi)
            fan = rho * (np.maximum(fan_c, 0) / c) ** (2 / (g - 1))
            out = np.where(sign * (xi - tail) < 0, rs, fan)
            return np.where(sign * (xi - head) > 0, rho, out)
        return [head, tail], sample

    def density(self, x, t):
        xi = x / t
        el, sl = self.side(self.L, self.cL, -1)
        er, sr = self.side(self.R, self.cR, +1)
        return np.where(xi < self.us, sl(xi), sr(xi)), sorted(el + [self.us] + er)


def read_run(d):
    """summary.json, and of the final snapshot t, x - x_interface, rho, v and p."""
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    snap = sorted(glob.glob(os.path.join(d, "snapshot_*.h5")))[-1]
    with h5py.File(snap, "r") as f:
        t = float(f["Header"].attrs["Time"])
        x = f["PartType0/Coordinates"][:, 0] - summary["parameters"]["x_interface"]
        rho = f["PartType0/Densities"][:]
        v = f["PartType0/Velocities"][:, 0]
        p = f["PartType0/Pressures"][:]
    return summary, t, x, rho, v, p


def analyse(d):
    summary, t, x, rho, _, _ = read_run(d)
    prm = summary["parameters"]
    ex = Exact((prm["left.rho"], prm["left.v"], prm["left.p"]),
               (prm["right.rho"], prm["right.v"], prm["right.p"]), prm["gamma"])
    ref, edges = ex.density(x, t)
    err = np.abs(rho - ref) / len(x)
    half = 0.02 / 0.17 * t
    cuts, names = [-np.inf], []
    nl = len(ex.side(ex.L, ex.cL, -1)[0])
    nr = len(edges) - nl - 1
    edge_names = (["left shock"] if nl == 1 else ["left head", "left tail"]) + ["contact"] + \
                 (["right shock"] if nr == 1 else ["right tail", "right head"])
    for k, (e, n) in enumerate(zip(edges, edge_names)):
        names += ["left state" if k == 0 else "between", n]
        cuts += [e * t - half, e * t + half]
    names.append("right state")
    cuts.append(np.inf)
    shares = [err[(x >= a) & (x < b)].sum() for a, b in zip(cuts[:-1], cuts[1:])]
    # label the "between" regions by their neighbours
    names = [f"{names[i - 1]} .. {names[i + 1]}" if n == "between" else n for i, n in enumerate(names)]
    return prm["mass"], names, shares, summary["l1"]["rho"]


def fan_bias(d):
    """(mean rho - rho_exact, mean v - v_exact, mean |entropy / entropy_L - 1|, mean |rho - rho_exact|)
    over the particles inside the left rarefaction fan, outside the head and tail windows."""
    summary, t, x, rho, v, p = read_run(d)
    prm = summary["parameters"]
    L = (prm["left.rho"], prm["left.v"], prm["left.p"])
    g = prm["gamma"]
    ex = Exact(L, (prm["right.rho"], prm["right.v"], prm["right.p"]), g)
    edges, sample = ex.side(ex.L, ex.cL, -1)
    if len(edges) != 2:
        sys.exit(f"error_regions: {d}: the left wave is a shock, --fan needs a rarefaction")
    half = 0.02 / 0.17 * t
    inside = (x > edges[0] * t + half) & (x < edges[1] * t - half)
    xi = x[inside] / t
    u = 2 / (g + 1) * (ex.cL + 0.5 * (g - 1) * L[1] + xi)  # the fan's velocity (Toro 4.56)
    ref = sample(xi)
    s_l = L[2] / L[0] ** g
    return ((rho[inside] - ref).mean(), (v[inside] - u).mean(),
            np.abs(p[inside] / rho[inside] ** g / s_l - 1).mean(), np.abs(rho[inside] - ref).mean())


def main(argv):
    check = "--check" in argv
    fan = "--fan" in argv
    argv = [a for a in argv if a not in ("--check", "--fan")]
    if not argv:
        sys.exit(__doc__)
    rows = [analyse(d) for d in argv]
    names = rows[0][1]
    width = max(len(n) for n in names)
    print(f"{'region':<{width}} " + " ".join(f"m={m:<9g}" for m, *_ in rows) +
          ("  orders" if len(rows) > 1 else ""))
    for i, n in enumerate(names):
        vals = [r[2][i] for r in rows]
        orders = [math.log2(a / b) if a > 0 and b > 0 else float("nan") for a, b in zip(vals, vals[1:])]
        print(f"{n:<{width}} " + " ".join(f"{v:<11.3e}" for v in vals) + "  " + " ".join(f"{o:5.2f}" for o in orders))
    tot = [sum(r[2]) for r in rows]
    print(f"{'L1(rho)':<{width}} " + " ".join(f"{v:<11.3e}" for v in tot) + "  " +
          " ".join(f"{math.log2(a / b):5.2f}" for a, b in zip(tot, tot[1:])))
    if fan:
        biases = [fan_bias(d) for d in argv]
        print("inside the fan: mean rho - rho_exact, mean v - v_exact, mean |entropy/entropy_L - 1|")
        for d, (dr, dv, ds, _) in zip(argv, biases):
            print(f"  {d}: {dr:+.2e} {dv:+.2e} {ds:.1e}")
        print("  orders of mean |rho - rho_exact|: " +
              " ".join(f"{math.log2(a[3] / b[3]):.2f}" for a, b in zip(biases, biases[1:])))
    if check:
        bad = [(d, t, r[3]) for d, t, r in zip(argv, tot, rows) if not abs(t - r[3]) <= 1e-9 * r[3]]
        for d, t, e in bad:
            print(f"error_regions: {d}: L1(rho) {t:.15g} here, {e:.15g} in summary.json", file=sys.stderr)
        if bad:
            sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
