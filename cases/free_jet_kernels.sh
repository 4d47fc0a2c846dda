#!/usr/bin/env bash
# The small free-jet preset with the paper's Gaussian and with the Wendland C2 kernel (each at its
# own h_factor), for SPH (alpha 1), GSPH and RSPH: the jet fronts and the ambient check side by
# side (docs/performance.md, "Kernels"). Runs into OUT (default out/free_jet_kernels) and records
# each run's jet_front.csv, summary.json and ambient.csv in cases/results/free_jet_small_kernels/
# <kernel>_<run>/, from which `python3 cases/doc_blocks.py --write` renders the table.
# usage: bash cases/free_jet_kernels.sh [OUT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ -n "${RSPH_BINARY:-}" ] || "$root/tests/setup.sh"  # the packages and build/rsph
out="${1:-$root/out/free_jet_kernels}"
rsph="${RSPH_BINARY:-$root/build/rsph}"
record="$root/cases/results/free_jet_small_kernels"
declare -A sets=([sph_a1]="--set scheme=sph --set sph.alpha=1 --set sph.beta=2"
                 [gsph]="--set scheme=gsph --set gsph.order=1 --set riemann=hllc"
                 [rsph]="--set scheme=rsph")
mkdir -p "$out" "$record"
for kernel in gaussian wendland_c2; do
  for run in sph_a1 gsph rsph; do
    name="${kernel}_${run}"
    rm -rf "$out/$name"
    # shellcheck disable=SC2086
    "$rsph" run "$root/cases/free_jet_small.yaml" --quiet --out "$out/$name" --set kernel="$kernel" ${sets[$run]}
    mkdir -p "$record/$name"
    cp "$out/$name/jet_front.csv" "$out/$name/summary.json" "$record/$name/"
    (cd "$root/cases" && /usr/bin/python3 -c "import sys, free_jet_ambient as a; a.write_csv(a.run_rows(sys.argv[1]), sys.argv[2])" \
       "$out/$name" "$record/$name/ambient.csv")
    echo "$name: recorded"
  done
done
