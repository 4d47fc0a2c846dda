#!/usr/bin/python3
"""How well the ambient gas of a free-jet run stays ambient, snapshot by snapshot.

usage: free_jet_ambient.py RUN_DIR [R_FAR]   (RUN_DIR written by `rsph run`; R_FAR in m, default 40)

For the ambient gas (Origin 0) farther than R_FAR from the jet axis: mean and standard deviation
of the pressure and the median speed; for the ambient gas within 8 m of a side face: the median
and the 5/95 % points of the outward normal velocity, and the mean pressure. Gas far from the
jet should stay near p_a at rest, and the outlets should neither draw it out nor push it in.
"""
import glob
import sys

import h5py
import numpy as np

if len(sys.argv) not in (2, 3):
    sys.exit(__doc__)
run, r_far = sys.argv[1], float(sys.argv[2]) if len(sys.argv) == 3 else 40.0
paths = sorted(glob.glob(f"{run}/snapshot_*.h5"))
if not paths:
    sys.exit(f"free_jet_ambient.py: no snapshot_*.h5 in {run}")
print("| t [s] | fluid | jet | far ambient p [kPa] | sd [kPa] | median speed [m/s] | side faces u_n median (5 %, 95 %) [m/s] | p [kPa] |")
print("|---|---|---|---|---|---|---|---|")
for path in paths:
    with h5py.File(path, "r") as f:
        x, v = f["PartType0/Coordinates"][:], f["PartType0/Velocities"][:]
        o, p = f["PartType0/Origin"][:], f["PartType0/Pressures"][:]
        t, box = float(f["Header"].attrs["Time"]), f["Header"].attrs["BoxSize"]
    far = (o == 0) & (np.hypot(x[:, 0], x[:, 1]) > r_far)
    speed = np.linalg.norm(v[far], axis=1)
    near = (o == 0) & (np.maximum(np.abs(x[:, 0]) - box[0] / 2, np.abs(x[:, 1]) - box[1] / 2) > -8.0)
    xn = x[near]
    on_x = np.abs(xn[:, 0]) - box[0] / 2 > np.abs(xn[:, 1]) - box[1] / 2
    un = np.where(on_x, np.sign(xn[:, 0]) * v[near, 0], np.sign(xn[:, 1]) * v[near, 1])
    print(f"| {t:g} | {len(x)} | {int((o == 1).sum())} | {p[far].mean() / 1e3:.2f} | {p[far].std() / 1e3:.2f} | "
          f"{np.median(speed):.1f} | {np.median(un):+.1f} ({np.percentile(un, 5):+.0f}, {np.percentile(un, 95):+.0f}) | "
          f"{p[near].mean() / 1e3:.1f} |")
