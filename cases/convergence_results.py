#!/usr/bin/python3
"""The records of the convergence study (Fig. 6) on Test 1: cases/results/convergence.csv and
cases/results/error_regions.csv.

usage: /usr/bin/python3 cases/convergence_results.py [--rsph PATH] [--out DIR]
       (default build/rsph, cases/results)

convergence.csv: `rsph converge` of cases/convergence.sh (CONVERGE_ARGS) without its wall
times, which no rerun reproduces. error_regions.csv: RSPH's L1(rho) split by waves
(cases/error_regions.py) of `rsph run` at the same five masses (REGION_SETS), one row per run,
coarse to fine, and the bias inside the rarefaction fan (error_regions.py --fan). The ctest
fixtures of tests/CMakeLists.txt run the same commands and tests/docs/check_convergence_record.py
holds them to these records; cases/doc_blocks.py renders the tables of the docs from them.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    import error_regions  # noqa: E402
except ImportError as e:  # numpy and h5py: Debian's python3 has them (tests/setup.sh)
    sys.exit(f"convergence_results.py: {e}: run it with /usr/bin/python3")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = os.path.join(ROOT, "cases", "shock_tube_test1.yaml")
CONVERGE_ARGS = ["--mass", "0.006", "--levels", "5", "--schemes", "rsph,sph,gsph,gsph-roe,gsph2",
                 "--set", "cfl=0.2", "--set", "rsph.sample_range=0.7"]
REGION_MASSES = ["0.006", "0.003", "0.0015", "0.00075", "0.000375"]
REGION_SETS = ["cfl=0.2", "rsph.sample_range=0.7"]
CONVERGENCE_FIELDS = ["scheme", "level", "mass", "particles", "l1_rho", "l1_v", "l1_p", "l1_e", "order_rho", "steps"]
FAN_FIELDS = ["fan_mean_drho", "fan_mean_dv", "fan_mean_dentropy", "fan_mean_abs_drho"]


def convergence_rows(path):
    """The rows of an `rsph converge` convergence.csv, results only (no wall_seconds)."""
    with open(path) as f:
        return [{k: r[k] for k in CONVERGENCE_FIELDS} for r in csv.DictReader(f)]


def region_rows(run_dirs):
    """One row per run folder: mass, the engine's L1(rho), the share of every region of
    error_regions.analyse, and the fan's bias (error_regions.fan_bias), at full precision."""
    rows = []
    for d in run_dirs:
        mass, names, shares, l1 = error_regions.analyse(d)
        row = {"mass": repr(float(mass)), "l1_rho": repr(float(l1))}
        row.update({n: repr(float(s)) for n, s in zip(names, shares)})
        row.update({k: repr(float(v)) for k, v in zip(FAN_FIELDS, error_regions.fan_bias(d))})
        rows.append(row)
    return rows


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rsph", default=os.path.join(ROOT, "build", "rsph"))
    ap.add_argument("--out", default=os.path.join(ROOT, "cases", "results"))
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="convergence_")
    try:
        subprocess.run([args.rsph, "converge", CASE, *CONVERGE_ARGS, "--out", os.path.join(work, "converge")],
                       check=True, stdout=subprocess.DEVNULL)
        runs = []
        for m in REGION_MASSES:
            d = os.path.join(work, f"m{m}")
            sets = [a for s in REGION_SETS + [f"mass={m}"] for a in ("--set", s)]
            subprocess.run([args.rsph, "run", CASE, "--quiet", *sets, "--out", d], check=True, stdout=subprocess.DEVNULL)
            runs.append(d)
        conv, regions = convergence_rows(os.path.join(work, "converge", "convergence.csv")), region_rows(runs)
    finally:
        shutil.rmtree(work)
    os.makedirs(args.out, exist_ok=True)
    for name, rows in (("convergence.csv", conv), ("error_regions.csv", regions)):
        write_csv(rows, os.path.join(args.out, name))
        print(f"wrote {os.path.join(args.out, name)}")


if __name__ == "__main__":
    main()
