#!/usr/bin/python3
"""Bad keys of the multi-D cases stop `rsph run` with exit 2 and one line naming the key and the
file, before any output folder exists. Usage: check_case_keys.py RSPH SOURCE_DIR WORK_DIR"""
import pathlib
import shutil
import subprocess
import sys

BAD = [  # (case file, --set, what the message must name)
    ("gresho.yaml", "n=2", "'n'"),
    ("gresho.yaml", "n=1e6", "'n'"),
    ("kelvin_helmholtz.yaml", "t_end=-1", "'t_end'"),
    ("kelvin_helmholtz.yaml", "ramp=0.1", "'ramp'"),
    ("sound_wave.yaml", "mode=compression", "'mode'"),
    ("shear_wave.yaml", "amplitude=0.5", "'amplitude'"),
    ("noh.yaml", "n=abc", "'n'"),
    ("sedov.yaml", "energy=0", "'energy'"),
    ("sedov.yaml", "n=100000", "n"),  # 10^15 particles: refused by the estimate
]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    rsph, src, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    failures = []
    for case, sets, key in BAD:
        out = work / "out"
        r = subprocess.run([rsph, "run", str(src / "cases" / case), "--quiet", "--set", sets, "--out", str(out)],
                           capture_output=True, text=True)
        lines = r.stderr.strip().splitlines()
        ok = r.returncode == 2 and len(lines) == 1 and key in lines[0] and case in lines[0] and not out.exists()
        print(f"{'ok  ' if ok else 'FAIL'} {case} --set {sets}: exit {r.returncode}: {r.stderr.strip()}")
        if not ok:
            failures.append(f"{case} {sets}")
    if failures:
        sys.exit(f"check_case_keys.py: {len(failures)} failed: {', '.join(failures)}")


if __name__ == "__main__":
    main()
