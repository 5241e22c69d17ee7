#!/usr/bin/env python3
"""Side-by-side table of the wetdem/Yade capillary benchmark (bench/yade/run.sh).

    compare.py CASE:YADE.csv:WETDEM.csv [...] [--summary OUT.csv]
    compare.py --relaxed CASE:YADE.csv:WETDEM.csv [...] [--summary OUT.csv]   (yade_relaxed.py, bench_dem_packing)

Per case and suction: time per capillary update of each code (Yade: the Law2_ScGeom_CapillaryPhys_Capillarity
engine's own time per step; wetdem: bridges + fusion + forces, bench_yade_capillary), the ratio Yade / wetdem,
and the agreement: relative difference of the total water (meniscus) volume and of the mean capillary force
(after fusion, F / (1 + m)) and of the total capillary force (sum over the bridges), absolute difference of the mean fusion number, and the bridge counts.
On one thread it also gives CPU-time estimates, which a loaded shared machine distorts less than wall time:
wetdem's is the update's CPU time; Yade's is the engine's wall time scaled by the step's CPU/wall fraction
(the process's CPU time over the timed steps, one thread: the engine is slowed like the rest of the step).
"""
import argparse
import csv
import sys


def read(path):
    with open(path) as f:
        return {float(r['suction_Pa']): r for r in csv.DictReader(f)}


def rel(a, b):
    return (a - b) / b if b != 0 else (0.0 if a == 0 else float('inf'))


def relaxed(specs, summary):
    """Per repetition: ms per DEM step (Yade: wall over the timed steps and its engines' sum; wetdem: wall),
    the ratio, where Yade's step goes, the bridge counts (after the first step, before anything moved, and
    after the timed steps) and one SWCC point's relaxation."""
    cols = ['case', 'threads', 'particles', 'suction_Pa', 'detection_gap', 'bridges_first_yade',
            'bridges_first_wetdem', 'bridges_yade', 'bridges_wetdem', 'yade_ms', 'wetdem_ms', 'ratio',
            'yade_cpu_ms', 'wetdem_cpu_ms', 'cpu_ratio', 'yade_capillary_ms', 'yade_iloop_ms', 'yade_collider_ms',
            'yade_newton_ms', 'wetdem_capillary_ms', 'yade_relax_steps', 'wetdem_relax_steps', 'yade_relax_s',
            'wetdem_relax_s', 'relax_ratio']
    rows = []
    for spec in specs:
        case, ypath, wpath = spec.split(':')
        with open(ypath) as f:
            y = next(csv.DictReader(f))
        with open(wpath) as f:
            w = next(csv.DictReader(f))
        g = lambda r, k: float(r[k])
        ty, tw = g(y, 'step_wall_s'), g(w, 'step_wall_s')
        rs_y, rs_w = g(y, 'relax_s'), g(w, 'relax_s')
        rows.append(dict(
            case=case, threads=y['threads'], particles=y['particles'], suction_Pa=g(y, 'suction_Pa'),
            detection_gap=g(y, 'detection_gap'), bridges_first_yade=int(y['bridges_first_step']),
            bridges_first_wetdem=int(w['bridges_first_step']), bridges_yade=int(y['bridges']),
            bridges_wetdem=int(w['bridges']), yade_ms=ty * 1e3, wetdem_ms=tw * 1e3, ratio=ty / tw,
            yade_cpu_ms=g(y, 'step_cpu_s') * 1e3, wetdem_cpu_ms=g(w, 'step_cpu_s') * 1e3,
            cpu_ratio=g(y, 'step_cpu_s') / g(w, 'step_cpu_s'), yade_capillary_ms=g(y, 'capillary_s_per_step') * 1e3,
            yade_iloop_ms=g(y, 'interaction_loop_s_per_step') * 1e3,
            yade_collider_ms=g(y, 'collider_s_per_step') * 1e3, yade_newton_ms=g(y, 'newton_s_per_step') * 1e3,
            wetdem_capillary_ms=g(w, 'capillary_s_per_step') * 1e3, yade_relax_steps=int(y['relax_steps']),
            wetdem_relax_steps=int(w['relax_steps']), yade_relax_s=rs_y, wetdem_relax_s=rs_w,
            relax_ratio=(rs_y / rs_w if rs_w > 0 else float('nan'))))
    hdr = '%-14s %3s %6s %7s %13s %13s %8s %8s %6s %8s %8s %6s %s %s %9s' % (
        'case', 'thr', 'N', 'gap', 'brg1 Y/W', 'brg Y/W', 'Yade ms', 'wdm ms', 'ratio', 'Y cpu', 'W cpu', 'cpu x',
        'Yade cap/iloop/coll/newton ms', 'wdm cap ms', 'SWCC point Y/W steps, s, ratio')
    print(hdr)
    print('-' * len(hdr))
    for r in rows:
        print('%-14s %3s %6s %7.4f %6d/%-6d %6d/%-6d %8.2f %8.2f %6.2f %8.2f %8.2f %6.2f %6.2f/%6.2f/%5.2f/%5.2f '
              '%8.2f   %d/%d, %.2f/%.2f, %.2f' % (
                  r['case'], r['threads'], r['particles'], r['detection_gap'], r['bridges_first_yade'],
                  r['bridges_first_wetdem'], r['bridges_yade'], r['bridges_wetdem'], r['yade_ms'], r['wetdem_ms'],
                  r['ratio'], r['yade_cpu_ms'], r['wetdem_cpu_ms'], r['cpu_ratio'], r['yade_capillary_ms'],
                  r['yade_iloop_ms'], r['yade_collider_ms'], r['yade_newton_ms'], r['wetdem_capillary_ms'],
                  r['yade_relax_steps'], r['wetdem_relax_steps'], r['yade_relax_s'], r['wetdem_relax_s'],
                  r['relax_ratio']))
    if summary:
        with open(summary, 'w', newline='') as f:
            wr = csv.DictWriter(f, fieldnames=cols)
            wr.writeheader()
            wr.writerows(rows)
    return 0


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument('cases', nargs='+', help='CASE:YADE_CSV:WETDEM_CSV')
    p.add_argument('--summary', help='CSV of the table')
    p.add_argument('--relaxed', action='store_true', help='relaxed-skeleton CSVs (one row each)')
    a = p.parse_args(argv)
    if a.relaxed:
        return relaxed(a.cases, a.summary)
    cols = ['case', 'threads', 'suction_Pa', 'particles', 'detection_gap', 'bridges_yade', 'bridges_wetdem',
            'yade_ms', 'wetdem_ms',
            'ratio', 'yade_cpu_ms', 'wetdem_cpu_ms', 'cpu_ratio', 'volume_rel_diff', 'force_rel_diff',
            'total_force_rel_diff', 'fusion_abs_diff', 'me_yade', 'me_wetdem']
    rows = []
    for spec in a.cases:
        case, ypath, wpath = spec.split(':')
        y, w = read(ypath), read(wpath)
        for su in sorted(y):
            if su not in w:
                continue
            yr, wr = y[su], w[su]
            ty, tw = float(yr['capillary_s_per_step']), float(wr['capillary_s_per_step'])
            cy = cw = float('nan')
            if yr['threads'] == '1' and yr.get('step_cpu_s') and wr.get('capillary_cpu_s_per_step'):
                cy = ty * float(yr['step_cpu_s']) / float(yr['step_s'])
                cw = float(wr['capillary_cpu_s_per_step'])
            rows.append(dict(
                case=case, threads=yr['threads'], suction_Pa=su, particles=yr['particles'],
                detection_gap=float(yr.get('detection_gap', 'nan')),
                bridges_yade=int(yr['bridges']), bridges_wetdem=int(wr['bridges']),
                yade_ms=ty * 1e3, wetdem_ms=tw * 1e3, ratio=(ty / tw if tw > 0 else float('nan')),
                yade_cpu_ms=cy * 1e3, wetdem_cpu_ms=cw * 1e3, cpu_ratio=(cy / cw if cw > 0 else float('nan')),
                volume_rel_diff=rel(float(wr['total_volume_m3']), float(yr['total_volume_m3'])),
                force_rel_diff=rel(float(wr['mean_force_N']), float(yr['mean_force_N'])),
                total_force_rel_diff=rel(float(wr['mean_force_N']) * int(wr['bridges']),
                                         float(yr['mean_force_N']) * int(yr['bridges'])),
                fusion_abs_diff=float(wr['mean_fusion_number']) - float(yr['mean_fusion_number']),
                me_yade=float(yr['mean_fusion_number']), me_wetdem=float(wr['mean_fusion_number'])))
    hdr = '%-11s %3s %8s %6s %9s %6s %6s %9s %9s %6s %8s %8s %6s %9s %9s %9s %6s' % (
        'case', 'thr', 'Su (Pa)', 'N', 'gap', 'brg Y', 'brg W', 'Yade ms', 'wetdem ms', 'ratio', 'Y cpu ms', 'W cpu ms',
        'cpu x', 'dV/V', 'dF/F', 'dSF/SF', 'Me Y-W')
    print(hdr)
    print('-' * len(hdr))
    for r in rows:
        print('%-11s %3s %8.4g %6s %9.3g %6d %6d %9.2f %9.2f %6.2f %8.2f %8.2f %6.2f %9.2e %9.2e %9.2e %6.3f' % (
            r['case'], r['threads'], r['suction_Pa'], r['particles'], r['detection_gap'], r['bridges_yade'], r['bridges_wetdem'],
            r['yade_ms'], r['wetdem_ms'], r['ratio'], r['yade_cpu_ms'], r['wetdem_cpu_ms'], r['cpu_ratio'],
            r['volume_rel_diff'], r['force_rel_diff'], r['total_force_rel_diff'], r['me_yade'] - r['me_wetdem']))
    if a.summary:
        with open(a.summary, 'w', newline='') as f:
            wr = csv.DictWriter(f, fieldnames=cols)
            wr.writeheader()
            wr.writerows(rows)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
