#!/usr/bin/python3
"""A recorded free-jet run (cases/free_jet_record.py) holds the run's slab of every snapshot, and
plot_free_jet.py gives the same table from it as from the run folder, its ambient.csv holds the
ambient check of every snapshot (free_jet_ambient.py prints the same table from the record as from
the run); an unfinished run is refused and leaves nothing behind.  usage: check_free_jet_record.py RUN_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np
from PIL import Image

cases = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases")
run = sys.argv[1]
work = tempfile.mkdtemp()
try:
    shutil.copytree(run, os.path.join(work, "run"))
    rec = os.path.join(work, "recorded")
    subprocess.run([sys.executable, os.path.join(cases, "free_jet_record.py"), run, rec], check=True)
    snaps = sorted(p for p in os.listdir(run) if p.startswith("snapshot_") and p.endswith(".h5"))
    assert len(snaps) >= 2, snaps
    for snap in snaps:
        with h5py.File(os.path.join(run, snap), "r") as f:
            t = float(f["Header"].attrs["Time"])
            x, o = f["PartType0/Coordinates"][:], f["PartType0/Origin"][:]
        keep = np.abs(x[:, 1]) < 9.0
        with np.load(os.path.join(rec, f"slab_{t:g}.npz")) as r:
            assert float(r["time"]) == t
            assert np.array_equal(r["x"], x[keep, 0].astype(np.float32)), snap
            assert np.array_equal(r["z"], x[keep, 2].astype(np.float32)), snap
            assert np.array_equal(r["origin"], o[keep]), snap
            last_has_jet = bool((r["origin"] == 1).any())
    assert last_has_jet, "no jet gas in the last slab"
    amb = os.path.join(cases, "free_jet_ambient.py")
    with open(os.path.join(rec, "ambient.csv")) as f:
        assert sum(1 for _ in f) == len(snaps) + 1, "ambient.csv: not one row per snapshot"
    from_run, from_record = (subprocess.run([sys.executable, amb, d], check=True, capture_output=True,
                                            text=True).stdout for d in (run, rec))
    assert from_run == from_record and from_run.count("\n") == len(snaps) + 2, (from_run, from_record)
    table = subprocess.run([sys.executable, os.path.join(cases, "plot_free_jet.py"), work, "run", "recorded"],
                           check=True, capture_output=True, text=True).stdout
    rows = [line.split("|")[1:-1] for line in table.splitlines() if line.startswith("| 0")]
    assert rows and all(r[1] == r[2] for r in rows), table
    # the figure is a real picture: panels of ambient (blue) and jet gas (red)
    with Image.open(os.path.join(work, "free_jet_slices.png")) as im:
        px = np.asarray(im.convert("RGB")).astype(int)
    assert px.shape[0] > 200 and px.shape[1] > 400, px.shape  # two panels a row here
    red = (px[..., 0] > 150) & (px[..., 1] < 90) & (px[..., 2] < 90)
    blue = (px[..., 2] > 140) & (px[..., 0] < 90)
    assert 0 < red.sum() < blue.sum(), (red.sum(), blue.sum())  # more ambient than jet gas
    # An unfinished run (here: its summary says failed) is refused with nothing written.
    with open(os.path.join(work, "run", "summary.json")) as f:
        s = json.load(f)
    s["status"] = "failed"
    with open(os.path.join(work, "run", "summary.json"), "w") as f:
        json.dump(s, f)
    bad = subprocess.run([sys.executable, os.path.join(cases, "free_jet_record.py"), os.path.join(work, "run"),
                          os.path.join(work, "bad")], capture_output=True, text=True)
    assert bad.returncode != 0 and "did not finish" in bad.stderr, bad.stderr
    assert not os.path.exists(os.path.join(work, "bad")) and not os.path.exists(os.path.join(work, "bad.tmp"))
    print(f"recorded run checked: {len(snaps)} slabs, {len(rows)} table rows equal")
finally:
    shutil.rmtree(work)
