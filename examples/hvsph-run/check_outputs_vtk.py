"""Opens every output file of hvsph-run runs with VTK's Python module (Debian python3-vtk9).

    python3 check_outputs_vtk.py DIR...

For each DIR (an --output-dir of hvsph-run): summary.json parses and gives the particle count;
snapshots.pvd is a VTK Collection (read as XML: VTK 9.1 itself has no .pvd reader, ParaView's
PVDReader reads the same format) whose every DataSet is a .vtu that vtkXMLUnstructuredGridReader
opens with that many points and cells and the arrays velocity (3 components), density, pressure,
internal_energy, material, id, mass and smoothing_length, each with one value per point; every
snapshot_<k>.csv opens with vtkDelimitedTextReader with one row per particle. Exit status: 0
when all hold, 1 when one does not, 77 (CTest SKIP_RETURN_CODE) when `import vtk` fails.
"""
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

try:
    import vtk
except ImportError as error:
    print(f"check_outputs_vtk: skipped, cannot import vtk ({error})")
    sys.exit(77)

ARRAYS = {"velocity": 3, "density": 1, "pressure": 1, "internal_energy": 1, "material": 1,
          "id": 1, "mass": 1, "smoothing_length": 1}


def fail(message):
    print(f"check_outputs_vtk: {message}")
    sys.exit(1)


def check_vtu(path, particles):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() != particles:
        fail(f"{path}: {grid.GetNumberOfPoints() if grid else 'no'} points, expected {particles}")
    if grid.GetNumberOfCells() != particles:
        fail(f"{path}: {grid.GetNumberOfCells()} cells, expected {particles}")
    data = grid.GetPointData()
    for name, components in ARRAYS.items():
        array = data.GetArray(name)
        if array is None:
            fail(f"{path}: no point array {name}")
        if array.GetNumberOfComponents() != components or array.GetNumberOfTuples() != particles:
            fail(f"{path}: {name} has {array.GetNumberOfTuples()} tuples of "
                 f"{array.GetNumberOfComponents()}, expected {particles} of {components}")
    density = data.GetArray("density").GetRange()
    if not density[0] > 0.0:
        fail(f"{path}: density range {density} is not positive")


def check_csv(path, particles):
    reader = vtk.vtkDelimitedTextReader()
    reader.SetFileName(path)
    reader.SetFieldDelimiterCharacters(",")
    reader.SetHaveHeaders(True)
    reader.DetectNumericColumnsOn()
    reader.Update()
    table = reader.GetOutput()
    if table.GetNumberOfRows() != particles:
        fail(f"{path}: {table.GetNumberOfRows()} rows, expected {particles}")
    if table.GetColumnByName("density") is None:
        fail(f"{path}: no density column")
    return table.GetNumberOfRows()


def check_dir(directory):
    with open(os.path.join(directory, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    particles = summary["particles"]
    pvd = os.path.join(directory, "snapshots.pvd")
    root = ElementTree.parse(pvd).getroot()
    if root.get("type") != "Collection":
        fail(f"{pvd}: not a VTK Collection")
    entries = root.findall("./Collection/DataSet")
    if not entries:
        fail(f"{pvd}: no DataSet")
    for entry in entries:
        check_vtu(os.path.join(directory, entry.get("file")), particles)
    csvs = sorted(f for f in os.listdir(directory) if f.startswith("snapshot_") and f.endswith(".csv"))
    for name in csvs:
        check_csv(os.path.join(directory, name), particles)
    print(f"check_outputs_vtk: {directory}: summary.json, {len(entries)} .vtu of {particles} "
          f"points through snapshots.pvd, {len(csvs)} .csv")
    return len(csvs)


def main():
    if len(sys.argv) < 2:
        fail("usage: check_outputs_vtk.py DIR...")
    csvs = sum(check_dir(d) for d in sys.argv[1:])
    if csvs == 0:
        fail("no .csv output among the directories")


main()
