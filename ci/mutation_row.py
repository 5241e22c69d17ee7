#!/usr/bin/env python3
"""One row of ci/mutations.sh's table from a verify summary.json: the failing cases and the failing seed bands."""
import json, sys
path, name, patch, rc, wall = sys.argv[1:]
try:
    s = json.load(open(path))
except Exception as e:
    print(f"| {name} | {patch} | no summary (verify exit {rc}: {e}) | | {wall} |"); sys.exit(0)
failing, bands = [], []
for c in s["cases"]:
    if c["status"] != "FAIL": continue
    rows = [r for r in s["rows"] if r["case"] == c["case"] and r["status"] == "fail"]
    failing.append(f'{c["case"]} ({len(rows)})' + (" run failed" if not c["run_ok"] else ""))
    nb = [r for r in rows if r["source"].startswith("reference/ensemble/")]
    if nb:
        worst = max(nb, key=lambda r: abs(r["deviation"] or 0) / (r["tolerance"] or 1e-300))
        bands.append(f'{c["case"]}: {len(nb)} (e.g. {worst["quantity"]}: {worst["note"]})')
print(f"| {name} | {patch} | {', '.join(failing) or 'NONE: not caught'} | {'; '.join(bands) or '-'} | {wall} |")
