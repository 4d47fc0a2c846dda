#!/usr/bin/env bash
# The multi-D validation suite of docs/validation/multid.md: every case with every scheme on its
# resolution ladder, then each case's analysis script over all its runs (one JSON line per run,
# into cases/results/multid/<case>.jsonl) and its figure at the finest level
# (cases/figures/multid_<case>.png). About 30 minutes on 2 cores.
# Usage: bash cases/multid_suite.sh [CASE...]   (default: every case)
#   RSPH (default build/rsph), OUT (default out/multid), JOBS (default: the cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rsph="${RSPH:-$root/build/rsph}"
out="${OUT:-$root/out/multid}"
jobs="${JOBS:-$(nproc)}"
cases=("$@")
((${#cases[@]})) || cases=(kelvin_helmholtz gresho sound_wave shear_wave noh sedov)
declare -A ladder=([kelvin_helmholtz]="32 48 64" [gresho]="32 48 64" [sound_wave]="32 48 64" [shear_wave]="32 48 64"
                   [noh]="48 64 96" [sedov]="16 24 32")
declare -A script=([kelvin_helmholtz]=kelvin_helmholtz [gresho]=gresho [sound_wave]=linear_wave
                   [shear_wave]=linear_wave [noh]=noh [sedov]=sedov)
# SPH at alpha = 0.3 (the paper's free-jet sweep) only where no shock needs the full viscosity.
smooth_variants=("sph_a0.3|--set scheme=sph --set sph.alpha=0.3")
variants=("sph|--set scheme=sph" "gsph1|--set scheme=gsph --set gsph.order=1" "gsph2|--set scheme=gsph --set gsph.order=2"
          "rsph_s0|--set scheme=rsph --set rsph.seed=0" "rsph_s1|--set scheme=rsph --set rsph.seed=1"
          "rsph_s2|--set scheme=rsph --set rsph.seed=2")
list=$(mktemp)
for c in "${cases[@]}"; do
  [[ -n "${ladder[$c]:-}" ]] || { echo "multid_suite.sh: unknown case $c" >&2; exit 2; }
  vs=("${variants[@]}")
  [[ "$c" == noh || "$c" == sedov ]] || vs+=("${smooth_variants[@]}")
  for n in ${ladder[$c]}; do
    for v in "${vs[@]}"; do
      IFS='|' read -r name sets <<< "$v"
      echo "$rsph run $root/cases/$c.yaml --quiet --threads 1 --set n=$n $sets --out $out/$c/${name}_n$n" >> "$list"
    done
  done
done
echo "multid_suite.sh: $(wc -l < "$list") runs, $jobs at a time, into $out"
xargs -P "$jobs" -I CMD bash -c 'CMD > /dev/null || echo "multid_suite.sh: FAILED: CMD"' < "$list"
rm -f "$list"
mkdir -p "$root/cases/results/multid" "$root/cases/figures"
for c in "${cases[@]}"; do
  runs=("$out/$c"/*)
  finest="${ladder[$c]##* }"
  fine=("$out/$c"/*_n"$finest")
  /usr/bin/python3 "$root/cases/${script[$c]}.py" "${runs[@]}" > "$root/cases/results/multid/$c.jsonl"
  /usr/bin/python3 "$root/cases/${script[$c]}.py" "${fine[@]}" --plot "$root/cases/figures/multid_$c.png" > /dev/null
  echo "multid_suite.sh: $c: cases/results/multid/$c.jsonl, cases/figures/multid_$c.png"
done
