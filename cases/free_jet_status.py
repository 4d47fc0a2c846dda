#!/usr/bin/python3
"""Where a free-jet comparison stands (cases/free_jet_comparison.sh writes OUT_DIR/<run>/).

usage: free_jet_status.py OUT_DIR [T_END]   (T_END: default, the latest t_end of any run, the
                                             comparison's end even while it goes in stages)
One line per run: done (steps, wall time summed over its continuations), stopped (a finished run or its
record that ended before T_END, e.g. at an earlier stage, with no checkpoint to go on from), in
progress (time, step and wall time of its last checkpoint, and an ETA from its own pace so far),
started (no checkpoint yet), or not started. Then the jet-front distances [m] the runs have
reached so far, one row per output time (from each run's jet_front.csv, which grows as a run
goes), so that the orderings can be watched while the comparison is under way. Reads only summary.json, jet_front.csv and the JSON
header of checkpoint.bin, so it is cheap while the runs go on.
"""
import csv
import json
import os
import signal
import struct
import sys

RUNS = ("sph_a0.3", "sph_a1", "sph_a2", "gsph", "rsph")


def checkpoint_header(path):
    with open(path, "rb") as f:
        head = f.read(16)  # 8-byte magic, then the header length
        (length,) = struct.unpack("<Q", head[8:16])
        return json.loads(f.read(length))


def run_parameters(d):
    """The resolved keys of the run in d (summary.json, else its checkpoint), or None."""
    try:
        with open(os.path.join(d, "summary.json")) as f:
            return json.load(f)["parameters"]
    except (OSError, ValueError, KeyError):
        pass
    try:
        return checkpoint_header(os.path.join(d, "checkpoint.bin"))["parameters"]
    except (OSError, ValueError, KeyError, struct.error):
        return None


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    out = sys.argv[1]
    t_arg = float(sys.argv[2]) if len(sys.argv) == 3 else None
    if t_arg is None:  # a staged run's own t_end is its current stage
        ends = [p["t_end"] for p in (run_parameters(os.path.join(out, run)) for run in RUNS) if p]
        t_arg = max(ends) if ends else None
    for run in RUNS:
        d = os.path.join(out, run)
        summary = os.path.join(d, "summary.json")
        if os.path.exists(summary):
            with open(summary) as f:
                s = json.load(f)
            t_end = t_arg if t_arg is not None else s["parameters"]["t_end"]
            if s.get("status") == "ok" and abs(s.get("time", 0.0) - t_end) < 1e-9:
                wall = s.get("wall_seconds_total", s.get("wall_seconds", 0.0))
                print(f"{run:9s} done: t = {s['time']:g} s, {s['steps']} steps, {wall:,.0f} s of wall time")
                continue
        ckpt = os.path.join(d, "checkpoint.bin")
        if os.path.exists(summary) and not os.path.exists(ckpt) and s.get("status") == "ok":
            # a record of a run that ended at an earlier stage (its own t_end then)
            wall = s.get("wall_seconds_total", s.get("wall_seconds", 0.0))
            print(f"{run:9s} stopped at t = {s['time']:g} s, {s['steps']} steps, {wall:,.0f} s of wall time; "
                  f"not yet run to t = {t_end:g} s")
        elif os.path.exists(ckpt):
            m = checkpoint_header(ckpt)
            t_end = t_arg if t_arg is not None else m["parameters"]["t_end"]
            t, wall = m["time"], m["wall_seconds"]
            eta = wall / t * (t_end - t) if t > 0 else float("nan")
            print(f"{run:9s} at t = {t:.3g} s (checkpoint), step {m['step']}, {wall:,.0f} s of wall time; "
                  f"ETA ~{eta / 3600:.1f} h at its pace so far")
        elif os.path.isdir(d):
            print(f"{run:9s} started, no checkpoint yet")
        else:
            print(f"{run:9s} not started")
    print_fronts(out)


def print_fronts(out):
    fronts = {}  # run -> {time: front}
    for run in RUNS:
        path = os.path.join(out, run, "jet_front.csv")
        if os.path.exists(path):
            with open(path) as f:
                fronts[run] = {float(r["time"]): float(r["jet_front"]) for r in csv.DictReader(f)}
    times = sorted({t for rows in fronts.values() for t in rows if t > 0})
    if not times:
        return
    runs = [r for r in RUNS if r in fronts]
    print("\njet front so far [m]:")
    print("| t [s] | " + " | ".join(runs) + " |")
    print("|---" * (len(runs) + 1) + "|")
    for t in times:
        cells = [f"{fronts[r][t]:.1f}" if t in fronts[r] else "-" for r in runs]
        print(f"| {t:g} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet when piped into head
    main()
