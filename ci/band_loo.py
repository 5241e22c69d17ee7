#!/usr/bin/env python3
"""Leave-one-out view of a case's seed bands (docs/reproducibility.md): for each band comparison of
cases/<case>/case.toml, each member seed against the band of the other members (mean, sd without it) at the
case's k and abs, and the smallest k at which every member passes. Reads reference/ensemble/<case>/*.members.csv.
Usage: ci/band_loo.py CASE [CASE...]"""
import csv, math, re, sys, tomllib
from pathlib import Path

root = Path(__file__).resolve().parent.parent

def members(path):
    rows = [r for r in csv.reader(l for l in open(path) if not l.startswith('#'))]
    head, data = rows[0], rows[1:]
    by_seed = {}
    for r in data:
        by_seed.setdefault(r[0], []).append(dict(zip(head, r)))
    return by_seed

def stats(xs):
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
    return m, sd

for case in sys.argv[1:]:
    spec = tomllib.load(open(root / 'cases' / case / 'case.toml', 'rb'))
    for c in spec['compare']:
        if not c['columns'][0].get('k'): continue
        mf = root / (c['reference'][:-4] + '.members.csv')
        if not mf.exists():
            print(f'{case}: {c["reference"]}: no members file'); continue
        by_seed = members(mf)
        seeds = sorted(by_seed)
        nrows = len(by_seed[seeds[0]])
        fails = {s: 0 for s in seeds}
        k_needed, where = 0.0, ''
        checks = 0
        for col in c['columns']:
            k, floor = col['k'], col['abs']
            for i in range(nrows):
                xs = [float(by_seed[s][i][col['name']]) for s in seeds]
                for j, s in enumerate(seeds):
                    m, sd = stats(xs[:j] + xs[j + 1:])
                    d = abs(xs[j] - m)
                    checks += 1
                    if d > max(k * sd, floor): fails[s] += 1
                    if d > floor and sd > 0 and d / sd > k_needed:
                        k_needed, where = d / sd, f'{col["name"]} @ {c["key"]}={by_seed[s][i][c["key"]]}, seed {s}'
                    if d > floor and sd == 0: k_needed, where = math.inf, f'{col["name"]} (sd 0 above floor), seed {s}'
        failing = [s for s in seeds if fails[s]]
        print(f'{case}: {Path(c["reference"]).name}: k={c["columns"][0]["k"]}: {sum(fails.values())}/{checks} '
              f'member quantities outside, {len(failing)}/{len(seeds)} members with any; '
              f'all pass from k = {k_needed:.2f} ({where})')
