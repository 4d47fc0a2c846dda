#!/usr/bin/pvpython
"""Check, with pvpython, the ways of opening an rsph run in ParaView that the README documents.

usage: check_paraview.py RUN_DIR [RUN_DIR ...]

For every RUN_DIR (a folder with snapshots.xmf and its snapshot_*.h5), each of
  OpenDataFile("/abs/RUN_DIR/snapshots.xmf")       ParaView's default reader, Xdmf3ReaderS
  OpenDataFile("RUN_DIR/snapshots.xmf")            relative, from the folder above the run
  XDMFReader(FileNames=["snapshots.xmf"])          inside the run folder
  rsph_paraview.open_run(".")                      inside the run folder, and
  rsph_paraview.open_run("RUN_DIR")                from the folder above it
must report the index's time steps and, at every one, every particle with every array equal to
what h5py reads; the XDMF2 reader and open_run must also give one vertex cell per particle (what
the render view draws). `rsph-paraview RUN_DIR`, the GUI launcher, is run with a pvpython
stand-in for the GUI ($RSPH_PARAVIEW), which must open the run the same way.
The interpreter is $RSPH_PVPYTHON (default /usr/bin/pvpython); another one re-executes itself
under it. Exit 0 on success, 1 on failure, 77 (skipped, with the reason on stdout and in
$RSPH_SKIP_NOTE if set) where pvpython is missing.
"""
import os
import stat
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import skip_note

PVPYTHON = os.environ.get("RSPH_PVPYTHON", "/usr/bin/pvpython")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HELPERS = os.path.join(ROOT, "python")


def skip(why):
    skip_note.skip("client_paraview", why)


if not os.environ.get("RSPH_IN_PVPYTHON"):  # python3 can import paraview too: test pvpython
    if not os.access(PVPYTHON, os.X_OK):
        skip(f"ParaView not installed ({PVPYTHON} not found; Debian: paraview, python3-paraview)")
    os.environ["RSPH_IN_PVPYTHON"] = "1"  # guard against an exec loop
    os.execv(PVPYTHON, [PVPYTHON, os.path.abspath(__file__)] + sys.argv[1:])
try:
    from paraview import servermanager as sm
    from paraview import simple
    from vtk.numpy_interface import dataset_adapter as dsa
    import numpy as np
except ImportError as e:
    skip(f"ParaView's Python modules not importable in {PVPYTHON} ({e})")
import h5py  # python3-h5py, installed by tests/setup.sh

sys.path.insert(0, HELPERS)  # this tree's helper, not an installed one
import rsph_paraview  # noqa: E402


def expected_steps(xmf):
    """(time, file) for every grid of the temporal collection, in file order."""
    steps = []
    for grid in ET.parse(xmf).getroot().iter("Grid"):
        if grid.get("GridType") == "Uniform":
            item = grid.find("Geometry/DataItem").text.strip()
            steps.append((float(grid.find("Time").get("Value")), item.split(":", 1)[0]))
    return steps


def check_reader(what, reader, run_dir, steps, need_cells):
    """Every time step of `reader` against the HDF5 files; returns the cell counts seen."""
    times = rsph_paraview.timesteps(reader)
    if times != [t for t, _ in steps]:
        raise AssertionError(f"{what}: time steps {times} != {[t for t, _ in steps]}")
    cells = set()
    for time, file in steps:
        reader.UpdatePipeline(time)
        data = dsa.WrapDataObject(sm.Fetch(reader))
        where = f"{what} t={time} ({file})"
        with h5py.File(os.path.join(run_dir, file), "r") as f:
            part = f["PartType0"]
            n = len(part["ParticleIDs"])
            if data.GetNumberOfPoints() != n:
                raise AssertionError(f"{where}: {data.GetNumberOfPoints()} points, file has {n}")
            arrays = [("Coordinates", np.asarray(data.Points))]
            for name in part:
                if name in ("Coordinates", "Density", "SmoothingLength", "InternalEnergy"):
                    continue  # the geometry, and GADGET's aliases of the plural datasets
                if name not in data.PointData.keys():
                    raise AssertionError(f"{where}: no point array {name}")
                arrays.append((name, np.asarray(data.PointData[name])))
            for name, got in arrays:
                want = part[name][...]
                if got.shape != want.shape or not np.array_equal(got, want):
                    raise AssertionError(f"{where}: {name} differs from the HDF5 file")
        cells.add(data.GetNumberOfCells())
        if need_cells and data.GetNumberOfCells() != n:
            raise AssertionError(f"{where}: {data.GetNumberOfCells()} cells, expected {n} "
                                 "vertices (the render view would not show every particle)")
    return times, cells


def check_path(what, cwd, make, run_dir, steps, need_cells=False):
    os.chdir(cwd)
    reader = make()
    if reader is None:
        raise AssertionError(f"{what}: no reader")
    times, cells = check_reader(what, reader, run_dir, steps, need_cells)
    cell_note = ("one vertex per particle" if need_cells else
                 "no cells: a render view shows nothing" if cells == {0} else f"cells {cells}")
    print(f"  {what} (in {cwd}): {reader.GetXMLName()}, {len(times)} step(s), every particle "
          f"and array equal to h5py, {cell_note}: ok")
    simple.Delete(reader)


def check_launcher(run_dir, steps):
    """rsph-paraview RUN_DIR from inside the run folder, with pvpython standing in for the GUI."""
    with tempfile.TemporaryDirectory() as tmp:
        gui = os.path.join(tmp, "paraview")
        with open(gui, "w") as f:  # the GUI gets --script=FILE: run FILE with pvpython instead
            f.write(f'#!/bin/sh\nexec "{PVPYTHON}" "${{1#--script=}}"\n')
        os.chmod(gui, stat.S_IRWXU)
        env = dict(os.environ, RSPH_PARAVIEW=gui)
        out = subprocess.run([os.path.join(HELPERS, "rsph-paraview"), "."], cwd=run_dir, env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with h5py.File(os.path.join(run_dir, steps[0][1]), "r") as f:
        n0 = len(f["PartType0/ParticleIDs"])
    want = (f"rsph-paraview: {os.path.join(run_dir, rsph_paraview.INDEX)}: {len(steps)} "
            f"time step(s), {n0} points at the first")
    if out.returncode != 0 or want not in out.stdout:
        raise AssertionError(f"rsph-paraview .: exit {out.returncode}, output {out.stdout!r}, "
                             f"expected {want!r}")
    print(f"  rsph-paraview . (in {run_dir}), GUI stand-in: {want}: ok")


def check_run(run_dir):
    xmf = os.path.join(run_dir, rsph_paraview.INDEX)
    if not os.path.isfile(xmf):
        raise AssertionError(f"{xmf} does not exist")
    steps = expected_steps(xmf)
    if not steps:
        raise AssertionError(f"{xmf} has no non-empty snapshot (ParaView cannot open it)")
    parent, name = os.path.split(run_dir)
    print(f"{run_dir}: {len(steps)} step(s)")
    check_path(f'OpenDataFile("{xmf}")', "/", lambda: simple.OpenDataFile(xmf), run_dir, steps)
    rel = os.path.join(name, rsph_paraview.INDEX)
    check_path(f'OpenDataFile("{rel}")', parent, lambda: simple.OpenDataFile(rel), run_dir, steps)
    check_path('XDMFReader(FileNames=["snapshots.xmf"])', run_dir,
               lambda: simple.XDMFReader(FileNames=[rsph_paraview.INDEX]), run_dir, steps,
               need_cells=True)

    def helper(path):
        r = rsph_paraview.open_run(path)
        # open_run hands the reader back already updated at the first step.
        with h5py.File(os.path.join(run_dir, steps[0][1]), "r") as f:
            n0 = len(f["PartType0/ParticleIDs"])
        if r.GetDataInformation().GetNumberOfPoints() != n0:
            raise AssertionError(f"open_run: {r.GetDataInformation().GetNumberOfPoints()} points"
                                 f" before any update, expected {n0}")
        return r
    for cwd, path in ((run_dir, "."), (parent, name)):
        check_path(f'rsph_paraview.open_run("{path}")', cwd, lambda: helper(path), run_dir, steps,
                   need_cells=True)
    check_launcher(run_dir, steps)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    version = sm.vtkSMProxyManager.GetParaViewSourceVersion()
    print(f"{version}, pvpython {PVPYTHON}, {rsph_paraview.__file__}")
    try:
        for run_dir in [os.path.realpath(d) for d in argv[1:]]:  # before any chdir
            check_run(run_dir)
    except Exception as e:  # any reader failure is a check failure
        print(f"FAIL: {type(e).__name__}: {e}")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
