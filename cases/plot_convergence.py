#!/usr/bin/python3
"""Log-log plot of L1(rho) against particle mass from `rsph converge`'s convergence.csv (Fig. 6).

usage: plot_convergence.py convergence.csv OUT.png
"""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

if len(sys.argv) != 3:
    sys.exit(__doc__)
series = {}
with open(sys.argv[1]) as f:
    for r in csv.DictReader(f):
        series.setdefault(r["scheme"], []).append((float(r["mass"]), float(r["l1_rho"])))
fig, ax = plt.subplots(figsize=(6.5, 5))
for name, pts in series.items():
    m, e = zip(*pts)
    ax.loglog(m, e, "o-", label=name)
m0, e0 = series[next(iter(series))][0]
for order, style in ((1, ":"), (1.5, "--")):
    ax.loglog([m0, m0 / 8], [e0, e0 / 8 ** order], "k" + style, lw=0.8, label=f"order {order}")
ax.set_xlabel("particle mass m")
ax.set_ylabel("L1(rho)")
ax.set_title("Test 1: L1 error of the density (eq. 34)")
ax.grid(alpha=0.3, which="both")
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
print(f"wrote {sys.argv[2]}")
