#!/usr/bin/python3
"""Does a case give bitwise the same snapshots, jet front and results on any number of ranks and
threads? Runs it once on one rank (no mpirun), then under mpirun for each RANKSxTHREADS, and
compares every run with the first (bench/compare_snapshots.py: every dataset and /Header
attribute of every snapshot, the results of summary.json).
Usage: check_rank_invariance.py RSPH CASE.yaml OUT --runs 2x1,3x2,... [--set K=V ...]
Exit 0 when all agree; 1 with the first difference."""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "bench"))
from compare_snapshots import differences  # noqa: E402

# The results a rank count must not change. neighbour_rebuilds is not one: a distributed run
# rebuilds its lists at every step (they index its halo copies), and lists never change results.
RESULTS = ("status", "time", "steps", "l1", "conserved", "particles", "jet_front")


def mpirun(ranks, threads):
    # As root in a container OpenMPI needs the two variables; more ranks than cores need
    # --oversubscribe; --bind-to none leaves oneTBB its threads (rsph divides the cores).
    return ["mpirun", "-n", str(ranks), "--oversubscribe", "--bind-to", "none"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rsph")
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--runs", required=True, help="RANKSxTHREADS,... (e.g. 2x1,4x2)")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_btl="self,vader",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    out = pathlib.Path(a.out)
    shutil.rmtree(out, ignore_errors=True)
    sets = [x for s in a.set for x in ("--set", s)]
    base = out / "1x0"
    subprocess.run([a.rsph, "run", a.case, "--out", str(base), "--quiet", *sets], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    for run in a.runs.split(","):
        ranks, threads = (int(x) for x in run.split("x"))
        d = out / run
        subprocess.run([*mpirun(ranks, threads), a.rsph, "run", a.case, "--out", str(d), "--quiet",
                        "--threads", str(threads), *sets], check=True, env=env, stdout=subprocess.DEVNULL)
        summary = json.loads((d / "summary.json").read_text())
        if summary.get("ranks") != ranks:
            print(f"{a.case} {run}: summary.json says ranks = {summary.get('ranks')}")
            return 1
        for diff in differences(base, d, RESULTS):
            print(f"{a.case} {' '.join(a.set)} {run} ranks x threads differs from one rank: {diff}")
            return 1
    print(f"{a.case} {' '.join(a.set)}: bitwise the same on 1 rank and {a.runs} ranks x threads")
    return 0


if __name__ == "__main__":
    sys.exit(main())
