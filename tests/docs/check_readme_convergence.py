#!/usr/bin/python3
"""The README's convergence tables (section "Convergence (Fig. 6)") state what the runs give:
the table of `rsph converge` (L1(rho) to five decimals, observed orders to two, every scheme and
level) and the split of RSPH's L1(rho) by waves (cases/error_regions.py: three significant
digits, orders to two) of the RUN_DIRs, coarse to fine, with the bias inside the rarefaction fan
of the finest (error_regions.py --fan).
Usage: check_readme_convergence.py README.md convergence.csv RUN_DIR...  (exit 1 naming each mismatch)."""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases"))
import error_regions  # noqa: E402

LABELS = {"RSPH": "rsph", "SPH": "sph", "GSPH (HLLC)": "gsph", "GSPH (Roe)": "gsph-roe", "GSPH order 2": "gsph2"}
# README row of the wave table -> error_regions.py's regions it sums (None: all of them, L1)
REGIONS = {"rarefaction head": ["left head"], "inside the fan": ["left head .. left tail"],
           "rarefaction tail": ["left tail"], "contact": ["contact"], "shock": ["right shock"], "all (L1)": None}


def readme_tables(path, heading):
    """The Markdown tables of the section under `heading`, each as rows of cells (header and
    |---| line dropped)."""
    lines = open(path).read().splitlines()
    start = lines.index(heading)  # ValueError names the missing heading
    tables, rows = [], []
    for line in lines[start + 1:]:
        if line.startswith("#"):
            break
        if line.startswith("|"):
            rows.append([c.strip() for c in line.strip("|").split("|")])
        elif rows:
            tables.append(rows[2:])
            rows = []
    if rows:
        tables.append(rows[2:])
    return tables


def check_regions(rows, run_dirs, errors):
    analysed = [error_regions.analyse(d) for d in run_dirs]
    if sorted(row[0] for row in rows) != sorted(REGIONS):
        errors.append(f"wave table rows {[row[0] for row in rows]}, expected {sorted(REGIONS)}")
    for row in rows:
        if row[0] not in REGIONS or len(row) != len(analysed) + 2:
            errors.append(f"wave table row {row}: not {len(analysed)} levels")
            continue
        parts = REGIONS[row[0]]
        values = [sum(v for n, v in zip(names, shares) if parts is None or n in parts)
                  for _, names, shares, _ in analysed]
        for cell, v in zip(row[1:-1], values):
            if float(cell) != float(f"{v:.2e}"):
                errors.append(f"wave table {row[0]}: README {cell}, measured {v:.3e}")
        orders = ", ".join(f"{math.log2(a / b):.2f}" for a, b in zip(values, values[1:]))
        if row[-1] != orders:
            errors.append(f"wave table {row[0]}: README orders {row[-1]}, measured {orders}")


def short(x, spec):
    """x formatted as the README writes it: 8.5e-4, not 8.5e-04."""
    return format(x, spec).replace("e-0", "e-").replace("e+0", "e+")


def check_fan(readme, run_dir, errors):
    """The README's numbers for the fan's bias at the finest level (error_regions.py --fan)."""
    mass = error_regions.analyse(run_dir)[0]
    drho, dv, dentropy, _ = error_regions.fan_bias(run_dir)
    text = " ".join(open(readme).read().split())
    want = (f"at m = {mass:g} {short(drho, '+.1e')} in rho, {short(dv, '+.2e')} in v, the entropy "
            f"p/rho^gamma within {short(dentropy, '.1e')} of the left state's")
    if want not in text:
        errors.append(f"README should say: {want}")


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    measured = {}
    for r in csv.DictReader(open(sys.argv[2])):
        measured.setdefault(r["scheme"], []).append(r)
    errors = []
    tables = readme_tables(sys.argv[1], "### Convergence (Fig. 6)")
    if len(tables) < 2:
        sys.exit("README.md: the convergence section has fewer than two tables")
    rows = tables[0]
    if sorted(row[0] for row in rows) != sorted(LABELS):
        errors.append(f"README rows {[row[0] for row in rows]}, expected {sorted(LABELS)}")
    for row in rows:
        levels = measured.get(LABELS.get(row[0], ""), [])
        if len(row) != len(levels) + 2:
            errors.append(f"{row[0]}: {len(row) - 2} levels in the README, {len(levels)} measured")
            continue
        l1 = [f"{float(r['l1_rho']):.5f}" for r in levels]
        orders = ", ".join(f"{float(r['order_rho']):.2f}" for r in levels[1:])
        if row[1:-1] != l1:
            errors.append(f"{row[0]}: README L1 {row[1:-1]}, measured {l1}")
        if row[-1] != orders:
            errors.append(f"{row[0]}: README orders {row[-1]}, measured {orders}")
    rsph_orders = [float(r["order_rho"]) for r in measured.get("rsph", [])[1:4]]
    if len(rsph_orders) < 3 or min(rsph_orders) < 1.0:  # the target: order >= 1 to m = 0.00075
        errors.append(f"RSPH's orders to m = 0.00075 {rsph_orders}: not all >= 1")
    check_regions(tables[1], sys.argv[3:], errors)
    check_fan(sys.argv[1], sys.argv[-1], errors)
    for e in errors:
        print(e)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
