"""sloshing/freeSloshing: the period of free sloshing in the first mode against linear theory.

The water's centre of mass (postProcessing/energy/<t0>/momentum.dat, xCentre) follows the
antisymmetric modes, the first dominating (the third at about 1/9 of its amplitude). The
period is the mean time between every other zero crossing of xCentre - mean after t = 0.5 s
(the start from a flat hydrostatic pressure under a curved surface sheds a transient first);
a sinusoid fit is biased by the third mode (measured: crossings +1.1 %, a plain fit +0.9 to
+1.8 %, a fit with a decay term -4 %, at dx 0.02). Linear theory: T1 = 2 pi / omega1,
omega1^2 = g k tanh(k D), k = pi / L: 1.6678 s for L = 1.73 m, D = 0.6 m.

postProcessing/validation.dat, one line per treatment (this case first, then dynamic/):
  period            the measured period [s]
  periodError       period / T1 - 1 (linear theory at a / L = 0.023: a few tenths of a
                    per cent from the nonlinear period)
  crossings         zero crossings used
  swingFirst        the first complete swing of xCentre [m], and swingLast the last
  decayPerPeriod    amplitude ratio per period of a log-linear fit to the swings (1: no
                    damping; the third mode's beating dominates it over a few periods)
plus case, boundary, dx, particles, steps, wall time, particle-steps/s and threads of the run
(log.twoPhaseSph). Plot: freeSloshing.png (xCentre - L/2 of both treatments against the
linear first mode with the measured initial offset).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

L, D, G = 1.73, 0.6, 9.81
K = np.pi / L
T1 = 2 * np.pi / np.sqrt(G * K * np.tanh(K * D))
T_SKIP = 0.5
CASES = ((".", "pressureInterpolation"), ("dynamic", "dynamic"))


def measure(case):
    names, d = sphtools.postprocessing(case, "energy", "momentum.dat")
    t, xc = d[:, 0], d[:, names.index("xCentre")]
    m = t >= T_SKIP
    x = xc[m] - np.mean(xc[m])
    tm = t[m]
    z = np.array([tm[i] - x[i] * (tm[i + 1] - tm[i]) / (x[i + 1] - x[i])
                  for i in range(len(x) - 1) if x[i] * x[i + 1] < 0])
    out = {"t": t, "x": xc - L / 2, "crossings": len(z)}
    if len(z) < 5:
        print(f"{case}: only {len(z)} zero crossings after t = {T_SKIP} s: run longer "
              f"(the period needs 5; {t.max():.2f} s simulated)")
        out.update(period=float("nan"), swings=[float("nan")], decay=float("nan"))
        return out
    periods = z[2:] - z[:-2]
    swings = [float(np.abs(x[(tm >= a) & (tm < b)]).max()) for a, b in zip(z[:-1], z[1:])]
    full = np.array(swings[:-1])
    decay = float(np.exp(2 * np.polyfit(np.arange(len(full)), np.log(full), 1)[0])) if len(full) > 1 else float("nan")
    out.update(period=float(np.mean(periods)), periods=periods, swings=swings, decay=decay)
    return out


rows = []
results = {}
for case, boundary in CASES:
    if case != "." and not os.path.isdir(os.path.join(case, "postProcessing")):
        continue
    r = measure(case)
    results[boundary] = r
    run = sphtools.run_summary(case)
    dx = float(sphtools.dictionary_value(case, "system/sphSchemes.variant", "particleSpacing")
               or sphtools.dictionary_value(case, "system/sphSchemes", "particleSpacing"))
    rows.append({"case": "sloshing/freeSloshing" + ("" if case == "." else "/" + case), "boundary": boundary,
                 "dx": dx, "particles": run["particles"], "steps": run["steps"], "wallTime": run["wallTime"],
                 "particleStepsPerSecond": run["particleStepsPerSecond"], "threads": run["threads"], "guardShare": run["guardShare"],
                 "period": r["period"], "periodError": r["period"] / T1 - 1, "crossings": r["crossings"],
                 "swingFirst": r["swings"][0], "swingLast": r["swings"][-1], "decayPerPeriod": r["decay"],
                 "tEnd": float(r["t"].max())})
    print(f"{boundary}: period {r['period']:.4f} s ({100 * (r['period'] / T1 - 1):+.2f} % of linear theory's "
          f"{T1:.4f} s, {r['crossings']} crossings), swings [mm] {np.round(1000 * np.array(r['swings']), 1)}, "
          f"amplitude ratio per period {r['decay']:.3f}")
sphtools.write_validation_rows(".", rows)

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(figsize=(9, 4))
colours = {"pressureInterpolation": "tab:blue", "dynamic": "tab:red"}
for boundary, r in results.items():
    ax.plot(r["t"], 1000 * r["x"], color=colours[boundary],
            label=f"{boundary}: T = {r['period']:.4f} s ({100 * (r['period'] / T1 - 1):+.2f} %)")
r0 = next(iter(results.values()))
tt = np.linspace(0, r0["t"].max(), 800)
ax.plot(tt, 1000 * r0["x"][0] * np.cos(2 * np.pi * tt / T1), "k--", lw=1,
        label=f"linear first mode, T1 = {T1:.4f} s")
ax.axvline(T_SKIP, color="0.6", lw=0.8, ls=":")
ax.set_xlabel("t [s]")
ax.set_ylabel("x of the centre of mass - L/2 [mm]")
ax.set_title(f"Free sloshing, Faltinsen et al. (2000) tank, a = 0.04 m, dx = {rows[0]['dx']:g} m")
ax.legend(fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig("freeSloshing.png", dpi=100)
print("wrote freeSloshing.png and postProcessing/validation.dat")
