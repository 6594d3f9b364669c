"""sloshing/faltinsen2000: the wave gauge (0.05 m from the left wall, tank frame) of every
variant against the linear forced-surge theory and against each other.

Variants (the directories that exist): this case (pressureInterpolation), dynamic/ (the
standard dynamic boundary, same dx), and the convergence pair at the second resolution
(Allrun -convergence: fine/, fineDynamic/; -paper: coarse/, coarseDynamic/).
The elevation is the gauge's tank-frame y minus the still-water depth 0.6 m; the linear
theory (sphtools.linear_surge_elevation: 25 odd modes, fluid at rest at t = 0, no damping)
uses the amplitude, period and function of constant/motionProperties.

postProcessing/validation.dat, one line per variant (this case first):
  corrLinear        correlation of the gauge elevation with linear theory over the first
                    4 forcing periods (or the simulated time, if shorter)
  rmsLinear         RMS of (SPH - linear) over the same window [m]
  rmsLinearRel      rmsLinear / the largest |linear elevation| there
  maxElevation      largest SPH elevation over the whole run [m]
  maxElevation4T    largest SPH elevation in the window, and maxLinear4T the linear one [m]
  minElevation4T    lowest SPH elevation in the window [m] (linear: minLinear4T)
  guardCorrections  particle corrections of the wall-penetration guard over the run
plus case, boundary, dx, particles, steps, wall time, particle-steps/s and threads of the
run (log.twoPhaseSph). Plots: faltinsen2000Gauge.png (the paper's Fig. 3 layout: (a) the
standard dynamic boundary, (b) the improved boundary, each with its resolutions and the
linear theory), faltinsen2000Snapshot.png (pressure at the written time nearest the highest
gauge elevation, tank frame, both boundaries at this case's dx; the paper's Fig. 4).
"""
import os
import re
import sys

import h5py
import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

L, H_TANK, DEPTH, X_GAUGE, G = 1.73, 1.05, 0.6, 0.05, 9.81
CANDIDATES = (".", "dynamic", "fine", "fineDynamic", "coarse", "coarseDynamic")


def read_text(case, relpath):
    """A dictionary and its .variant (later entries win), comments removed."""
    text = ""
    for p in (relpath, relpath + ".variant"):
        full = os.path.join(case, p)
        if os.path.exists(full):
            with open(full) as f:
                text += "\n" + f.read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def last(pattern, text, default=None):
    m = re.findall(pattern, text)
    return m[-1] if m else default


def case_settings(case):
    schemes = read_text(case, "system/sphSchemes")
    motion = read_text(case, "constant/motionProperties")
    dx = float(last(r"(?m)^\s*particleSpacing\s+([^;\s]+)\s*;", schemes))
    boundary = last(r"boundary\s*\{[^}]*?\btype\s+(\w+)\s*;", schemes, "pressureInterpolation")
    amplitude = float(last(r"\bamplitude\s+([^;\s]+)\s*;", motion))
    period = last(r"\bperiod\s+([^;\s]+)\s*;", motion)
    omega = last(r"\bomega\s+([^;\s]+)\s*;", motion)
    omega = 2 * np.pi / float(period) if period is not None else float(omega)
    function = last(r"\bfunction\s+(\w+)\s*;", motion, "sin")
    return {"dx": dx, "boundary": boundary, "A": amplitude, "omega": omega, "function": function}


def gauge(case):
    _, d = sphtools.postprocessing(case, "gauge", "height")
    return d[:, 0], d[:, 1] - DEPTH


variants = []
for c in CANDIDATES:
    if os.path.isdir(os.path.join(c, "postProcessing", "gauge")):
        s = case_settings(c)
        s["case"] = c
        s["t"], s["zeta"] = gauge(c)
        variants.append(s)
if not variants or variants[0]["case"] != ".":
    sys.exit("plot.py: no gauge output in this case; run ./Allrun first")

main = variants[0]
A, omega, function = main["A"], main["omega"], main["function"]
T = 2 * np.pi / omega
for v in variants[1:]:
    if (v["A"], v["omega"], v["function"]) != (A, omega, function):
        sys.exit(f"plot.py: {v['case']} has another motion than this case")

rows = []
for v in variants:
    t, z = v["t"], v["zeta"]
    lin = sphtools.linear_surge_elevation(X_GAUGE, t, L, DEPTH, A, omega, function, G)
    w = t <= min(4 * T, t.max()) + 1e-9
    rms = float(np.sqrt(np.nanmean((z[w] - lin[w]) ** 2)))
    run = sphtools.run_summary(v["case"])
    guard = sphtools.guard_corrections(v["case"])
    rows.append({
        "case": "sloshing/faltinsen2000" + ("" if v["case"] == "." else "/" + v["case"]),
        "boundary": v["boundary"], "dx": v["dx"], "particles": run["particles"], "steps": run["steps"],
        "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
        "threads": run["threads"], "guardShare": run["guardShare"], "amplitude": A, "period": T, "tEnd": float(t.max()),
        "corrLinear": sphtools.correlation(z[w], lin[w]), "rmsLinear": rms,
        "rmsLinearRel": rms / float(np.abs(lin[w]).max()),
        "maxElevation": float(np.nanmax(z)), "maxElevation4T": float(np.nanmax(z[w])),
        "maxLinear4T": float(lin[w].max()), "minElevation4T": float(np.nanmin(z[w])),
        "minLinear4T": float(lin[w].min()),
        "guardCorrections": guard if guard is not None else float("nan"),
    })
    v["row"] = rows[-1]

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
tl = np.linspace(0.0, max(v["t"].max() for v in variants), 4000)
lin = sphtools.linear_surge_elevation(X_GAUGE, tl, L, DEPTH, A, omega, function, G)
for a, bt, title in ((ax[0], "dynamic", "(a) standard dynamic boundary"),
                     (ax[1], "pressureInterpolation", "(b) improved boundary (pressure interpolation, eq. 15)")):
    a.plot(tl, lin, "k--", lw=1, label="linear theory (25 modes, no damping)")
    for v, style in zip([v for v in variants if v["boundary"] == bt], ("b-", "r-")):
        r = v["row"]
        a.plot(v["t"], v["zeta"], style, lw=1,
               label=f"dx = {v['dx']:g} m: corr. {r['corrLinear']:.3f}, RMS {1000 * r['rmsLinear']:.1f} mm (first 4 T)")
    a.axvline(4 * T, color="0.6", lw=0.8, ls=":")
    a.set_ylabel(r"$\zeta$ at x = 0.05 m [m]")
    a.set_title(title, fontsize=10)
    a.grid(alpha=0.3)
    a.legend(fontsize=8, loc="upper left")
ax[1].set_xlabel("t [s]")
fig.suptitle(f"sloshing/faltinsen2000: surge X = {A:g} {function}(2 pi t / {T:g} s), gauge 0.05 m from the left wall")
fig.tight_layout()
fig.savefig("faltinsen2000Gauge.png", dpi=120)

# snapshot at the written time nearest the highest gauge elevation of this case (tank frame)
to_tank = sphtools.surge_to_tank_frame(A, omega, function)
t_peak = float(main["t"][np.nanargmax(main["zeta"])])
snaps = [v for v in variants if v["dx"] == main["dx"]]
fig, ax = plt.subplots(len(snaps), 1, figsize=(9, 3.6 * len(snaps)), squeeze=False)
for a, v in zip(ax[:, 0], snaps):
    times = sphtools.saved_times(v["case"])
    tv, name = min(times, key=lambda x: abs(x[0] - t_peak))
    with h5py.File(os.path.join(v["case"], name, "particles.h5"), "r") as f:
        x, y, p, kind = (f["particles/" + k][:] for k in ("x", "y", "p", "kind"))
        tv = float(f.attrs["time"])
    xt, yt = to_tank(x, y, tv)
    fl = kind == 0
    sc = a.scatter(xt[fl], yt[fl], c=p[fl], s=0.5, cmap="jet", vmin=0, vmax=1000 * G * DEPTH * 1.3)
    a.plot(xt[~fl], yt[~fl], ".", color="0.5", ms=0.5)
    a.set_aspect("equal")
    a.set_xlim(-0.05, L + 0.05)
    a.set_ylim(-0.05, H_TANK + 0.05)
    a.set_title(f"{v['boundary']}, dx = {v['dx']:g} m, t = {tv:g} s (tank frame)", fontsize=10)
    fig.colorbar(sc, ax=a, label="p [Pa]")
fig.tight_layout()
fig.savefig("faltinsen2000Snapshot.png", dpi=110)

path = sphtools.write_validation_rows(".", rows)
print("wrote faltinsen2000Gauge.png, faltinsen2000Snapshot.png and", path)
