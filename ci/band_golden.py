#!/usr/bin/env python3
"""Where each case's seed-1 golden run falls in its seed bands (docs/reproducibility.md), without running it:
for every band comparison of cases/<case>/case.toml, the golden file of the same result (the comparison of that
result against reference/golden/...) against the ensemble, at the case's k and floors: quantities inside, the
largest |x - mean| / sd (rows with sd > 0) and the largest |x - mean| / half-width, with where. The golden is the
seed-1 run bit for bit on the toolchain that recorded it (its case-bitwise test says whether this build is one).
Usage: ci/band_golden.py CASE [CASE...]"""
import csv, sys, tomllib
from pathlib import Path

root = Path(__file__).resolve().parent.parent


def rows(path):
    return list(csv.DictReader(l for l in open(root / path) if not l.startswith('#')))


def same_key(a, b, tol):
    try:
        x, y = float(a), float(b)
        return abs(x - y) <= tol * max(abs(x), abs(y)) if tol else x == y
    except ValueError:
        return a == b


print('| case | result against band file (k) | inside | largest \\|x − mean\\|/sd (where) | largest \\|x − mean\\|/half-width |')
print('|---|---|---|---|---|')
for case in sys.argv[1:]:
    spec = tomllib.load(open(root / 'cases' / case / 'case.toml', 'rb'))
    goldens = {c['result']: c['reference'] for c in spec['compare'] if c['reference'].startswith('reference/golden/')}
    for c in spec['compare']:
        if not c['columns'][0].get('k'): continue
        golden = goldens.get(c['result'])
        if golden is None:
            print(f'| {case} | {c["result"]} against {Path(c["reference"]).name} | no golden of this result | - | - |')
            continue
        ours, band = rows(golden), rows(c['reference'])
        tol = c.get('key_tolerance', 0.0)
        n = inside = 0
        zmax, zwhere, hmax = 0.0, '', 0.0
        for b in band:
            g = next((r for r in ours if same_key(r[c['key']], b[c['key']], tol)), None)
            if g is None: continue
            for col in c['columns']:
                name = col['name']
                x, m, sd = float(g[name]), float(b[name + '_mean']), float(b[name + '_sd'])
                half = max(col['k'] * sd, col['abs'])
                n += 1
                inside += abs(x - m) <= half
                if sd > 0 and abs(x - m) / sd > zmax:
                    zmax, zwhere = abs(x - m) / sd, f'{name} @ {c["key"]}={b[c["key"]]}'
                hmax = max(hmax, abs(x - m) / half)
        ks = sorted({col['k'] for col in c['columns']})
        print(f'| {case} | {c["result"]} against {Path(c["reference"]).name} (k {", ".join(f"{k:g}" for k in ks)}) | '
              f'{inside}/{n} | {zmax:.2f} ({zwhere}) | {hmax:.2f} |')
