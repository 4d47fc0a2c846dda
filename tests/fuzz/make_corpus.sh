#!/usr/bin/env bash
# Writes the binary seeds of tests/fuzz/corpus (checkpoint/, checkpoint_sealed/, snapshot/) anew with an rsph binary
# (default build/rsph), after a change of the checkpoint or snapshot format: small runs of a 1D
# tube (far-field and periodic ends) and of a tiny 3D free jet (boundary, inlet and outlet
# particles, the Origin dataset). The suite's fuzz_seeds test writes the same tube seeds at test
# time, so the smoke tests follow the formats even before this is rerun.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rsph="${1:-$root/build/rsph}"
corpus="$root/tests/fuzz/corpus"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
tube=(--quiet --set mass=0.02 --set checkpoint.interval=0.05 --set output.interval=0.1)
"$rsph" run "$root/cases/shock_tube_test1.yaml" "${tube[@]}" --out "$tmp/far_field" >/dev/null
"$rsph" run "$root/cases/shock_tube_test1.yaml" "${tube[@]}" --set boundary=periodic --out "$tmp/periodic" >/dev/null
"$rsph" run "$root/cases/free_jet_small.yaml" --quiet --set spacing=4 --set box.x=16 --set box.y=16 --set box.z=16 \
  --set nozzle.radius=4 --set t_end=0.02 --set checkpoint.interval=0.01 --set output.interval=0.01 --out "$tmp/jet" >/dev/null
cp "$tmp/far_field/checkpoint.bin" "$corpus/checkpoint/tube_far_field.bin"
cp "$tmp/periodic/checkpoint.bin" "$corpus/checkpoint/tube_periodic.bin"
cp "$tmp/far_field/snapshot_0001.h5" "$corpus/snapshot/tube.h5"
cp "$tmp/jet/snapshot_0002.h5" "$corpus/snapshot/jet.h5"
# checkpoint_sealed seeds (targets.cpp): a dimension byte, the header's JSON, NUL, then the first
# particles of each array. Element sizes in Particles' for_each_array order: x, v, 7 scalars, id,
# kind (1 byte), origin (4 bytes), a, dedt, vhalf.
python3 - "$corpus/checkpoint_sealed" "$tmp/far_field/checkpoint.bin" 1 "$tmp/jet/checkpoint.bin" 3 <<'PY'
import json, struct, sys
out = sys.argv[1]
for file, dim in zip(sys.argv[2::2], sys.argv[3::2]):
    d = int(dim)
    b = open(file, 'rb').read()
    n_header = struct.unpack_from('<Q', b, 8)[0]
    header = json.loads(b[16:16 + n_header])
    n = header['particles']
    sizes = [8 * d, 8 * d] + [8] * 7 + [8, 1, 4, 8 * d, 8, 8 * d]
    # version 3 has the header's checksum (8 bytes) after the header
    at, keep, arrays = 16 + n_header + (8 if b[:8] == b'RSPHCKP3' else 0), min(n, 12), b''
    for size in sizes:
        arrays += b[at:at + keep * size]
        at += n * size
    for key in ('dimension', 'particles', 'sections'):
        header.pop(key, None)
    name = 'tube.seed' if d == 1 else 'jet.seed'
    open(f'{out}/{name}', 'wb').write(bytes([d == 3]) + json.dumps(header).encode() + b'\0' + arrays)
PY
ls -l "$corpus/checkpoint" "$corpus/checkpoint_sealed" "$corpus/snapshot"
