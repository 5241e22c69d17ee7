# Yade side of the relaxed wetdem/Yade benchmark (bench/yade/run.sh --relaxed). Run headless:
#
#   yade -n -x -j 1 yade_relaxed.py --packing P.txt --tables DIR --suction 2000 --detection-gap 0.05 \
#        --warmup 50 --steps 200 [--relax --unbalanced 1e-2] --out yade.csv
#
# The same physics as bench_dem_packing (the wetdem side): every sphere free in the file's fixed periodic
# cell, FrictMat with young 50 MPa (kn = 2 E R1 R2 / (R1 + R2), Ip2_FrictMat_FrictMat_CapillaryPhys as
# wetdem's eq. (1)), poisson 0.4 (Yade's ks/kn), friction 30 deg, density 2650; NewtonIntegrator damping 0.7
# (Cundall local damping, as wetdem); dt = 0.3 min sqrt(m / (2 E r)) (wetdem's rule); no gravity. Capillary:
# Law2_ScGeom_CapillaryPhys_Capillarity(fusionDetection=True, binaryFusion=False: F / (1 + m), wetdem's
# `reduce`; createDistantMeniscii=True: a meniscus at every detected pair within rupture, wetdem's drying
# path), tables from `wetdem bridge-yade-tables`. Detection range: --detection-gap (gap / (R1 + R2)),
# run.sh gives the law's largest rupture gap ratio over the packing's radii (detection_range.hpp). Collider:
# InsertionSortCollider with Yade's default Verlet distance.
#
# Measures (1) --warmup steps, then --steps steps: wall, CPU and engine seconds per step and each engine's
# share; (2) with --relax, from the file's state again: steps until unbalancedForce() <= --unbalanced
# (checked every 50 steps), one SWCC point; its time leaves out the first step (the initial collision
# detection, which a suction test pays once, not per point), its step count includes it.
import argparse
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0]))) # yade -x: argv[0] = this script
from yade_inputs import read_packing, require_tables # noqa: E402 (after the path)


def parse_args(argv):
    p = argparse.ArgumentParser(prog='yade_relaxed.py')
    p.add_argument('--packing', required=True)
    p.add_argument('--tables', required=True, help='directory holding M(r=1) ... M(r=10)')
    p.add_argument('--suction', type=float, required=True, help='Pa')
    p.add_argument('--detection-gap', type=float, required=True, help='largest detected gap / (R1 + R2)')
    p.add_argument('--warmup', type=int, default=50)
    p.add_argument('--steps', type=int, default=200)
    p.add_argument('--relax', action='store_true')
    p.add_argument('--unbalanced', type=float, default=1e-2)
    p.add_argument('--max-relax-steps', type=int, default=200000)
    p.add_argument('--surface-tension', type=float, default=0.0728)
    p.add_argument('--out', required=True)
    return p.parse_args(argv)


YOUNG, KS_KN, FRICTION_DEG, DENSITY, DAMPING, SAFETY = 50e6, 0.4, 30.0, 2650.0, 0.7, 0.3


def build_scene(cell, spheres, args):
    O.reset()
    O.periodic = True
    O.cell.setBox(cell[0], cell[1], cell[2])
    mat = O.materials.append(FrictMat(young=YOUNG, poisson=KS_KN, frictionAngle=math.radians(FRICTION_DEG),
                                      density=DENSITY))
    O.bodies.append([sphere(center=(x, y, z), radius=r, material=mat, fixed=False) for (x, y, z, r) in spheres])
    factor = 1.0 + args.detection_gap
    os.chdir(args.tables) # the engine reads M(r=...) from the working directory when it is built
    cap = Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=args.suction, fusionDetection=True,
                                                binaryFusion=False, createDistantMeniscii=True,
                                                surfaceTension=args.surface_tension, label='capillary')
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)], label='collider'),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=factor)],
                        [Ip2_FrictMat_FrictMat_CapillaryPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)], label='iloop'),
        cap,
        NewtonIntegrator(damping=DAMPING, gravity=(0, 0, 0)),
    ]
    # wetdem's rule: dt = 0.3 min_i sqrt(m_i / (2 E r_i)), m = 4/3 pi r^3 rho
    O.dt = SAFETY * min(math.sqrt(4.0 / 3.0 * math.pi * r ** 3 * DENSITY / (2.0 * YOUNG * r))
                        for (_, _, _, r) in spheres)
    O.timingEnabled = True
    return cap


def menisci():
    return sum(1 for i in O.interactions if i.isReal and i.phys.meniscus and i.phys.vMeniscus > 0.0)


def contacts():
    return sum(1 for i in O.interactions if i.isReal and i.geom.penetrationDepth > 0.0)


def run(args):
    args.tables = os.path.abspath(args.tables)
    out = os.path.abspath(args.out)
    require_tables(args.tables, 'yade_relaxed.py')
    cell, spheres = read_packing(os.path.abspath(args.packing), 'yade_relaxed.py')
    build_scene(cell, spheres, args)
    O.run(1, True)
    bridges_first = menisci()
    O.run(args.warmup, True)
    for e in O.engines:
        e.execTime, e.execCount = 0, 0
    collider = O.engines[1]
    t0, c0 = time.perf_counter(), time.process_time()
    O.run(args.steps, True)
    wall = (time.perf_counter() - t0) / args.steps
    cpu = (time.process_time() - c0) / args.steps
    engine = {e.__class__.__name__: e.execTime * 1e-9 / args.steps for e in O.engines}
    step = sum(engine.values())
    row = dict(particles=len(spheres), threads=O.numThreads, suction_Pa=args.suction,
               detection_gap=args.detection_gap, bridges_first_step=bridges_first, bridges=menisci(),
               contacts=contacts(), interactions=len(O.interactions), collider_runs=collider.execCount,
               timed_steps=args.steps, step_wall_s=wall, step_cpu_s=cpu, step_s=step,
               capillary_s_per_step=engine['Law2_ScGeom_CapillaryPhys_Capillarity'],
               interaction_loop_s_per_step=engine['InteractionLoop'],
               collider_s_per_step=engine['InsertionSortCollider'], newton_s_per_step=engine['NewtonIntegrator'],
               relax_unbalanced=args.unbalanced, relax_steps=0, relax_s=0.0, relax_converged=0,
               relax_final_unbalanced=0.0)
    print('yade: %d spheres, Su %g Pa, gap %.6g: %.3f ms/step wall (%.3f CPU, engines %.3f: capillary %.3f, '
          'interaction loop %.3f, collider %.3f (%d runs), Newton %.3f); %d bridges (%d after the first step), '
          '%d contacts, %d interactions'
          % (len(spheres), args.suction, args.detection_gap, wall * 1e3, cpu * 1e3, step * 1e3,
             row['capillary_s_per_step'] * 1e3, row['interaction_loop_s_per_step'] * 1e3,
             row['collider_s_per_step'] * 1e3, collider.execCount, row['newton_s_per_step'] * 1e3,
             row['bridges'], bridges_first, row['contacts'], row['interactions']))
    if args.relax:
        build_scene(cell, spheres, args)
        O.run(1, True) # the first step (initial collision detection) is setup, not part of a point
        t0 = time.perf_counter()
        steps, ub = 1, float('inf')
        while steps < args.max_relax_steps:
            O.run(50, True)
            steps += 50
            ub = unbalancedForce()
            if ub <= args.unbalanced:
                break
        row.update(relax_steps=steps, relax_s=time.perf_counter() - t0, relax_converged=int(ub <= args.unbalanced),
                   relax_final_unbalanced=ub)
        print('yade: relaxation to unbalanced force %g: %s in %d steps, %.3f s'
              % (args.unbalanced, 'converged' if ub <= args.unbalanced else 'NOT converged', steps,
                 row['relax_s']))
    cols = list(row.keys())
    with open(out, 'w') as f:
        f.write(','.join(cols) + '\n')
        f.write(','.join(repr(row[c]) for c in cols) + '\n')


run(parse_args(sys.argv[1:]))
