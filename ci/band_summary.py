#!/usr/bin/env python3
"""Where one verify run's seed falls in the seed bands (docs/reproducibility.md): per case and band file, the
number of banded quantities, how many are inside, the largest |x - mean| / sd and |x - mean| / half-width, and
the band of Sr (or the first column) at its widest point. Usage: ci/band_summary.py OUT CASE [CASE...]
(OUT holds <case>/outcome.json of `wetdem verify`)."""
import json, re, sys
from pathlib import Path

out = Path(sys.argv[1])
print('| case | band file (N seeds, k) | quantities inside | largest \\|x − mean\\|/sd | largest \\|x − mean\\|/half-width | widest Sr band (suction) |')
print('|---|---|---|---|---|---|')
for case in sys.argv[2:]:
    o = json.load(open(out / case / 'outcome.json'))
    groups = {}
    for r in o['rows']:
        if not r['source'].startswith('reference/ensemble/') or r['status'] == 'reported': continue
        groups.setdefault(r['source'].split(' ')[0], []).append(r)
    for f, rows in groups.items():
        inside = sum(r['status'] == 'pass' for r in rows)
        zs, hs, nk = [], [], ''
        widest = None
        for r in rows:
            m = re.search(r'the (\d+)-seed band .*sd ([0-9.e+-]+), ([0-9.]+ sd|abs floor)', r['note'])
            if m:
                n, sd = m.group(1), float(m.group(2))
                if m.group(3) != 'abs floor': nk = f'{n}, k = {m.group(3).split()[0]}'
                if sd > 0: zs.append(abs(r['deviation']) / sd)
            if r['tolerance']: hs.append(abs(r['deviation']) / r['tolerance'])
            if r['column'] == 'saturation' and (widest is None or r['tolerance'] > widest['tolerance']): widest = r
        w = f'±{widest["tolerance"]:.3g} at Sr {widest["reference"]:.3g} ({widest["key"]} Pa)' if widest else '-'
        print(f'| {case} | {Path(f).name} ({nk}) | {inside}/{len(rows)} | {max(zs, default=0):.2f} | {max(hs, default=0):.2f} | {w} |')
