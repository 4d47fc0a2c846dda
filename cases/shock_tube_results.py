#!/usr/bin/python3
"""The record of the six shock tubes of Table 1 with every scheme: cases/results/shock_tubes.json.

usage: shock_tube_results.py [--rsph PATH] [--out FILE]   (default build/rsph, the record above)

Runs `rsph run cases/shock_tube_test{1..6}.yaml --quiet` with each variant's --set keys into a
temporary folder and writes, per test and variant, the L1 errors (eq. 34) of rho, v, p and e and
the step count from the run's summary.json, at full precision. tests/validation/test_table1.cpp
holds the runs to it and cases/doc_blocks.py renders its tables (Test 1, Table 1) from it.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RECORD = os.path.join(ROOT, "cases", "results", "shock_tubes.json")
TESTS = [1, 2, 3, 4, 5, 6]
VARIANTS = {  # name -> the --set keys of its runs
    "rsph": ["scheme=rsph"],
    "sph": ["scheme=sph"],
    "gsph": ["scheme=gsph", "gsph.order=1", "riemann=hllc"],
    "gsph2": ["scheme=gsph", "gsph.order=2", "riemann=hllc"],
}
FIELDS = ["rho", "v", "p", "e"]


def case_file(test):
    return f"cases/shock_tube_test{test}.yaml"


def run(rsph, test, sets, out):
    cmd = [rsph, "run", os.path.join(ROOT, case_file(test)), "--quiet", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if s.get("status") != "ok":
        sys.exit(f"shock_tube_results.py: {' '.join(cmd)}: status {s.get('status')!r}: {s.get('failure', '')}")
    return {"l1": {k: s["l1"][k] for k in FIELDS}, "steps": s["steps"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rsph", default=os.path.join(ROOT, "build", "rsph"))
    ap.add_argument("--out", default=RECORD)
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="shock_tubes_")
    try:
        tests = {}
        for test in TESTS:
            tests[str(test)] = {v: run(args.rsph, test, sets, os.path.join(work, f"test{test}_{v}"))
                                for v, sets in VARIANTS.items()}
    finally:
        shutil.rmtree(work)
    record = {
        "made_by": "python3 cases/shock_tube_results.py",
        "cases": {str(t): case_file(t) for t in TESTS},
        "variants": VARIANTS,
        "tests": tests,
    }
    with open(args.out, "w") as f:
        json.dump(record, f, indent=2)
        f.write("\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
