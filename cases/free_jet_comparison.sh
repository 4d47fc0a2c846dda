#!/usr/bin/env bash
# The comparison of Figs. 12-13: SPH with alpha = 0.3, 1, 2 (beta = 2 alpha), GSPH (order 1, HLLC)
# and RSPH on the same free-jet set-up; prints the jet-front distance of each at every output
# time and draws front views of the slab -9 m < y < 9 m (jet gas red, ambient blue) at the last
# two output times. Usage: cases/free_jet_comparison.sh [CASE.yaml] [OUT_DIR]
#   (default: cases/free_jet_small.yaml into out/free_jet_comparison; the paper's times 1.5 s and
#    3.0 s need cases/free_jet.yaml)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
case="${1:-$root/cases/free_jet_small.yaml}"
out="${2:-$root/out/free_jet_comparison}"
rsph="$root/build/rsph"
declare -A sets=([sph_a0.3]="--set scheme=sph --set sph.alpha=0.3 --set sph.beta=0.6"
                 [sph_a1]="--set scheme=sph --set sph.alpha=1 --set sph.beta=2"
                 [sph_a2]="--set scheme=sph --set sph.alpha=2 --set sph.beta=4"
                 [gsph]="--set scheme=gsph --set gsph.order=1 --set riemann=hllc"
                 [rsph]="--set scheme=rsph")
order=(sph_a0.3 sph_a1 sph_a2 gsph rsph)
start=$(date +%s)
for v in "${order[@]}"; do
  # shellcheck disable=SC2086
  "$rsph" run "$case" --quiet --out "$out/$v" ${sets[$v]} > "$out.$v.log" 2>&1 || { cat "$out.$v.log" >&2; exit 3; }
done
echo "wall time: $(( $(date +%s) - start )) s"
/usr/bin/python3 "$root/cases/plot_free_jet.py" "$out" "${order[@]}"
