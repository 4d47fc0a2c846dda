#!/usr/bin/env bash
# The convergence study of Fig. 6 on Test 1: particle mass halved from 0.006 over LEVELS levels for
# every scheme; prints and writes the L1(rho) table with observed orders and the log-log plot.
# h_factor is 1.1 here: the default 0.9 carries the Gaussian lattice bias 2 exp(-pi^2 0.81) = 6.8e-4 in
# the summation density, an error that does not shrink with m and flattens the curve (README).
# Usage: cases/convergence.sh [LEVELS] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
levels="${1:-5}"
out="${2:-$root/out/convergence}"
"$root/build/rsph" converge "$root/cases/shock_tube_test1.yaml" --mass 0.006 --levels "$levels" --set h_factor=1.1 \
  --schemes rsph,sph,gsph,gsph-roe,gsph2 --out "$out"
/usr/bin/python3 "$root/cases/plot_convergence.py" "$out/convergence.csv" "$out/convergence.png"
