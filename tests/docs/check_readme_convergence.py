#!/usr/bin/python3
"""The README's convergence table (section "Convergence (Fig. 6)") states what `rsph converge`
gives: L1(rho) to five decimals and the observed orders to two, for every scheme and level.
Usage: check_readme_convergence.py README.md convergence.csv  (exit 1 naming each mismatch)."""
import csv
import sys

LABELS = {"RSPH": "rsph", "SPH": "sph", "GSPH (HLLC)": "gsph", "GSPH (Roe)": "gsph-roe", "GSPH order 2": "gsph2"}


def readme_rows(path, heading):
    lines = open(path).read().splitlines()
    start = lines.index(heading)  # ValueError names the missing heading
    rows = []
    for line in lines[start + 1:]:
        if line.startswith("|"):
            rows.append([c.strip() for c in line.strip("|").split("|")])
        elif rows:
            break
    return rows[2:]  # header and |---|


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    measured = {}
    for r in csv.DictReader(open(sys.argv[2])):
        measured.setdefault(r["scheme"], []).append(r)
    errors = []
    rows = readme_rows(sys.argv[1], "### Convergence (Fig. 6)")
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
    for e in errors:
        print(e)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
