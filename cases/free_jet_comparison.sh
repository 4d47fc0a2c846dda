#!/usr/bin/env bash
# The comparison of Figs. 12-13: SPH with alpha = 0.3, 1, 2 (beta = 2 alpha), GSPH (order 1, HLLC)
# and RSPH on the same free-jet set-up; prints the jet-front distance of each at every output
# time and draws front views of the slab -9 m < y < 9 m (jet gas red, ambient blue) at the last
# two output times. Usage: cases/free_jet_comparison.sh [CASE.yaml] [OUT_DIR]
#   (default: cases/free_jet_small.yaml into out/free_jet_comparison; the paper's times 1.5 s and
#    3.0 s need cases/free_jet.yaml)
# Resumable: a run whose summary.json says it reached t_end is kept; one that left a checkpoint
# (killed, or the session ended) is continued from it with --restart, bitwise as if it had never
# stopped. RSPH_COMPARISON_ONLY="rsph gsph" limits the runs (the plot then waits for all five).
# Each run appends its progress lines to OUT_DIR.<run>.log (`tail -f` it to follow a long run).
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
t_end=$(awk -F: '/^t_end:/ {gsub(/ /, "", $2); print $2}' "$case")
finished() {  # summary.json of a completed run
  /usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j["status"] == "ok" and abs(j["time"] - float(sys.argv[2])) < 1e-9 else 1)' "$1/summary.json" "$t_end" 2>/dev/null
}
start=$(date +%s)
mkdir -p "$out"
for v in ${RSPH_COMPARISON_ONLY:-${order[@]}}; do
  if finished "$out/$v"; then echo "$v: done"; continue; fi
  resume=()
  if [ -f "$out/$v/checkpoint.bin" ]; then resume=(--restart "$out/$v"); echo "$v: continuing from its checkpoint"
  else echo "$v: starting"; fi
  echo "$v: progress (simulated time, step, particles, ETA) every 100 steps in $out.$v.log"
  # shellcheck disable=SC2086
  "$rsph" run "$case" --progress-every 100 --out "$out/$v" "${resume[@]}" ${sets[$v]} >> "$out.$v.log" 2>&1 ||
    { tail -n 20 "$out.$v.log" >&2; exit 3; }
done
echo "wall time: $(( $(date +%s) - start )) s (this invocation)"
for v in "${order[@]}"; do finished "$out/$v" || { echo "not all runs are complete: no table yet"; exit 0; }; done
/usr/bin/python3 "$root/cases/plot_free_jet.py" "$out" "${order[@]}"
