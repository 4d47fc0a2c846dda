#!/usr/bin/env python3
"""Open an rsph run (a folder with snapshots.xmf) in ParaView, from any working directory.

pvpython:  from rsph_paraview import open_run
           r = open_run("out/test1/rsph")     # the reader, every time step, data at the first
shell:     rsph-paraview out/test1/rsph       # the paraview GUI with the run open

ParaView 5.11 offers three readers for .xmf. Its default, Xdmf3ReaderS (also Xdmf3ReaderT),
reads every point and array but makes no cells of a Polyvertex topology without a connectivity
array, so the render view stays empty; it finds the HDF5 files by the .xmf name up to its last
'/', so a bare "snapshots.xmf" aborts it; and it gives 0 points when no time is requested
(UpdatePipeline() without an argument). The XDMF2 reader, XDMFReader, has none of these
problems: open_run uses it (on the absolute path) and updates it at the first time step.
$RSPH_PARAVIEW names the GUI binary for the launcher (default: paraview on PATH).
"""
import os
import sys

INDEX = "snapshots.xmf"
GUI_ENV = "RSPH_PARAVIEW_RUN"  # set by the launcher for the copy of this file the GUI runs


def run_index(path):
    """Absolute path of a run's snapshots.xmf, given the run folder or the .xmf itself."""
    path = os.path.abspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, INDEX)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path} does not exist (rsph writes {INDEX} into a run folder)")
    return path


def timesteps(reader):
    """The reader's time values as a list (ParaView hands back a single one bare)."""
    tv = reader.TimestepValues
    return list(tv) if hasattr(tv, "__len__") else [tv]


def open_run(path, reader="XDMFReader"):
    """The ParaView reader of run folder (or .xmf) `path`, with all time steps, updated at the
    first. reader: "XDMFReader" (XDMF2), or "Xdmf3ReaderS" / "Xdmf3ReaderT" (no cells)."""
    from paraview import simple

    xmf = run_index(path)
    name = os.path.basename(os.path.dirname(xmf)) or INDEX
    if reader == "XDMFReader":  # the XDMF2 reader takes a list of files
        r = simple.XDMFReader(registrationName=name, FileNames=[xmf])
    else:
        r = getattr(simple, reader)(registrationName=name, FileName=xmf)
    r.UpdatePipelineInformation()
    r.UpdatePipeline(timesteps(r)[0])
    scene = simple.GetAnimationScene()
    if scene is not None:
        scene.UpdateAnimationUsingDataTimeSteps()
    return r


def _show_in_gui(path):
    """Run inside the GUI (paraview --script): open the run and show it."""
    from paraview import simple

    r = open_run(path)
    view = simple.GetActiveView()
    if view is None:  # no GUI (a stand-in for it in tests): nothing to show
        print(f"rsph-paraview: {run_index(path)}: {len(timesteps(r))} time step(s), "
              f"{r.GetDataInformation().GetNumberOfPoints()} points at the first")
        return
    display = simple.Show(r, view)
    display.SetRepresentationType("Points")
    simple.ColorBy(display, ("POINTS", "Densities"))
    display.RescaleTransferFunctionToDataRange(True, False)
    simple.ResetCamera(view)
    simple.Render(view)


def launch(argv):
    """rsph-paraview RUN_DIR [paraview options]: start the GUI with this file as its script."""
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: rsph-paraview RUN_DIR [paraview options]\n"
              "Starts the paraview GUI with RUN_DIR/snapshots.xmf open (XDMF Reader).")
        return 0 if argv else 2
    try:
        xmf = run_index(argv[0])
    except FileNotFoundError as e:
        print(f"rsph-paraview: {e}", file=sys.stderr)
        return 1
    gui = os.environ.get("RSPH_PARAVIEW", "paraview")
    os.environ[GUI_ENV] = xmf
    try:
        os.execvp(gui, [gui, f"--script={os.path.realpath(__file__)}"] + argv[1:])
    except OSError as e:
        print(f"rsph-paraview: cannot start {gui}: {e} (Debian: apt-get install paraview)",
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    if os.environ.get(GUI_ENV):
        _show_in_gui(os.environ.pop(GUI_ENV))
    else:
        sys.exit(launch(sys.argv[1:]))
