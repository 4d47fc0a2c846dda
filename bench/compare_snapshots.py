#!/usr/bin/python3
"""Are two rsph runs bitwise the same? Compares every dataset and /Header attribute of every
snapshot (bytes, not values: -0.0 and 0.0, or two NaNs, count as different), the jet-front CSV
where there is one, and the L1 errors, steps and conserved totals of summary.json.
Usage: compare_snapshots.py RUN_A RUN_B [--summary-keys K1,K2,...]
  (exit 0: the same; 1: the first difference is printed). --summary-keys compares only those keys
  of summary.json: for two cases that build the same problem, whose summaries differ in form."""
import json
import pathlib
import sys

import h5py
import numpy as np

# summary.json keys that are results; the rest (wall time, threads, rates) describe the invocation.
RESULT_KEYS = ("status", "time", "steps", "l1", "conserved", "particles", "jet_front", "neighbour_rebuilds")


def differences(a: pathlib.Path, b: pathlib.Path, result_keys=RESULT_KEYS):
    names_a = sorted(p.name for p in a.glob("snapshot_*.h5"))
    names_b = sorted(p.name for p in b.glob("snapshot_*.h5"))
    if not names_a:
        yield f"{a}: no snapshots"
        return
    if names_a != names_b:
        yield f"snapshot lists differ: {names_a} against {names_b}"
        return
    for name in names_a:
        with h5py.File(a / name, "r") as fa, h5py.File(b / name, "r") as fb:
            for key, value in fa["Header"].attrs.items():
                if np.asarray(value).tobytes() != np.asarray(fb["Header"].attrs.get(key)).tobytes():
                    yield f"{name} /Header {key}: {value} against {fb['Header'].attrs.get(key)}"
            fields = []
            fa.visititems(lambda path, obj: fields.append(path) if isinstance(obj, h5py.Dataset) else None)
            for path in fields:
                if path not in fb:
                    yield f"{name} {path}: missing in {b}"
                    continue
                da, db = fa[path][()], fb[path][()]
                if da.shape != db.shape or da.tobytes() != db.tobytes():
                    yield f"{name} {path}: first difference at {first_difference(da, db)}"
    csv_a, csv_b = a / "jet_front.csv", b / "jet_front.csv"
    if csv_a.exists() and csv_a.read_bytes() != csv_b.read_bytes():
        yield "jet_front.csv differs"
    sa = json.loads((a / "summary.json").read_text())
    sb = json.loads((b / "summary.json").read_text())
    for key in result_keys:
        if key in sa and sa[key] != sb.get(key):
            yield f"summary.json {key}: {sa[key]} against {sb.get(key)}"


def first_difference(da, db):
    if da.shape != db.shape:
        return f"shapes {da.shape} and {db.shape}"
    flat_a, flat_b = da.reshape(da.shape[0], -1), db.reshape(db.shape[0], -1)
    rows_a = flat_a.view(np.uint8).reshape(flat_a.shape[0], -1)
    rows_b = flat_b.view(np.uint8).reshape(flat_b.shape[0], -1)
    i = int(np.flatnonzero((rows_a != rows_b).any(axis=1))[0])
    return f"row {i}: {da[i]!r} against {db[i]!r}"


def main():
    args = sys.argv[1:]
    keys = RESULT_KEYS
    if len(args) == 4 and args[2] == "--summary-keys":
        keys = tuple(args[3].split(","))
        args = args[:2]
    if len(args) != 2:
        sys.exit(__doc__)
    for d in differences(pathlib.Path(args[0]), pathlib.Path(args[1]), keys):
        print(d)
        sys.exit(1)


if __name__ == "__main__":
    main()
