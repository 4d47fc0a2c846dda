"""Reading rsph run folders for the analysis scripts of cases/: the snapshots of a run in time
order, each as a dict of numpy arrays (x, v: N x 3; m, rho, p, e, h, id: N) with its time, box
and dimension, and the run's summary.json."""
import json
import pathlib
import sys

import h5py
import numpy as np


def snapshot(path):
    with h5py.File(path, "r") as f:
        h = f["Header"].attrs
        p = f["PartType0"]
        return {
            "time": float(h["Time"]),
            "dimension": int(h["Dimension"]),
            "box": np.asarray(h["BoxSize"], dtype=float),
            "lo": np.asarray(h["BoxLowerCorner"], dtype=float),
            "x": p["Coordinates"][()],
            "v": p["Velocities"][()],
            "m": p["Masses"][()],
            "rho": p["Densities"][()],
            "p": p["Pressures"][()],
            "e": p["InternalEnergies"][()],
            "h": p["SmoothingLengths"][()],
            "id": p["ParticleIDs"][()],
        }


def series(run):
    """Every snapshot of the run folder, in time order."""
    files = sorted(pathlib.Path(run).glob("snapshot_*.h5"), key=lambda f: int(f.stem.split("_")[1]))
    if not files:
        raise SystemExit(f"{run}: no snapshots")
    return [snapshot(f) for f in files]


def summary(run):
    return json.loads((pathlib.Path(run) / "summary.json").read_text())


def label(run):
    """The run's scheme as the docs name it, from its summary's parameters."""
    par = summary(run)["parameters"]
    s = par["scheme"]
    if s == "gsph":
        return f"GSPH{par['gsph.order']}"
    if s == "sph":
        return f"SPH a={par['sph.alpha']:g}"
    return f"RSPH seed {par['rsph.seed']}"


def radius(s, centre):
    d = s["x"][:, : s["dimension"]] - np.asarray(centre)[: s["dimension"]]
    return np.sqrt((d * d).sum(axis=1)), d


def failure_record(run):
    """For a run that stopped (summary.json status "failed"): its record without measurements,
    naming the failure; else None."""
    summ = summary(run)
    if summ.get("status") == "ok":
        return None
    par = summ["parameters"]
    return {"run": pathlib.Path(run).name, "label": label(run), "n": par.get("n"), "failed": summ.get("failure", "")}


def binned(r, q, width=0.01, rmax=0.5):
    """The mean of q in radial bins of `width` up to rmax: (bin centres, means) of the bins that hold a particle."""
    edges = np.arange(0.0, rmax + width, width)
    k = np.digitize(r, edges) - 1
    centres, means = [], []
    for b in range(len(edges) - 1):
        sel = k == b
        if sel.any():
            centres.append(0.5 * (edges[b] + edges[b + 1]))
            means.append(q[sel].mean())
    return np.array(centres), np.array(means)


def main(doc, measure, draw):
    """The command line every analysis script shares: RUN... [--plot OUT.png]. Prints one JSON
    line per run (its lists left out); draw(ax, [(run, record)]) draws the runs that finished."""
    args = sys.argv[1:]
    plot = None
    if "--plot" in args:
        i = args.index("--plot")
        plot = args[i + 1]
        del args[i : i + 2]
    if not args:
        sys.exit(doc)
    results = [measure(r) for r in args]
    for m in results:
        print(json.dumps({k: v for k, v in m.items() if not isinstance(v, list)}))
    ok = [(r, m) for r, m in zip(args, results) if "failed" not in m]
    if plot and ok:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        draw(ax, ok)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(plot, dpi=120)
