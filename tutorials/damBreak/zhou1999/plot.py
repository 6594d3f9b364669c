"""damBreak/zhou1999: gauges H1, H2 and the wall pressure against Zhou et al. (1999).

Time origin of the digitised experiment (sphtools.zhou1999_data): released at t_raw = 3.40 s,
so t* = (t_raw - 3.40) sqrt(g/H), H = 0.6 m (see tests/data/damBreak/README.md).
Errors written to postProcessing/validation.dat:
  h1RmsError, h2RmsError   RMS of (h_sph - h_exp)/H over the stable stage the paper
                           names (gauge 1: t* 3.0-5.5, gauge 2: t* 2.3-6.3), within
                           the simulated time
  p1PeakRatio              first impact peak (t* 2.4-3.6) / measured peak 0.684 rho g H
                           (the SPH signal averaged over the 90 mm sensor face and
                           low-passed by the paper's Chebyshev filter first)
  pMeanRatio               time-mean wall pressure over t* 3-5.5 (every sample) / the mean
                           of the measured points there
  p2PeakRatio              second peak (t* 5.5-6.5, the plunging jet's return) / the
                           measured peak there (filtered as p1PeakRatio)
  impactImpulseRatio       the integral of the raw sensor-face average over t* 2.5-3.5 (the
                           impact) / the measured one there: unlike the filtered peak, blind
                           to how the zero-phase filter spreads the impact's ringing
  ...MLS                   the same four read by the wallPressureMLS sensor: the same
                           face from the fluid alone by a first-order MLS fit (the one
                           sensor on which wall treatments compare; issue 13)
  h1RmsErrorTo8, h2RmsErrorTo8
                           the gauges' RMS over the whole record to t* = 8 (the reflected
                           bore reaches H2 at t* 6.5-7.5, after the paper's windows)
Plots: zhou1999Gauges.png, zhou1999Snapshots.png (the paper's instants, nearest
written times).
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
dx = float(sphtools.dictionary_value(".", "system/sphSchemes.variant", "particleSpacing")
           or sphtools.dictionary_value(".", "system/sphSchemes", "particleSpacing"))

# background pressure chi: the probes record the absolute p = chi + gauge; the metric is gauge
# pressure with a dry probe at 0 Pa gauge (issue 13; before 2026-12-24 dry probes counted 0
# absolute, so -paper's chi = 1000 Pa entered the wet samples only)
chi = float(sphtools.dictionary_value(".", "constant/phaseProperties.variant", "backgroundPressure")
            or sphtools.dictionary_value(".", "constant/phaseProperties", "backgroundPressure") or 0.0)

_, gauges = sphtools.postprocessing(".", "gauges", "height")
ts = gauges[:, 0] / TS
h1, h2 = gauges[:, 1] / H, gauges[:, 2] / H

zhou = sphtools.zhou1999_data()
e1t, e1 = zhou["h1"]
e2t, e2 = zhou["h2"]
ept, ep = zhou["p"]


def rms(te, he, lo, hi):
    hi = min(hi, ts.max())
    sel = (te >= lo) & (te <= hi)
    if not sel.any():
        return float("nan")
    return float(np.sqrt(np.mean((np.interp(te[sel], ts, h1 if te is e1t else h2) - he[sel] / H) ** 2)))


h1_rms = rms(e1t, e1, 3.0, 5.5)
h2_rms = rms(e2t, e2, 2.3, 6.3)
h1_rms8 = rms(e1t, e1, 0.0, 8.0)
h2_rms8 = rms(e2t, e2, 0.0, 8.0)
EP2 = float(ep[(ept >= 5.5) & (ept <= 6.5)].max() / (RHO * G * H))   # the measured second peak


def sensor(name):
    """The sensor-face average of probes 'name' (gauge pressure / rho g H, dry = 0), filtered as
    the paper (Allrun: chebyshevFilter 10/20 Hz, 1 dB, zero phase, over the whole record with dry
    samples read as chi; without that file a 0.01 s running mean), and its three ratios."""
    _, pw = sphtools.postprocessing(".", name, "p")
    tp = pw[:, 0] / TS
    # the 90 mm transducer integrates over its face
    p = np.mean(np.where(np.isfinite(pw[:, 1:]), pw[:, 1:] - chi, 0.0), axis=1) / (RHO * G * H)
    filtered = os.path.join("postProcessing", name, "0", "p.filtered")
    if os.path.exists(filtered):
        _, pf = sphtools.read_probe_file(filtered)
        ps = np.interp(pw[:, 0], pf[:, 0], np.mean(pf[:, 1:] - chi, axis=1)) / (RHO * G * H)
        label = "Chebyshev 10/20 Hz (the paper's filter)"
    else:
        win = max(1, int(round(0.01 / max(np.median(np.diff(pw[:, 0])), 1e-9))))
        ps = np.convolve(p, np.ones(win) / win, mode="same")
        label = "0.01 s running mean"
    nan = float("nan")
    sel = (tp >= 2.4) & (tp <= 3.6)
    p1 = float(ps[sel].max() / 0.684) if sel.any() else nan
    sel2 = (tp >= 5.5) & (tp <= 6.5)
    p2 = float(ps[sel2].max() / EP2) if sel2.any() and tp.max() >= 6.5 else nan
    # the time mean of every sample over the window (uniform sampling), against the mean of the
    # measured points there; before 2026-12-24 the raw record was read at the ~60 measured times
    # only, which took the impact's +-2 rho g H ringing as a random +-0.1-0.3 (issue 13)
    selm = (ept >= 3.0) & (ept <= min(5.5, tp.max()))
    selw = (tp >= 3.0) & (tp <= min(5.5, tp.max()))
    pm = float(np.mean(p[selw]) / np.mean(ep[selm] / (RHO * G * H))) if selm.any() and selw.any() else nan
    # the impact's impulse: the integral of the raw record over t* 2.5-3.5 (the rise, the peak
    # and the start of the run-up) against the measured points' there (trapezoids on both); it
    # does not depend on how the filter treats the impact's ringing, which the filtered peak does
    seli = (tp >= 2.5) & (tp <= 3.5)
    sele = (ept >= 2.5) & (ept <= 3.5)
    pi_ = (float(np.trapz(p[seli], tp[seli]) / np.trapz(ep[sele] / (RHO * G * H), ept[sele]))
           if seli.sum() > 1 and sele.sum() > 1 and tp.max() >= 3.5 else nan)
    return {"t": tp, "p": p, "ps": ps, "label": label, "p1": p1, "pm": pm, "p2": p2, "pi": pi_}


wall = sensor("wallPressure")
mls = sensor("wallPressureMLS")
tp, p, ps, filter_label = wall["t"], wall["p"], wall["ps"], wall["label"]
p1_ratio, pm_ratio = wall["p1"], wall["pm"]

plt = sphtools.matplotlib_pyplot()
fig, ax = plt.subplots(3, 1, figsize=(9, 10), sharex=True)
ax[0].plot(ts, h1, "b-", label="twoPhaseSph (single phase)")
ax[0].plot(e1t, e1 / H, "k.", ms=3, label="Zhou et al. (1999)")
ax[0].set_ylabel("H1: h / H"); ax[0].set_title(f"gauge 1 (x = 2.725 m): RMS error t* 3-5.5 = {h1_rms:.3f} H")
ax[1].plot(ts, h2, "b-"); ax[1].plot(e2t, e2 / H, "k.", ms=3)
ax[1].set_ylabel("H2: h / H"); ax[1].set_title(f"gauge 2 (x = 2.228 m): RMS error t* 2.3-6.3 = {h2_rms:.3f} H")
ax[2].plot(tp, p, "b-", lw=0.5, alpha=0.5, label="raw")
ax[2].plot(tp, ps, "b-", label=filter_label)
ax[2].plot(mls["t"], mls["ps"], "g-", lw=1, label="the same face, first-order MLS of the fluid (filtered)")
ax[2].plot(ept, ep / (RHO * G * H), "k.", ms=3, label="Zhou et al. (1999)")
ax[2].set_ylabel(r"$p / \rho g H$")
ax[2].set_title(f"right wall, sensor 0.115-0.205 m: peaks / measured {p1_ratio:.2f}, {wall['p2']:.2f} "
                f"(MLS {mls['p1']:.2f}, {mls['p2']:.2f}), mean t* 3-5.5 {pm_ratio:.2f} (MLS {mls['pm']:.2f})",
                fontsize=10)
ax[2].set_ylim(-1.0, 2.5)
ax[2].set_xlabel(r"$t\sqrt{g/H}$")
for a in ax:
    a.grid(alpha=0.3); a.legend(fontsize=8); a.set_xlim(0, 8)
fig.tight_layout()
fig.savefig("zhou1999Gauges.png", dpi=120)

# snapshots at the paper's instants (Fig. 9), nearest written time
times = sorted((float(d), d) for d in os.listdir(".") if os.path.isfile(os.path.join(d, "particles.h5")))
fig, ax = plt.subplots(2, 2, figsize=(12, 7))
for a, tstar in zip(ax.flat, (5.5, 6.12, 6.5, 7.5)):
    tv, name = min(times, key=lambda x: abs(x[0] - tstar * TS))
    f = h5py.File(os.path.join(name, "particles.h5"), "r")
    fl = f["particles/kind"][:] == 0
    sc = a.scatter(f["particles/x"][:][fl], f["particles/y"][:][fl], c=f["particles/p"][:][fl], s=1, cmap="jet",
                   vmin=0, vmax=RHO * G * H)
    a.set_title(f"t sqrt(g/H) = {tv / TS:.2f} (paper: {tstar})"); a.set_aspect("equal")
    a.set_xlim(0, 3.22); a.set_ylim(0, 1.0)
fig.colorbar(sc, ax=ax, label="p [Pa]")
fig.savefig("zhou1999Snapshots.png", dpi=110)

run = sphtools.run_summary(".")
path = sphtools.write_validation(".", {
    "case": "damBreak/zhou1999", "dx": dx, "particles": run["particles"], "steps": run["steps"],
    "wallTime": run["wallTime"], "particleStepsPerSecond": run["particleStepsPerSecond"],
    "threads": run["threads"], "guardShare": run["guardShare"], "h1RmsError": h1_rms, "h2RmsError": h2_rms, "p1PeakRatio": p1_ratio, "pMeanRatio": pm_ratio,
    "tStarMax": float(ts.max()), "p2PeakRatio": wall["p2"], "p1PeakRatioMLS": mls["p1"], "pMeanRatioMLS": mls["pm"],
    "p2PeakRatioMLS": mls["p2"], "impactImpulseRatio": wall["pi"], "impactImpulseRatioMLS": mls["pi"], "h1RmsErrorTo8": h1_rms8, "h2RmsErrorTo8": h2_rms8,
})
print("wrote zhou1999Gauges.png, zhou1999Snapshots.png and", path)
