"""damBreak/zhou1999TwoPhase: gauges H1, H2 and the wall pressure of the two-phase run, the
single-phase run of the same case (singlePhase/) and Zhou et al. (1999).

Time origin of the digitised experiment: the dam is released at t_raw = 3.40 s, so
t* = (t_raw - 3.40) sqrt(g/H), H = 0.6 m (tests/data/damBreak/README.md).
postProcessing/validation.dat, one line per run (twoPhase, singlePhase):
  h1RmsError, h2RmsError   RMS of (h_sph - h_exp)/H over the stable stages the paper names
                           (gauge 1: t* 3.0-5.5, gauge 2: t* 2.3-6.3), within the simulated time
  pMeanRatio               mean wall pressure (sensor-face average) over t* 3-5.5 / measured
  h1RmsErrorTo8, h2RmsErrorTo8   the same RMS over the whole record to t* = 8 (the reflected bore
                           and, with air, the water-air mixture at the wall after t* 6, which the
                           windows leave out; the gauges scan fromBottom, README "Accuracy")
and on the twoPhase line
  h1SingleTwoRms, h2SingleTwoRms   RMS difference of the two runs' gauges over t* < 5.5 (before
                           the cavity closes; the paper: "almost no difference")
  cavityClosureTStar       the closure of the air cavity (cavity function object): the first
                           sample with a closed cavity after which one is found in at least 25 %
                           of the samples over the next 0.25 in t* (an air pocket caught for one
                           sample in the splash is not the closure; the cavity under the plunging
                           tongue flickers between closed and open while the tongue is one or two
                           particles thick, which the function object does not count as closed:
                           measured at dx 0.02, 40-48 % of the samples over t* 5.3-6.0); the
                           paper: 6.12 (Fig. 9, "after the air cavity is enclosed at tau > 6.12");
                           nan if none
  cavityX, cavityY         the largest cavity's centroid at the closure [m]
  cavityVolume             its volume then [m^2 per metre]
  cavityPressure           its mean pressure over the closed samples of the next 1.0 in t* / rho g H
  cavityPersistence        the fraction of the samples over the next 1.0 in t* with a closed cavity
Plots: zhou1999TwoPhaseGauges.png (gauges, wall pressure, the cavity's volume and pressure),
zhou1999TwoPhaseSnapshots.png (the paper's instants t* = 5.5, 6.12, 6.5, 7.5, nearest written
times; water and air; the cavity's centroid at the closure).
"""
import os
import sys

import h5py
import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

H, G, RHO = 0.6, 9.81, 1000.0
TS = np.sqrt(H / G)        # 0.2473 s


zhou = sphtools.zhou1999_data()
e1t, e1 = zhou["h1"]
e2t, e2 = zhou["h2"]
ept, ep = zhou["p"]


def background_pressure(case):
    """chi of constant/phaseProperties (its .variant first): the probes record p = chi + gauge."""
    return float(sphtools.dictionary_value(case, "constant/phaseProperties.variant", "backgroundPressure")
                 or sphtools.dictionary_value(case, "constant/phaseProperties", "backgroundPressure") or 0.0)


def load(case):
    _, g = sphtools.postprocessing(case, "gauges", "height")
    _, pw = sphtools.postprocessing(case, "wallPressure", "p")
    # gauge pressure, a dry probe at 0 Pa gauge (issue 13; before 2026-12-24 the wet samples
    # kept chi = 1000 Pa, 0.17 rho g H, and dry ones counted 0)
    chi = background_pressure(case)
    p = np.mean(np.where(np.isfinite(pw[:, 1:]), pw[:, 1:] - chi, 0.0), axis=1) / (RHO * G * H)
    return {"ts": g[:, 0] / TS, "h1": g[:, 1] / H, "h2": g[:, 2] / H, "tp": pw[:, 0] / TS, "p": p}


def rms_vs(r, te, he, key, lo, hi):
    hi = min(hi, r["ts"].max())
    sel = (te >= lo) & (te <= hi)
    if not sel.any():
        return float("nan")
    return float(np.sqrt(np.mean((np.interp(te[sel], r["ts"], r[key]) - he[sel] / H) ** 2)))


def p_mean_ratio(r):
    sel = (ept >= 3.0) & (ept <= min(5.5, r["tp"].max()))
    if not sel.any():
        return float("nan")
    return float(np.mean(np.interp(ept[sel], r["tp"], r["p"])) / np.mean(ep[sel] / (RHO * G * H)))


runs = {"twoPhase": load(".")}
if os.path.isdir("singlePhase"):
    runs["singlePhase"] = load("singlePhase")

two = runs["twoPhase"]
diff = {}
if "singlePhase" in runs:
    one = runs["singlePhase"]
    tmax = min(5.5, two["ts"].max(), one["ts"].max())
    grid = np.linspace(0.0, tmax, 500)
    for key in ("h1", "h2"):
        diff[key] = float(np.sqrt(np.mean((np.interp(grid, two["ts"], two[key]) - np.interp(grid, one["ts"], one[key])) ** 2)))

CAVITY_KEYS = ("cavityClosureTStar", "cavityX", "cavityY", "cavityVolume", "cavityPressure", "cavityPersistence")


def cavity_closure(case, window=0.25, fraction=0.25, after_span=1.0):
    """The cavity function object's record and the closure (see the module's docstring)."""
    out = {k: float("nan") for k in CAVITY_KEYS}
    if not os.path.isdir(os.path.join(case, "postProcessing", "cavity")):
        return None, out
    names, c = sphtools.postprocessing(case, "cavity", "cavity.dat")
    cav = {"ts": c[:, 0] / TS, "n": c[:, 1], "volume": c[:, 2], "v1": c[:, names.index("volume_1")],
           # gauge pressure (the record is chi + gauge)
           "p1": c[:, names.index("p_1")] - background_pressure(case), "x1": c[:, names.index("x_1")],
           "y1": c[:, names.index("y_1")]}
    closed = cav["n"] > 0
    for i in np.nonzero(closed)[0]:
        sel = (cav["ts"] >= cav["ts"][i]) & (cav["ts"] <= cav["ts"][i] + window)
        if cav["ts"][-1] - cav["ts"][i] >= window and closed[sel].mean() >= fraction:
            after = (cav["ts"] >= cav["ts"][i]) & (cav["ts"] <= cav["ts"][i] + after_span)
            out.update(cavityClosureTStar=float(cav["ts"][i]), cavityX=float(cav["x1"][i]),
                       cavityY=float(cav["y1"][i]), cavityVolume=float(cav["v1"][i]),
                       cavityPressure=float(np.nanmean(cav["p1"][after & closed])) / (RHO * G * H),
                       cavityPersistence=float(closed[after].mean()))
            break
    return cav, out


cav, closure = cavity_closure(".")

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(4, 1, figsize=(9, 13), sharex=True)
style = {"twoPhase": ("r-", "two phases"), "singlePhase": ("b-", "single phase")}
for name, r in runs.items():
    st, label = style[name]
    ax[0].plot(r["ts"], r["h1"], st, lw=1, label=label)
    ax[1].plot(r["ts"], r["h2"], st, lw=1, label=label)
    win = max(1, int(round(0.01 / TS / max(np.median(np.diff(r["tp"])), 1e-9))))
    ax[2].plot(r["tp"], np.convolve(r["p"], np.ones(win) / win, mode="same"), st, lw=1, label=label + " (0.01 s mean)")
ax[0].plot(e1t, e1 / H, "k.", ms=3, label="Zhou et al. (1999)")
ax[1].plot(e2t, e2 / H, "k.", ms=3)
ax[2].plot(ept, ep / (RHO * G * H), "k.", ms=3, label="Zhou et al. (1999)")
ax[0].set_ylabel("H1: h / H")
ax[1].set_ylabel("H2: h / H")
ax[2].set_ylabel(r"$p / \rho g H$")
if diff:
    ax[0].set_title(f"gauge 1 (x = 2.725 m); single vs two phases, t* < 5.5: RMS {diff['h1']:.3f} H")
    ax[1].set_title(f"gauge 2 (x = 2.228 m); single vs two phases, t* < 5.5: RMS {diff['h2']:.3f} H")
ax[2].set_title("right wall, sensor 0.115-0.205 m (face average)")
ax[2].set_ylim(-1.0, 2.5)
ax[3].set_xlabel(r"$t\sqrt{g/H}$")
ax[3].axvline(6.12, color="0.5", lw=1, ls="--", label="the paper's closure, t* = 6.12")
if cav is not None and cav["n"].any():
    ax[3].plot(cav["ts"], cav["volume"] * 1e4, "k-", lw=1, label="closed cavities: total volume [cm^2]")
    a3 = ax[3].twinx()
    a3.plot(cav["ts"], cav["p1"] / (RHO * G * H), "r-", lw=0.8)
    a3.set_ylabel(r"largest cavity: mean $p / \rho g H$", color="r")
    ax[3].set_title(f"closed air cavity: closes at t* = {closure['cavityClosureTStar']:.2f} "
                    f"at ({closure['cavityX']:.2f}, {closure['cavityY']:.2f}) m (the paper: t* = 6.12)")
else:
    ax[3].set_title("closed air cavity: none (single phase, or not closed)")
ax[3].set_ylabel("volume [cm^2]")
for a in ax:
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
    a.set_xlim(0, 8)
fig.tight_layout()
fig.savefig("zhou1999TwoPhaseGauges.png", dpi=120)

times = sorted((float(d), d) for d in os.listdir(".") if os.path.isfile(os.path.join(d, "particles.h5")))
fig, ax = plt.subplots(2, 2, figsize=(12, 7))
for a, tstar in zip(ax.flat, (5.5, 6.12, 6.5, 7.5)):
    tv, name = min(times, key=lambda x: abs(x[0] - tstar * TS))
    f = h5py.File(os.path.join(name, "particles.h5"), "r")
    kind, phase = f["particles/kind"][:], f["particles/phase"][:]
    x, y = f["particles/x"][:], f["particles/y"][:]
    water, air = (kind == 0) & (phase == 0), (kind == 0) & (phase == 1)
    a.scatter(x[air], y[air], s=0.5, c="0.8")
    a.scatter(x[water], y[water], s=1, c="tab:blue")
    if np.isfinite(closure["cavityX"]) and tv / TS >= closure["cavityClosureTStar"]:
        a.plot([closure["cavityX"]], [closure["cavityY"]], "rx", ms=8, label="cavity at its closure")
        a.legend(fontsize=7, loc="upper left")
    a.set_title(f"t sqrt(g/H) = {tv / TS:.2f} (paper: {tstar})")
    a.set_aspect("equal")
    a.set_xlim(0, 3.22)
    a.set_ylim(0, 1.2)
fig.tight_layout()
fig.savefig("zhou1999TwoPhaseSnapshots.png", dpi=110)

dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           or sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))
rows = []
for name, r in runs.items():
    run = sphtools.run_summary("." if name == "twoPhase" else name)
    row = {"case": "damBreak/zhou1999TwoPhase/" + name, "dx": dx, "particles": run["particles"],
           "steps": run["steps"], "wallTime": run["wallTime"],
           "particleStepsPerSecond": run["particleStepsPerSecond"], "threads": run["threads"], "guardShare": run["guardShare"],
           "h1RmsError": rms_vs(r, e1t, e1, "h1", 3.0, 5.5), "h2RmsError": rms_vs(r, e2t, e2, "h2", 2.3, 6.3),
           "pMeanRatio": p_mean_ratio(r), "tStarMax": float(r["ts"].max()),
           "h1RmsErrorTo8": rms_vs(r, e1t, e1, "h1", 0.0, 8.0), "h2RmsErrorTo8": rms_vs(r, e2t, e2, "h2", 0.0, 8.0),
           "h1SingleTwoRms": diff.get("h1", float("nan")) if name == "twoPhase" else float("nan"),
           "h2SingleTwoRms": diff.get("h2", float("nan")) if name == "twoPhase" else float("nan")}
    row.update({k: (closure[k] if name == "twoPhase" else float("nan")) for k in CAVITY_KEYS})
    rows.append(row)
sphtools.write_validation_rows(".", rows)
print("wrote zhou1999TwoPhaseGauges.png, zhou1999TwoPhaseSnapshots.png and postProcessing/validation.dat")
