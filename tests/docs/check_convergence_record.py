#!/usr/bin/python3
"""The records of the convergence study state what the runs give: the convergence.csv of
`rsph converge` against cases/results/convergence.csv (L1 of every field to five decimals, the
observed order to two, the particle and step counts exactly), and RSPH's L1(rho) split by waves
and the fan's bias (cases/error_regions.py) of the RUN_DIRs, coarse to fine, against
cases/results/error_regions.csv (three significant digits; the bias to the digits the tables
print). Also the target: RSPH's observed orders are >= 1 to m = 0.00075.
A mismatch means the engine's results changed: rerun `python3 cases/convergence_results.py` and
`python3 cases/doc_blocks.py --write`.
Usage: check_convergence_record.py convergence.csv RUN_DIR...  (exit 1 naming each mismatch)."""
import os
import sys

CASES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases")
sys.path.insert(0, CASES)
import convergence_results  # noqa: E402

# field -> how it is compared: the digits its tables print
CONVERGENCE_DIGITS = {"level": None, "mass": "g", "particles": None, "steps": None, "order_rho": ".2f",
                      "l1_rho": ".5f", "l1_v": ".5f", "l1_p": ".5f", "l1_e": ".5f"}
FAN_DIGITS = {"fan_mean_drho": "+.1e", "fan_mean_dv": "+.2e", "fan_mean_dentropy": ".1e", "fan_mean_abs_drho": ".2e"}


def shown(value, spec):
    if value == "" or spec is None:
        return value
    if spec == ".2e" and abs(float(value)) < 1e-8:  # the undisturbed states' share: round-off, no digits to keep
        return "< 1e-8"
    return format(float(value), spec)


def compare(what, measured, recorded, digits, errors):
    if len(measured) != len(recorded):
        errors.append(f"{what}: {len(measured)} rows measured, {len(recorded)} recorded")
        return
    for k, (m, r) in enumerate(zip(measured, recorded)):
        if sorted(m) != sorted(r):
            errors.append(f"{what} row {k}: columns {sorted(m)} measured, {sorted(r)} recorded")
            continue
        for col in m:
            a, b = shown(m[col], digits(col)), shown(r[col], digits(col))
            if a != b:
                run = f"{r['scheme']}, m = {r['mass']}" if "scheme" in r else f"m = {r['mass']}"
                errors.append(f"{what} row {k} ({run}) {col}: measured {a}, recorded {b}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    results = os.path.join(CASES, "results")
    errors = []
    measured = convergence_results.convergence_rows(sys.argv[1])
    recorded = convergence_results.read_csv(os.path.join(results, "convergence.csv"))
    compare("convergence.csv", measured, recorded, lambda c: CONVERGENCE_DIGITS.get(c), errors)
    regions = convergence_results.region_rows(sys.argv[2:])
    compare("error_regions.csv", regions, convergence_results.read_csv(os.path.join(results, "error_regions.csv")),
            lambda c: FAN_DIGITS.get(c, ".2e"), errors)
    rsph_orders = [float(r["order_rho"]) for r in [row for row in measured if row["scheme"] == "rsph"][1:4]]
    if len(rsph_orders) < 3 or min(rsph_orders) < 1.0:  # the target: order >= 1 to m = 0.00075
        errors.append(f"RSPH's orders to m = 0.00075 {rsph_orders}: not all >= 1")
    for e in errors:
        print(e)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
