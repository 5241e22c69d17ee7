#!/usr/bin/env python3
"""Per-bridge comparison of Yade and wetdem (ctest "yade: contacts-only menisci, ...", crosscheck.sh).

    compare.py YADE.csv WETDEM.csv --packing P.txt [--control NAME=WETDEM_OTHER.csv ...]

Reference: Yade 2023.02a's menisci (crosscheck.py), keyed by (suction, id1, id2). Gates, per suction:
  * the bridge set: every Yade meniscus is a wetdem bridge and the reverse (exact);
  * id order: Yade's id1 < id2 for every meniscus (the angle rule's premise: Delta1 goes to the lower id);
  * fusion numbers: wetdem's m equals Yade's fusionNumber for every bridge (exact integers), except where the
    cap test itself is within Yade's arithmetic: Yade's checkFusion takes the angle between two normals with
    Mathr::FastInvCos0, the polynomial arccos of Abramowitz & Stegun 4.4.45 (coefficients 1.5707288,
    -0.2121144, 0.0742610, -0.0187293), whose error is at most ACOS_ERROR = 6.8e-5 rad (as Wild Magic, its
    source, documents), and tests strictly (>); wetdem takes the exact acos (<=). A differing fusion number is
    accepted only if it is explained by cap pairs of that bridge whose exact margin |acos(u.v) - (a + c)| is
    within ACOS_ERROR (at least |m_Yade - m_wetdem| of them); each is printed. Any other difference fails.
  * volumes and pendular forces F' (1 + m): |V_wetdem / V_yade - 1| <= VOLUME_REL, the same for F. Every bridge lies on a node of the tables
    (crosscheck.sh), where Yade's trilinear weights are 0 and 1, so Yade returns the number the writer computed
    (young-laplace evaluated in its scaled groups, bridge/young_laplace: the law is solved dimensionless and
    unscaled); wetdem evaluates the same law at the physical radii, i.e. the same scaled solve. What remains is
    round-off: the scalings by R2, R2^3, 2 pi gamma R2 and Yade's weights from D*, P* recomputed in double,
    each ~1e-16 -- ACOS_ERROR = 6.8e-5 # rad, A&S 4.4.45 (FastInvCos0)
VOLUME_REL = 1e-12 allows three orders of magnitude over a handful of such operations. Off
    the nodes the tables' own interpolation error (percent level at P* steps of 2^(1/4)) would dominate: this
    check is designed so that it does not enter.
The controls (wetdem with one option at its default) are reported, not gated: how much each option matters.
"""
import argparse
import csv
import math
import sys

ACOS_ERROR = 6.8e-5 # rad, A&S 4.4.45 (FastInvCos0)
VOLUME_REL = 1e-12 # see above: round-off of a few scalings (young_laplace solves scaled by r1: exact to ~1e-15)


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


def read_packing(path):
    cell, x = None, []
    for line in open(path):
        w = line.split()
        if w and w[0] == '#':
            if len(w) == 5 and w[1] == 'cell':
                cell = [float(v) for v in w[2:]]
        elif w:
            x.append([float(v) for v in w[:3]])
    return cell, x


def near_boundary_pairs(w, su, packing):
    """Per bridge (i, j) at suction su: its cap pairs (on either particle) whose exact margin is within
    ACOS_ERROR, with wetdem's angles under yade-id-order (the larger, at most 90 deg, on the lower index)."""
    cell, x = packing
    ends = {}
    for k, r in w.items():
        if k[0] != su:
            continue
        i, j = k[1], k[2]
        d = [x[j][c] - x[i][c] for c in range(3)]
        d = [d[c] - cell[c] * round(d[c] / cell[c]) for c in range(3)]
        n = math.sqrt(sum(v * v for v in d))
        u = [v / n for v in d]
        a, b = float(r['angle_i']), float(r['angle_j'])
        hi, lo = min(max(a, b), math.pi / 2), min(a, b)
        ends.setdefault(i, []).append((k, u, hi))
        ends.setdefault(j, []).append((k, [-v for v in u], lo))
    near = {}
    for p, e in ends.items():
        for s in range(len(e)):
            for t in range(s + 1, len(e)):
                dot = sum(e[s][1][c] * e[t][1][c] for c in range(3))
                margin = e[s][2] + e[t][2] - math.acos(max(-1.0, min(1.0, dot)))
                if abs(margin) <= ACOS_ERROR:
                    for b, o in ((e[s][0], e[t][0]), (e[t][0], e[s][0])):
                        near.setdefault(b, []).append((p, o, margin))
    return near


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument('yade')
    p.add_argument('wetdem')
    p.add_argument('--packing', required=True)
    p.add_argument('--control', action='append', default=[])
    a = p.parse_args(argv)
    y, w = read(a.yade), read(a.wetdem)
    packing = read_packing(a.packing)
    ys, ws = by_suction(y), by_suction(w)
    fail = False
    for su in sorted(set(ys) | set(ws)):
        yk, wk = ys.get(su, set()), ws.get(su, set())
        only_y, only_w = yk - wk, wk - yk
        both = sorted(yk & wk)
        bad_order = sum(1 for k in yk if int(y[k]['i']) >= int(y[k]['j']))
        fusion_diff = [k for k in both if int(y[k]['fusion']) != int(w[k]['fusion'])]
        near = near_boundary_pairs(w, su, packing) if fusion_diff else {}
        unexplained = [k for k in fusion_diff
                       if len(near.get(k, [])) < abs(int(y[k]['fusion']) - int(w[k]['fusion']))]
        dv = max((abs(float(w[k]['volume_m3']) / float(y[k]['volume_m3']) - 1) for k in both), default=0.0)
        # the pendular force F = F' (1 + m): a bridge with an explained fusion difference is still compared
        df = max((abs(float(w[k]['force_N']) * (1 + int(w[k]['fusion'])) /
                      (float(y[k]['force_N']) * (1 + int(y[k]['fusion']))) - 1) for k in both), default=0.0)
        me_y = sum(int(y[k]['fusion']) for k in yk) / max(len(yk), 1)
        ok = not only_y and not only_w and not bad_order and not unexplained and dv <= VOLUME_REL and df <= VOLUME_REL
        fail |= not ok
        print('%s: Su %.6g Pa: bridges Yade %d wetdem %d (only Yade %d, only wetdem %d), Me %.4f, fusion numbers '
              'differing %d (unexplained %d), max |dV/V| %.3g, max |dF/F| %.3g (F = F_fused (1 + m)) (tolerance %.0e)%s'
              % ('ok' if ok else 'FAIL', su, len(yk), len(wk), len(only_y), len(only_w), me_y, len(fusion_diff), len(unexplained), dv,
                 df, VOLUME_REL, ', id1 >= id2: %d' % bad_order if bad_order else ''))
        for k in fusion_diff[:10]:
            print('    pair %d-%d: Yade m %s, wetdem m %s; cap pairs within %.1e rad of touching: %s'
                  % (k[1], k[2], y[k]['fusion'], w[k]['fusion'], ACOS_ERROR,
                     ', '.join('on %d with %d-%d, margin %+.3e rad' % (q, o[1], o[2], m)
                               for q, o, m in near.get(k, [])) or 'none'))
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
