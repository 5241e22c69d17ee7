#!/usr/bin/env python3
"""The LAMMPS side's numbers and the side-by-side table of bench/lammps/run.sh.

    lammps_log.py LOG --packing P --repetition K --ranks R --load L --summary S.csv   one LAMMPS run: append
    lammps_log.py --table S.csv                                                       the table of all runs

From a LAMMPS log (two `run`s: warm-up, then the timed one) the timed run's "Loop time of T on R procs for N
steps", its MPI task timing breakdown (Pair, Neigh, Comm, Modify, Other: % of the loop), "Total # of
neighbors" (the pair list: newton on, each pair once), "Neighbor list builds" and "% CPU use" (the ranks' CPU
time over the wall time, averaged over the ranks: CPU ms per step = wall ms x that fraction x ranks, the CPU
of all ranks, as wetdem's process CPU time is that of all its threads).
"""
import argparse
import csv
import re
import statistics
import sys


def parse(path):
    text = open(path).read()
    loops = list(re.finditer(r'Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps', text))
    if len(loops) < 2:
        sys.exit('lammps_log.py: %s has no timed run (two "Loop time" lines expected)' % path)
    tail = text[loops[-1].start():]
    t, steps = float(loops[-1].group(1)), int(loops[-1].group(3))
    split = {}
    for name in ('Pair', 'Neigh', 'Comm', 'Output', 'Modify', 'Other'):
        m = re.search(r'^%s\s*\|.*\|\s*([0-9.]+)\s*$' % name, tail, re.M)
        split[name] = float(m.group(1)) if m else float('nan')
    cpu = re.search(r'([0-9.]+)% CPU use with', tail) # CPU time / wall time of the ranks, %
    split['cpu_pct'] = float(cpu.group(1)) if cpu else float('nan')
    pairs = int(re.search(r'Total # of neighbors = (\d+)', tail).group(1))
    builds = int(re.search(r'Neighbor list builds = (\d+)', tail).group(1))
    return t / steps * 1e3, pairs, builds, split


def append(a):
    ms, pairs, builds, split = parse(a.log)
    print('run.sh: %s rep %s LAMMPS %s rank(s):  %8.3f ms/step, %d list pairs, %d rebuilds; Pair %.1f %%, '
          'Neigh %.1f %%, Comm %.1f %%, Modify %.1f %%, Other %.1f %% (%s)'
          % (a.packing, a.repetition, a.ranks, ms, pairs, builds, split['Pair'], split['Neigh'], split['Comm'],
             split['Modify'], split['Other'], a.load))
    with open(a.summary, 'a') as f:
        f.write('%s,%s,lammps,%s,%.6g,%.6g,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%s\n'
                % (a.packing, a.repetition, a.ranks, ms, ms * split['cpu_pct'] / 100.0 * int(a.ranks), pairs, builds,
                   split['Pair'], split['Neigh'], split['Comm'], split['Modify'], split['Other'],
                   a.load.split()[1]))


def table(path):
    rows = list(csv.DictReader(open(path)))
    runs = {}
    for r in rows:
        runs.setdefault((r['packing'], r['code'], r['parallel']), []).append(r)
    print('\n%-14s %-7s %3s %5s %22s %18s %10s %9s  %s' % (
        'packing', 'code', 'par', 'reps', 'ms/step min-max (med)', 'CPU ms/step min-max', 'list pairs', 'rebuilds',
        'LAMMPS split: Pair/Neigh/Comm/Modify/Other %'))
    for (pk, code, par), rs in sorted(runs.items()):
        ms = [float(r['ms_per_step']) for r in rs]
        split = ''
        if code == 'lammps':
            split = '/'.join('%.0f' % statistics.median(float(r[k]) for r in rs)
                             for k in ('pair_pct', 'neigh_pct', 'comm_pct', 'modify_pct', 'other_pct'))
        cpu = [float(r['cpu_ms_per_step']) for r in rs]
        print('%-14s %-7s %3s %5d %9.3f-%-7.3f (%.3f) %8.3f-%-9.3f %10s %9s  %s'
              % (pk, code, par, len(rs), min(ms), max(ms), statistics.median(ms), min(cpu), max(cpu),
                 rs[0]['list_pairs'], '/'.join(sorted({r['rebuilds'] for r in rs})), split))
    print('\nratio wetdem / LAMMPS per repetition (same packing, same parallelism: threads vs ranks), > 1: wetdem '
          'slower; loads (1-min average) of the runs:')
    for (pk, code, par), rs in sorted(runs.items()):
        if code != 'wetdem' or (pk, 'lammps', par) not in runs:
            continue
        lm = {r['repetition']: r for r in runs[(pk, 'lammps', par)]}
        ratios = ['%.2f' % (float(r['ms_per_step']) / float(lm[r['repetition']]['ms_per_step']))
                  for r in rs if r['repetition'] in lm]
        cpu = ['%.2f' % (float(r['cpu_ms_per_step']) / float(lm[r['repetition']]['cpu_ms_per_step']))
               for r in rs if r['repetition'] in lm]
        loads = sorted(float(r['load1']) for r in rs + runs[(pk, 'lammps', par)])
        print('  %-14s %s: wall %s; CPU %s   (load %.1f-%.1f)'
              % (pk, par, ' '.join(ratios), ' '.join(cpu), loads[0], loads[-1]))


    print('\nwetdem 2 threads against 1 per repetition (speed-up), and the ceiling of the machine at that time: two '
          'independent 1-thread runs at once, 2 x 1-thread / their time:')
    for pk in sorted({k[0] for k in runs}):
        one, two, pair = (runs.get((pk, c, p), []) for c, p in (('wetdem', '1'), ('wetdem', '2'), ('wetdem-2x1', '2')))
        by = lambda rs: {r['repetition']: float(r['ms_per_step']) for r in rs}
        o, t, q = by(one), by(two), by(pair)
        speed = ['%.2f' % (o[k] / t[k]) for k in sorted(o) if k in t]
        ceil = ['%.2f' % (2 * o[k] / q[k]) for k in sorted(o) if k in q]
        if speed:
            print('  %-14s speed-up %s; ceiling %s' % (pk, ' '.join(speed), ' '.join(ceil) or '-'))


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument('log', nargs='?')
    p.add_argument('--packing')
    p.add_argument('--repetition')
    p.add_argument('--ranks')
    p.add_argument('--load')
    p.add_argument('--summary')
    p.add_argument('--table')
    a = p.parse_args(argv)
    if a.table:
        table(a.table)
    else:
        append(a)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
