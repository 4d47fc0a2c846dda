#!/usr/bin/env bash
# RSPH's observed convergence order on Test 1 (m = 0.006 ... 0.00075, four levels) over a grid of
# the settings that move it: h_factor, cfl, rsph.sample_range and the Riemann solver. It backs the
# statements of docs/validation/shock_tubes.md on which settings bring all three orders to 1.
# Prints one line per setting: L1(rho) at m = 0.003, the three level-to-level orders and the
# least-squares slope over the four levels.
# Usage: cases/convergence_scan.sh [OUT_DIR]     (about 1 minute on 2 cores)
# RSPH_SCAN_WIDE=1 scans a wider grid (h_factor 0.8-1.2, cfl 0.15-0.3, sample_range 0.4-1.0: 224
# settings) over five levels (to m = 0.000375), one thread each: 17-21 minutes on 2 cores.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
out="${1:-$root/out/convergence_scan}"
mkdir -p "$out"

run() {  # run TAG KEY=VALUE...
    local tag=$1; shift
    local sets=()
    for kv in "$@"; do sets+=(--set "$kv"); done
    "$root/build/rsph" converge "$root/cases/shock_tube_test1.yaml" --mass 0.006 --levels "$levels" --schemes rsph \
        "${sets[@]}" "${threads[@]}" --out "$out/$tag" > /dev/null
    /usr/bin/python3 - "$out/$tag/convergence.csv" "$*" <<'EOF'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
m = [float(r["mass"]) for r in rows]
e = [float(r["l1_rho"]) for r in rows]
orders = [math.log2(a / b) for a, b in zip(e, e[1:])]
lx = [math.log(v) for v in m]; ly = [math.log(v) for v in e]
mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
slope = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sum((x - mx) ** 2 for x in lx)
print("%-58s %.5f   %s   %.3f" % (sys.argv[2], e[1], " ".join("%.3f" % o for o in orders), slope))
EOF
}

levels=4 threads=() hfs="0.85 0.9 0.95" cfls="0.2 0.25 0.3" ws="0.5 0.6 0.7 0.8"
if [ "${RSPH_SCAN_WIDE:-0}" = 1 ]; then
    levels=5 threads=(--threads 1) hfs="0.8 0.85 0.9 0.95 1.0 1.05 1.1 1.2" cfls="0.15 0.2 0.25 0.3"
    ws="0.4 0.5 0.6 0.7 0.8 0.9 1.0"
fi
printf "%-58s %-9s %-25s %s\n" "setting" "L1(0.003)" "orders" "fit"
for hf in $hfs; do
    for cfl in $cfls; do
        for w in $ws; do
            run "h${hf}_cfl${cfl}_w${w}" h_factor=$hf cfl=$cfl rsph.sample_range=$w
        done
    done
done
[ "${RSPH_SCAN_WIDE:-0}" = 1 ] && exit 0
for solver in roe exact; do
    run "cfl0.2_w0.7_$solver" cfl=0.2 rsph.sample_range=0.7 riemann=$solver
done
