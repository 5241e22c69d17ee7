"""Independent check of wetdem's VTKHDF output: VTK's own reader (vtkHDFReader, VTK >= 9.1) must read the
per-step particle and bridge files of `wetdem run --vtk` with the expected counts, cell types and arrays, and
the JSON series files must list every step's file with its suction (the CSV's, exactly) as the time.
Usage: check_vtkhdf.py WETDEM SCENE OUTDIR PARTICLES BRIDGES"""
import csv
import json
import subprocess
import sys

import vtk

wetdem, scene, out, n_particles, n_bridges = sys.argv[1:6]
subprocess.run([wetdem, "run", scene, "--out", out, "--vtk", "--quiet"], check=True, stdout=subprocess.DEVNULL)
name = scene.rsplit("/", 1)[-1].rsplit(".", 1)[0]


def read(path):
    r = vtk.vtkHDFReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


p = read(f"{out}/{name}-particles-0000.hdf")
b = read(f"{out}/{name}-bridges-0000.hdf")
errors = []
with open(f"{out}/{name}.csv") as f:
    suctions = [float(row["suction_Pa"]) for row in csv.DictReader(f)]
for what in ("particles", "bridges"):
    with open(f"{out}/{name}-{what}.hdf.series") as f:
        series = json.load(f)
    expected = [{"name": f"{name}-{what}-{k:04d}.hdf", "time": s} for k, s in enumerate(suctions)]
    if series.get("file-series-version") != "1.0" or series.get("files") != expected:
        errors.append(f"{what}.hdf.series: {series.get('files', [])[:2]}... expected {expected[:2]}...")
suction = p.GetFieldData().GetArray("suction_Pa")
if suction is None or suction.GetValue(0) != suctions[0]:
    errors.append(f"particles-0000 FieldData suction_Pa {suction and suction.GetValue(0)}, expected {suctions[0]}")
if p.GetNumberOfPoints() != int(n_particles) or p.GetNumberOfCells() != int(n_particles) or p.GetCellType(0) != 1:
    errors.append(f"particles: {p.GetNumberOfPoints()} points, {p.GetNumberOfCells()} cells")
if b.GetNumberOfCells() != int(n_bridges) or b.GetNumberOfPoints() != 2 * int(n_bridges) or b.GetCellType(0) != 3:
    errors.append(f"bridges: {b.GetNumberOfPoints()} points, {b.GetNumberOfCells()} cells")
for arr in ("radius", "fixed", "fused_bridges"):
    if p.GetPointData().GetArray(arr) is None:
        errors.append(f"particles lack {arr}")
for arr in ("volume", "force", "fusion_number"):
    if b.GetCellData().GetArray(arr) is None:
        errors.append(f"bridges lack {arr}")
radius = p.GetPointData().GetArray("radius").GetRange() if p.GetPointData().GetArray("radius") else (0, 0)
if abs(radius[0] - 1e-4) > 1e-18 or abs(radius[1] - 1e-4) > 1e-18:
    errors.append(f"radius range {radius}")
print("\n".join(errors) if errors else "VTKHDF read by VTK", vtk.vtkVersion.GetVTKVersion())
sys.exit(1 if errors else 0)
