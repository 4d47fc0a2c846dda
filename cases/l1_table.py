#!/usr/bin/python3
"""Print the L1 errors (eq. 34) of rsph runs as a Markdown table.

usage: l1_table.py LABEL=RUN_DIR [LABEL=RUN_DIR ...]
"""
import json
import os
import sys

rows = []
for arg in sys.argv[1:]:
    label, _, d = arg.rpartition("=")
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    if s["status"] != "ok":
        rows.append(f"| {label} | failed: {s.get('failure', '')} |")
        continue
    l1 = s["l1"]
    rows.append(f"| {label} | {l1['rho']:.5f} | {l1['v']:.5f} | {l1['p']:.5f} | {l1['e']:.5f} | "
                f"{s['steps']} | {s['wall_seconds']:.2f} |")
print("| run | L1(rho) | L1(v) | L1(p) | L1(e) | steps | wall s |")
print("|---|---|---|---|---|---|---|")
print("\n".join(rows))
