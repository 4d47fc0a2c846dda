#!/usr/bin/pvpython
"""Check that ParaView opens an rsph run through its XDMF index.

usage: /usr/bin/pvpython tests/clients/check_paraview.py RUN_DIR
       (plain python3 re-executes itself under /usr/bin/pvpython)

RUN_DIR holds snapshots.xmf and the snapshot_*.h5 it names. Every XDMF reader ParaView
offers (XDMFReader = XDMF2, Xdmf3ReaderS, Xdmf3ReaderT) must report the index's time steps
and, at every step, the right number of points with the arrays of that snapshot; where h5py
is importable the values are compared with the file too.
Exit 0 on success, 1 on failure, 77 (skipped) if ParaView is not installed.
"""
import os
import sys
import xml.etree.ElementTree as ET

PVPYTHON = "/usr/bin/pvpython"

try:
    from paraview import servermanager as sm
    from paraview import simple
    from vtk.numpy_interface import dataset_adapter as dsa
except ImportError as e:
    if os.access(PVPYTHON, os.X_OK) and not os.environ.get("RSPH_IN_PVPYTHON"):
        os.environ["RSPH_IN_PVPYTHON"] = "1"  # guard against an exec loop
        os.execv(PVPYTHON, [PVPYTHON, os.path.abspath(__file__)] + sys.argv[1:])
    print(f"SKIP: ParaView not available ({e})")
    sys.exit(77)

import numpy as np

try:
    import h5py
except ImportError:
    h5py = None

REQUIRED_ARRAYS = ("Densities", "Velocities")


def expected_steps(xmf):
    """(time, file, n, arrays) for every grid of the temporal collection, in file order."""
    steps = []
    for grid in ET.parse(xmf).getroot().iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        time = float(grid.find("Time").get("Value"))
        n = int(grid.find("Topology").get("NumberOfElements"))
        item = grid.find("Geometry/DataItem").text.strip()
        arrays = [a.get("Name") for a in grid.findall("Attribute")]
        steps.append((time, item.split(":", 1)[0], n, arrays))
    return steps


def make_reader(name, xmf):
    ctor = getattr(simple, name, None)
    if ctor is None:
        return None
    # The XDMF2 reader takes a list of files, the Xdmf3 ones a single name.
    return ctor(FileNames=[xmf]) if name == "XDMFReader" else ctor(FileName=xmf)


def check_reader(name, xmf, steps, run_dir):
    reader = make_reader(name, xmf)
    if reader is None:
        print(f"  {name}: not in this ParaView, skipped")
        return False
    reader.UpdatePipelineInformation()
    tv = reader.TimestepValues
    times = list(tv) if hasattr(tv, "__len__") else [tv]  # a single step comes back bare
    want = [s[0] for s in steps]
    if times != want:
        raise AssertionError(f"{name}: time steps {times} != {want}")
    for time, file, n, arrays in steps:
        reader.UpdatePipeline(time)
        data = dsa.WrapDataObject(sm.Fetch(reader))
        where = f"{name} t={time} ({file})"
        if data.GetNumberOfPoints() != n:
            raise AssertionError(f"{where}: {data.GetNumberOfPoints()} points, expected {n}")
        names = list(data.PointData.keys())
        for a in set(REQUIRED_ARRAYS) | set(arrays):
            if a not in names:
                raise AssertionError(f"{where}: point array {a!r} missing (have {names})")
        if data.PointData["Velocities"].shape != (n, 3):
            raise AssertionError(f"{where}: Velocities shape {data.PointData['Velocities'].shape}")
        if h5py is not None:
            with h5py.File(os.path.join(run_dir, file), "r") as f:
                part = f["PartType0"]
                pairs = [("Coordinates", np.asarray(data.Points))] + [
                    (a, np.asarray(data.PointData[a])) for a in arrays]
                for dataset, got in pairs:
                    if not np.array_equal(got, part[dataset][...]):
                        raise AssertionError(f"{where}: {dataset} differs from the HDF5 file")
    simple.Delete(reader)
    print(f"  {name}: {len(times)} time step(s) {times}, points {[s[2] for s in steps]}: ok")
    return True


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    run_dir = os.path.abspath(argv[1])
    xmf = os.path.join(run_dir, "snapshots.xmf")
    if not os.path.isfile(xmf):
        print(f"FAIL: {xmf} does not exist")
        return 1
    from paraview import servermanager
    version = servermanager.vtkSMProxyManager.GetParaViewSourceVersion()
    try:
        steps = expected_steps(xmf)
        if not steps:
            print(f"FAIL: {xmf} has no non-empty snapshot (ParaView cannot open it)")
            return 1
        print(f"{version}: {xmf}, {len(steps)} step(s)"
              + ("" if h5py else " (h5py missing: values not compared)"))
        # What the GUI's File > Open picks by default must work too.
        default = simple.OpenDataFile(xmf)
        if default is None:
            raise AssertionError("OpenDataFile found no reader for .xmf")
        print(f"  OpenDataFile picks {default.GetXMLName()}")
        simple.Delete(default)
        checked = [check_reader(r, xmf, steps, run_dir)
                   for r in ("XDMFReader", "Xdmf3ReaderS", "Xdmf3ReaderT")]
        if not any(checked):
            raise AssertionError("no XDMF reader available")
    except Exception as e:  # any reader failure is a check failure
        print(f"FAIL: {type(e).__name__}: {e}")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
