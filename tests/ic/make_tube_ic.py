#!/usr/bin/python3
"""Writes the periodic Sod tube of tests/ic/tube_reference.yaml as a SWIFT-layout IC file, the
way a makeIC.py script does (h5py, /Header BoxSize and Dimension, /PartType0 datasets), with the
lattice that make_shock_tube (engine/cases/shock_tube.cpp) lays for that case: a whole number of
cells on each side, x ascending, IDs ascending, h = h_factor * dx, e = p / ((gamma - 1) rho).
Usage: make_tube_ic.py OUT.h5 [--float32] (--float32: Masses and InternalEnergy in single
precision, as many SWIFT examples write them; the run then differs, but must still be accepted)."""
import pathlib
import sys

import h5py
import numpy as np

GAMMA, H_FACTOR, MASS = 1.4, 0.9, 0.004
X_MIN, X_MAX, X_INTERFACE = 0.0, 1.0, 0.5
LEFT, RIGHT = (1.0, 1.0), (0.125, 0.1)  # (rho, p)


def side(length, rho):
    n = max(1, round(length / (MASS / rho)))  # no tie at these values: Python's round is C's here
    return n, length / n


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    nl, dxl = side(X_INTERFACE - X_MIN, LEFT[0])
    nr, dxr = side(X_MAX - X_INTERFACE, RIGHT[0])
    x = [X_INTERFACE - (i + 0.5) * dxl for i in range(nl - 1, -1, -1)]
    x += [X_INTERFACE + (i + 0.5) * dxr for i in range(nr)]
    e = [LEFT[1] / ((GAMMA - 1.0) * LEFT[0])] * nl + [RIGHT[1] / ((GAMMA - 1.0) * RIGHT[0])] * nr
    h = [H_FACTOR * dxl] * nl + [H_FACTOR * dxr] * nr
    n = nl + nr
    coords = np.zeros((n, 3))
    coords[:, 0] = x
    single = len(sys.argv) == 3 and sys.argv[2] == "--float32"
    scalar_type = "f" if single else "d"
    pathlib.Path(sys.argv[1]).parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(sys.argv[1], "w") as f:
        header = f.create_group("Header")
        header.attrs["BoxSize"] = np.array([X_MAX - X_MIN, 1.0, 1.0])
        header.attrs["Dimension"] = np.int32(1)
        header.attrs["NumPart_Total"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
        header.attrs["NumPart_ThisFile"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
        header.attrs["Flag_Entropy_ICs"] = 0
        part = f.create_group("PartType0")
        part.create_dataset("Coordinates", data=coords, dtype="d")
        part.create_dataset("Velocities", data=np.zeros((n, 3)), dtype="f")
        part.create_dataset("Masses", data=np.full(n, MASS), dtype=scalar_type)
        part.create_dataset("InternalEnergy", data=np.array(e), dtype=scalar_type)
        part.create_dataset("SmoothingLength", data=np.array(h), dtype="d")
        part.create_dataset("ParticleIDs", data=np.arange(n, dtype=np.int64), dtype="L")


if __name__ == "__main__":
    main()
