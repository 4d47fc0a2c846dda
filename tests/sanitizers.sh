#!/usr/bin/env bash
# Sanitizer builds and a CI-sized run of the suite under them:
#
#   bash tests/sanitizers.sh [asan|tsan|all]      (default: all)
#
# asan: ASan + UBSan build in build-asan; tsan: TSan build in build-tsan (without the AVX2 clones,
# see CMakeLists.txt, and with an instrumented libtbb, see below). Each builds rsph, the unit and
# validation test binaries and the fuzz harness (-O1 -g, assertions on), then runs the unit tests
# whole, the validation cases of VALIDATION_FILTER, a few rsph runs on 2 threads (a 1D tube to
# t = 0.1 with a checkpoint, continued with --restart to t = 0.2; the small 3D free jet) and, under
# ASan, each fuzz target for 300 inputs after its regression inputs. Any sanitizer report fails
# the run: every report is written to build-*/sanitizer-reports/ (so that one from an rsph that a
# test starts, and whose exit status the test expects to be non-zero, is not lost), and the script
# prints them and exits 1 if there is any. The suppressions, each with its reason, are in
# tests/sanitizers/. Run it after tests/setup.sh (the packages); on 2 cores from scratch it takes
# about half an hour, most of it compiling.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-all}"
case "$mode" in asan | tsan | all) ;; *) echo "usage: tests/sanitizers.sh [asan|tsan|all]" >&2; exit 2 ;; esac
jobs="$(nproc)"
supp="$root/tests/sanitizers"

# The validation cases that take seconds to half a minute each under ASan (doctest's -tc filter,
# test case names); the long ones (Table 1, Test 1's comparison, the 3D free jet cases: up to 5
# minutes each under ASan) stay with the plain build's suite, and the free jet runs below instead.
VALIDATION_FILTER="${VALIDATION_FILTER:-2D*,periodic tube*,Galilean*,bitwise identical*,results do not depend*,the h-rho*,shock tube:*,wall:*,outlets: gas at rest*,outlets: gas crossing*}"

failed=0
seconds() { date +%s; }

build() {  # build() DIR SANITIZERS
  local dir="$1" sanitize="$2" t0
  t0=$(seconds)
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DRSPH_SANITIZE="$sanitize" -DRSPH_BUILD_BENCH=OFF >/dev/null
  cmake --build "$dir" -j"$jobs" --target rsph rsph_unit_tests rsph_validation_tests rsph_fuzz >/dev/null
  echo "sanitizers: built $dir ($sanitize) in $(($(seconds) - t0)) s"
}

# run NAME COMMAND...: runs one step; a failing step is reported and the run goes on.
run() {
  local name="$1" t0 rc=0
  shift
  t0=$(seconds)
  "$@" >"$log_dir/$name.log" 2>&1 || rc=$?
  if ((rc)); then
    echo "sanitizers: FAILED $name (exit $rc, $(($(seconds) - t0)) s); its output:"
    tail -n 60 "$log_dir/$name.log"
    failed=1
  else
    echo "sanitizers: ok $name ($(($(seconds) - t0)) s)"
  fi
}

suite() {  # suite() DIR: the subset, with the sanitizer options already exported
  local dir="$1" out
  out="$dir/sanitizer-runs"
  rm -rf "$out" "$reports"
  mkdir -p "$out" "$reports" "$log_dir"
  run unit_tests "$dir/tests/rsph_unit_tests"
  run validation_tests "$dir/tests/rsph_validation_tests" -tc="$VALIDATION_FILTER" --duration=true
  run tube "$dir/rsph" run "$root/cases/shock_tube_test2.yaml" --quiet --threads 2 --out "$out/tube" \
    --set t_end=0.1 --set checkpoint.interval=0.05
  run tube_restart "$dir/rsph" run "$root/cases/shock_tube_test2.yaml" --quiet --threads 2 --restart "$out/tube" \
    --set t_end=0.2 --set checkpoint.interval=0.05
  run free_jet "$dir/rsph" run "$root/cases/free_jet_small.yaml" --quiet --threads 2 --out "$out/free_jet" \
    --set t_end=0.01 --set output.interval=0.005
}

# Prints the reports in $reports; any report fails the run.
check_reports() {
  local kind="$1" files
  files=$(find "$reports" -type f | sort)
  if [[ -n "$files" ]]; then
    echo "sanitizers: $kind: $(echo "$files" | wc -l) report file(s):"
    for f in $files; do
      echo "---- $f"
      head -n 80 "$f"
    done
    failed=1
  else
    echo "sanitizers: $kind: no reports"
  fi
}

if [[ "$mode" == asan || "$mode" == all ]]; then
  t_asan=$(seconds)
  dir="$root/build-asan"
  build "$dir" address,undefined
  reports="$dir/sanitizer-reports"
  log_dir="$dir/sanitizer-logs"
  # allocator_may_return_null: an allocation too large for ASan throws std::bad_alloc, as it
  # would without ASan, so that the code's own handling of it is what runs.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:allocator_may_return_null=1:strict_init_order=1:log_path=$reports/asan"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp:log_path=$reports/ubsan"
  suite "$dir"
  # Snapshot regressions in the HDF5 1.8 file format (superblock version 0 or 1: metadata without
  # checksums) reach libhdf5 1.10.8's attribute decoder, which reads past its buffer on them
  # (docs/reliability.md, known limitations); rsph writes the checksummed 1.10 format, whose
  # damage libhdf5 refuses before decoding. Under ASan only the regressions in that format are
  # replayed; the plain build's fuzz_smoke_snapshot replays all of them.
  checksummed="$dir/fuzz-regressions-checksummed"
  rm -rf "$checksummed"
  mkdir -p "$checksummed"
  for f in "$root"/tests/fuzz/regressions/snapshot/*; do
    if [[ "$(od -An -tu1 -j8 -N1 "$f" | tr -d ' ')" -ge 2 ]]; then
      cp "$f" "$checksummed/"
    else
      echo "sanitizers: fuzz_snapshot: not replayed under ASan (HDF5 1.8 format): $(basename "$f")"
    fi
  done
  for target in yaml checkpoint checkpoint_sealed snapshot; do
    replay="$root/tests/fuzz/regressions/$target"
    [[ "$target" == snapshot ]] && replay="$checksummed"
    run "fuzz_$target" "$dir/tests/rsph_fuzz" "$target" --inputs 300 --seconds 120 --seed 2 \
      --corpus "$root/tests/fuzz/corpus/$target" --corpus "$root/cases" --corpus "$dir/sanitizer-runs/tube" \
      --replay "$replay" --crash-dir "$dir/fuzz-crashes/$target"
  done
  check_reports asan
  unset ASAN_OPTIONS UBSAN_OPTIONS
  echo "sanitizers: asan took $(($(seconds) - t_asan)) s"
fi

# TSan sees a happens-before edge only where both sides are instrumented. Debian's libtbb is not,
# so every hand-off through oneTBB's scheduler (the caller's writes before a parallel loop, the
# workers' results after it, one stage's task after another's) looks like a race: thousands of
# false reports, mixed with any real one. So the TSan run uses a libtbb built with
# -fsanitize=thread from Debian's own source of the installed version (same ABI, so the binaries
# built against Debian's headers load it through LD_LIBRARY_PATH unchanged): then TSan sees
# every synchronisation oneTBB makes, and what it still reports is a real race. Fetched with
# apt-get source (apt's own client, from the archive the system's sources name, as deb-src, in
# a private list folder; the system's apt configuration is left alone) and built once into
# build-tsan/onetbb (about 2 minutes on 2 cores).
instrumented_tbb() {  # instrumented_tbb DIR: prints the folder that holds the instrumented libtbb.so.12
  local dir="$1" src version lib
  lib=$(find "$dir/build" -name libtbb.so.12 2>/dev/null | head -n 1)
  if [[ -n "$lib" ]]; then
    dirname "$lib"
    return
  fi
  version=$(dpkg-query -W -f='${source:Package}=${source:Version}' libtbb-dev)
  src="$dir/apt"
  rm -rf "$dir"
  mkdir -p "$src/lists/partial" "$src/sources.list.d" "$dir/source"
  # the system's sources, as deb-src
  [[ -f /etc/apt/sources.list ]] && sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' /etc/apt/sources.list >"$src/sources.list"
  touch "$src/sources.list"
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -f "$f" ]] && sed 's/^Types:.*/Types: deb-src/' "$f" >"$src/sources.list.d/$(basename "$f")"
  done
  for f in /etc/apt/sources.list.d/*.list; do
    [[ -f "$f" ]] && sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p' "$f" >"$src/sources.list.d/$(basename "$f")"
  done
  local apt=(-o "Dir::Etc::SourceList=$src/sources.list" -o "Dir::Etc::SourceParts=$src/sources.list.d"
             -o "Dir::State::Lists=$src/lists" -o "Dir::Cache::Archives=$src")
  # apt checks the source files against the signed index; dpkg-source, lacking the uploader's
  # key, only warns that it cannot check the .dsc's own signature.
  if ! { apt-get "${apt[@]}" -qq update &&
         (cd "$dir/source" && apt-get "${apt[@]}" -qq source --download-only "$version" &&
            dpkg-source -x ./*.dsc tree) &&
         cmake -S "$dir/source/tree" -B "$dir/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
           -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF &&
         cmake --build "$dir/build" -j"$jobs" --target tbb; } >"$dir/build.log" 2>&1; then
    tail -n 20 "$dir/build.log" >&2
    echo "sanitizers: could not build oneTBB $version with TSan (log: $dir/build.log)" >&2
    return 1
  fi
  lib=$(find "$dir/build" -name libtbb.so.12 | head -n 1)
  [[ -n "$lib" ]] || { echo "sanitizers: no instrumented libtbb was built in $dir" >&2; return 1; }
  dirname "$lib"
}

if [[ "$mode" == tsan || "$mode" == all ]]; then
  t_tsan=$(seconds)
  dir="$root/build-tsan"
  build "$dir" thread
  tbb_lib=$(instrumented_tbb "$dir/onetbb") || exit 1
  echo "sanitizers: instrumented libtbb in $tbb_lib"
  reports="$dir/sanitizer-reports"
  log_dir="$dir/sanitizer-logs"
  saved_path="${LD_LIBRARY_PATH-}"
  export LD_LIBRARY_PATH="$tbb_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
  if ! ldd "$dir/rsph" | grep -q "$tbb_lib/libtbb.so.12"; then
    echo "sanitizers: $dir/rsph does not load the instrumented libtbb; TSan would report false races"
    exit 1
  fi
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:log_path=$reports/tsan"
  suite "$dir"
  check_reports tsan
  unset TSAN_OPTIONS
  export LD_LIBRARY_PATH="$saved_path"
  echo "sanitizers: tsan took $(($(seconds) - t_tsan)) s"
fi

if ((failed)); then
  echo "sanitizers: FAILED"
  exit 1
fi
echo "sanitizers: passed"
