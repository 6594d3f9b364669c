"""wedgeEntry/gong2016Lab: the laboratory wedge drop (Gong et al. 2016, Figs. 19-22): the falling
speed and force against the free-fall von Karman and Wagner theories until the chine wets
(shared/reference/README.md, "Wedge entry"; sphtools.wedge_entry_theory), the closed cavity
behind the wedge against the paper's reported times (closed at t = 0.235 s, jets at 0.267 s;
read as after the impact, see Allrun). The paper's experimental outlines are not available to
the project, so the shapes are compared by eye with its Figs. 21-22.

Plots
  gong2016LabWedge.png           falling speed with the free-fall theories, vertical force per
                                 unit length, closed-cavity volume and mean pressure (the
                                 paper's times marked)
  gong2016LabWedgeSnapshots.png  particles near the wedge at the paper's Fig. 21-22 times
                                 (0.235, 0.245, 0.251, 0.259, 0.267 s; system/controlDict
                                 writeTimes): water coloured by pressure, air grey, the wedge
                                 red, the water-air outline (0.5 contour of the phase over the
                                 fluid particles' triangulation) black
  gong2016LabCavity.png          the outline around the wedge at the written times (Fig. 22)
postProcessing/validation.dat, one line:
  dx particles steps wallTime particleStepsPerSecond threads tEnd  (the run)
  vWagnerWetRatio the speed at Wagner's chine wetting time over Wagner's free-fall speed then
                  (Wagner's force is an upper bound, so >= 1)
  tClosure        the first sample with a closed cavity (cavity function object, at least
                  minParticles air particles) (the paper: 0.235 s); nan if none
  cavityVolumeClosure  the closed cavities' volume then [m^2/m]
  cavityVolumeMax the largest closed-cavity volume [m^2/m]
  cavityPressureMax  the largest mean pressure of the largest cavity [Pa]
  depth0235, depth0267  the apex's depth below the still surface at 0.235 and 0.267 s [m]
  vEnd            the wedge's downward speed at the end [m/s]
  guardCorrections  particle corrections of the wall-penetration guard (log.twoPhaseSph)
  deepestInside   the deepest fluid particle inside the wedge over the written times [dx]
"""
import os
import sys

import h5py
import numpy as np

# tutorials/resources/python: through SPH_PROJECT_DIR (RunFunctions, etc/bashrc), so that a copied case runs
sys.path.insert(0, os.path.join(os.environ.get("SPH_PROJECT_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."),
                                "tutorials", "resources", "python"))
import sphtools  # noqa: E402

RHO, BETA, BREADTH, MASS, G, DROP = 1000.0, 30.0, 0.1, 11.48, 9.81, 0.2
V_IMPACT = np.sqrt(2.0 * G * DROP)          # 1.981 m/s at t = 0
HW = 0.5 * BREADTH * np.tan(np.radians(BETA))
PAPER_TIMES = {"closure": 0.235, "jets": 0.267}
SNAP_TIMES = (0.235, 0.245, 0.251, 0.259, 0.267)

_, f = sphtools.postprocessing(".", "wedge", "forces.dat")
_, s = sphtools.postprocessing(".", "wedge", "bodyState.dat")
tf, F = f[:, 0], f[:, 2]
ts, V, yc = s[:, 0], -s[:, 5], s[:, 2]
apex = yc - 2.0 * HW / 3.0                  # the centre of mass is the triangle's centroid
dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           if os.path.exists("system/sphSchemes.variant") else
           sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))

# free-fall theories from the impact
tt = np.linspace(0.0, max(ts.max(), 1e-6), 2001)
theory = {th: sphtools.wedge_entry_theory(tt, V_IMPACT, BETA, BREADTH, RHO, MASS, G, th)
          for th in ("wagner", "vonKarman")}


def wet_ratio(th):
    tw = theory[th]["tWet"]
    if not np.isfinite(tw) or ts.max() < tw:
        return float("nan")
    return float(np.interp(tw, ts, V)) / theory[th]["VWet"]


cav = None
if os.path.isdir(os.path.join("postProcessing", "cavity")):
    names, c = sphtools.postprocessing(".", "cavity", "cavity.dat")
    cav = {"t": c[:, 0], "n": c[:, 1], "volume": c[:, 2], "p1": c[:, names.index("p_1")]}
closed = np.nonzero(cav["n"] > 0)[0] if cav is not None else []
tClosure = float(cav["t"][closed[0]]) if len(closed) else float("nan")

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(3, 1, figsize=(9, 11))
ms = 1e3
ax[0].plot(ts, V, "r-", lw=1.2, label="two-phase SPH")
ax[0].plot(tt, theory["wagner"]["V"], "g--", lw=1, label="Wagner, free fall (to chine wetting)")
ax[0].plot(tt, theory["vonKarman"]["V"], "m--", lw=1, label="von Karman, free fall")
ax[0].set_ylabel("downward speed V [m/s]")
ax[0].set_title(f"iron wedge, {MASS} kg/m, dropped from 0.2 m: {V_IMPACT:.3f} m/s at the impact, t = 0",
                fontsize=10)
ax[1].plot(tf, F, "r-", lw=0.8, label="two-phase SPH")
ax[1].plot(tt, theory["wagner"]["F"], "g--", lw=1, label="Wagner, free fall")
ax[1].plot(tt, theory["vonKarman"]["F"], "m--", lw=1, label="von Karman, free fall")
ax[1].set_ylabel("vertical force on the wedge [N/m]")
ax[1].set_title(f"fluid force per unit length (weight {MASS * G:.1f} N/m)", fontsize=10)
if cav is not None and len(closed):
    ax[2].plot(cav["t"], cav["volume"] * 1e4, "k-", lw=1, label="closed cavities: total volume")
    ax[2].set_ylabel("volume [cm^2] (area of the 2D cavity)")
    a2 = ax[2].twinx()
    a2.plot(cav["t"], cav["p1"], "r-", lw=1)
    a2.set_ylabel("largest cavity: mean pressure [Pa]", color="r")
    ax[2].set_title(f"closed air cavity behind the wedge: first at {tClosure:.4f} s (the paper: 0.235 s)",
                    fontsize=10)
else:
    ax[2].text(0.5, 0.5, f"no closed air cavity up to t = {ts.max():.3f} s\n(the paper's closes at t = 0.235 s)",
               ha="center", va="center", transform=ax[2].transAxes)
    ax[2].set_title("closed air cavity", fontsize=10)
    ax[2].set_yticks([])
for a in ax:
    for name, tv in PAPER_TIMES.items():
        a.axvline(tv, color="0.5", lw=0.8, ls="-.")
    a.set_xlim(ts[0], ts.max())
    a.set_xlabel("t [s] after the impact (grey: the paper's cavity closure 0.235 s and jets 0.267 s)")
    a.grid(alpha=0.3)
    if a.get_legend_handles_labels()[0]:
        a.legend(fontsize=7, loc="best")
fig.tight_layout()
fig.savefig("gong2016LabWedge.png", dpi=120)


def read_fluid(d):
    with h5py.File(os.path.join(d, "particles.h5"), "r") as h:
        kind, phase = h["particles/kind"][:], h["particles/phase"][:]
        x, y, p = h["particles/x"][:], h["particles/y"][:], h["particles/p"][:]
        t = float(h.attrs["time"])
    return t, kind, phase, x, y, p


def outline(ax_, x, y, water, color="k", lw=0.8):
    """The 0.5 contour of the phase indicator over the fluid particles' Delaunay triangulation,
    triangles longer than 2.5 dx (across the wedge or a wall gap) masked."""
    import matplotlib.tri as mtri
    tri = mtri.Triangulation(x, y)
    e = tri.edges
    long = np.hypot(x[e[:, 0]] - x[e[:, 1]], y[e[:, 0]] - y[e[:, 1]]) > 2.5 * dx
    bad = set(map(tuple, np.sort(e[long], axis=1)))
    t3 = np.sort(tri.triangles, axis=1)
    mask = np.array([(a, b) in bad or (b, c_) in bad or (a, c_) in bad for a, b, c_ in t3]) if bad else None
    if mask is not None:
        tri.set_mask(mask)
    return ax_.tricontour(tri, water.astype(float), levels=[0.5], colors=color, linewidths=lw)


times = sphtools.saved_times(".")
pick = []
for tv in SNAP_TIMES:
    if times:
        j = int(np.argmin([abs(t - tv) for t, _ in times]))
        if abs(times[j][0] - tv) < 0.003 and times[j] not in pick:
            pick.append(times[j])
if not pick:
    pick = times[-4:]
# the window: the tank's middle from below the deepest apex shown to above the jets
bottom = float(min(np.interp(t, ts, apex) for t, _ in pick)) - 0.05 if pick else -0.1
top, half = 0.12, 0.2
fig, ax = plt.subplots(1, len(pick), figsize=(2.8 * len(pick), 1.4 * 2.8 * (top - bottom) / (2 * half) + 1.2),
                       squeeze=False, constrained_layout=True)
sc = None
ps = 2.0 * (0.005 / dx) ** 2 * (0.4 / (2 * half)) ** 2
for j, (tv, d) in enumerate(pick):
    a = ax[0, j]
    t, kind, phase, x, y, p = read_fluid(d)
    near = (np.abs(x) < half + 3 * dx) & (y > bottom - 3 * dx) & (y < top + 3 * dx)
    fl = near & (kind == 0)
    water, air, body = fl & (phase == 0), fl & (phase == 1), near & (kind == 2)
    a.scatter(x[air], y[air], s=ps, c="0.8", lw=0)
    sc = a.scatter(x[water], y[water], s=ps, c=p[water] / 1e3, cmap="viridis", vmin=0, vmax=6, lw=0)
    a.scatter(x[body], y[body], s=ps, c="r", lw=0)
    outline(a, x[fl], y[fl], phase[fl] == 0)
    a.set_xlim(-half, half)
    a.set_ylim(bottom, top)
    a.set_aspect("equal")
    a.set_title(f"t = {t:.3f} s", fontsize=9)
if sc is not None:
    fig.colorbar(sc, ax=ax, shrink=0.7, label="water pressure [kPa]")
fig.suptitle("the paper's Figs. 21-22: cavity closed at 0.235 s, jets at 0.267 s", fontsize=10)
fig.savefig("gong2016LabWedgeSnapshots.png", dpi=110)

# the outline over time (the paper's Fig. 22), with the wedge at each time
fig, a = plt.subplots(1, 1, figsize=(6, 7))
late = [td for td in times if td[0] > 0.0]
cmap = plt.get_cmap("plasma")
deep = 0.0
for k, (tv, d) in enumerate(late):
    t, kind, phase, x, y, p = read_fluid(d)
    col = cmap(0.85 * k / max(1, len(late) - 1))
    fl = (kind == 0) & (np.abs(x) < 0.25)
    outline(a, x[fl], y[fl], phase[fl] == 0, color=[col])
    ya = float(np.interp(t, ts, apex))
    deep = min(deep, ya)
    a.plot([0, BREADTH / 2, -BREADTH / 2, 0], [ya, ya + HW, ya + HW, ya], "-", color=col, lw=1.2)
a.set_xlim(-0.2, 0.2)
a.set_ylim(deep - 0.05, 0.15)
a.set_aspect("equal")
a.set_xlabel("x [m]")
a.set_ylabel("y [m] (still surface 0)")
if late:
    a.set_title(f"water-air outline and wedge, {late[0][0]:.3f} s (dark) to {late[-1][0]:.3f} s (light)",
                fontsize=9)
fig.tight_layout()
fig.savefig("gong2016LabCavity.png", dpi=110)


def depth_at(tv):
    return float(-np.interp(tv, ts, apex)) if ts.max() >= tv else float("nan")


run = sphtools.run_summary(".")
inside = sphtools.fluid_inside_body(".", "wedge", lambda x, y, th: sphtools.wedge_corners(x, y, th, BREADTH, BETA))
row = {"case": "wedgeEntry/gong2016Lab", "dx": dx, "particles": run["particles"], "steps": run["steps"],
       "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
       "threads": run["threads"], "guardShare": run["guardShare"], "tEnd": float(ts.max()), "vWagnerWetRatio": wet_ratio("wagner"),
       "tClosure": tClosure,
       "cavityVolumeClosure": float(cav["volume"][closed[0]]) if len(closed) else float("nan"),
       "cavityVolumeMax": float(np.nanmax(cav["volume"])) if len(closed) else 0.0,
       "cavityPressureMax": float(np.nanmax(cav["p1"])) if len(closed) else float("nan"),
       "depth0235": depth_at(0.235), "depth0267": depth_at(0.267), "vEnd": float(V[-1]),
       "guardCorrections": sphtools.guard_corrections(".") or 0,
       "deepestInside": inside["deepest"] / dx}
sphtools.write_validation_rows(".", [row])
print("wrote gong2016LabWedge.png, gong2016LabWedgeSnapshots.png, gong2016LabCavity.png and "
      "postProcessing/validation.dat")
