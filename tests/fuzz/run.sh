#!/usr/bin/env bash
# A longer fuzz run of one target by hand:
#
#   bash tests/fuzz/run.sh TARGET SECONDS               the mutation harness, build/ (g++, Release)
#   bash tests/fuzz/run.sh TARGET SECONDS --libfuzzer   libFuzzer, build-fuzz/clang (clang, ASan + UBSan)
#
# TARGET: yaml, checkpoint or snapshot. SEED=K picks the harness's seed (default: from the clock,
# printed, so that a run can be repeated). Failures land in out/fuzz/TARGET/ (one input per
# distinct failure, reduced); once understood, copy each to tests/fuzz/regressions/TARGET/, where
# the suite's fuzz_smoke_TARGET test replays it on every run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
if (($# < 2)); then
  echo "usage: tests/fuzz/run.sh TARGET SECONDS [--libfuzzer]" >&2
  exit 2
fi
target="$1" seconds="$2" engine="${3:-}"
out="$root/out/fuzz/$target"
mkdir -p "$out"
corpus=("$root/tests/fuzz/corpus/$target" "$root/cases")

if [[ "$engine" != --libfuzzer ]]; then
  cmake -S "$root" -B "$root/build" >/dev/null
  cmake --build "$root/build" -j"$(nproc)" --target rsph_fuzz >/dev/null
  seed="${SEED:-$(date +%s)}"
  echo "fuzz: $target for $seconds s, seed $seed"
  args=()
  for c in "${corpus[@]}"; do args+=(--corpus "$c"); done
  exec "$root/build/tests/rsph_fuzz" "$target" "${args[@]}" --replay "$root/tests/fuzz/regressions/$target" \
    --inputs 1000000000 --seconds "$seconds" --seed "$seed" --crash-dir "$out"
fi

# libFuzzer: coverage-guided, with ASan and UBSan; it grows its own corpus in out/fuzz/TARGET/corpus.
if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz: libFuzzer needs clang and libclang-rt-14-dev: RSPH_FUZZ=1 bash tests/setup.sh" >&2
  exit 2
fi
build="$root/build-fuzz/clang"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRSPH_FUZZ=ON \
  -DRSPH_SANITIZE=address,undefined -DRSPH_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target "rsph_libfuzzer_$target" rsph_fuzz >/dev/null
"$build/tests/rsph_fuzz" "$target" --dict >"$out/dictionary.txt"
mkdir -p "$out/corpus" "$out/seeds"
seeds=("$out/corpus" "$root/tests/fuzz/corpus/$target" "$out/seeds")
[[ "$target" == yaml ]] && cp "$root"/cases/*.yaml "$out/seeds/"
[[ -d "$root/tests/fuzz/regressions/$target" ]] && seeds+=("$root/tests/fuzz/regressions/$target")
export ASAN_OPTIONS="allocator_may_return_null=1:detect_leaks=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$root/tests/sanitizers/ubsan.supp"
exec "$build/tests/rsph_libfuzzer_$target" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 \
  -malloc_limit_mb=2048 -dict="$out/dictionary.txt" -artifact_prefix="$out/" "${seeds[@]}"
