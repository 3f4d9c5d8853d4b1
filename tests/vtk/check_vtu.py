"""ctest VtkReader.SnapshotAndMeshFiles: reads a snapshot of `fdem run` and
the VTU of `fdem mesh` with VTK's own XML reader (Debian's python3-vtk9)
and checks what docs/vtu-fields.md says they hold. Exits 77 (ctest's
SKIP_RETURN_CODE) with a message when vtk cannot be imported.

    check_vtu.py FDEM_EXE CASE.toml SCRATCH_DIR
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:
    print(f"SKIPPED: VTK's Python module is missing ({e}); install Debian's python3-vtk9")
    sys.exit(77)
import numpy as np

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def read(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{os.path.basename(path)}: VTK reads it without error")
    return reader.GetOutput()


def array(data, name):
    a = data.GetArray(name)
    check(a is not None, f"array {name} is there")
    return a


def components(data, expected, where):
    for name, count in expected.items():
        a = array(data, name)
        if a is not None:
            check(a.GetNumberOfComponents() == count,
                  f"{where} {name} has {count} components (got {a.GetNumberOfComponents()})")


def strings(grid, name):
    a = grid.GetFieldData().GetAbstractArray(name)
    check(a is not None, f"field data {name} is there")
    return [] if a is None else [a.GetValue(i) for i in range(a.GetNumberOfValues())]


fdem, case, scratch = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
run = os.path.join(scratch, "run")
# Three requested times, none on a step; the sensor sampled every step so
# that a row of sensors.csv is at each snapshot's step.
times = [1.13e-6, 3.07e-6, 5.51e-6]
subprocess.run([fdem, "run", case, "-o", run, "--quiet", "--threads", "1",
                "--set", "output.fields_every=0",
                "--set", f"output.fields_times=[{', '.join(map(repr, times))}]",
                "--set", "sensors.0.every=1"], check=True)
mesh_file = os.path.join(scratch, "mesh.vtu")
subprocess.run([fdem, "mesh", case, "-o", mesh_file], check=True, stdout=subprocess.DEVNULL)

summary = json.load(open(os.path.join(run, "summary.json")))
dt = summary["time"]["dt"]
pvd = [(float(d.get("timestep")), d.get("file"))
       for d in ElementTree.parse(os.path.join(run, "fields.pvd")).iter("DataSet")]
check(len(pvd) == len(times), f"fields.pvd lists {len(times)} snapshots (got {len(pvd)})")
for (t, _), asked in zip(pvd, times):
    # The first step at or after the asked time: 0 <= t - asked < dt.
    check(0 <= t - asked < dt, f"snapshot for {asked} s at t = {t} s, the first step after it")

mesh = read(mesh_file)
reference = vtk_to_numpy(mesh.GetPoints().GetData())
with open(os.path.join(run, "sensors.csv")) as f:
    rows = {float(r["t"]): r for r in csv.DictReader(f)}
sensor = (4e-3, 6e-3)  # tests/cases/small_cracked.toml
for t, name in pvd:
    grid = read(os.path.join(run, name))
    where = os.path.basename(name)
    points = vtk_to_numpy(grid.GetPoints().GetData())
    check(np.array_equal(points, reference), f"{where}: the points are the reference mesh's")
    pd, cd = grid.GetPointData(), grid.GetCellData()
    components(pd, {"displacement": 3, "velocity": 3, "contact_force": 3, "in_contact": 1,
                    "boundary": 1, "crack": 1, "crack_face": 1}, f"{where}: point data")
    components(cd, {"stress": 6, "von_mises": 1, "region": 1}, f"{where}: cell data")
    check(pd.GetVectors() is not None and pd.GetVectors().GetName() == "displacement",
          f"{where}: displacement is the points' vectors (Warp By Vector)")
    check(cd.GetTensors() is not None and cd.GetTensors().GetName() == "stress",
          f"{where}: stress is the cells' tensors")
    stress = cd.GetArray("stress")
    names = [stress.GetComponentName(c) for c in range(6)]
    check(names == ["XX", "YY", "ZZ", "XY", "YZ", "XZ"], f"{where}: stress components {names}")
    s = vtk_to_numpy(stress)
    vm = vtk_to_numpy(cd.GetArray("von_mises"))
    # Plane stress (szz = 0): s_vm^2 = sxx^2 - sxx syy + syy^2 + 3 sxy^2.
    expected = np.sqrt(s[:, 0] ** 2 - s[:, 0] * s[:, 1] + s[:, 1] ** 2 + 3 * s[:, 3] ** 2)
    check(np.allclose(vm, expected, rtol=1e-12, atol=0) and not s[:, [2, 4, 5]].any(),
          f"{where}: von_mises of the plane-stress tensor (ZZ, YZ, XZ zero)")
    time = grid.GetFieldData().GetArray("TimeValue")
    check(time is not None and time.GetValue(0) == t, f"{where}: TimeValue is the .pvd's {t}")
    # The displacement and velocity at the sensor, by VTK's own linear
    # interpolation in its triangle, against the sensor's row at that step.
    # Both are the same barycentric sums, perhaps in another order: to 1e-12
    # of the largest nodal value (measured: 1.2e-16 at most; a snapshot one
    # step off differs by about 1e-2, deformed points by 1e-8).
    probe = vtk.vtkProbeFilter()
    line = vtk.vtkPolyData()
    line.SetPoints(vtk.vtkPoints())
    line.GetPoints().SetDataTypeToDouble()
    line.GetPoints().InsertNextPoint(sensor[0], sensor[1], 0.0)
    probe.SetInputData(line)
    probe.SetSourceData(grid)
    probe.Update()
    row = min(rows, key=lambda r: abs(r - t))
    check(abs(row - t) < 1e-3 * dt, f"{where}: sensors.csv has a row at t = {t}")
    for field, columns in (("displacement", ("s.ux", "s.uy")), ("velocity", ("s.vx", "s.vy"))):
        at = vtk_to_numpy(probe.GetOutput().GetPointData().GetArray(field))[0]
        csv_value = np.array([float(rows[row][c]) for c in columns])
        scale = np.abs(vtk_to_numpy(pd.GetArray(field))).max()
        error = np.abs(at[:2] - csv_value).max() / scale if scale > 0 else math.inf
        check(error <= 1e-12 and at[2] == 0, f"{where}: {field} at the sensor {at[:2]} equals "
              f"sensors.csv's {csv_value} to {error:.1e} of the largest nodal value")

for where, grid in (("mesh.vtu", mesh), ("snapshot", read(os.path.join(run, pvd[-1][1])))):
    pd, cd = grid.GetPointData(), grid.GetCellData()
    boundary_names = strings(grid, "boundary_names")
    check(boundary_names == ["bottom", "left", "right", "top"],
          f"{where}: boundary_names {boundary_names}")
    check(strings(grid, "crack_names") == ["mid"], f"{where}: crack_names")
    tags = {n: vtk_to_numpy(pd.GetArray(n)) for n in ("boundary", "crack", "crack_face")}
    y = vtk_to_numpy(grid.GetPoints().GetData())[:, 1]
    bottom = tags["boundary"] == 1
    check(bottom.any() and np.all(y[bottom] == 0), f"{where}: boundary 1 (bottom) is at y = 0")
    faces = tags["crack_face"]
    lower, upper, tips = (faces == 1).sum(), (faces == 2).sum(), (faces == 3).sum()
    # An interior crack: both faces have the same nodes but the two shared tips.
    check(lower == upper > 0 and tips == 2, f"{where}: crack faces {lower}/{upper}, tips {tips}")
    check(np.array_equal(tags["crack"] > 0, faces > 0), f"{where}: crack 1 on the face nodes")
    check(np.all(np.abs(y[faces > 0] - 4e-3) < 1e-9), f"{where}: the faces are at y = 4 mm")
    region = vtk_to_numpy(cd.GetArray("region"))
    check(len(region) == grid.GetNumberOfCells(), f"{where}: a region code per cell")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
shutil.rmtree(scratch)
print("all checks passed")
