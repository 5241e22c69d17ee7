# Yade side of the wetdem/Yade capillary benchmark (bench/yade/run.sh). Run headless:
#
#   yade -n -x -j THREADS yade_capillary.py --packing P.txt --tables DIR --suctions 100,1000 \
#        --detection-gaps 0,0.01 --out yade.csv
#
# Fixed spheres in a periodic cell, Law2_ScGeom_CapillaryPhys_Capillarity with fusionDetection=True,
# binaryFusion=False (F' = F / (1 + m), wetdem's `reduce` variant). Per suction: one warm-up step (meniscus
# creation, erasure of pairs past rupture), then --steps timed steps; the capillary engine's own time comes from
# Yade's engine timing (O.timingEnabled, Engine.execTime in ns / execCount).
#
# The packing file (written by `yade_prep lattice|random`): '#' comment lines, one of them
#   # cell LX LY LZ
# (m), then one sphere per line: x y z r (m).
#
# Yade reads the capillary tables M(r=1) ... M(r=10) from its working directory when the engine is built and
# silently gives zero forces without them: this script checks they exist and chdirs into --tables first.
import argparse
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0]))) # yade -x: argv[0] = this script
from yade_inputs import read_packing, require_tables # noqa: E402 (after the path)


def parse_args(argv):
    p = argparse.ArgumentParser(prog='yade_capillary.py')
    p.add_argument('--packing', required=True, help='packing text file (x y z r per line, SI; "# cell LX LY LZ")')
    p.add_argument('--tables', required=True, help='directory holding M(r=1) ... M(r=10)')
    p.add_argument('--suctions', required=True, help='comma-separated suctions in Pa, increasing (drying path)')
    p.add_argument('--steps', type=int, default=20, help='timed steps per suction (after one warm-up step)')
    p.add_argument('--out', required=True, help='CSV written here')
    p.add_argument('--surface-tension', type=float, default=0.0728, help='N/m (Yade default 0.073)')
    p.add_argument('--path', choices=['drying', 'wetting'], default='drying',
                   help='drying: a bridge at every pair within rupture (createDistantMeniscii=True); '
                        'wetting: bridges at contacts only')
    p.add_argument('--detection-gaps', required=True,
                   help='comma-separated, one per suction: the largest surface gap over (R1 + R2) at which an '
                        'interaction is detected (interactionDetectionFactor = aabbEnlargeFactor = 1 + gap); '
                        'run.sh passes the narrowest that finds wetdem\'s bridges (bench_yade_capillary\'s '
                        'bridge_gap_ratio)')
    return p.parse_args(argv)


def build_scene(cell, spheres, args, gap):
    O.reset()
    O.periodic = True
    O.cell.setBox(cell[0], cell[1], cell[2])
    mat = O.materials.append(FrictMat(young=1e8, poisson=0.3, frictionAngle=0.5, density=2650))
    O.bodies.append([sphere(center=(x, y, z), radius=r, material=mat, fixed=True) for (x, y, z, r) in spheres])
    r_min = min(s[3] for s in spheres)
    r_max = max(s[3] for s in spheres)
    if r_max / r_min > 10.0:
        sys.exit('yade_capillary.py: radius ratio %g > 10, beyond Yade\'s tables' % (r_max / r_min))
    # Detection: distance <= factor (r1 + r2), i.e. gap <= (factor - 1)(r1 + r2).
    factor = 1.0 + gap if args.path == 'drying' else 1.0 + 1e-6
    os.chdir(args.tables) # the engine reads M(r=...) from the working directory when it is built
    cap = Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=0.0, fusionDetection=True, binaryFusion=False,
                                                createDistantMeniscii=(args.path == 'drying'),
                                                surfaceTension=args.surface_tension, label='capillary')
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)], label='collider'),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=factor)],
                        [Ip2_FrictMat_FrictMat_CapillaryPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)], label='iloop'),
        cap,
        NewtonIntegrator(damping=0.0), # every body is fixed: nothing moves, the collider runs once
    ]
    O.dt = 1e-9
    O.timingEnabled = True
    return cap


def snapshot():
    volume, forces, fusion = 0.0, [], []
    for i in O.interactions:
        if not i.isReal or not i.phys.meniscus or i.phys.vMeniscus <= 0.0:
            continue
        volume += i.phys.vMeniscus
        forces.append(i.phys.fCap.norm()) # after fusion: fCap /= (1 + fusionNumber)
        fusion.append(i.phys.fusionNumber)
    n = len(forces)
    return dict(bridges=n, total_volume_m3=volume, mean_force_N=(sum(forces) / n if n else 0.0),
                mean_fusion_number=(sum(fusion) / float(n) if n else 0.0))


def run(args):
    packing = os.path.abspath(args.packing)
    out = os.path.abspath(args.out)
    args.tables = os.path.abspath(args.tables)
    require_tables(args.tables, 'yade_capillary.py')
    suctions = [float(s) for s in args.suctions.split(',') if s]
    if not suctions or any(s <= 0 or not math.isfinite(s) for s in suctions):
        sys.exit('yade_capillary.py: --suctions must be positive finite Pa values')
    if args.steps < 1:
        sys.exit('yade_capillary.py: --steps must be >= 1')
    gaps = [float(g) for g in args.detection_gaps.split(',') if g]
    if len(gaps) != len(suctions) or any(g < 0 or not math.isfinite(g) for g in gaps):
        sys.exit('yade_capillary.py: --detection-gaps needs one finite value >= 0 per suction')
    cell, spheres = read_packing(packing, 'yade_capillary.py')
    rows = []
    for su, gap in zip(suctions, gaps):
        cap = build_scene(cell, spheres, args, gap) # a fresh scene per suction: its own detection range
        cap.capillaryPressure = su
        O.run(1, True) # warm-up: menisci created, pairs past rupture erased
        for e in O.engines:
            e.execTime, e.execCount = 0, 0
        t0, c0 = time.perf_counter(), time.process_time()
        O.run(args.steps, True)
        wall = (time.perf_counter() - t0) / args.steps
        cpu = (time.process_time() - c0) / args.steps # whole step, all threads of the process
        cap_time = cap.execTime * 1e-9 / max(cap.execCount, 1)
        engines_time = sum(e.execTime for e in O.engines) * 1e-9 / args.steps # the step without Python's polling
        iloop_time = O.engines[2].execTime * 1e-9 / max(O.engines[2].execCount, 1)
        row = dict(suction_Pa=su, particles=len(spheres), threads=O.numThreads, **snapshot())
        row.update(detection_gap=gap, capillary_s_per_step=cap_time, interaction_loop_s_per_step=iloop_time, step_s=engines_time,
                   step_wall_s=wall, step_cpu_s=cpu)
        rows.append(row)
        print('yade: Su = %g Pa, detection gap %.6g (R1 + R2): %d interactions, %d bridges, V = %.6e m3, '
              '<F> = %.6e N, Me = %.4f, capillary %.3f ms/step'
              % (su, gap, len(O.interactions), row['bridges'], row['total_volume_m3'], row['mean_force_N'],
                 row['mean_fusion_number'], cap_time * 1e3))
    cols = ['suction_Pa', 'particles', 'threads', 'detection_gap', 'bridges', 'total_volume_m3', 'mean_force_N', 'mean_fusion_number',
            'capillary_s_per_step', 'interaction_loop_s_per_step', 'step_s', 'step_wall_s', 'step_cpu_s']
    with open(out, 'w') as f:
        f.write(','.join(cols) + '\n')
        for r in rows:
            f.write(','.join(repr(r[c]) for c in cols) + '\n')


run(parse_args(sys.argv[1:]))
