#!/usr/bin/python3
"""Does a case give bitwise the same snapshots, jet front and results on any number of ranks and
threads? Runs it once on one rank (no mpirun), then under mpirun for each RANKSxTHREADS, and
compares every run with the first (bench/compare_snapshots.py: every dataset and /Header
attribute of every snapshot, the results of summary.json).
Usage: check_rank_invariance.py RSPH OUT --case CASE.yaml [--case ...] --runs 2x1,3x2,... [--set K=V ...]
  or   check_rank_invariance.py RSPH OUT --bench "BENCH OPTIONS" --runs ...: the state after the steps of
  `rsph bench` (its --snapshot) and its JSON line's counts; every distributed run must have sorted twice.
  [--restart-from 4x1 --restart-on 2 --t-split T]: also continue, on --restart-on ranks, the
  checkpoint that a --restart-from run (to t = T, then continued to the case's t_end) wrote.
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


def mpirun(ranks):
    # As root in a container OpenMPI needs the two variables (env below); more ranks than cores
    # need --oversubscribe; --bind-to none leaves oneTBB its threads (rsph divides the cores).
    return ["mpirun", "-n", str(ranks), "--oversubscribe", "--bind-to", "none"]


def run_once(a, env, case, d, launcher=(), threads=()):
    """One run into the folder d: of the case, or of `rsph bench` (its snapshot and JSON line)."""
    if a.bench:
        d.mkdir(parents=True)
        line = subprocess.run([*launcher, a.rsph, "bench", *a.bench.split(), *threads, "--snapshot",
                               str(d / "snapshot_0000.h5")], check=True, env=env, stdout=subprocess.PIPE, text=True)
        (d / "summary.json").write_text(line.stdout)
        return
    sets = [x for s in a.set for x in ("--set", s)]
    subprocess.run([*launcher, a.rsph, "run", case, "--out", str(d), "--quiet", *threads, *sets], check=True,
                   env=env, stdout=subprocess.DEVNULL)


def check_case(a, env, case, out):
    sets = [x for s in a.set for x in ("--set", s)]
    base = out / "1x0"
    run_once(a, env, case, base)
    runs = [r for r in a.runs.split(",") if r]
    for run in runs:
        ranks, threads = (int(x) for x in run.split("x"))
        d = out / run
        run_once(a, env, case, d, mpirun(ranks), ("--threads", str(threads)))
        summary = json.loads((d / "summary.json").read_text())
        if summary.get("ranks") != ranks:
            print(f"{case} {run}: summary.json says ranks = {summary.get('ranks')}")
            return False
        if a.bench and summary.get("sorts", 0) < 2:
            print(f"{case} {run}: {summary.get('sorts')} spatial sorts in the timed steps; the check needs 2")
            return False
        for diff in differences(base, d, RESULTS):
            print(f"{case} {' '.join(a.set)}: {run} ranks x threads differs from one rank: {diff}")
            return False
    if a.restart_from:
        # a checkpoint written on restart_from ranks at t_split, continued on restart_on ranks
        ranks, threads = (int(x) for x in a.restart_from.split("x"))
        d = out / f"restart_{a.restart_from}_on_{a.restart_on}"
        subprocess.run([*mpirun(ranks), a.rsph, "run", case, "--out", str(d), "--quiet", "--threads", str(threads),
                        *sets, "--set", f"t_end={a.t_split}", "--set", f"checkpoint.interval={a.t_split}"],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        subprocess.run([*mpirun(a.restart_on), a.rsph, "run", case, "--restart", str(d), "--quiet", *sets,
                        "--set", f"checkpoint.interval={a.t_split}"],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        straight = out / "straight"
        subprocess.run([a.rsph, "run", case, "--out", str(straight), "--quiet", *sets,
                        "--set", f"checkpoint.interval={a.t_split}"], check=True, env=env, stdout=subprocess.DEVNULL)
        for diff in differences(straight, d, RESULTS):
            print(f"{case}: checkpoint of {a.restart_from} ranks x threads continued on {a.restart_on} ranks "
                  f"differs from the straight run: {diff}")
            return False
        runs.append(f"restart {a.restart_from} -> {a.restart_on} ranks")
    print(f"{case} {' '.join(a.set)}: bitwise the same on 1 rank and {', '.join(runs)} (ranks x threads)")
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rsph")
    ap.add_argument("out")
    ap.add_argument("--case", action="append", default=[])
    ap.add_argument("--bench", help="options of rsph bench, instead of cases")
    ap.add_argument("--runs", required=True, help="RANKSxTHREADS,... (e.g. 2x1,4x2)")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--restart-from", help="RANKSxTHREADS of the run that writes the checkpoint")
    ap.add_argument("--restart-on", type=int, default=2)
    ap.add_argument("--t-split", type=float)
    a = ap.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    out = pathlib.Path(a.out)
    shutil.rmtree(out, ignore_errors=True)
    if not a.case and not a.bench:
        ap.error("give --case or --bench")
    for k, case in enumerate(a.case or [f"rsph bench {a.bench}"]):
        if not check_case(a, env, case, out / str(k)):
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
