"""wedgeEntry/zhao1996: the falling wedge with air (this case) and without (singlePhase/), and
the constant-speed entry (constantVelocity/), against the early-stage theories of von Karman
and Wagner (shared/reference/README.md, "Wedge entry"; sphtools.wedge_entry_theory).

Plots
  zhao1996Wedge.png           falling velocity, single vs two phases (the paper's Fig. 13),
                              with the free-fall von Karman and Wagner curves up to their chine
                              wetting; vertical force per unit length (Fig. 18) of the three
                              runs with the constant-speed (and free-fall) von Karman and Wagner
                              lines; closed-cavity volume and pressure (Fig. 17) if one formed
  zhao1996WedgeSnapshots.png  particles coloured by pressure, single phase (top) and two
                              phases (bottom, air grey) at four written times
postProcessing/validation.dat, one line per run (twoPhase, singlePhase, constantVelocity):
  dx particles steps wallTime particleStepsPerSecond threads tEnd  (the run)
  vEnd            the wedge's downward speed at the end [m/s]
  vSingleTwoRms   RMS difference of the single- and two-phase falling speeds over the
                  common time [m/s] (twoPhase line; the paper, Fig. 13: "almost no
                  difference" before the cavity closes)
  vSingleTwoMax   the largest difference [m/s] (twoPhase line)
  forceRatio      F / (rho V^3 t) averaged over the early stage, t = 2 ms to 0.9 x Wagner's
                  chine wetting (constant speed: between von Karman 9.42 and Wagner 23.25
                  for 30 deg; free fall: with the wedge's speed V(t) at each sample)
  vWagnerWetRatio the free-fall speed at Wagner's chine wetting time over Wagner's free-fall
                  speed then (free-fall lines; Wagner's force is an upper bound, so >= 1)
  guardCorrections  particle corrections of the wall-penetration guard (log.twoPhaseSph)
  deepestInside   the deepest fluid particle inside the wedge over the written times [dx]
  cavityVolumeMax the largest closed-cavity volume [m^2/m] (twoPhase line; 0: none closed)
"""
import os
import sys

import h5py
import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

RHO, V0, BETA, BREADTH, MASS, G = 1000.0, 6.15, 30.0, 0.5, 241.0, 9.81
WAGNER = np.pi ** 3 / (4 * np.tan(np.radians(BETA)) ** 2)   # 23.25
KARMAN = np.pi / np.tan(np.radians(BETA)) ** 2              # 9.42

CASES = {"twoPhase": ".", "singlePhase": "singlePhase", "constantVelocity": "constantVelocity"}
runs = {}
for name, case in CASES.items():
    if not os.path.isfile(os.path.join(case, "log.twoPhaseSph")):
        continue
    _, f = sphtools.postprocessing(case, "wedge", "forces.dat")
    _, s = sphtools.postprocessing(case, "wedge", "bodyState.dat")
    runs[name] = {"case": case, "tf": f[:, 0], "F": f[:, 2], "ts": s[:, 0], "V": -s[:, 5], "y": s[:, 2]}
if "twoPhase" not in runs:
    sys.exit("plot.py: no two-phase run in this directory")

dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           if os.path.exists("system/sphSchemes.variant") else
           sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))
tEnd = max(r["ts"].max() for r in runs.values())
tt = np.linspace(0.0, tEnd, 2001)
theory = {(th, m): sphtools.wedge_entry_theory(tt, V0, BETA, BREADTH, RHO, MASS if m == "free" else None, G, th)
          for th in ("wagner", "vonKarman") for m in ("free", "constant")}
tWetConst = theory[("wagner", "constant")]["tWet"]
tWetFree = theory[("wagner", "free")]["tWet"]


def force_ratio(r, free):
    """Mean F / (rho V^3 t) over 2 ms < t < 0.9 x Wagner's chine wetting (V(t) for free fall)."""
    hi = 0.9 * (tWetFree if free else tWetConst)
    sel = (r["tf"] > 0.002) & (r["tf"] < hi)
    if not sel.any():
        return float("nan")
    V = np.interp(r["tf"][sel], r["ts"], r["V"]) if free else V0
    return float(np.mean(r["F"][sel] / (RHO * V ** 3 * r["tf"][sel])))


diff = {}
if "singlePhase" in runs:
    one, two = runs["singlePhase"], runs["twoPhase"]
    tc = min(one["ts"].max(), two["ts"].max())
    grid = np.linspace(0.0, tc, 1000)
    d = np.interp(grid, two["ts"], two["V"]) - np.interp(grid, one["ts"], one["V"])
    diff = {"rms": float(np.sqrt(np.mean(d ** 2))), "max": float(np.abs(d).max()), "tEnd": float(tc)}

# closed cavities (two phases)
cav = None
if os.path.isdir(os.path.join("postProcessing", "cavity")):
    names, c = sphtools.postprocessing(".", "cavity", "cavity.dat")
    cav = {"t": c[:, 0], "n": c[:, 1], "volume": c[:, 2], "p1": c[:, names.index("p_1")] if "p_1" in names else None}

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(3, 1, figsize=(9, 11))
ms = 1e3
style = {"twoPhase": ("r-", "free fall, two phases"), "singlePhase": ("b-", "free fall, single phase"),
         "constantVelocity": ("k-", "constant 6.15 m/s, single phase")}
for name in ("singlePhase", "twoPhase"):
    if name in runs:
        st, label = style[name]
        ax[0].plot(ms * runs[name]["ts"], runs[name]["V"], st, lw=1.2, label=label)
ax[0].plot(ms * tt, theory[("wagner", "free")]["V"], "g--", lw=1, label="Wagner, free fall (to chine wetting)")
ax[0].plot(ms * tt, theory[("vonKarman", "free")]["V"], "m--", lw=1, label="von Karman, free fall")
ax[0].set_ylabel("downward speed V [m/s]")
title = "falling wedge, 241 kg/m, from 6.15 m/s (the paper's Fig. 13)"
if diff:
    title += f"\nsingle vs two phases to {ms * diff['tEnd']:.0f} ms: RMS {diff['rms']:.3f} m/s, max {diff['max']:.3f} m/s"
ax[0].set_title(title, fontsize=10)

for name, r in runs.items():
    st, label = style[name]
    ax[1].plot(ms * r["tf"], r["F"] / 1e3, st, lw=0.8, label=label)
ax[1].plot(ms * tt, theory[("wagner", "constant")]["F"] / 1e3, "g-", lw=1.5, alpha=0.6,
           label=f"Wagner, 6.15 m/s: F = {WAGNER:.2f} rho V^3 t")
ax[1].plot(ms * tt, theory[("vonKarman", "constant")]["F"] / 1e3, "m-", lw=1.5, alpha=0.6,
           label=f"von Karman, 6.15 m/s: F = {KARMAN:.2f} rho V^3 t")
ax[1].plot(ms * tt, theory[("wagner", "free")]["F"] / 1e3, "g--", lw=1, label="Wagner, free fall")
ax[1].plot(ms * tt, theory[("vonKarman", "free")]["F"] / 1e3, "m--", lw=1, label="von Karman, free fall")
ax[1].set_ylabel("vertical force on the wedge [kN/m]")
ax[1].set_title("fluid force per unit length (the paper's Fig. 18)", fontsize=10)
top = np.nanmax(theory[("wagner", "constant")]["F"]) / 1e3
ax[1].set_ylim(-0.2 * top, 1.6 * top)

if cav is not None and np.nanmax(cav["volume"]) > 0:
    ax[2].plot(ms * cav["t"], cav["volume"], "k-", lw=1, label="closed cavities: total volume")
    ax[2].set_ylabel("volume [m^2/m]")
    if cav["p1"] is not None:
        a2 = ax[2].twinx()
        a2.plot(ms * cav["t"], cav["p1"], "r-", lw=1)
        a2.set_ylabel("largest cavity: mean pressure [Pa]", color="r")
    ax[2].set_title("closed air cavity (the paper's Fig. 17: closure at 552 ms)", fontsize=10)
else:
    ax[2].text(0.5, 0.5, f"no closed air cavity up to t = {ms * tEnd:.0f} ms\n(the paper's closes at t = 552 ms)",
               ha="center", va="center", transform=ax[2].transAxes)
    ax[2].set_title("closed air cavity (the paper's Fig. 17)", fontsize=10)
    ax[2].set_xlim(0, ms * tEnd)
    ax[2].set_yticks([])
for a in ax:
    a.set_xlabel("t [ms] after the apex touches the water")
    a.grid(alpha=0.3)
    if a.get_legend_handles_labels()[0]:
        a.legend(fontsize=7, loc="best")
fig.tight_layout()
fig.savefig("zhao1996Wedge.png", dpi=120)

# snapshots: four written times, single phase on top, two phases below
times = sphtools.saved_times(".")
pick = [times[int(round(i))] for i in np.linspace(len(times) / 4, len(times) - 1, 4)] if len(times) >= 4 else times
rows = [n for n in ("singlePhase", "twoPhase") if n in runs]
fig, ax = plt.subplots(len(rows), len(pick), figsize=(4 * len(pick), 3.6 * len(rows)), squeeze=False,
                       constrained_layout=True)
depth = float(runs["twoPhase"]["y"][0] - runs["twoPhase"]["y"].min())    # penetration at the end
span = max(0.5, 0.3 + 1.5 * depth)
for i, name in enumerate(rows):
    case = runs[name]["case"]
    for j, (tv, d) in enumerate(pick):
        a = ax[i, j]
        path = os.path.join(case, d, "particles.h5")
        if not os.path.isfile(path):
            a.set_visible(False)
            continue
        with h5py.File(path, "r") as f:
            kind, phase = f["particles/kind"][:], f["particles/phase"][:]
            x, y, p = f["particles/x"][:], f["particles/y"][:], f["particles/p"][:]
        water, air, body = (kind == 0) & (phase == 0), (kind == 0) & (phase == 1), kind == 2
        ps = 4.0 * (0.5 / span) ** 2      # marker size ~ dx on the page
        a.scatter(x[air], y[air], s=ps, c="0.75", lw=0)
        sc = a.scatter(x[water], y[water], s=ps, c=p[water] / 1e3, cmap="viridis", vmin=0, vmax=60, lw=0)
        a.scatter(x[body], y[body], s=ps, c="r", lw=0)
        a.set_xlim(-span, span)
        a.set_ylim(-1.1 * span, 0.7 * span)
        a.set_aspect("equal")
        a.set_title(f"{'two phases' if name == 'twoPhase' else 'single phase'}, t = {ms * tv:.1f} ms", fontsize=9)
fig.colorbar(sc, ax=ax, shrink=0.6, label="water pressure [kPa]")
fig.savefig("zhao1996WedgeSnapshots.png", dpi=110)

rows = []
for name, r in runs.items():
    run = sphtools.run_summary(r["case"])
    free = name != "constantVelocity"
    inside = sphtools.fluid_inside_body(r["case"], "wedge",
                                        lambda x, y, th: sphtools.wedge_corners(x, y, th, BREADTH, BETA))
    row = {"case": "wedgeEntry/zhao1996/" + name, "dx": dx, "particles": run["particles"], "steps": run["steps"],
           "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
           "threads": run["threads"], "guardShare": run["guardShare"], "tEnd": float(r["ts"].max()), "vEnd": float(r["V"][-1]),
           "vSingleTwoRms": diff.get("rms", float("nan")) if name == "twoPhase" else float("nan"),
           "vSingleTwoMax": diff.get("max", float("nan")) if name == "twoPhase" else float("nan"),
           "forceRatio": force_ratio(r, free),
           "vWagnerWetRatio": (float(np.interp(tWetFree, r["ts"], r["V"])) / theory[("wagner", "free")]["VWet"]
                               if free and r["ts"].max() >= tWetFree else float("nan")),
           "guardCorrections": sphtools.guard_corrections(r["case"]) or 0,
           "deepestInside": inside["deepest"] / dx,
           "cavityVolumeMax": (float(np.nanmax(cav["volume"])) if cav is not None else float("nan"))
           if name == "twoPhase" else float("nan")}
    rows.append(row)
sphtools.write_validation_rows(".", rows)
print("wrote zhao1996Wedge.png, zhao1996WedgeSnapshots.png and postProcessing/validation.dat")
