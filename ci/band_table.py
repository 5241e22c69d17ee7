#!/usr/bin/env python3
"""The paper's values against our seed bands at each case's size (docs/reproducibility.md): for every paper
comparison of a case that names a band (band = ..., band_k), the ensemble's mean, sd, min-max and mean +- band_k
sd per column, and where the paper's value lies. Markdown on stdout. Usage: ci/band_table.py CASE [CASE...]"""
import csv, sys, tomllib
from pathlib import Path

root = Path(__file__).resolve().parent.parent

def table(path):
    lines = [l for l in open(root / path) if not l.startswith('#')]
    return list(csv.DictReader(lines)), {l.split(':', 1)[0][2:]: l.split(':', 1)[1].strip()
                                         for l in open(root / path) if l.startswith('# ') and ':' in l}

print('| case (size) | quantity | paper | ours: mean ± sd (min – max), N seeds | paper in mean ± 2 sd? | paper − mean in sd |')
print('|---|---|---|---|---|---|')
for case in sys.argv[1:]:
    spec = tomllib.load(open(root / 'cases' / case / 'case.toml', 'rb'))
    for c in spec['compare']:
        if 'band' not in c or not (root / c['band']).exists(): continue
        paper, _ = table(c['reference'])
        band, prov = table(c['band'])
        k = c['band_k']
        rk = c.get('reference_key', c['key'])
        for prow in paper:
            key = prow[rk]
            brow = next((b for b in band if b[c['key']] == key or
                         (key.replace('.', '', 1).isdigit() and float(b[c['key']]) == float(key))), None)
            if brow is None: continue
            for col in c['columns']:
                name, ref = col['name'], col.get('reference', col['name'])
                p = float(prow[ref]); m = float(brow[name + '_mean']); sd = float(brow[name + '_sd'])
                lo, hi = float(brow[name + '_min']), float(brow[name + '_max'])
                inside = abs(p - m) <= k * sd
                z = (p - m) / sd if sd > 0 else float('inf')
                print(f'| {case} ({key}) | {name} | {p:.4g} | {m:.4g} ± {sd:.2g} ({lo:.4g} – {hi:.4g}), {prov["members"]} | '
                      f'{"inside" if inside else "outside"} [{m - k * sd:.4g}, {m + k * sd:.4g}] | {z:+.1f} |')
