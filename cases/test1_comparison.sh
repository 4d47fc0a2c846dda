#!/usr/bin/env bash
# The main job: Test 1 (Table 1) with RSPH, GSPH (order 1, HLLC) and SPH (alpha = 1, beta = 2),
# each into its own folder under out/test1/, then the figure in the manner of Figs. 2-4 and the
# L1 table. Usage: cases/test1_comparison.sh [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
out="${1:-$root/out/test1}"
rsph="$root/build/rsph"
case="$root/cases/shock_tube_test1.yaml"
"$rsph" run "$case" --quiet --out "$out/rsph" --set scheme=rsph
"$rsph" run "$case" --quiet --out "$out/gsph" --set scheme=gsph --set gsph.order=1 --set riemann=hllc
"$rsph" run "$case" --quiet --out "$out/sph" --set scheme=sph --set sph.alpha=1 --set sph.beta=2
/usr/bin/python3 "$root/cases/plot_shock_tube.py" "$out/test1.png" --title "Test 1, t_f = 0.17, m = 0.003" \
  "RSPH=$out/rsph" "GSPH (order 1, HLLC)=$out/gsph" "SPH (alpha=1, beta=2)=$out/sph"
/usr/bin/python3 "$root/cases/l1_table.py" "RSPH=$out/rsph" "GSPH=$out/gsph" "SPH=$out/sph"
