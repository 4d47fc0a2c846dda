"""The records of the multi-D suite (cases/results/multid/<case>.jsonl, written by
bash cases/multid_suite.sh) as the tables of docs/validation/multid.md (cases/doc_blocks.py)."""
import json
import math
import os
import statistics

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "multid")
# (variant prefix of the run folder, label), in table order; rsph_s0..2 are folded into one row.
SCHEMES = (("sph_n", "SPH (alpha 1, beta 2)"), ("sph_a0.3", "SPH (alpha 0.3)"), ("gsph1", "GSPH order 1"),
           ("gsph2", "GSPH order 2"), ("rsph", "RSPH (3 seeds)"))


def read(case):
    with open(os.path.join(RESULTS, f"{case}.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


def variant(run):
    """'rsph_s1_n64' -> ('rsph_s1', 64)."""
    name, n = run.rsplit("_n", 1)
    return name, int(n)


def pick(records, prefix, n):
    """The records of one scheme row at resolution n (three for RSPH)."""
    out = []
    for r in records:
        name, rn = variant(r["run"])
        if rn != n:
            continue
        if prefix == "sph_n" and name == "sph" or prefix == "rsph" and name.startswith("rsph_s") or name == prefix:
            out.append(r)
    return out


def cell(records, key, fmt):
    """One run's value, or the mean and the spread (max - min) of RSPH's seeds, with the count of
    runs that failed (their state turned non-physical); '-' where there is no run."""
    if not records:
        return "-"
    values = [r[key] for r in records if "failed" not in r and r.get(key) is not None and not math.isnan(r[key])]
    failed = sum("failed" in r for r in records)
    if not values:
        text = "failed"
    elif len(values) == 1:
        text = format(values[0], fmt)
    else:
        text = f"{format(statistics.fmean(values), fmt)} ± {format(max(values) - min(values), fmt)}"
    if failed and values:
        text += f" ({failed} of {len(records)} failed)"
    return text


def ladder(case):
    return sorted({variant(r["run"])[1] for r in read(case)})


def ladder_table(case, key, fmt):
    """Rows: schemes; columns: the metric `key` at each resolution of the ladder."""
    records = read(case)
    ns = ladder(case)
    rows = []
    for prefix, label in SCHEMES:
        cells = [cell(pick(records, prefix, n), key, fmt) for n in ns]
        if any(c != "-" for c in cells):
            rows.append((label, *cells))
    return [f"n = {n}" for n in ns], rows


def claim_table():
    """Every case's headline number at its finest resolution, scheme by scheme."""
    cols = (("kelvin_helmholtz", "M(1)", ".4f", "KH M(t = 1)"),
            ("kelvin_helmholtz", "M(1.5)", ".4f", "KH M(t = 1.5)"),
            ("gresho", "l1_vphi", ".4f", "Gresho L1(v_phi)"),
            ("gresho", "kinetic_loss", ".3f", "Gresho KE lost"),
            ("sound_wave", "nu_eff_over_ch", ".4f", "sound nu_eff / (c h)"),
            ("shear_wave", "nu_eff_over_ch", ".4f", "shear nu_eff / (c h)"),
            ("noh", "post_shock_rho", ".2f", "Noh rho post-shock (16)"),
            ("noh", "centre_rho", ".2f", "Noh rho at centre (16)"),
            ("sedov", "peak_rho", ".2f", "Sedov peak rho (4)"),
            ("sedov", "shock_radius", ".3f", "Sedov R (0.347)"))
    header = ["scheme"] + [c[3] for c in cols]
    rows = []
    cache = {}
    for prefix, label in SCHEMES:
        row = [label]
        for case, key, fmt, _ in cols:
            if case not in cache:
                cache[case] = (read(case), ladder(case)[-1])
            records, finest = cache[case]
            row.append(cell(pick(records, prefix, finest), key, fmt))
        rows.append(row)
    return header, rows
