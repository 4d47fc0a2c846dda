#!/usr/bin/python3
"""Coarse validation of a multi-D case (ctest multid_*): measures the run folder RUN with the
case's analysis script and checks (1) the physics bounds of the case below, and (2) that every
number equals the suite's record of the same run (cases/results/multid/<case>.jsonl, the run
folder named like the suite's, e.g. rsph_s0_n32) to 9 significant digits, so that the tables of
docs/validation/multid.md are what the code computes.
Usage: multid_check.py CASE RUN"""
import json
import math
import pathlib
import sys

import multid_results

SCRIPT = {"kelvin_helmholtz": "kelvin_helmholtz", "gresho": "gresho", "sound_wave": "linear_wave",
          "shear_wave": "linear_wave", "noh": "noh", "sedov": "sedov"}
# Bounds every coarse run must meet: key -> (low, high).
BOUNDS = {
    "kelvin_helmholtz": {"M(1)": (1e-4, 0.5)},
    "gresho": {"l1_vphi": (0.0, 0.2), "kinetic_loss": (0.0, 0.9)},
    "sound_wave": {"nu_eff": (0.0, 0.02)},   # decays: the scheme is not anti-dissipative
    "shear_wave": {"nu_eff": (0.0, 0.02)},   # at h_factor 0.9 it grows (nu_eff < 0)
    "noh": {"post_shock_rho": (12.0, 20.0), "shock_radius": (0.17, 0.23)},
    "sedov": {"shock_radius": (0.28, 0.40), "peak_rho": (1.3, 4.5)},
}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    case, run = sys.argv[1], pathlib.Path(sys.argv[2])
    module = __import__(SCRIPT[case])
    got = module.measure(run)
    problems = []
    for key, (lo, hi) in BOUNDS[case].items():
        if not (lo <= got[key] <= hi):
            problems.append(f"{key} = {got[key]:.6g} outside [{lo:g}, {hi:g}]")
    record = [r for r in multid_results.read(case) if r["run"] == run.name]
    if len(record) != 1:
        problems.append(f"no record of {run.name} in cases/results/multid/{case}.jsonl")
    else:
        for key, want in record[0].items():
            if isinstance(want, float) and not math.isclose(got[key], want, rel_tol=1e-9, abs_tol=1e-300):
                problems.append(f"{key} = {got[key]!r}, the record has {want!r}")
    print(json.dumps({k: v for k, v in got.items() if not isinstance(v, list)}))
    if problems:
        sys.exit(f"multid_check.py {case} {run}: " + "; ".join(problems))


if __name__ == "__main__":
    main()
