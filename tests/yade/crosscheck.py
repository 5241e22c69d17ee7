# Yade side of the ctest "yade: contacts-only menisci, ..." (crosscheck.sh). Run headless:
#   yade -n -x crosscheck.py PACKING TABLE_DIR SUCTIONS_PA OUT.csv
# The packing file's spheres (bench/yade/packing_text: "# cell LX LY LZ", then x y z r) appended in file order
# (body id = line order = wetdem's particle index), fixed, periodic cell. Law2_ScGeom_CapillaryPhys_Capillarity
# with createDistantMeniscii=False (menisci only where spheres touch), fusionDetection=True, binaryFusion=False
# (F / (1 + fusionNumber)). Per suction (in the order given: drying), one step, then every interaction holding a
# meniscus: suction_Pa, id1, id2 (as Yade holds them), vMeniscus, fusionNumber, |fCap|, Delta1, Delta2 (Yade's angles, degrees).
import os
import sys

packing, tables, suctions, out = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3], os.path.abspath(sys.argv[4])
gamma = 0.0728
cell, spheres = None, []
for line in open(packing):
    w = line.split()
    if not w:
        continue
    if w[0] == '#':
        if len(w) == 5 and w[1] == 'cell':
            cell = [float(v) for v in w[2:]]
        continue
    spheres.append([float(v) for v in w])
O.periodic = True
O.cell.setBox(*cell)
mat = O.materials.append(FrictMat(young=1e8, poisson=0.3, frictionAngle=0.5, density=2650))
O.bodies.append([sphere(center=(x, y, z), radius=r, material=mat, fixed=True) for (x, y, z, r) in spheres])
os.chdir(tables) # Yade reads M(r=...) from the working directory when the engine is built
cap = Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=1.0, fusionDetection=True, binaryFusion=False,
                                            createDistantMeniscii=False, surfaceTension=gamma)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_CapillaryPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)]),
    cap,
    NewtonIntegrator(damping=0.0),
]
O.dt = 1e-9
rows = []
for su in [float(s) for s in suctions.split(',')]:
    cap.capillaryPressure = su
    O.run(1, True)
    n = 0
    for i in O.interactions:
        if not i.isReal or not i.phys.meniscus:
            continue
        ph = i.phys
        rows.append('%.17g,%d,%d,%.17g,%d,%.17g,%.17g,%.17g' % (su, i.id1, i.id2, ph.vMeniscus,
                    ph.fusionNumber, ph.fCap.norm(), ph.Delta1, ph.Delta2))
        n += 1
    print('yade: Su = %g Pa: %d menisci over %d interactions' % (su, n, len([i for i in O.interactions if i.isReal])))
with open(out, 'w') as f:
    f.write('suction_Pa,i,j,volume_m3,fusion,force_N,delta1_deg,delta2_deg\n')
    f.write('\n'.join(rows) + '\n')
