#!/usr/bin/env bash
# Strong and weak scaling of the whole step with `rsph bench`.
#   bench/scaling.sh [--n N] [--per-thread P] [--scheme S] [--steps K] [--out DIR] THREADS...
# Strong: N particles (default 10^6) on each thread count. Weak: P particles per thread (default
# 2.5 x 10^5). Writes DIR/scaling.csv and DIR/scaling.png (speed-up and parallel efficiency);
# the thread counts are arguments, so the same script runs on a machine with many cores:
#   bench/scaling.sh 1 2                 (this 2-core machine)
#   bench/scaling.sh 1 2 4 8 16          (a 16-core machine)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
n=1000000 per=250000 scheme=rsph steps=3 out="$root/out/scaling" threads=()
while (($#)); do
  case "$1" in
    --n) n="$2"; shift 2 ;;
    --per-thread) per="$2"; shift 2 ;;
    --scheme) scheme="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) threads+=("$1"); shift ;;
  esac
done
((${#threads[@]})) || threads=(1 "$(nproc)")
rsph="$root/build/rsph"
[ -x "$rsph" ] || { echo "scaling.sh: build first (bash tests/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
csv="$out/scaling.csv"
echo "mode,threads,particles,mean_neighbours,wall_seconds_per_step,particle_updates_per_second,neighbour_interactions_per_second_per_core,peak_rss_bytes_per_particle" > "$csv.tmp"
for mode in strong weak; do
  for t in "${threads[@]}"; do
    np=$n
    [ "$mode" = weak ] && np=$((per * t))
    line=$("$rsph" bench --dim 3 --n "$np" --scheme "$scheme" --steps "$steps" --threads "$t")
    /usr/bin/python3 - "$mode" "$t" "$line" >> "$csv.tmp" <<'PY'
import json, sys
mode, t, j = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
print(f"{mode},{t},{j['particles']},{j['mean_neighbours']:.2f},{j['wall_seconds_per_step']:.6g},"
      f"{j['particle_updates_per_second']:.6g},{j['neighbour_interactions_per_second_per_core']:.6g},"
      f"{j['peak_rss_bytes_per_particle']:.0f}")
PY
    echo "$mode threads=$t particles=$np: $(tail -n 1 "$csv.tmp")"
  done
done
mv "$csv.tmp" "$csv"
/usr/bin/python3 - "$csv" "$out/scaling.png" "$scheme" <<'PY'
import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
for mode, style in (("strong", "o-"), ("weak", "s--")):
    r = [x for x in rows if x["mode"] == mode]
    if not r:
        continue
    t = [int(x["threads"]) for x in r]
    w = [float(x["wall_seconds_per_step"]) for x in r]
    n = [float(x["particles"]) for x in r]
    # strong: speed-up T1/Tp; weak: scaled speed-up p T1/Tp (work grows with p)
    s = [w[0] / wi * (ni / n[0] if mode == "weak" else 1.0) for wi, ni in zip(w, n)]
    e = [si / ti * t[0] for si, ti in zip(s, t)]
    ax[0].plot(t, s, style, label=f"{mode} scaling")
    ax[1].plot(t, e, style, label=f"{mode} scaling")
tmax = max(int(x["threads"]) for x in rows)
ax[0].plot([1, tmax], [1, tmax], "k:", lw=0.8, label="ideal")
ax[0].set_xlabel("threads"); ax[0].set_ylabel("speed-up"); ax[0].legend(); ax[0].grid(alpha=0.3)
ax[1].axhline(0.8, color="k", ls=":", lw=0.8)
ax[1].set_xlabel("threads"); ax[1].set_ylabel("parallel efficiency"); ax[1].set_ylim(0, 1.1); ax[1].grid(alpha=0.3)
fig.suptitle(f"rsph whole step, 3D, {sys.argv[3]}")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
print("wrote", sys.argv[2])
PY
