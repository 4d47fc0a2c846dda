#!/usr/bin/env bash
# The comparison of Figs. 12-13: SPH with alpha = 0.3, 1, 2 (beta = 2 alpha), GSPH (order 1, HLLC)
# and RSPH on the same free-jet set-up; prints the jet-front distance of each at every output
# time and draws front views of the slab -9 m < y < 9 m (jet gas red, ambient blue) at the last
# two output times. Usage: cases/free_jet_comparison.sh [CASE.yaml] [OUT_DIR]
#   (default: cases/free_jet_small.yaml into out/free_jet_comparison; the paper's times 1.5 s and
#    3.0 s need cases/free_jet.yaml)
# Resumable: a run whose summary.json says it reached t_end is kept; one that left a checkpoint
# (killed, or its machine went away) is continued from it with --restart, bitwise as if it had never
# stopped. RSPH_COMPARISON_ONLY="rsph gsph" limits the runs (the plot then waits for all five).
# RSPH_COMPARISON_STAGES="1.5 3" takes every run to 1.5 s before any goes on to 3 s, so that the
# first comparison time is complete hours earlier (a run continued from its checkpoint is bitwise
# the straight one). RSPH_BINARY runs another build (a run continues bitwise only on its own).
# RSPH_COMPARISON_RECORD=DIR records every run that reaches t_end in DIR/<run>
# (cases/free_jet_record.py: its summary, front table and slabs, a few hundred kB), skips the runs
# DIR already holds and plots from DIR, so that a comparison longer than a work folder lives can be
# assembled in git run by run (cases/results/free_jet for cases/free_jet.yaml).
# RSPH_COMPARISON_FRONTS=DIR copies, once all five runs are complete, each run's jet_front.csv and
# summary.json to DIR/<run>/: the record of the jet-front table alone (cases/results/free_jet_small
# for cases/free_jet_small.yaml, which cases/doc_blocks.py renders).
# Each run appends its progress lines to OUT_DIR.<run>.log (`tail -f` it to follow a long run);
# cases/free_jet_status.py OUT_DIR tells where each stands.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
case="${1:-$root/cases/free_jet_small.yaml}"
out="${2:-$root/out/free_jet_comparison}"
rsph="${RSPH_BINARY:-$root/build/rsph}"
declare -A sets=([sph_a0.3]="--set scheme=sph --set sph.alpha=0.3 --set sph.beta=0.6"
                 [sph_a1]="--set scheme=sph --set sph.alpha=1 --set sph.beta=2"
                 [sph_a2]="--set scheme=sph --set sph.alpha=2 --set sph.beta=4"
                 [gsph]="--set scheme=gsph --set gsph.order=1 --set riemann=hllc"
                 [rsph]="--set scheme=rsph")
order=(sph_a0.3 sph_a1 sph_a2 gsph rsph)
t_end=$(awk -F: '/^t_end:/ {gsub(/ /, "", $2); print $2}' "$case")
reached() {  # the run in $1 got to time $2: a completed run's summary.json, or its checkpoint
  /usr/bin/python3 - "$root/cases" "$1" "$2" <<'PY' 2>/dev/null
import json, os, sys
sys.path.insert(0, sys.argv[1])
from free_jet_status import checkpoint_header
d, t = sys.argv[2], float(sys.argv[3])
try:
    s = json.load(open(os.path.join(d, "summary.json")))
    if s["status"] == "ok" and s["time"] >= t - 1e-9:
        sys.exit(0)
except (OSError, ValueError, KeyError):
    pass
try:
    sys.exit(0 if checkpoint_header(os.path.join(d, "checkpoint.bin"))["time"] >= t - 1e-9 else 1)
except Exception:
    sys.exit(1)
PY
}
finished() { reached "$1" "$t_end"; }
# A stage ends a run early, which lands a step on the stage time: only at a checkpoint time does a
# continued run then repeat the straight one bit for bit.
interval=$(awk -F: '/^checkpoint.interval:/ {gsub(/ /, "", $2); print $2}' "$case")
for stage in ${RSPH_COMPARISON_STAGES:-}; do
  /usr/bin/python3 -c 'import sys; s, i, t = map(float, sys.argv[1:]); k = round(s / i)
sys.exit(0 if 0 < s <= t and abs(k * i - s) <= 1e-9 * s else 1)' "$stage" "${interval:-0}" "$t_end" 2>/dev/null ||
    { echo "free_jet_comparison.sh: RSPH_COMPARISON_STAGES: $stage is not a multiple of checkpoint.interval" \
           "(${interval:-not set}) of $case up to t_end $t_end" >&2; exit 2; }
done
start=$(date +%s)
mkdir -p "$out"
rec="${RSPH_COMPARISON_RECORD:-}"
for stage in ${RSPH_COMPARISON_STAGES:-$t_end}; do
  for v in ${RSPH_COMPARISON_ONLY:-${order[@]}}; do
    if [ -n "$rec" ] && finished "$rec/$v"; then echo "$v: recorded in $rec"; continue; fi
    if reached "$out/$v" "$stage"; then
      echo "$v: at t = $stage s"
    else
      resume=()
      if [ -f "$out/$v/checkpoint.bin" ] || [ -f "$out/$v/checkpoint.prev.bin" ]; then resume=(--restart "$out/$v"); echo "$v: continuing from its checkpoint to t = $stage s"
      else echo "$v: starting, to t = $stage s"; fi
      echo "$v: progress (simulated time, step, particles, ETA) every 100 steps in $out.$v.log"
      # shellcheck disable=SC2086
      "$rsph" run "$case" --progress-every 100 --out "$out/$v" "${resume[@]}" ${sets[$v]} --set t_end="$stage" \
        >> "$out.$v.log" 2>&1 || { tail -n 20 "$out.$v.log" >&2; exit 3; }
    fi
    if [ -n "$rec" ] && finished "$out/$v"; then /usr/bin/python3 "$root/cases/free_jet_record.py" "$out/$v" "$rec/$v"; fi
  done
done
echo "wall time: $(( $(date +%s) - start )) s (this invocation)"
done_in="${rec:-$out}"
for v in "${order[@]}"; do finished "$done_in/$v" || { echo "not all runs are complete in $done_in: no table yet"; exit 0; }; done
/usr/bin/python3 "$root/cases/plot_free_jet.py" "$done_in" "${order[@]}"
if [ -n "${RSPH_COMPARISON_FRONTS:-}" ]; then
  for v in "${order[@]}"; do
    mkdir -p "$RSPH_COMPARISON_FRONTS/$v"
    cp "$done_in/$v/jet_front.csv" "$done_in/$v/summary.json" "$RSPH_COMPARISON_FRONTS/$v/"
  done
  echo "recorded the jet fronts in $RSPH_COMPARISON_FRONTS"
fi
