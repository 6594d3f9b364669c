"""damBreak/boxObstacle: the surge front before the box, the water's force on the box.

Front Z = (x_max + dx/2) / L against T = t sqrt(2 g / L) with Koshizuka & Oka (1996)'s measured
front for the same column (no obstacle), compared while the front is upstream of the box
(Z < (2L - B/2) / L = 1.92); the force on the box (forces function object, patch box) and its
moment about the box's foot centre against T; snapshots of the particles at four times.
Writes boxObstacle.png, boxSnapshots.png and postProcessing/validation.dat with the largest
front error |Z - Z_KO| before the box, the peak horizontal force on the box and its time, the
horizontal impulse on the box and the number of water particles found inside the box or under
the floor in the written states (0 expected).
"""
import glob
import os
import sys

import h5py
import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

L, G, B, HB, RHO = 0.146, 9.81, 0.024, 0.048, 1000.0
X0 = 2 * L - B / 2
dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           or sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))
TS = np.sqrt(2 * G / L)

names, ext = sphtools.postprocessing(".", "front", "extremes.dat")
T = ext[:, 0] * TS
Z = (ext[:, names.index("xMax")] + 0.5 * dx) / L
ko = sphtools.read_csv("damBreak/koshizukaOka1996_front_experiment.csv")
upstream = np.flatnonzero(Z >= X0 / L)
T_hit = float(T[upstream[0]]) if upstream.size else float("inf")
sel = (ko[:, 0] <= min(T_hit, T.max())) & (ko[:, 1] < X0 / L)
err = np.abs(np.interp(ko[sel, 0], T, Z) - ko[sel, 1])
front_err = float(err.max()) if err.size else float("nan")

fnames, F = sphtools.postprocessing(".", "boxForces", "forces.dat")
_, M = sphtools.postprocessing(".", "boxForces", "moment.dat")
tf = F[:, 0]
fx, fy, mz = F[:, 1], F[:, 2], M[:, 3]
k = int(np.argmax(fx))
impulse = float(np.trapz(fx, tf)) if tf.size > 1 else float("nan")
# scale: the column's hydrostatic force on a wall, rho g (2L)^2 / 2
Fs = 0.5 * RHO * G * (2 * L) ** 2

leaks, states = 0, 0
times = []
for d in glob.glob("[0-9]*"):
    if not os.path.isfile(os.path.join(d, "particles.h5")):
        continue
    try:
        times.append((float(d), d))
    except ValueError:
        pass
times.sort()
for _, d in times:
    with h5py.File(os.path.join(d, "particles.h5"), "r") as f:
        p = {q: f["particles/" + q][:] for q in ("x", "y", "kind")}
    fl = p["kind"] == 0
    x, y = p["x"][fl], p["y"][fl]
    leaks += int(((x > X0) & (x < X0 + B) & (y < HB)).sum() + (y < 0).sum())
    states += 1

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
ax[0].plot(T, Z, "b-", label=f"twoPhaseSph, dx = L/{L / dx:.0f}")
ax[0].plot(ko[:, 0], ko[:, 1], "rs", mfc="none", label="Koshizuka & Oka (1996), no obstacle")
ax[0].axhline(X0 / L, color="k", lw=0.8, ls="--", label="the box's upstream face")
ax[0].set_xlabel(r"$T = t\sqrt{2g/L}$"); ax[0].set_ylabel(r"$Z = x_{front}/L$"); ax[0].grid(alpha=0.3)
ax[0].set_ylim(0.9, 4.1); ax[0].legend(loc="upper left")
ax[0].set_title(f"front before the box: max |Z - Z_KO| = {front_err:.3f}")
ax[1].plot(tf * TS, fx / Fs, "r-", lw=0.8, label=r"$F_x$")
ax[1].plot(tf * TS, fy / Fs, "b-", lw=0.8, label=r"$F_y$")
ax[1].plot(tf * TS, mz / (Fs * HB), "g-", lw=0.6, label=r"$M_z$ about the foot centre / $H_b$")
ax[1].set_xlabel(r"$T = t\sqrt{2g/L}$"); ax[1].set_ylabel(r"force / $(\rho g (2L)^2 / 2)$"); ax[1].grid(alpha=0.3)
ax[1].legend(); ax[1].set_title(f"the water's load on the box (peak F_x {fx[k]:.1f} N/m at T = {tf[k] * TS:.2f})")
fig.tight_layout()
fig.savefig("boxObstacle.png", dpi=120)

pick = [d for _, d in times[1:]]
pick = [pick[int(i)] for i in np.linspace(0, len(pick) - 1, min(4, len(pick)))] if pick else []
if pick:
    fig, axs = plt.subplots(1, len(pick), figsize=(4 * len(pick), 2.6), squeeze=False)
    for a, d in zip(axs[0], pick):
        with h5py.File(os.path.join(d, "particles.h5"), "r") as f:
            q = {n: f["particles/" + n][:] for n in ("x", "y", "kind", "p")}
        w = q["kind"] != 0
        a.scatter(q["x"][w], q["y"][w], s=0.3, c="0.5")
        s = a.scatter(q["x"][~w], q["y"][~w], s=0.5, c=q["p"][~w], cmap="viridis", vmin=0, vmax=RHO * G * 2 * L)
        a.set_aspect("equal"); a.set_xlim(-0.01, 4 * L + 0.01); a.set_ylim(-0.01, 3 * L + 0.01)
        a.set_title(f"T = {float(d) * TS:.2f}"); a.set_xticks([]); a.set_yticks([])
    fig.colorbar(s, ax=axs[0].tolist(), label="p [Pa]", shrink=0.8)
    fig.savefig("boxSnapshots.png", dpi=120, bbox_inches="tight")

run = sphtools.run_summary(".")
path = sphtools.write_validation(".", {
    "case": "damBreak/boxObstacle", "dx": dx, "particles": run["particles"], "steps": run["steps"],
    "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
    "threads": run["threads"], "guardShare": run["guardShare"], "frontErrorMaxBy_L": front_err, "THitBox": T_hit,
    "peakFx": float(fx[k]), "TPeakFx": float(tf[k] * TS), "impulseX": impulse,
    "statesChecked": states, "waterInsideBoxOrFloor": leaks, "TMax": float(T.max()),
})
print("wrote boxObstacle.png, boxSnapshots.png and", path)
