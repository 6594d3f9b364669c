"""damBreak/columnCollapse: surge front and column height against the experiments.

Front Z = (x_max + dx/2) / a (a particle stands for a dx-wide cell) against
T = t sqrt(2 g / a), with Martin & Moyce (1952, n^2 = 2) and Koshizuka & Oka (1996);
column height H = eta / (2a) at x = 0.1 a against Martin & Moyce's Table 6 with
tau = t sqrt(g / a). Writes frontVsMartinMoyce.png and postProcessing/validation.dat
with the largest front error |Z - Z_MM| for T <= 2.5 (MM's points, SPH interpolated)
and the ratio of the front speeds dZ/dT over 1.5 <= T <= 2.5 (SPH / MM).
"""
import os
import sys

import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

A, G = 0.05715, 9.81
dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           or sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))

names, ext = sphtools.postprocessing(".", "front", "extremes.dat")
t = ext[:, 0]
T = t * np.sqrt(2 * G / A)
Z = (ext[:, names.index("xMax")] + 0.5 * dx) / A
_, col = sphtools.postprocessing(".", "column", "height")
tau = col[:, 0] * np.sqrt(G / A)
Hc = col[:, 1] / (2 * A)

mm = sphtools.read_csv("damBreak/martinMoyce1952_n2eq2_front.csv")
mmh = sphtools.read_csv("damBreak/martinMoyce1952_n2eq2_height.csv")
ko = sphtools.read_csv("damBreak/koshizukaOka1996_front_experiment.csv")

sel = mm[:, 0] <= min(2.5, T.max())
err = np.abs(np.interp(mm[sel, 0], T, Z) - mm[sel, 1])
front_err = float(err.max()) if err.size else float("nan")
# front speed dZ/dT over 1.5 <= T <= 2.5 (least-squares slopes): insensitive to the
# experiment's gate-release delay, which shifts the whole MM curve later in time
def slope(tt, zz):
    m = (tt >= 1.5) & (tt <= min(2.5, T.max()))
    return float(np.polyfit(tt[m], zz[m], 1)[0]) if m.sum() >= 2 else float("nan")
speed_ratio = slope(T, Z) / slope(mm[:, 0], mm[:, 1])
selh = mmh[:, 0] <= tau.max()
height_err = float(np.abs(np.interp(mmh[selh, 0], tau, Hc) - mmh[selh, 1]).max()) if selh.any() else float("nan")

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
ax[0].plot(T, Z, "b-", label=f"twoPhaseSph, dx = a/{A / dx:.0f}")
ax[0].plot(mm[:, 0], mm[:, 1], "ko", label="Martin & Moyce (1952)")
ax[0].plot(ko[:, 0], ko[:, 1], "rs", mfc="none", label="Koshizuka & Oka (1996)")
ax[0].set_xlabel(r"$T = t\sqrt{2g/a}$"); ax[0].set_ylabel(r"$Z = x/a$"); ax[0].grid(alpha=0.3); ax[0].legend()
ax[0].set_title(f"front: max |Z - Z_MM| (T <= 2.5) = {front_err:.3f}, speed ratio {speed_ratio:.2f}")
ax[1].plot(tau, Hc, "b-", label="twoPhaseSph, x = 0.1 a")
ax[1].plot(mmh[:, 0], mmh[:, 1], "ko", label="Martin & Moyce (1952)")
ax[1].set_xlabel(r"$\tau = t\sqrt{g/a}$"); ax[1].set_ylabel(r"$H = \eta / (2a)$"); ax[1].grid(alpha=0.3); ax[1].legend()
ax[1].set_title("residual column height")
fig.tight_layout()
fig.savefig("frontVsMartinMoyce.png", dpi=120)

run = sphtools.run_summary(".")
path = sphtools.write_validation(".", {
    "case": "damBreak/columnCollapse", "dx": dx, "particles": run["particles"], "steps": run["steps"],
    "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
    "threads": run["threads"], "guardShare": run["guardShare"], "frontErrorMaxBy_a": front_err, "frontSpeedRatio": speed_ratio, "heightErrorMax": height_err,
    "TMax": float(T.max()),
})
print("wrote frontVsMartinMoyce.png and", path)
