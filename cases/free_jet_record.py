#!/usr/bin/python3
"""Record a finished free-jet run in a few hundred kB, for a comparison assembled run by run.

usage: free_jet_record.py RUN_DIR DEST_DIR
Copies RUN_DIR's summary.json and jet_front.csv to DEST_DIR and writes, for every snapshot, the
slab the figures show (-9 m < y < 9 m) as DEST_DIR/slab_<time>.npz: x and z (float32) and Origin
(int8) of its fluid particles, and the ambient check of every snapshot as DEST_DIR/ambient.csv
(free_jet_ambient.py, which prints it for a record). plot_free_jet.py reads a recorded run like a
run folder.
Why: the five default runs take about 12 hours on 2 cores, and a run folder may not outlive its
machine; a recorded run (with its build_id) survives in git.
Refuses a run that did not end with status ok at its t_end.
"""
import json
import os
import shutil
import sys
import glob

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import free_jet_ambient  # noqa: E402

SLAB = 9.0  # m, half-width of the slab of Figs. 12-13


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src, dest = sys.argv[1:]
    summary_path = os.path.join(src, "summary.json")
    try:
        with open(summary_path) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"free_jet_record.py: cannot read {summary_path}: {e}")
    if s.get("case") != "free_jet":
        sys.exit(f"free_jet_record.py: {summary_path}: case is {s.get('case')!r}, not free_jet")
    t_end = s["parameters"]["t_end"]
    if s.get("status") != "ok" or abs(s.get("time", -1.0) - t_end) > 1e-9:
        sys.exit(f"free_jet_record.py: {summary_path}: the run did not finish (status "
                 f"{s.get('status')!r}, time {s.get('time')} of t_end {t_end})")
    snaps = sorted(glob.glob(os.path.join(src, "snapshot_*.h5")))
    if not snaps:
        sys.exit(f"free_jet_record.py: {src}: no snapshot_*.h5")
    tmp = dest.rstrip("/") + ".tmp"  # written aside and renamed: no half-recorded run
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    shutil.copy(summary_path, tmp)
    shutil.copy(os.path.join(src, "jet_front.csv"), tmp)
    rows = []
    for path in snaps:  # each snapshot read once, for its slab and its ambient row
        snap = free_jet_ambient.read_snapshot(path)
        t, x, origin = snap["t"], snap["x"], snap["o"]
        rows.append(free_jet_ambient.row(snap))
        keep = (x[:, 1] > -SLAB) & (x[:, 1] < SLAB)
        np.savez_compressed(os.path.join(tmp, f"slab_{t:g}.npz"), time=np.float64(t),
                            x=x[keep, 0].astype(np.float32), z=x[keep, 2].astype(np.float32),
                            origin=origin[keep].astype(np.int8))
    free_jet_ambient.write_csv(rows, os.path.join(tmp, "ambient.csv"))
    shutil.rmtree(dest, ignore_errors=True)
    os.rename(tmp, dest)
    size = sum(os.path.getsize(p) for p in glob.glob(os.path.join(dest, "*")))
    print(f"recorded {src} (t = {s['time']:g} s, {s['steps']} steps, build {s.get('build_id')}) "
          f"in {dest}: {len(snaps)} slabs, {size / 1024:.0f} KiB")


if __name__ == "__main__":
    main()
