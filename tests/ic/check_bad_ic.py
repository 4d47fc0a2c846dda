#!/usr/bin/python3
"""Bad IC files stop `rsph run` of an initial_conditions case with exit 2 and one line naming the
file and the dataset (or attribute), before any output folder exists; an rsph snapshot is a
valid IC file. Usage: check_bad_ic.py RSPH WORK_DIR"""
import pathlib
import shutil
import subprocess
import sys

import h5py
import numpy as np

N = 64


def write(path, drop=(), replace=None, header=None):
    """A valid 2D periodic IC of N particles on a lattice in the unit square, then damaged."""
    side = int(np.sqrt(N))
    g = (np.arange(side) + 0.5) / side
    x, y = np.meshgrid(g, g, indexing="ij")
    data = {
        "Coordinates": np.stack([x.ravel(), y.ravel(), np.zeros(N)], axis=1),
        "Velocities": np.zeros((N, 3)),
        "Masses": np.full(N, 1.0 / N),
        "InternalEnergy": np.full(N, 2.5 / (2.0 / 3.0)),
        "SmoothingLength": np.full(N, 0.9 / side),
        "ParticleIDs": np.arange(N, dtype=np.uint64),
    }
    attrs = {"BoxSize": np.array([1.0, 1.0, 1.0]), "Dimension": np.int32(2)}
    data.update(replace or {})
    attrs.update(header or {})
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        for k, v in attrs.items():
            if k not in drop:
                h.attrs[k] = v
        p = f.create_group("PartType0")
        for k, v in data.items():
            if k not in drop:
                p.create_dataset(k, data=v)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rsph, work = sys.argv[1], pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    yaml = work / "ic.yaml"
    yaml.write_text("case: initial_conditions\nfile: ic.h5\nt_end: 0.01\ngamma: 1.6666666666666667\n")
    dup = np.arange(N, dtype=np.uint64)
    dup[7] = 3
    bad = {
        "missing Masses": (dict(drop=("Masses",)), "/PartType0/Masses"),
        "missing InternalEnergy": (dict(drop=("InternalEnergy",)), "/PartType0/InternalEnergy"),
        "missing Coordinates": (dict(drop=("Coordinates",)), "/PartType0/Coordinates"),
        "missing BoxSize": (dict(drop=("BoxSize",)), "/Header/BoxSize"),
        "Coordinates of the wrong shape": (dict(replace={"Coordinates": np.zeros((N, 4))}), "/PartType0/Coordinates"),
        "Velocities too short": (dict(replace={"Velocities": np.zeros((N - 1, 3))}), "/PartType0/Velocities"),
        "a zero mass": (dict(replace={"Masses": np.r_[np.full(N - 1, 1.0 / N), 0.0]}), "/PartType0/Masses"),
        "a negative energy": (dict(replace={"InternalEnergy": np.r_[-1.0, np.full(N - 1, 3.75)]}), "/PartType0/InternalEnergy"),
        "a NaN coordinate": (dict(replace={"Coordinates": np.full((N, 3), np.nan)}), "/PartType0/Coordinates"),
        "a particle outside the periodic box": (
            dict(replace={"Coordinates": np.r_[np.zeros((N - 1, 3)) + 0.5, [[1.5, 0.5, 0.0]]]}), "/PartType0/Coordinates"),
        "duplicate IDs": (dict(replace={"ParticleIDs": dup}), "/PartType0/ParticleIDs"),
        "dimension 4": (dict(header={"Dimension": np.int32(4)}), "/Header/Dimension"),
        "a zero box length": (dict(header={"BoxSize": np.array([1.0, 0.0, 1.0])}), "/Header/BoxSize"),
    }
    failures = []
    for name, (damage, where) in bad.items():
        ic = work / "ic.h5"
        write(ic, **damage)
        out = work / "out"
        shutil.rmtree(out, ignore_errors=True)
        r = subprocess.run([rsph, "run", str(yaml), "--quiet", "--out", str(out)], capture_output=True, text=True)
        lines = r.stderr.strip().splitlines()
        ok = r.returncode == 2 and len(lines) == 1 and str(ic) in lines[0] and where in lines[0] and not out.exists()
        print(f"{'ok  ' if ok else 'FAIL'} {name}: exit {r.returncode}: {r.stderr.strip()}")
        if not ok:
            failures.append(name)
    (work / "ic.h5").write_bytes(b"not an HDF5 file\n")
    r = subprocess.run([rsph, "run", str(yaml), "--quiet", "--out", str(work / "out")], capture_output=True, text=True)
    ok = r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "ic.h5" in r.stderr
    print(f"{'ok  ' if ok else 'FAIL'} not HDF5: exit {r.returncode}: {r.stderr.strip()}")
    if not ok:
        failures.append("not HDF5")
    # A valid file runs; its final snapshot is an IC file in turn, with every particle.
    write(work / "ic.h5")
    runs = []
    for i, extra in enumerate(([], ["--set", f"file={work / 'first' / 'snapshot_0001.h5'}"])):
        out = work / ("first" if i == 0 else "second")
        r = subprocess.run([rsph, "run", str(yaml), "--quiet", "--out", str(out)] + extra, capture_output=True, text=True)
        runs.append(out)
        if r.returncode != 0:
            print(f"FAIL run {i}: exit {r.returncode}: {r.stderr.strip()}")
            failures.append(f"run {i}")
    if not failures:
        with h5py.File(runs[1] / "snapshot_0000.h5") as b, h5py.File(runs[0] / "snapshot_0001.h5") as a:
            same = np.array_equal(a["PartType0/Coordinates"][()], b["PartType0/Coordinates"][()])
            same = same and np.array_equal(a["PartType0/ParticleIDs"][()], b["PartType0/ParticleIDs"][()])
        print(f"{'ok  ' if same else 'FAIL'} an rsph snapshot as IC file starts from its particles")
        if not same:
            failures.append("snapshot as IC")
    # The step limit holds during the run too (an IC file's first step is unknown before it).
    out = work / "limited"
    r = subprocess.run([rsph, "run", str(yaml), "--quiet", "--out", str(out), "--set", "limits.max_steps=3", "--set", "t_end=1"],
                       capture_output=True, text=True)
    ok = r.returncode == 3 and "reached limits.max_steps = 3 steps" in r.stderr and (out / "summary.json").exists()
    print(f"{'ok  ' if ok else 'FAIL'} limits.max_steps=3 stops the run: exit {r.returncode}: {r.stderr.strip()}")
    if not ok:
        failures.append("limits.max_steps")
    if failures:
        sys.exit(f"check_bad_ic.py: {len(failures)} failed: {', '.join(failures)}")


if __name__ == "__main__":
    main()
