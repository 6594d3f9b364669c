"""hydrostatic/tank: pressure against rho g (H - y) for both boundary treatments.

Reads the latest time of this case (pressureInterpolation) and of dynamic/
(dynamic boundary), plots the pressure of every fluid particle against depth
and the bottom-probe history, and writes postProcessing/validation.dat with
the errors: bottom-wall pressure vs rho g H, and the largest spurious speed
relative to sqrt(g H), at the end time.
"""
import os
import sys

import h5py
import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

H, RHO, G = 0.6, 1000.0, 9.81


def latest_state(case):
    times = [d for d in os.listdir(case) if os.path.isfile(os.path.join(case, d, "particles.h5"))]
    t = max(times, key=float)
    f = h5py.File(os.path.join(case, t, "particles.h5"), "r")
    fluid = f["particles/kind"][:] == 0
    return float(t), {k: f["particles/" + k][:][fluid] for k in ("x", "y", "u", "v", "p")}


def errors(case):
    t, s = latest_state(case)
    names, p = sphtools.postprocessing(case, "pressure", "p")
    pb = p[-1, 1]                      # probe 0: on the bottom wall
    speed = np.hypot(s["u"], s["v"]).max()
    return t, s, p, {"bottomPressureError": (pb - RHO * G * H) / (RHO * G * H),
                     "maxSpeedBySqrtGH": speed / np.sqrt(G * H)}


plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
rows = {}
for label, case in (("pressureInterpolation", "."), ("dynamic", "dynamic")):
    if not os.path.isdir(os.path.join(case, "postProcessing")):
        continue
    t, s, p, e = errors(case)
    rows[label] = e
    ax[0].plot(s["p"], s["y"], ".", ms=2, label=f"{label}, t = {t:g} s")
    ax[1].plot(p[:, 0], p[:, 1] / (RHO * G * H), label=f"{label}: bottom probe")
yy = np.linspace(0, H, 50)
ax[0].plot(RHO * G * (H - yy), yy, "k-", lw=1, label=r"$\rho g (H - y)$")
ax[0].set_xlabel("p [Pa]"); ax[0].set_ylabel("y [m]"); ax[0].legend(); ax[0].grid(alpha=0.3)
ax[1].axhline(1.0, color="k", lw=1)
ax[1].set_xlabel("t [s]"); ax[1].set_ylabel(r"$p / \rho g H$ at the bottom"); ax[1].legend(); ax[1].grid(alpha=0.3)
fig.suptitle("hydrostatic/tank: still water, H = 0.6 m")
fig.tight_layout()
fig.savefig("hydrostatic.png", dpi=120)

run = sphtools.run_summary(".")
dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           or sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))
pi, dy = rows.get("pressureInterpolation", {}), rows.get("dynamic", {})
path = sphtools.write_validation(".", {
    "case": "hydrostatic/tank", "dx": dx, "particles": run["particles"], "steps": run["steps"],
    "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
    "threads": run["threads"], "guardShare": run["guardShare"],
    "bottomPressureError": pi.get("bottomPressureError", float("nan")),
    "maxSpeedBySqrtGH": pi.get("maxSpeedBySqrtGH", float("nan")),
    "bottomPressureErrorDynamic": dy.get("bottomPressureError", float("nan")),
    "maxSpeedBySqrtGHDynamic": dy.get("maxSpeedBySqrtGH", float("nan")),
})
print("wrote hydrostatic.png and", path)
