# Yade side of the ctest "yade: loads wetdem's M(r=...) tables" (load_tables.sh). Run headless:
#   yade -n -x load_tables.py TABLE_DIR RATIO_NAME D_STAR P_STAR OUT
# Two fixed spheres, R2 = 1e-4 m and R1 = R2 / ratio, at surface gap D = D* R2, under suction P* gamma / R2, with
# Law2_ScGeom_CapillaryPhys_Capillarity (createDistantMeniscii, no fusion): one step, then the meniscus as Yade
# reads it from the tables, in Yade's own normalisation, written as "V* F* delta1 delta2" to OUT.
import math
import os
import sys

tables, ratio_name, d_star, p_star, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
out = os.path.abspath(out)
gamma = 0.0728
r2 = 1e-4
r1 = r2 / float(ratio_name)
gap = d_star * r2
mat = O.materials.append(FrictMat(young=1e8, poisson=0.3, frictionAngle=0.5, density=2650))
O.bodies.append([sphere(center=(0, 0, 0), radius=r1, material=mat, fixed=True),
                 sphere(center=(r1 + r2 + gap, 0, 0), radius=r2, material=mat, fixed=True)])
factor = 1.0 + 2.0 * (gap / (r1 + r2) + 0.1) # detect the pair whatever its gap
os.chdir(tables) # Yade reads M(r=...) from the working directory when the engine is built
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=factor)]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=factor)],
                    [Ip2_FrictMat_FrictMat_CapillaryPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack(neverErase=True)]),
    Law2_ScGeom_CapillaryPhys_Capillarity(capillaryPressure=p_star * gamma / r2, fusionDetection=False,
                                          createDistantMeniscii=True, surfaceTension=gamma),
    NewtonIntegrator(damping=0.0),
]
O.dt = 1e-9
O.run(1, True)
menisci = [i for i in O.interactions if i.isReal and i.phys.meniscus]
if len(menisci) != 1:
    sys.exit('load_tables.py: %d menisci, expected 1' % len(menisci))
ph = menisci[0].phys
with open(out, 'w') as f:
    f.write('%.17g %.17g %.17g %.17g\n' % (ph.vMeniscus / r2 ** 3, ph.fCap.norm() / (2 * math.pi * gamma * r2),
                                          ph.Delta1, ph.Delta2))
