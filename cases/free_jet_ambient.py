#!/usr/bin/python3
"""How well the ambient gas of a free-jet run stays ambient, snapshot by snapshot.

usage: free_jet_ambient.py DIR [R_FAR]   (DIR: a run folder written by `rsph run`, or a record of
                                          one by free_jet_record.py; R_FAR in m, default 40)

For the ambient gas (Origin 0) farther than R_FAR from the jet axis: mean and standard deviation
of the pressure and the median speed; for the ambient gas within 8 m of a side face: the median
and the 5/95 % points of the outward normal velocity, and the mean pressure. Gas far from the
jet should stay near p_a at rest, and the outlets should neither draw it out nor push it in.
A record keeps only slabs, so it carries these numbers as ambient.csv, computed from the run's
snapshots with the default R_FAR when it was recorded; for a record they are printed from there.
"""
import csv
import glob
import os
import sys

try:  # to read snapshots; a record's ambient.csv (read_csv, markdown) needs neither
    import h5py
    import numpy as np
except ImportError:
    h5py = np = None

FIELDS = ["time", "fluid", "jet", "far_p_kpa", "far_p_sd_kpa", "far_median_speed",
          "side_un_median", "side_un_p5", "side_un_p95", "side_p_kpa"]
SIDE = 8.0  # m: "near a side face"


def _stat(f, a, *args):
    return float(f(a, *args)) if a.size else float("nan")


def read_snapshot(path):
    """What the ambient check needs of one snapshot: time, box, and x, v, Origin, pressure."""
    with h5py.File(path, "r") as f:
        return {"t": float(f["Header"].attrs["Time"]), "box": f["Header"].attrs["BoxSize"],
                "x": f["PartType0/Coordinates"][:], "v": f["PartType0/Velocities"][:],
                "o": f["PartType0/Origin"][:], "p": f["PartType0/Pressures"][:]}


def snapshot_row(path, r_far=40.0):
    """The numbers above for one snapshot, keyed by FIELDS."""
    return row(read_snapshot(path), r_far)


def row(snap, r_far=40.0):
    """The numbers above for a snapshot read by read_snapshot."""
    t, box, x, v, o, p = (snap[k] for k in ("t", "box", "x", "v", "o", "p"))
    far = (o == 0) & (np.hypot(x[:, 0], x[:, 1]) > r_far)
    speed = np.linalg.norm(v[far], axis=1)
    near = (o == 0) & (np.maximum(np.abs(x[:, 0]) - box[0] / 2, np.abs(x[:, 1]) - box[1] / 2) > -SIDE)
    xn = x[near]
    on_x = np.abs(xn[:, 0]) - box[0] / 2 > np.abs(xn[:, 1]) - box[1] / 2
    un = np.where(on_x, np.sign(xn[:, 0]) * v[near, 0], np.sign(xn[:, 1]) * v[near, 1])
    return {"time": t, "fluid": len(x), "jet": int((o == 1).sum()),
            "far_p_kpa": _stat(np.mean, p[far]) / 1e3, "far_p_sd_kpa": _stat(np.std, p[far]) / 1e3,
            "far_median_speed": _stat(np.median, speed), "side_un_median": _stat(np.median, un),
            "side_un_p5": _stat(np.percentile, un, 5), "side_un_p95": _stat(np.percentile, un, 95),
            "side_p_kpa": _stat(np.mean, p[near]) / 1e3}


def run_rows(run, r_far=40.0):
    """One row per snapshot of a run folder, in time order (empty if it has none)."""
    return [snapshot_row(path, r_far) for path in sorted(glob.glob(os.path.join(run, "snapshot_*.h5")))]


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: repr(r[k]) if isinstance(r[k], float) else r[k] for k in FIELDS})


def read_csv(path):
    with open(path) as f:
        return [{k: (int(v) if k in ("fluid", "jet") else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]


def cells(r):
    """A row's numbers as the tables print them: far p and sd, median speed, side-face u_n."""
    return {"far_p": f"{r['far_p_kpa']:.2f}", "far_p_sd": f"{r['far_p_sd_kpa']:.2f}",
            "speed": f"{r['far_median_speed']:.1f}",
            "side_un": f"{r['side_un_median']:+.1f} ({r['side_un_p5']:+.0f}, {r['side_un_p95']:+.0f})",
            "side_p": f"{r['side_p_kpa']:.1f}"}


def markdown(rows):
    lines = ["| t [s] | fluid | jet | far ambient p [kPa] | sd [kPa] | median speed [m/s] | "
             "side faces u_n median (5 %, 95 %) [m/s] | p [kPa] |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        c = cells(r)
        lines.append(f"| {r['time']:g} | {r['fluid']} | {r['jet']} | {c['far_p']} | {c['far_p_sd']} | "
                     f"{c['speed']} | {c['side_un']} | {c['side_p']} |")
    return "\n".join(lines)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    run, r_far = sys.argv[1], float(sys.argv[2]) if len(sys.argv) == 3 else 40.0
    rows = run_rows(run, r_far)
    if not rows:
        recorded = os.path.join(run, "ambient.csv")
        if not os.path.exists(recorded):
            sys.exit(f"free_jet_ambient.py: no snapshot_*.h5 and no ambient.csv in {run}")
        if len(sys.argv) == 3:
            sys.exit(f"free_jet_ambient.py: {run} is a record: its ambient.csv has R_FAR = 40 m only")
        rows = read_csv(recorded)
    print(markdown(rows))


if __name__ == "__main__":
    main()
