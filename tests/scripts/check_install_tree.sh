#!/usr/bin/env bash
# `cmake --install BUILD --prefix PREFIX` gives bin/rsph and bin/rsph-paraview, the Python helpers
# and every case file and script, and the installed rsph runs an installed case.
# usage: check_install_tree.sh SOURCE_DIR BUILD_DIR PREFIX
set -euo pipefail
src="$1" build="$2" prefix="$3"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
py="$prefix/lib/python3/dist-packages"
fail() { echo "FAIL: $*"; exit 1; }
for f in bin/rsph bin/rsph-paraview; do
  [[ -x "$prefix/$f" ]] || fail "$prefix/$f missing or not executable"
done
cmp -s "$src/python/rsph_paraview.py" "$prefix/bin/rsph-paraview" || fail "bin/rsph-paraview differs"
for m in rsph_yt.py rsph_paraview.py; do
  cmp -s "$src/python/$m" "$py/$m" || fail "$py/$m missing or different"
done
n=0
for f in "$src"/cases/*.yaml "$src"/cases/*.py "$src"/cases/*.sh; do
  cmp -s "$f" "$prefix/share/rsph/cases/${f##*/}" || fail "share/rsph/cases/${f##*/} missing or different"
  n=$((n + 1))
done
"$prefix/bin/rsph" run "$prefix/share/rsph/cases/shock_tube_test1.yaml" --quiet --out "$prefix/run"
[[ -f "$prefix/run/summary.json" && -f "$prefix/run/snapshots.xmf" ]] || fail "the installed rsph wrote no run"
"$prefix/bin/rsph-paraview" --help >/dev/null || fail "rsph-paraview --help"
# The helpers import from the documented PYTHONPATH (rsph_yt needs yt itself).
PYTHONPATH="$py" /usr/bin/python3 -c 'import rsph_paraview' || fail "import rsph_paraview from $py"
if /usr/bin/python3 -c 'import yt' 2>/dev/null; then
  PYTHONPATH="$py" /usr/bin/python3 -c "
import sys, yt, rsph_yt
assert rsph_yt.__file__.startswith('$py'), rsph_yt.__file__
yt.set_log_level(40)
ds = yt.load('$prefix/run/snapshot_0001.h5')
assert type(ds).__name__ == 'RsphDataset', type(ds)
" || fail "yt.load with the installed rsph_yt"
fi
echo "OK: $prefix holds rsph, rsph-paraview, the helpers and $n case files; the installed rsph ran Test 1"
