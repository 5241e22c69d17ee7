#!/usr/bin/env python3
"""Per-bridge comparison of Yade and wetdem (ctest "yade: contacts-only menisci, ...", crosscheck.sh).

    compare.py YADE.csv WETDEM.csv [--control NAME=WETDEM_OTHER.csv ...]

Reference: Yade 2023.02a's menisci (crosscheck.py), keyed by (suction, id1, id2). Gates, per suction:
  * the bridge set: every Yade meniscus is a wetdem bridge and the reverse (exact);
  * id order: Yade's id1 < id2 for every meniscus (the angle rule's premise: Delta1 goes to the lower id);
  * fusion numbers: wetdem's m equals Yade's fusionNumber for every bridge (exact integers);
  * volumes and forces: |V_wetdem / V_yade - 1| <= VOLUME_REL. Every bridge lies on a node of the tables
    (crosscheck.sh), where Yade's trilinear weights are 0 and 1, so Yade returns the number the writer computed
    (young-laplace at R2 = 1 scale); wetdem evaluates the same law at the physical radii. The two differ by the
    law's reproducibility under a change of scale plus Yade's arithmetic (weights from D*, P* recomputed in
    double: ~1e-15) -- VOLUME_REL below, set from the young-laplace solver's tolerance, not from this result.
The controls (wetdem with one option at its default) are reported, not gated: how much each option matters.
"""
import argparse
import csv
import sys

VOLUME_REL = 1e-8 # young-laplace: shooting and root finding to ~1e-10 relative (bridge/young_laplace), x 100


def read(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            i, j = int(r['i']), int(r['j'])
            rows[(float(r['suction_Pa']), min(i, j), max(i, j))] = r
    return rows


def by_suction(rows):
    out = {}
    for k in rows:
        out.setdefault(k[0], set()).add(k)
    return out


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument('yade')
    p.add_argument('wetdem')
    p.add_argument('--control', action='append', default=[])
    a = p.parse_args(argv)
    y, w = read(a.yade), read(a.wetdem)
    ys, ws = by_suction(y), by_suction(w)
    fail = False
    for su in sorted(set(ys) | set(ws)):
        yk, wk = ys.get(su, set()), ws.get(su, set())
        only_y, only_w = yk - wk, wk - yk
        both = sorted(yk & wk)
        bad_order = sum(1 for k in yk if int(y[k]['i']) >= int(y[k]['j']))
        fusion_diff = [k for k in both if int(y[k]['fusion']) != int(w[k]['fusion'])]
        dv = max((abs(float(w[k]['volume_m3']) / float(y[k]['volume_m3']) - 1) for k in both), default=0.0)
        df = max((abs(float(w[k]['force_N']) / float(y[k]['force_N']) - 1) for k in both), default=0.0)
        me_y = sum(int(y[k]['fusion']) for k in yk) / max(len(yk), 1)
        ok = not only_y and not only_w and not bad_order and not fusion_diff and dv <= VOLUME_REL and df <= VOLUME_REL
        fail |= not ok
        print('%s: Su %.6g Pa: bridges Yade %d wetdem %d (only Yade %d, only wetdem %d), Me %.4f, fusion numbers '
              'differing %d, max |dV/V| %.3g, max |dF/F| %.3g (tolerance %.0e)%s'
              % ('ok' if ok else 'FAIL', su, len(yk), len(wk), len(only_y), len(only_w), me_y, len(fusion_diff), dv,
                 df, VOLUME_REL, ', id1 >= id2: %d' % bad_order if bad_order else ''))
        for k in fusion_diff[:5]:
            print('    pair %d-%d: Yade m %s, wetdem m %s' % (k[1], k[2], y[k]['fusion'], w[k]['fusion']))
        for k in sorted(only_y)[:3] + sorted(only_w)[:3]:
            print('    pair %d-%d only in %s' % (k[1], k[2], 'Yade' if k in y else 'wetdem'))
    for spec in a.control:
        name, path = spec.split('=', 1)
        c = read(path)
        common = [k for k in y if k in c]
        print('control (wetdem with %s, not gated): bridges %d vs Yade %d, not in Yade %d; fusion numbers differing '
              'from Yade %d of %d' % (name, len(c), len(y), len([k for k in c if k not in y]),
                                       sum(1 for k in common if int(c[k]['fusion']) != int(y[k]['fusion'])),
                                       len(common)))
    return 1 if fail else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
