"""sloshing/chen2013Roll: sensor pressure of the rolled tank, raw and Chebyshev-filtered.

Runs read (those that exist): this case (omega 3.09, pressureInterpolation), dynamic/,
omega0.95/, omega0.95/dynamic/. The roll is read from each run's constant/motionProperties
(and its .variant), the sensor is the wall probe of postProcessing/wallPressure, the filtered
pressure the output of chebyshevFilter (Allrun: -passband 10 -stopband 20 -ripple 1, zero phase).
Reference: the quasi-static hydrostatic pressure at the sensor, tank tilted by theta(t), water
at rest in it (free surface horizontal through the tank-frame point (0.5, 0.3)):
    p_qs = rho g (0.3 cos theta - (0.2 cos theta - 0.5 sin theta)).
There are no measured data in the repository (the paper's Fig. 7 is not digitised).

One line per run in postProcessing/validation.dat (the first: this case):
  qsAmplitude           half the range of p_qs [Pa]
  pAmplitude            half the range of the filtered pressure after the first roll period [Pa]
  pAmplitudeRatio       pAmplitude / qsAmplitude (about 1 for omega 0.95; the sloshing response
                        for omega 3.09)
  pRmsErrorQs           RMS of (filtered - p_qs) after the first roll period / p0, p0 = rho g
                        (0.3 - 0.2) = 981 Pa the sensor's pressure at rest (omega 0.95: the
                        error against the quasi-static answer; omega 3.09: the dynamic part)
  pRmsDiffBoundaries    RMS of (filtered pressureInterpolation - filtered dynamic) after the
                        first roll period / p0, the same for both runs of a frequency
  noiseRms              RMS of (raw - filtered) / p0: the noise the filter removes
  guardCorrections      wall-penetration guard interventions (log.twoPhaseSph)
  outsideTank           fluid particle-times outside the tank (every saved time, tank frame)
Plots: chen2013RollPressure.png, chen2013RollSnapshots.png (this case, last roll period).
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

RHO, G, DEPTH = 1000.0, 9.81, 0.3
SENSOR = (0.0, 0.2)                       # tank frame: left wall, 0.2 m above the corner
P0 = RHO * G * (DEPTH - SENSOR[1])        # 981 Pa
RUNS = (("3.09", "pressureInterpolation", "."), ("3.09", "dynamic", "dynamic"),
        ("0.95", "pressureInterpolation", "omega0.95"), ("0.95", "dynamic", os.path.join("omega0.95", "dynamic")))


def entry(case, key, default=None):
    """motion/<key> or a top-level key, the .variant (written by Allrun) first."""
    for rel in ("constant/motionProperties.variant", "constant/motionProperties"):
        path = os.path.join(case, rel)
        if os.path.exists(path):
            with open(path) as f:
                text = f.read()
            text = "\n".join(line.split("//")[0] for line in text.splitlines())
            m = re.search(r"\b" + re.escape(key) + r"\s+([^;]+);", text)
            if m:
                return float(m.group(1))
    return default


def scheme(case, key):
    return (sphtools.dictionary_value(case, "system/sphSchemes.variant", key)
            if os.path.exists(os.path.join(case, "system", "sphSchemes.variant")) else None) \
        or sphtools.dictionary_value(case, "system/sphSchemes", key)


def load(case):
    theta0, omega = entry(case, "amplitude"), entry(case, "omega")
    ramp = entry(case, "rampTime", 0.0)
    _, raw = sphtools.postprocessing(case, "wallPressure", "p")
    _, filt = sphtools.read_probe_file(os.path.join(case, "postProcessing", "wallPressure", "0", "p.filtered"))
    t, p = raw[:, 0], raw[:, 1]
    tf, pf = filt[:, 0], filt[:, 1]
    run = sphtools.run_summary(case)
    inside = sphtools.particles_inside_tank(case, sphtools.roll_to_tank_frame((0.5, 0.0), theta0, omega, ramp),
                                            0.0, 1.0, 0.0, 1.0)
    return {"t": t, "p": p, "tf": tf, "pf": pf, "theta0": theta0, "omega": omega, "ramp": ramp,
            "dx": float(scheme(case, "particleSpacing")), "run": run, "inside": inside,
            "guard": sphtools.guard_corrections(case)}


runs = {}
for om, bt, case in RUNS:
    if os.path.exists(os.path.join(case, "postProcessing", "wallPressure", "0", "p.filtered")):
        runs[(om, bt)] = load(case)
if ("3.09", "pressureInterpolation") not in runs:
    sys.exit("plot.py: no filtered pressure of this case; run ./Allrun first")

rows = []
for (om, bt), r in runs.items():
    period = 2 * np.pi / r["omega"]
    tf, pf = r["tf"], r["pf"]
    qs = sphtools.roll_quasistatic_pressure(sphtools.roll_angle(tf, r["theta0"], r["omega"], r["ramp"]), SENSOR, DEPTH)
    late = tf >= period
    if late.sum() < 10:                    # shorter than a roll period: use all of it
        late = np.ones_like(tf, dtype=bool)
    good = late & np.isfinite(pf)
    other = runs.get((om, "dynamic" if bt == "pressureInterpolation" else "pressureInterpolation"))
    diff = float("nan")
    if other is not None:
        po = np.interp(tf, other["tf"], other["pf"])
        diff = float(np.sqrt(np.nanmean((pf[good] - po[good]) ** 2)) / P0)
    pr = np.interp(tf, r["t"], r["p"])
    r["qs"], r["pAmp"] = qs, float((pf[good].max() - pf[good].min()) / 2)
    qs_amp = float((qs.max() - qs.min()) / 2)
    rows.append({
        "case": "sloshing/chen2013Roll", "omega": float(om), "boundary": bt, "dx": r["dx"],
        "particles": r["run"]["particles"], "steps": r["run"]["steps"], "wallTime": r["run"]["wallTime"],
        "particleStepsPerSecond": r["run"]["particleStepsPerSecond"], "threads": r["run"]["threads"], "guardShare": r["run"]["guardShare"],
        "theta0Deg": float(np.degrees(r["theta0"])), "endTime": float(r["t"].max()),
        "qsAmplitude": qs_amp, "pAmplitude": r["pAmp"], "pAmplitudeRatio": r["pAmp"] / qs_amp,
        "pRmsErrorQs": float(np.sqrt(np.mean((pf[good] - qs[good]) ** 2)) / P0),
        "pRmsDiffBoundaries": diff,
        "noiseRms": float(np.sqrt(np.nanmean((pr[good] - pf[good]) ** 2)) / P0),
        "guardCorrections": r["guard"] if r["guard"] is not None else "nan",
        "outsideTank": r["inside"]["outside"],
    })

plt = sphtools.matplotlib_pyplot()
freqs = [om for om in ("3.09", "0.95") if any(k[0] == om for k in runs)]
fig, axes = plt.subplots(len(freqs), 1, figsize=(10, 4.2 * len(freqs)), squeeze=False)
colours = {"pressureInterpolation": "tab:blue", "dynamic": "tab:red"}
for ax, om in zip(axes[:, 0], freqs):
    ref = None
    for bt in ("pressureInterpolation", "dynamic"):
        r = runs.get((om, bt))
        if r is None:
            continue
        c = colours[bt]
        ax.plot(r["t"], r["p"], "-", color=c, lw=0.4, alpha=0.35, label=f"{bt}, raw")
        ax.plot(r["tf"], r["pf"], "-", color=c, lw=1.3, label=f"{bt}, Chebyshev 10/20 Hz")
        ref = r
    ax.plot(ref["tf"], ref["qs"], "k--", lw=1, label="quasi-static hydrostatic")
    # the filtered and reference range plus half of it each side (raw start-up spikes clipped)
    lo = min(np.nanmin(runs[(om, b)]["pf"]) for b in ("pressureInterpolation", "dynamic") if (om, b) in runs)
    hi = max(np.nanmax(runs[(om, b)]["pf"]) for b in ("pressureInterpolation", "dynamic") if (om, b) in runs)
    lo, hi = min(lo, ref["qs"].min()), max(hi, ref["qs"].max())
    ax.set_ylim(lo - 0.5 * (hi - lo), hi + 0.5 * (hi - lo))
    ax.set_xlim(0, ref["t"].max())
    ax.set_xlabel("t [s]"); ax.set_ylabel("p [Pa] at the sensor")
    ax.set_title(rf"$\omega$ = {om} rad/s, $\theta_0$ = {np.degrees(ref['theta0']):.0f}$^\circ$ (our choice: "
                 f"the paper gives none), dx = {ref['dx']:g} m; sensor: left wall, 0.2 m above the corner",
                 fontsize=9)
    ax.grid(alpha=0.3); ax.legend(fontsize=7, ncol=3, loc="upper right")
fig.suptitle("sloshing/chen2013Roll: tank 1 m x 1 m, water 0.3 m, rolled about the bottom centre (Gong et al. 2016 Fig. 7)",
             fontsize=10)
fig.tight_layout()
fig.savefig("chen2013RollPressure.png", dpi=120)

# snapshots of this case over its last roll period (nearest saved times)
main = runs[("3.09", "pressureInterpolation")]
times = sphtools.saved_times(".")
period = 2 * np.pi / main["omega"]
tend = times[-1][0]
fig, ax = plt.subplots(2, 2, figsize=(11, 6))
to_tank = sphtools.roll_to_tank_frame((0.5, 0.0), main["theta0"], main["omega"], main["ramp"])
for a, frac in zip(ax.flat, (0.0, 0.25, 0.5, 0.75)):
    tv, name = min(times, key=lambda x: abs(x[0] - (tend - period + frac * period)))
    with h5py.File(os.path.join(name, "particles.h5"), "r") as f:
        kind = f["particles/kind"][:]
        x, y, p = f["particles/x"][:], f["particles/y"][:], f["particles/p"][:]
    fl = kind == 0
    sc = a.scatter(x[fl], y[fl], c=p[fl], s=2, cmap="jet", vmin=0, vmax=RHO * G * 0.35)
    a.scatter(x[~fl], y[~fl], c="0.6", s=1)
    th = float(sphtools.roll_angle(tv, main["theta0"], main["omega"], main["ramp"]))
    a.set_title(f"t = {tv:.2f} s, theta = {np.degrees(th):+.1f} deg", fontsize=9)
    a.set_aspect("equal"); a.set_xlim(-0.1, 1.1); a.set_ylim(-0.1, 0.6)
fig.colorbar(sc, ax=ax, label="p [Pa]")
fig.savefig("chen2013RollSnapshots.png", dpi=110)

path = sphtools.write_validation_rows(".", rows)
for row in rows:
    print(f"omega {row['omega']:g} {row['boundary']}: amplitude {row['pAmplitude']:.0f} Pa "
          f"({row['pAmplitudeRatio']:.2f} x quasi-static), RMS vs quasi-static {row['pRmsErrorQs']:.3f} p0, "
          f"treatments differ by {row['pRmsDiffBoundaries']:.3f} p0 RMS, guard {row['guardCorrections']}, "
          f"outside tank {row['outsideTank']}")
print("wrote chen2013RollPressure.png, chen2013RollSnapshots.png and", path)
