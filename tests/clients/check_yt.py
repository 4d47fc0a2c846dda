#!/usr/bin/python3
"""Check that yt opens rsph snapshots through its GADGET-HDF5 frontend.

usage: /usr/bin/python3 tests/clients/check_yt.py RUN_DIR
       (another python3 without yt re-executes itself under /usr/bin/python3)

RUN_DIR holds snapshot_*.h5 (written by rsph::io::write_snapshot). Every non-empty snapshot
is loaded with yt and its fields are compared with what h5py reads from the file.
Exit 0 on success, 1 on failure, 77 (skipped) if yt/h5py/numpy are not installed.

`load_rsph` below is also the recommended way to open a snapshot in yt (see the README):
plain yt.load(file) fails, since yt's GADGET frontend wants a scalar BoxSize (ours has three
components, SWIFT style) and it ignores /Units, so bounding box and units are passed in.
"""
import glob
import os
import sys

SYSTEM_PYTHON = "/usr/bin/python3"

try:
    import h5py
    import numpy as np
    import yt
except ImportError as e:  # the client is optional
    # A pyenv/venv python3 first in PATH lacks Debian's python3-yt: retry with the system one.
    if os.access(SYSTEM_PYTHON, os.X_OK) and not os.environ.get("RSPH_IN_SYSTEM_PYTHON"):
        os.environ["RSPH_IN_SYSTEM_PYTHON"] = "1"  # guard against an exec loop
        os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON, os.path.abspath(__file__)] + sys.argv[1:])
    print(f"SKIP: yt not available ({e})")
    sys.exit(77)


def load_rsph(path):
    """yt.load an rsph snapshot with its bounding box and unit system."""
    with h5py.File(path, "r") as f:
        u = f["Units"].attrs
        length, mass, time = (float(u[k]) for k in (
            "Unit length in cgs (U_L)", "Unit mass in cgs (U_M)", "Unit time in cgs (U_t)"))
        x = f["PartType0/Coordinates"][...]
        h = f["PartType0/SmoothingLengths"][...]
    # yt drops particles outside the bounding box and needs a non-zero width on every axis (1D
    # and 2D runs store zeros), and BoxSize has no lower corner (a tube may span [-0.4, 0.4]):
    # use the particle extent, padded by the largest smoothing length.
    if len(x) == 0:
        raise ValueError(f"{path}: no particles, nothing for yt to index")
    pad = max(float(h.max()), 1e-12 * float(np.abs(x).max()), 1e-300)
    return yt.load(
        path,
        bounding_box=np.stack([x.min(axis=0) - pad, x.max(axis=0) + pad], axis=1),
        unit_base={"length": (length, "cm"), "mass": (mass, "g"),
                   "velocity": (length / time, "cm/s")},
    )


def check_snapshot(path):
    with h5py.File(path, "r") as f:
        header = dict(f["Header"].attrs)
        units = dict(f["Units"].attrs)
        raw = {k: f["PartType0"][k][...] for k in f["PartType0"]}
    n = len(raw["ParticleIDs"])
    if n == 0:
        print(f"  {os.path.basename(path)}: N = 0, nothing for yt to index (skipped)")
        return
    ds = load_rsph(path)
    frontend = type(ds).__name__
    if frontend != "GadgetHDF5Dataset":
        raise AssertionError(f"{path}: opened by {frontend}, expected GadgetHDF5Dataset")
    ad = ds.all_data()

    def same(field, expected, what):
        got = ad[field]
        if got.shape != expected.shape:
            raise AssertionError(f"{path}: {field} shape {got.shape} != {expected.shape} ({what})")
        if not np.array_equal(got.d, expected):
            raise AssertionError(f"{path}: {field} values differ from h5py ({what})")

    # yt reads in code units, so raw values must match the file exactly.
    same(("PartType0", "Density"), raw["Densities"], "mapped density")
    same(("PartType0", "Densities"), raw["Densities"], "raw dataset")
    same(("PartType0", "Masses"), raw["Masses"], "mass")
    same(("PartType0", "particle_position"), raw["Coordinates"], "positions")
    same(("PartType0", "particle_velocity"), raw["Velocities"], "velocities")
    same(("PartType0", "smoothing_length"), raw["SmoothingLengths"], "our h, not yt's")
    same(("PartType0", "InternalEnergy"), raw["InternalEnergies"], "specific energy")
    same(("PartType0", "Pressures"), raw["Pressures"], "pressure")
    if "Origin" in raw:
        same(("PartType0", "Origin"), raw["Origin"].astype("f8"), "origin")
    ids = raw["ParticleIDs"]
    if ids.max() < 2**53:  # yt hands IDs back as float64
        same(("PartType0", "ParticleIDs"), ids.astype("f8"), "ids")

    # Units: the file's /Units must come through to physical values.
    u_m = float(units["Unit mass in cgs (U_M)"])
    u_l = float(units["Unit length in cgs (U_L)"])
    u_t = float(units["Unit time in cgs (U_t)"])
    rho_cgs = ad[("PartType0", "Density")].to("g/cm**3").d
    if not np.allclose(rho_cgs, raw["Densities"] * u_m / u_l**3, rtol=1e-12, atol=0):
        raise AssertionError(f"{path}: density in g/cm**3 does not follow /Units")
    t_s = float(ds.current_time.to("s"))
    if not np.isclose(t_s, float(header["Time"]) * u_t, rtol=1e-12, atol=1e-300):
        raise AssertionError(f"{path}: current_time {t_s} s != Time {header['Time']} x U_t")
    # The SPH machinery works too: ("gas", "density") is the smoothing-ready alias.
    gas = ad[("gas", "density")]
    if gas.shape != (n,):
        raise AssertionError(f"{path}: ('gas','density') has shape {gas.shape}")
    print(f"  {os.path.basename(path)}: {frontend}, N = {n}, t = {ds.current_time}, "
          f"rho[0] = {ad[('PartType0', 'Density')][0]} = {gas[0]:.6g}: ok")


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    yt.set_log_level(40)  # errors only; yt is chatty at INFO
    files = sorted(glob.glob(os.path.join(argv[1], "snapshot_*.h5")))
    if not files:
        print(f"FAIL: no snapshot_*.h5 in {argv[1]}")
        return 1
    print(f"yt {yt.__version__}: {len(files)} snapshot(s) in {argv[1]}")
    try:
        for path in files:
            check_snapshot(path)
    except Exception as e:  # report any yt failure as a check failure
        print(f"FAIL: {type(e).__name__}: {e}")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
