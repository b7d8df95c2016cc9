#!/usr/bin/env python3
"""A study's results.csv as a Markdown table, one row per case (docs/studies.md).

Each row names the parameter the case changed (one-at-a-time designs) and its value; the
study's outputs follow as columns. This is how docs/validation.md's sensitivity table is made:

    build/spinesim study run data/studies/sensitivity_flexion.xml --jobs 2
    scripts/study_table.py data/studies/sensitivity_flexion.xml \\
        results/studies/sensitivity_flexion/results.csv
"""
import csv
import sys
import xml.etree.ElementTree as ET


def fmt(v):
    try:
        x = float(v)
    except ValueError:
        return v
    return f"{x:.4g}" if abs(x) < 1e4 else f"{x:.0f}"


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    study = ET.parse(argv[1]).getroot()
    params = [p.get("name") for p in study.iter("parameter")]
    outputs = [o.get("name") or o.get("key") for o in study.iter("output")]
    with open(argv[2], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"study_table.py: {argv[2]} has no cases")
    missing = [c for c in params + outputs if c not in rows[0]]
    if missing:
        sys.exit(f"study_table.py: {argv[2]} lacks the columns {missing} of {argv[1]}")
    base = rows[0]
    print("| case | changed | value | " + " | ".join(outputs) + " |")
    print("|---|---|---|" + "---|" * len(outputs))
    for r in rows:
        if r["changed"]:
            name, value = r["changed"], r[r["changed"]]
        else:
            name, value = "base", ", ".join(f"{p}={base[p]}" for p in params)
        status = "" if r["status"] == "ok" else f" ({r['status']}: {r['message']})"
        print(f"| {r['case']} | {name} | {value}{status} | " + " | ".join(fmt(r[o]) for o in outputs) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
