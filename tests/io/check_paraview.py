"""Run by pvpython (tests/io/check_paraview.sh): ParaView's OpenDataFile must pick its VTKHDF reader for the
series file and for a single step's file from the extension alone, the series' time values must be the curve's
suctions (Pa, ascending as ParaView sorts them), and at each time the reader must load the step whose
FieldData suction_Pa is that time. Reference: the run's own CSV (17 digits: exact doubles)."""
import csv
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile

out, name, n_particles, n_bridges = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
with open(f"{out}/{name}.csv") as f:
    suctions = [float(row["suction_Pa"]) for row in csv.DictReader(f)]
errors = []
series = OpenDataFile(f"{out}/{name}-particles.hdf.series")
if series is None or series.GetXMLName() != "HDFReader":
    sys.exit(f"{name}-particles.hdf.series: not opened by ParaView's VTKHDF reader ({series})")
times = list(series.TimestepValues)
if times != sorted(suctions):
    errors.append(f"time values {times[:3]}... differ from the CSV suctions {sorted(suctions)[:3]}...")
for t in times:
    series.UpdatePipeline(t)
    data = servermanager.Fetch(series)
    value = data.GetFieldData().GetArray("suction_Pa").GetValue(0)
    if value != t or data.GetNumberOfPoints() != n_particles:
        errors.append(f"time {t}: loaded suction_Pa {value}, {data.GetNumberOfPoints()} points")
step = OpenDataFile(f"{out}/{name}-bridges-0000.hdf")
if step is None or step.GetXMLName() != "HDFReader":
    errors.append(f"{name}-bridges-0000.hdf: not opened by the VTKHDF reader")
else:
    step.UpdatePipeline()
    cells = step.GetDataInformation().GetNumberOfCells()
    if cells != n_bridges:
        errors.append(f"bridges-0000: {cells} line cells, expected {n_bridges}")
print("\n".join(errors) if errors else f"ParaView opened the series: {len(times)} time values = the suctions")
sys.exit(1 if errors else 0)
