"""The jet-front table of a free-jet comparison: the jet_front.csv of each run folder (or record of
one) as a Markdown table, one row per output time after the start. Plain Python (no numpy), so
that cases/doc_blocks.py renders it with any python3."""
import csv
import os


def read(out, runs):
    """run -> the rows of OUT/<run>/jet_front.csv (time, jet_front, momentum_estimate, ...)."""
    fronts = {}
    for r in runs:
        with open(os.path.join(out, r, "jet_front.csv")) as f:
            fronts[r] = list(csv.DictReader(f))
    return fronts


def markdown(fronts, runs, labels=None, estimate="momentum estimate", time_format="g"):
    """The table's lines: a column per run (headed by labels[run], default the run's name), the
    distances to 0.1 m, and the momentum estimate of the first run."""
    labels = labels or {}
    first = fronts[runs[0]]
    lines = ["| t [s] | " + " | ".join(labels.get(r, r) for r in runs) + f" | {estimate} |",
             "|---" * (len(runs) + 2) + "|"]
    for k in range(1, len(first)):
        cells = [f"{float(fronts[r][k]['jet_front']):.1f}" for r in runs]
        lines.append(f"| {format(float(first[k]['time']), time_format)} | " + " | ".join(cells) +
                     f" | {float(first[k]['momentum_estimate']):.1f} |")
    return lines
