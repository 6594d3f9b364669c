"""sphView.py: open a twoPhaseSph case in ParaView, ready to look at.

Loads the case's VTK series (VTK/fluid.vtu.series, VTK/walls.vtu.series and every interface
line series VTK/<name>.vtp.series), shows the particles as Point Gaussians with the radius
dx/2 (dx: particleSpacing of system/sphSchemes, its .variant first), the fluid coloured by
pressure with a colour bar, the walls grey, the interface lines black, in a 2D view fitted to
the tank; optionally writes a screenshot and a ParaView state file.

Usage
    pvbatch  $SPH_PROJECT_DIR/etc/paraview/sphView.py [-case DIR] [-time T | -latestTime]
             [-colorBy FIELD] [-png FILE] [-saveState FILE.pvsm] [-size W H]
    pvpython ...                       (the same; interactive afterwards with -i)
    paraview --script=$SPH_PROJECT_DIR/etc/paraview/sphView.py   (in the GUI; the case is
                                       $SPH_CASE or the current directory)

    -case DIR      the case directory (default: $SPH_CASE, else .)
    -time T        show the series at time T [s] (default: the first time; -latestTime: the last)
    -colorBy FIELD point array to colour the fluid by (default pressure; density, velocity,
                   phase, ...)
    -png FILE      write a screenshot (relative to the case)
    -saveState FILE  write a ParaView state file (open it with paraview --state=FILE;
                   not -state, which pvbatch takes as a state to load)
    -size W H      screenshot size in pixels (default 1200 700)

Without a display (a server, CI) run it as  xvfb-run -a pvbatch sphView.py ...: Debian's
pvbatch aborts with --force-offscreen-rendering and without an X server (Debian 12,
ParaView 5.11). Exit status: 0 done, 1 no VTK series in the case, 2 bad command line.
"""
import argparse
import os
import re
import sys

from paraview import simple as pv


def particle_spacing(case):
    """particleSpacing of system/sphSchemes (its .variant is included last, so it wins)."""
    for name in ("system/sphSchemes.variant", "system/sphSchemes"):
        path = os.path.join(case, name)
        if not os.path.isfile(path):
            continue
        text = re.sub(r"//.*", "", open(path).read())
        m = re.findall(r"(?:^|[;\s])particleSpacing\s+([-+0-9.eE]+)\s*;", text)
        if m:
            return float(m[-1])
    return None


def main(argv):
    p = argparse.ArgumentParser(prog="sphView.py", description=__doc__.split("\n\n")[0],
                                prefix_chars="-")
    # ParaView 5.11's pvbatch/pvpython hand the script its options with two dashes
    # (-case becomes --case): both forms are accepted
    p.add_argument("-case", "--case", default=os.environ.get("SPH_CASE", "."))
    p.add_argument("-time", "--time", type=float)
    p.add_argument("-latestTime", "--latestTime", action="store_true")
    p.add_argument("-colorBy", "--colorBy", default="pressure")
    p.add_argument("-png", "--png")
    p.add_argument("-saveState", "--saveState", dest="state")
    p.add_argument("-size", "--size", nargs=2, type=int, default=[1200, 700])
    a = p.parse_args(argv)

    case = os.path.abspath(a.case)
    vtk = os.path.join(case, "VTK")
    fluid = os.path.join(vtk, "fluid.vtu.series")
    if not os.path.isfile(fluid):
        print(f"sphView.py: {fluid}: no such file (run twoPhaseSph with writeVTK yes, or sphToVTK)",
              file=sys.stderr)
        return 1
    dx = particle_spacing(case)
    radius = 0.5 * dx if dx else None

    view = pv.GetActiveViewOrCreate("RenderView")
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    view.ViewSize = list(a.size)

    def points(series, name):
        r = pv.OpenDataFile(series)
        pv.RenameSource(name, r)
        d = pv.Show(r, view)
        d.SetRepresentationType("Point Gaussian")
        if radius:
            d.GaussianRadius = radius
        d.ShaderPreset = "Plain circle"
        return r, d

    reader, disp = points(fluid, "fluid")
    pv.ColorBy(disp, ("POINTS", a.colorBy))
    disp.RescaleTransferFunctionToDataRange(True, False)
    disp.SetScalarBarVisibility(view, True)

    walls = os.path.join(vtk, "walls.vtu.series")
    if os.path.isfile(walls):
        _, wd = points(walls, "walls")
        wd.ColorArrayName = ["POINTS", ""]
        wd.AmbientColor = wd.DiffuseColor = [0.55, 0.55, 0.55]

    lines = sorted(f for f in os.listdir(vtk) if f.endswith(".vtp.series"))
    for f in lines:
        r = pv.OpenDataFile(os.path.join(vtk, f))
        pv.RenameSource(f[:-len(".vtp.series")], r)
        d = pv.Show(r, view)
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = [0.0, 0.0, 0.0]
        d.LineWidth = 2.0

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
    if a.latestTime and times:
        scene.AnimationTime = times[-1]
    elif a.time is not None:
        scene.AnimationTime = a.time
    view.ResetCamera()
    pv.Render(view)
    shown = scene.AnimationTime
    print(f"sphView.py: {case}: fluid{', walls' if os.path.isfile(walls) else ''}"
          f"{''.join(', ' + f[:-len('.vtp.series')] for f in lines)}; {len(times)} times, shown t = {shown:g} s; "
          f"Point Gaussian radius {radius if radius else 'ParaView default (no particleSpacing found)'}; "
          f"coloured by {a.colorBy}")
    if a.png:
        png = os.path.join(case, a.png)
        pv.SaveScreenshot(png, view, ImageResolution=list(a.size))
        print(f"sphView.py: wrote {png}")
    if a.state:
        state = os.path.join(case, a.state)
        pv.SaveState(state)
        print(f"sphView.py: wrote {state} (paraview --state={state})")
    return 0


if __name__ == "__main__":
    # sys.exit inside pvbatch (ParaView 5.11) crashes its teardown with SIGSEGV (exit 139
    # after the work is done): success returns normally; a failure leaves with os._exit
    try:
        status = main(sys.argv[1:])
    except SystemExit as e:          # argparse: -help (0) or a bad command line (2)
        status = e.code if isinstance(e.code, int) else 2
    if status:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(status)
