#!/usr/bin/env bash
# All six tests of Table 1 with every scheme; prints the L1(rho) table of the README and writes
# the figure of each test. Usage: cases/table1_all.sh [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/tests/setup.sh"
out="${1:-$root/out/table1}"
rsph="$root/build/rsph"
declare -A sets=([rsph]="--set scheme=rsph" [sph]="--set scheme=sph"
                 [gsph]="--set scheme=gsph --set gsph.order=1" [gsph2]="--set scheme=gsph --set gsph.order=2")
echo "| test | RSPH | SPH (alpha=1) | GSPH order 1 | GSPH order 2 |"
echo "|---|---|---|---|---|"
for n in 1 2 3 4 5 6; do
  row="| $n |"
  for s in rsph sph gsph gsph2; do
    # shellcheck disable=SC2086
    "$rsph" run "$root/cases/shock_tube_test$n.yaml" --quiet --out "$out/test$n/$s" ${sets[$s]} >/dev/null
    row+=" $(/usr/bin/python3 -c "import json,sys; print('%.5f' % json.load(open(sys.argv[1]))['l1']['rho'])" "$out/test$n/$s/summary.json") |"
  done
  echo "$row"
  /usr/bin/python3 "$root/cases/plot_shock_tube.py" "$out/test$n.png" --no-zoom --title "Test $n" \
    "RSPH=$out/test$n/rsph" "SPH=$out/test$n/sph" "GSPH=$out/test$n/gsph" "GSPH order 2=$out/test$n/gsph2" >/dev/null
done
