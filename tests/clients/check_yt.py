#!/usr/bin/python3
"""Check that yt opens rsph snapshots the way a user does: `import rsph_yt; ds = yt.load(path)`.

usage: check_yt.py RUN_DIR [RUN_DIR ...]

Every snapshot_*.h5 of every RUN_DIR is loaded with plain yt.load (after importing this tree's
python/rsph_yt.py) and must come back as an RsphDataset with the domain, periodicity and units of
its /Header and /Units, and every /PartType0 dataset as a field equal to what h5py reads, for
every particle; yt.load of the snapshot_*.h5 pattern must give the series.
The interpreter is $RSPH_YT_PYTHON (default /usr/bin/python3, where Debian's python3-yt lives);
another python3 re-executes itself under it. Exit 0 on success, 1 on failure, 77 (skipped, with
the reason on stdout and in $RSPH_SKIP_NOTE if set) where that interpreter or yt is missing.
"""
import glob
import os
import sys

import skip_note

YT_PYTHON = os.environ.get("RSPH_YT_PYTHON", "/usr/bin/python3")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def skip(why):
    skip_note.skip("client_yt", why)


if os.path.realpath(sys.executable) != os.path.realpath(YT_PYTHON):
    if not os.access(YT_PYTHON, os.X_OK):
        skip(f"python3-yt not installed ({YT_PYTHON} not found)")
    if not os.environ.get("RSPH_IN_YT_PYTHON"):  # guard against an exec loop
        os.environ["RSPH_IN_YT_PYTHON"] = "1"
        os.execv(YT_PYTHON, [YT_PYTHON, os.path.abspath(__file__)] + sys.argv[1:])
try:
    import h5py
    import numpy as np
    import yt
except ImportError as e:
    skip(f"python3-yt not installed ({YT_PYTHON}: {e})")

sys.path.insert(0, os.path.join(ROOT, "python"))  # this tree's module, not an installed one
import rsph_yt  # noqa: E402  (registers the frontend)


def fail(path, what):
    raise AssertionError(f"{os.path.basename(path)}: {what}")


def check_snapshot(path):
    with h5py.File(path, "r") as f:
        header = dict(f["Header"].attrs)
        units = {k: float(v) for k, v in f["Units"].attrs.items()}
        raw = {k: f["PartType0"][k][...] for k in f["PartType0"]}
    ds = yt.load(path)  # exactly what a user types: no hints, no bounding box, no units
    if type(ds) is not rsph_yt.RsphDataset:
        fail(path, f"opened by {type(ds).__name__}, expected RsphDataset")

    dim = int(header["Dimension"])
    lo = np.asarray(header["BoxLowerCorner"], "f8")
    hi = lo + np.asarray(header["BoxSize"], "f8")
    left, right = ds.domain_left_edge.to("code_length").d, ds.domain_right_edge.to("code_length").d
    if ds.dimensionality != dim:
        fail(path, f"dimensionality {ds.dimensionality} != Dimension {dim}")
    if not (np.array_equal(left[:dim], lo[:dim]) and np.array_equal(right[:dim], hi[:dim])):
        fail(path, f"domain [{left}, {right}] is not the box [{lo}, {hi}]")
    if not all(left[k] < 0.0 < right[k] for k in range(dim, 3)):
        fail(path, f"unused axes of [{left}, {right}] do not hold the particles at 0")
    periodic = tuple(bool(p) for p in header["Periodic"])
    if tuple(ds.periodicity) != periodic:
        fail(path, f"periodicity {ds.periodicity} != Periodic {periodic}")

    u_l, u_m = units["Unit length in cgs (U_L)"], units["Unit mass in cgs (U_M)"]
    u_t, u_T = units["Unit time in cgs (U_t)"], units["Unit temperature in cgs (U_T)"]
    for q, unit, want in ((ds.length_unit, "cm", u_l), (ds.mass_unit, "g", u_m),
                          (ds.time_unit, "s", u_t), (ds.temperature_unit, "K", u_T)):
        if float(q.to(unit)) != want:
            fail(path, f"code unit {q} != {want} {unit} of /Units")
    if not np.isclose(float(ds.current_time.to("s")), float(header["Time"]) * u_t, rtol=1e-14):
        fail(path, f"current_time {ds.current_time.to('s')} != Time {header['Time']} x U_t")

    n = len(raw["ParticleIDs"])
    if n == 0:  # nothing for yt to index
        print(f"  {os.path.basename(path)}: N = 0, domain and units ok")
        return
    fields = set(ds.field_list)
    ad = ds.all_data()

    def same(field, expected):
        got = ad[field]
        if got.shape != expected.shape or not np.array_equal(got.d, expected):
            fail(path, f"{field} differs from h5py (shape {got.shape}, file {expected.shape})")
        return got

    for name, values in raw.items():
        if ("PartType0", name) not in fields:
            fail(path, f"/PartType0/{name} is not a yt field")
        if values.dtype.kind in "iu":
            if np.abs(values.astype("f8")).max() >= 2**53:
                continue  # yt hands integers back as float64; not exact beyond 2^53
            values = values.astype("f8")
        got = same(("PartType0", name), values)
        if got.units.is_dimensionless and name not in ("ParticleIDs", "Origin"):
            fail(path, f"{name} has no units in yt")
    # yt's own names for the same data, which its SPH machinery uses.
    same(("PartType0", "particle_position"), raw["Coordinates"])
    same(("PartType0", "particle_velocity"), raw["Velocities"])
    same(("PartType0", "particle_mass"), raw["Masses"])
    same(("PartType0", "density"), raw["Densities"])
    same(("PartType0", "smoothing_length"), raw["SmoothingLengths"])
    # Physical values follow /Units.
    checks = ((("PartType0", "Densities"), "g/cm**3", u_m / u_l**3, "Densities"),
              (("PartType0", "Velocities"), "cm/s", u_l / u_t, "Velocities"),
              (("PartType0", "Pressures"), "dyn/cm**2", u_m / (u_l * u_t**2), "Pressures"),
              (("PartType0", "InternalEnergies"), "erg/g", (u_l / u_t)**2, "InternalEnergies"),
              (("gas", "density"), "g/cm**3", u_m / u_l**3, "Densities"))
    for field, unit, factor, name in checks:
        if not np.allclose(ad[field].to(unit).d, raw[name] * factor, rtol=1e-13, atol=0):
            fail(path, f"{field} in {unit} does not follow /Units")
    print(f"  {os.path.basename(path)}: N = {n}, t = {ds.current_time.to('s')}, "
          f"domain {left[:dim]}..{right[:dim]}, periodic {periodic[:dim]}, "
          f"{len(raw)} fields: ok")


def check_run(run_dir):
    files = sorted(glob.glob(os.path.join(run_dir, "snapshot_*.h5")))
    if not files:
        raise AssertionError(f"no snapshot_*.h5 in {run_dir}")
    print(f"{run_dir}: {len(files)} snapshot(s)")
    for path in files:
        check_snapshot(path)
    series = yt.load(os.path.join(run_dir, "snapshot_*.h5"))
    got = [(type(ds).__name__, float(ds.current_time)) for ds in series]
    want = []
    for path in files:
        with h5py.File(path, "r") as f:
            want.append(("RsphDataset", float(f["Header"].attrs["Time"])))
    if got != want:
        raise AssertionError(f"yt.load('snapshot_*.h5') gives {got}, expected {want}")
    print(f"  yt.load('{os.path.basename(run_dir)}/snapshot_*.h5'): series of {len(got)}: ok")


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    yt.set_log_level(40)  # errors only; yt is chatty at INFO
    print(f"yt {yt.__version__}, {rsph_yt.__file__}")
    try:
        for run_dir in argv[1:]:
            check_run(run_dir)
    except Exception as e:  # report any yt failure as a check failure
        print(f"FAIL: {type(e).__name__}: {e}")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
