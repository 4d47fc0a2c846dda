#!/usr/bin/env bash
# Do two builds of rsph give bitwise the same results? Runs all six Table 1 tests in seven
# scheme/solver variants, the first 0.1 s of the coarse free jet (every scheme), and short coarse
# runs of the multi-D cases and of a case from an IC file (SPH, GSPH, RSPH) with each binary and
# compares every dataset of every snapshot bit for bit (bench/compare_snapshots.py).
# Usage: bench/compare_builds.sh RSPH_A RSPH_B [OUT_DIR]
#   e.g. the default build against one without AVX2 clones (the path CPUs without AVX2 take):
#   cmake -S . -B build-sse2 -DRSPH_CLONES=OFF && cmake --build build-sse2 --target rsph
#   bench/compare_builds.sh build/rsph build-sse2/rsph
# B_TUBE_SETS: extra arguments for RSPH_B's shock-tube runs only, for a B whose new key changes
#   the tubes by default: B_TUBE_SETS="--set match_density=false" bench/compare_builds.sh OLD NEW
#   checks that NEW still gives OLD's tubes with the key off.
# A_CASES: the folder of case files for RSPH_A (default cases/), for an A older than a change to
#   the case files: A_CASES=<checkout of A>/cases.
# Exit status 0 when every run matches, 1 when one differs (its first differing field is printed).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 2 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
bins=("$1" "$2")
for b in "${bins[@]}"; do [ -x "$b" ] || { echo "compare_builds.sh: $b is not an executable" >&2; exit 2; }; done
out="${3:-$(mktemp -d)}"
mkdir -p "$out"
declare -A sets=([rsph]="--set scheme=rsph" [sph]="--set scheme=sph"
                 [gsph1_hllc]="--set scheme=gsph --set gsph.order=1 --set riemann=hllc"
                 [gsph1_roe]="--set scheme=gsph --set gsph.order=1 --set riemann=roe"
                 [gsph1_exact]="--set scheme=gsph --set gsph.order=1 --set riemann=exact"
                 [gsph2]="--set scheme=gsph --set gsph.order=2"
                 [rsph_exact]="--set scheme=rsph --set riemann=exact")
runs=()
for n in 1 2 3 4 5 6; do
  for v in rsph sph gsph1_hllc gsph1_roe gsph1_exact gsph2 rsph_exact; do
    runs+=("test${n}_$v|$root/cases/shock_tube_test$n.yaml|${sets[$v]}")
  done
done
for v in rsph sph gsph1_hllc gsph2; do
  runs+=("free_jet_$v|$root/cases/free_jet_small.yaml|${sets[$v]} --set t_end=0.1")
done
# the multi-D cases and a case from an IC file, coarse and short
/usr/bin/python3 "$root/tests/ic/make_tube_ic.py" "$out/tube_ic.h5" > /dev/null
for v in rsph sph gsph1_hllc; do
  runs+=("kelvin_helmholtz_$v|$root/cases/kelvin_helmholtz.yaml|${sets[$v]} --set n=32 --set t_end=0.2 --set output.interval=0.1"
         "gresho_$v|$root/cases/gresho.yaml|${sets[$v]} --set n=32 --set t_end=0.2"
         "sound_wave_$v|$root/cases/sound_wave.yaml|${sets[$v]} --set n=32 --set t_end=0.5"
         "shear_wave_$v|$root/cases/shear_wave.yaml|${sets[$v]} --set n=32 --set t_end=0.5"
         "noh_$v|$root/cases/noh.yaml|${sets[$v]} --set n=48 --set t_end=0.1"
         "sedov_$v|$root/cases/sedov.yaml|${sets[$v]} --set n=16 --set t_end=0.01"
         "initial_conditions_$v|$root/tests/ic/tube_ic.yaml|${sets[$v]} --set file=$out/tube_ic.h5")
done
status=0
for r in "${runs[@]}"; do
  IFS='|' read -r name case args <<< "$r"
  for i in 0 1; do
    extra=""
    [ "$i" = 1 ] && [[ "$name" == test* ]] && extra="${B_TUBE_SETS:-}"
    # shellcheck disable=SC2086
    c="$case"
    [ "$i" = 0 ] && [ -n "${A_CASES:-}" ] && [ -f "$A_CASES/$(basename "$case")" ] && c="$A_CASES/$(basename "$case")"
    "${bins[$i]}" run "$c" --quiet --threads 2 --out "$out/$i/$name" $args $extra > /dev/null
  done
  if /usr/bin/python3 "$root/bench/compare_snapshots.py" "$out/0/$name" "$out/1/$name"; then
    echo "$name: bitwise the same"
  else
    echo "$name: DIFFERENT"; status=1
  fi
done
echo "runs in $out"
exit $status
