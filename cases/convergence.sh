#!/usr/bin/env bash
# The convergence study of Fig. 6 on Test 1: particle mass halved from 0.006 over LEVELS levels for
# every scheme; prints and writes the L1(rho) table with observed orders and the log-log plot.
# cfl 0.2 and rsph.sample_range 0.7 here (the defaults, 0.25 and 0.6, are chosen for Test 1's L1 at
# m = 0.003): inside the region of settings where RSPH's first three orders are all >= 1 (docs/validation/shock_tubes.md).
# Usage: cases/convergence.sh [LEVELS] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
levels="${1:-5}"
out="${2:-$root/out/convergence}"
"$root/build/rsph" converge "$root/cases/shock_tube_test1.yaml" --mass 0.006 --levels "$levels" \
  --set cfl=0.2 --set rsph.sample_range=0.7 \
  --schemes rsph,sph,gsph,gsph-roe,gsph2 --out "$out"
/usr/bin/python3 "$root/cases/plot_convergence.py" "$out/convergence.csv" "$out/convergence.png"
