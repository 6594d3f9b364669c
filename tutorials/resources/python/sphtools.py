"""Shared helpers for the tutorials' plot and validation scripts.

Reads the OpenFOAM-style files the solver writes (postProcessing/<name>/<t0>/<file>,
log.twoPhaseSph) and writes postProcessing/validation.dat, the one-line summary
(resolution, particles, steps, wall time, particle-steps/s, error metrics) from
which speed-against-error tables are made.

Run with /usr/bin/python3 (Debian's numpy and matplotlib), as etc/RunFunctions does.
"""
import os
import re
import sys

import numpy as np

PROJECT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
REFERENCE = os.path.join(PROJECT, "tests", "data")


def read_probe_file(path):
    """Return (column names, 2-D array with time first) of a postProcessing file."""
    header = []
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if not rows:
                    header.append(s[1:].split())
                continue
            rows.append([float(v) for v in s.split()])
    names = header[-1] if header else []
    return names, np.array(rows, dtype=float).reshape(-1, len(rows[0]) if rows else 0)


def postprocessing(case, function, filename):
    """Concatenate the files of every start-time directory of a function object
    (a restarted run writes a new one), later starts overriding earlier times."""
    base = os.path.join(case, "postProcessing", function)
    if not os.path.isdir(base):
        sys.exit(f"{base}: no such function object output; did the run finish?")
    starts = sorted(os.listdir(base), key=float)
    names, data = None, None
    for s in starts:
        p = os.path.join(base, s, filename)
        if not os.path.exists(p):
            continue
        n, d = read_probe_file(p)
        if data is None or len(d) == 0:
            names, data = n, d
        else:
            data = np.vstack([data[data[:, 0] < d[0, 0]], d])
    if data is None:
        sys.exit(f"{base}/*/{filename}: not found")
    return names, data


def run_summary(case, app="twoPhaseSph"):
    """Parse the 'Run summary' line of log.<app> (and the guard's line after it: guardShare, its
    corrections per fluid particle and step; nan where the guard is off)."""
    path = os.path.join(case, f"log.{app}")
    nan = float("nan")
    out = {"particles": nan, "steps": nan, "wallTime": nan, "particleStepsPerSecond": nan, "threads": nan,
           "guardShare": nan}
    if not os.path.exists(path):
        return out
    pat = re.compile(r"Run summary: (\d+) particles, (\d+) steps, ([0-9.eE+-]+) s wall, "
                     r"([0-9.eE+-]+) particle-steps/s, .*?(\d+) thread")
    # the wall-penetration guard's corrections per fluid particle and step (absent: guard off)
    guard = re.compile(r"Wall penetration guard: \d+ particle corrections .*?, ([0-9.eE+-]+) of the fluid "
                       r"particles per step")
    with open(path) as f:
        for line in f:
            m = pat.search(line)
            if m:
                out = {"particles": int(m.group(1)), "steps": int(m.group(2)),
                       "wallTime": float(m.group(3)), "particleStepsPerSecond": float(m.group(4)),
                       "threads": int(m.group(5)), "guardShare": nan}
            g = guard.search(line)
            if g:
                out["guardShare"] = float(g.group(1))
    return out


def dictionary_value(case, relpath, key):
    """Value of a top-level 'key value;' entry of a case dictionary (simple files)."""
    with open(os.path.join(case, relpath)) as f:
        text = re.sub(r"/\*.*?\*/", "", f.read(), flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"(?m)^\s*" + re.escape(key) + r"\s+([^;]+);", text)
    return m.group(1).strip() if m else None


def write_validation(case, fields):
    """postProcessing/validation.dat: '# key ...' then 'value ...'."""
    return write_validation_rows(case, [fields])


def zhou1999_data():
    """The Zhou et al. (1999) records of tests/data/damBreak as {name: (t*, value)} for
    name h1, h2 [m] and p [Pa], on t* = (t_raw - 3.40) sqrt(g/H), H = 0.6 m (the dam is
    released at t_raw = 3.40 s; tests/data/damBreak/README.md)."""
    ts = np.sqrt(0.6 / 9.81)
    out = {}
    for key, name in (("h1", "zhou1999_h1_raw.csv"), ("h2", "zhou1999_h2_raw.csv"), ("p", "zhou1999_p2_raw.csv")):
        d = read_csv("damBreak/" + name)
        out[key] = ((d[:, 0] - 3.40) / ts, d[:, 1])
    return out


def read_csv(name):
    """A reference CSV of tests/data (header line skipped)."""
    return np.loadtxt(os.path.join(REFERENCE, name), delimiter=",", skiprows=1)


def matplotlib_pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


# --- sloshing: linear forced-surge theory and the tank-frame checks ---------------

def surge_displacement(t, A, omega, function="cos"):
    """Tank displacement X(t) = A cos(omega t) or A sin(omega t) of motion type
    oscillatingLinear (constant/motionProperties, rampTime 0) and its second derivative."""
    t = np.asarray(t, dtype=float)
    if function == "cos":
        return A * np.cos(omega * t), -A * omega ** 2 * np.cos(omega * t)
    if function == "sin":
        return A * np.sin(omega * t), -A * omega ** 2 * np.sin(omega * t)
    raise ValueError(f"function must be 'cos' or 'sin', not {function!r}")


def linear_surge_modes(t, L, h, A, omega, function="cos", g=9.81, modes=25):
    """Mode amplitudes a_n(t) [m] of the linear forced-surge solution of a rectangular tank
    (shared/reference/README.md, "Linear forced-surge solution"): tank length L, depth h,
    X = A cos(omega t) (or sin), water at rest (lab frame) and flat at t = 0, no damping.
    Odd n = 1, 3, ..., 2 modes - 1 only (the even ones are not forced):
        a_n'' + w_n^2 a_n = K_n X'',  K_n = 4 L w_n^2 / (g n^2 pi^2),
        w_n^2 = g k_n tanh(k_n h),   k_n = n pi / L,
    a_n(0) = 0 and a_n'(0) = K_n X'(0): with sin the tank starts impulsively at speed
    A omega under water at rest (the delta in X'' at t = 0), as a run with rampTime 0 does;
    with cos it starts at rest (a_n'(0) = 0).
    Returns (n, k_n, w_n, a) with a of shape (modes, len(t))."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    n = np.arange(1, 2 * modes, 2, dtype=float)
    k = n * np.pi / L
    wn = np.sqrt(g * k * np.tanh(k * h))
    K = 4.0 * L * wn ** 2 / (g * n ** 2 * np.pi ** 2)
    if np.any(np.isclose(wn, omega, rtol=1e-9, atol=0.0)):
        raise ValueError(f"omega = {omega} is a natural frequency: the undamped response is unbounded")
    wt, wnt = np.outer(np.ones_like(n), omega * t), np.outer(wn, t)
    d = (wn ** 2 - omega ** 2)[:, None]
    if function == "cos":
        a = -(K * A * omega ** 2)[:, None] * (np.cos(wt) - np.cos(wnt)) / d
    elif function == "sin":
        a = (K * A * omega)[:, None] * (wn[:, None] * np.sin(wnt) - omega * np.sin(wt)) / d
    else:
        raise ValueError(f"function must be 'cos' or 'sin', not {function!r}")
    return n, k, wn, a


def linear_surge_elevation(x, t, L, h, A, omega, function="cos", g=9.81, modes=25):
    """Free-surface elevation zeta(x, t) [m] above the mean surface, tank frame (x from the
    left wall, 0 <= x <= L), of the linear forced-surge solution (linear_surge_modes):
    zeta = sum over odd n of a_n(t) cos(k_n x). x a number: an array over t."""
    n, k, wn, a = linear_surge_modes(t, L, h, A, omega, function, g, modes)
    return np.cos(np.outer(np.atleast_1d(x), k)) @ a if np.ndim(x) else np.cos(k * x) @ a


def linear_surge_centroid(t, L, h, A, omega, function="cos", g=9.81, modes=25):
    """Horizontal centre of mass of the water in the tank frame minus L/2 [m], linear theory:
    the water fills 0 < y < h + zeta(x), so x_c - L/2 = int (x - L/2) zeta dx / (L h)
    = -sum a_n 2 L / (n^2 pi^2 h). (Add X(t) - X(0) for the lab frame, e.g. to compare
    with momentum.dat of the energy function object.)"""
    n, k, wn, a = linear_surge_modes(t, L, h, A, omega, function, g, modes)
    return -(2.0 * L / (n ** 2 * np.pi ** 2 * h)) @ a


def linear_surge_self_check(L=1.73, h=0.6, A=0.032, omega=2 * np.pi / 1.3, function="cos", g=9.81,
                            modes=25, t_end=6.0):
    """Largest error of linear_surge_modes against a direct numerical integration of the mode
    equations (scipy's DOP853, rtol 1e-10, from a_n(0) = 0, a_n'(0) = K_n X'(0)) up to t_end,
    relative to the largest |a_n| of the integrated solution of each mode, over all modes. A
    correct closed form gives a few 1e-9 (measured); a sign or factor error gives O(1)."""
    from scipy.integrate import solve_ivp
    n = np.arange(1, 2 * modes, 2, dtype=float)
    k = n * np.pi / L
    wn = np.sqrt(g * k * np.tanh(k * h))
    K = 4.0 * L * wn ** 2 / (g * n ** 2 * np.pi ** 2)
    ts = np.linspace(0.0, t_end, 601)

    def rhs(t, y):
        a, da = y[:modes], y[modes:]
        return np.concatenate([da, K * surge_displacement(t, A, omega, function)[1] - wn ** 2 * a])
    dX0 = A * omega if function == "sin" else 0.0     # X'(0)
    y0 = np.concatenate([np.zeros(modes), K * dX0])
    sol = solve_ivp(rhs, (0.0, t_end), y0, t_eval=ts, method="DOP853",
                    rtol=1e-10, atol=1e-14)
    a = linear_surge_modes(ts, L, h, A, omega, function, g, modes)[3]
    scale = np.abs(sol.y[:modes]).max(axis=1)
    return float((np.abs(a - sol.y[:modes]).max(axis=1) / scale).max())


def correlation(a, b):
    """Pearson correlation coefficient of two equally sampled signals (NaNs dropped pairwise)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    m = np.isfinite(a) & np.isfinite(b)
    a, b = a[m] - a[m].mean(), b[m] - b[m].mean()
    return float(np.sum(a * b) / np.sqrt(np.sum(a * a) * np.sum(b * b)))


def saved_times(case):
    """(time, directory) of every time directory of a case with a particles.h5, sorted."""
    out = []
    for d in os.listdir(case):
        if os.path.isfile(os.path.join(case, d, "particles.h5")):
            try:
                out.append((float(d), d))
            except ValueError:
                pass
    return sorted(out)


def surge_to_tank_frame(A, omega, function="cos", direction=(1.0, 0.0)):
    """The lab -> tank mapping of motion oscillatingLinear with rampTime 0 (the walls move by
    X(t) - X(0), PrescribedMotion.H), as f(x, y, t) -> (x_tank, y_tank), for
    particles_inside_tank."""
    e = np.asarray(direction, dtype=float)
    e = e / np.hypot(*e)

    def to_tank(x, y, t):
        s = surge_displacement(t, A, omega, function)[0] - surge_displacement(0.0, A, omega, function)[0]
        return x - s * e[0], y - s * e[1]
    return to_tank


def particles_inside_tank(case, to_tank_frame, xmin, xmax, ymin, ymax):
    """Check that every fluid particle of every saved time of a case (<t>/particles.h5, kind 0)
    lies inside the tank xmin <= x <= xmax, ymin <= y <= ymax in the tank frame.
    to_tank_frame(x, y, t) maps lab positions (arrays) at time t (the file's 'time'
    attribute) to tank-frame positions (e.g. surge_to_tank_frame). Returns a dict: times
    (number checked), checked (particle-times), outside (particle-times outside), worst
    (largest distance outside the tank [m], 0 if none), first (time, id, x_tank, y_tank) of
    the first particle outside, or None; minWallGap: the smallest distance of a fluid particle
    inside the tank to the tank outline [m]."""
    import h5py
    out = {"times": 0, "checked": 0, "outside": 0, "worst": 0.0, "first": None,
           "minWallGap": float("inf")}
    for _, d in saved_times(case):
        with h5py.File(os.path.join(case, d, "particles.h5"), "r") as f:
            t = float(f.attrs["time"])
            fluid = f["particles/kind"][:] == 0
            x, y = f["particles/x"][:][fluid], f["particles/y"][:][fluid]
            ids = f["particles/id"][:][fluid]
        xt, yt = to_tank_frame(x, y, t)
        xt, yt = np.asarray(xt, dtype=float), np.asarray(yt, dtype=float)
        gap = np.minimum.reduce([xt - xmin, xmax - xt, yt - ymin, ymax - yt])
        bad = gap < 0
        out["times"] += 1
        out["checked"] += int(gap.size)
        if gap.size:
            out["minWallGap"] = min(out["minWallGap"], float(gap[~bad].min()) if (~bad).any() else 0.0)
        if bad.any():
            out["outside"] += int(bad.sum())
            out["worst"] = max(out["worst"], float(-gap[bad].min()))
            if out["first"] is None:
                i = int(np.flatnonzero(bad)[0])
                out["first"] = (t, int(ids[i]), float(xt[i]), float(yt[i]))
    return out



def check_no_crossing(case, name, to_tank_frame, xmin, xmax, ymin, ymax, min_times):
    """The no-crossing check of the moving-tank tutorial tests: every fluid particle of every
    saved time of case inside the tank in its frame (particles_inside_tank), at least
    min_times saved times, and the same check in the lab frame finding particles outside (a
    control: the check can see a crossing). Prints one report line (and the failures) under
    name; returns whether all three hold."""
    r = particles_inside_tank(case, to_tank_frame, xmin, xmax, ymin, ymax)
    lab = particles_inside_tank(case, lambda x, y, t: (x, y), xmin, xmax, ymin, ymax)
    print(f"{name}: {r['times']} saved times, {r['checked']} particle-times; tank frame: {r['outside']} outside "
          f"(worst {1000 * r['worst']:.2f} mm), nearest to a wall {1000 * r['minWallGap']:.2f} mm; "
          f"lab frame (control): {lab['outside']} outside, worst {1000 * lab['worst']:.1f} mm; "
          f"wall-penetration guard: {guard_corrections(case)} particle corrections")
    ok = True
    if r["times"] < min_times:
        print(f"  FAIL: only {r['times']} saved times (expected at least {min_times})"); ok = False
    if r["outside"]:
        t, pid, x, y = r["first"]
        print(f"  FAIL: particle {pid} outside the tank at t = {t:g} s: ({x:.4f}, {y:.4f}) in the tank frame"); ok = False
    if not lab["outside"]:
        print("  FAIL: the lab-frame control finds no particle outside: the check cannot see a crossing"); ok = False
    return ok

def write_validation_rows(case, rows):
    """postProcessing/validation.dat with one line per variant: '# key ...' (the keys of the
    first row) then one 'value ...' line per row (a dict each; a key it lacks is written nan).
    The first line is the case itself, so readers of write_validation's one-line files read
    the same first line."""
    path = os.path.join(case, "postProcessing", "validation.dat")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    keys = list(rows[0])

    def fmt(v):
        if isinstance(v, float):
            return f"{v:.6g}"
        return str(v)
    with open(path + ".tmp", "w") as f:
        f.write("# " + " ".join(keys) + "\n")
        for r in rows:
            f.write(" ".join(fmt(r.get(k, float("nan"))) for k in keys) + "\n")
    os.replace(path + ".tmp", path)
    return path


# --- rolling tank (sloshing/chen2013Roll, tests/regression/slowRoll.sh) ---------------------

def roll_angle(t, theta0, omega, ramp_time=0.0):
    """Roll angle theta(t) [rad] of motion type oscillatingRotating (constant/motionProperties):
    theta = r(t) theta0 sin(omega t), counter-clockwise positive, with the ramp
    r = (1 - cos(pi t / T_r)) / 2 for t < T_r, else 1 (PrescribedMotion.H)."""
    t = np.asarray(t, dtype=float)
    r = np.ones_like(t)
    if ramp_time > 0:
        r = np.where(t < ramp_time, 0.5 * (1.0 - np.cos(np.pi * t / ramp_time)), 1.0)
    return r * theta0 * np.sin(omega * t)


def roll_to_tank_frame(origin, theta0, omega, ramp_time=0.0):
    """The lab -> tank mapping of motion oscillatingRotating (the walls turn by theta(t) about
    origin, theta(0) = 0, so the tank frame is the geometry's frame), as f(x, y, t) ->
    (x_tank, y_tank) for particles_inside_tank: r_tank = o + R(-theta) (r - o)."""
    ox, oy = float(origin[0]), float(origin[1])

    def to_tank(x, y, t):
        th = float(roll_angle(t, theta0, omega, ramp_time))
        c, s = np.cos(th), np.sin(th)
        dx, dy = np.asarray(x) - ox, np.asarray(y) - oy
        return ox + c * dx + s * dy, oy - s * dx + c * dy
    return to_tank


def roll_quasistatic_pressure(theta, sensor, depth, xmin=0.0, xmax=1.0, origin=(0.5, 0.0), rho=1000.0,
                              g=9.81):
    """Hydrostatic pressure [Pa] at a tank-frame point `sensor` (x, y) of a rectangular tank
    (side walls xmin, xmax, bottom y = 0, still water `depth` deep) tilted by theta [rad]
    (array or number, counter-clockwise, about `origin`) with the water at rest in it: the
    free surface is horizontal in the lab and, by area conservation, passes through the tank-
    frame point ((xmin + xmax) / 2, depth) while it crosses both side walls (|tan theta|
    (xmax - xmin) / 2 < depth, else ValueError; the lid is not checked). p = rho g (c - y_s),
    c and y_s the lab heights of that point and of the sensor; 0 where the sensor is dry.
    For the Chen et al. (2013) tank rolled about the bottom centre: c = 0.3 cos(theta) and,
    for the sensor (0, 0.2), y_s = 0.2 cos(theta) - 0.5 sin(theta)."""
    th = np.asarray(theta, dtype=float)
    if np.any(np.abs(np.tan(th)) * 0.5 * (xmax - xmin) >= depth):
        raise ValueError("roll_quasistatic_pressure: the tilted free surface reaches the bottom")
    ox, oy = float(origin[0]), float(origin[1])

    def lab_height(px, py):
        return oy + np.sin(th) * (px - ox) + np.cos(th) * (py - oy)
    c = lab_height(0.5 * (xmin + xmax), depth)
    ys = lab_height(float(sensor[0]), float(sensor[1]))
    return rho * g * np.maximum(c - ys, 0.0)


def guard_corrections(case, app="twoPhaseSph"):
    """Particle corrections of the wall-penetration guard from log.<app> ('Wall penetration
    guard: N particle corrections'); None if the line is missing (guard off, or no log)."""
    path = os.path.join(case, f"log.{app}")
    if not os.path.exists(path):
        return None
    n = None
    with open(path) as f:
        for line in f:
            m = re.search(r"Wall penetration guard: (\d+) particle corrections", line)
            if m:
                n = int(m.group(1))
    return n


# --- wedge entry (wedgeEntry/zhao1996, tests/regression/zhao1996Tutorial.sh) ---------------

def wedge_entry_theory(t, V0=6.15, beta_deg=30.0, breadth=0.5, rho=1000.0, mass=None, g=9.81,
                       theory="wagner"):
    """Early-stage water entry of a 2D wedge (deadrise beta, breadth B) whose apex touches the
    still surface at t = 0 with the downward speed V0, per unit length
    (shared/reference/README.md, "Wedge entry"): wetted half-width c = k zeta, zeta the
    penetration, k = pi / (2 tan beta) (Wagner) or 1 / tan beta (von Karman, theory
    "vonKarman"); added mass m_a = rho pi c^2 / 2; force F = d(m_a V)/dt.
    mass None: constant speed V0, F = rho pi k^2 V0^3 t (Wagner pi^3 rho V^3 t / (4 tan^2 beta),
    von Karman pi rho V^3 t / tan^2 beta). mass M [kg/m]: free fall,
    d/dt[(M + m_a) V] = M g, so (M + m_a(zeta)) V = M (V0 + g t), zeta' = V (integrated with
    RK4 on 4000 steps to the last t), F = M (g - dV/dt) (upward on the wedge).
    Valid until the chine wets (c = B/2). Returns a dict of arrays over t (V downward, zeta,
    c, F; nan after the chine wetting) and the scalars tWet, zetaWet, VWet (speed at the
    chine wetting, interpolated; nan if t ends before it)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    tb = np.tan(np.radians(beta_deg))
    k = np.pi / (2.0 * tb) if theory == "wagner" else 1.0 / tb if theory == "vonKarman" else None
    if k is None:
        raise ValueError(f"theory must be 'wagner' or 'vonKarman', not {theory!r}")
    zetaWet = 0.5 * breadth / k
    if mass is None:
        zeta = V0 * t
        V = np.full_like(t, V0)
        F = rho * np.pi * k ** 2 * V0 ** 3 * t
        tWet, VWet = zetaWet / V0, V0
    else:
        M = float(mass)
        tt = np.linspace(0.0, max(float(t.max()), 1e-12), 4001)
        dt = tt[1] - tt[0]

        def speed(ti, z):
            return M * (V0 + g * ti) / (M + 0.5 * rho * np.pi * (k * z) ** 2)
        z = np.zeros_like(tt)
        for i in range(len(tt) - 1):
            ti, zi = tt[i], z[i]
            a1 = speed(ti, zi)
            a2 = speed(ti + dt / 2, zi + dt / 2 * a1)
            a3 = speed(ti + dt / 2, zi + dt / 2 * a2)
            a4 = speed(ti + dt, zi + dt * a3)
            z[i + 1] = zi + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        Vt = speed(tt, z)
        At = np.gradient(Vt, tt)
        zeta, V = np.interp(t, tt, z), np.interp(t, tt, Vt)
        F = M * (g - np.interp(t, tt, At))
        if z[-1] >= zetaWet:
            tWet = float(np.interp(zetaWet, z, tt))
            VWet = float(np.interp(tWet, tt, Vt))
        else:
            tWet = VWet = float("nan")
    wet = zeta > zetaWet
    nan = np.where(wet, np.nan, 1.0)
    return {"t": t, "V": V * nan, "zeta": zeta * nan, "c": k * zeta * nan, "F": F * nan,
            "tWet": tWet, "zetaWet": zetaWet, "VWet": VWet, "k": k}


def wedge_corners(xc, yc, theta=0.0, breadth=0.5, beta_deg=30.0):
    """Corners (apex, right chine, left chine) [3 x 2] of a wedge of breadth B and deadrise beta
    whose triangle's centroid is at (xc, yc) (the centreOfMass of constant/motionProperties),
    turned by theta [rad] counter-clockwise about it; apex down when theta = 0."""
    hw = 0.5 * breadth * np.tan(np.radians(beta_deg))
    local = np.array([(0.0, -2.0 * hw / 3.0), (0.5 * breadth, hw / 3.0), (-0.5 * breadth, hw / 3.0)])
    c, s = np.cos(theta), np.sin(theta)
    return np.column_stack([xc + c * local[:, 0] - s * local[:, 1], yc + s * local[:, 0] + c * local[:, 1]])


def fluid_inside_body(case, body, corners_of, min_times=1):
    """Fluid particles (kind 0) inside a rigid body's polygon at every saved time of a case.
    The body's state at each saved time (the file's 'time' attribute) is interpolated from
    postProcessing/<body>/*/bodyState.dat of a forces function object (x, y, theta columns);
    corners_of(x, y, theta) gives the polygon's corners (e.g. wedge_corners). The depth of a
    particle inside is its distance to the nearest edge. Returns a dict: times (number
    checked), inside (particle-times inside), deepest [m] (0 if none), worst (time, id, x, y,
    depth, phase) of the deepest, or None."""
    import h5py
    from matplotlib.path import Path
    _, s = postprocessing(case, body, "bodyState.dat")
    out = {"times": 0, "inside": 0, "deepest": 0.0, "worst": None}
    for _, d in saved_times(case):
        with h5py.File(os.path.join(case, d, "particles.h5"), "r") as f:
            t = float(f.attrs["time"])
            fluid = f["particles/kind"][:] == 0
            x, y = f["particles/x"][:][fluid], f["particles/y"][:][fluid]
            ids, phase = f["particles/id"][:][fluid], f["particles/phase"][:][fluid]
        bx, by, bth = (float(np.interp(t, s[:, 0], s[:, j])) for j in (1, 2, 3))
        poly = np.asarray(corners_of(bx, by, bth), dtype=float)
        out["times"] += 1
        xy = np.column_stack([x, y])
        ins = Path(poly).contains_points(xy)
        if not ins.any():
            continue
        out["inside"] += int(ins.sum())
        p = xy[ins]
        depth = np.full(len(p), np.inf)
        for i in range(len(poly)):
            a, b = poly[i], poly[(i + 1) % len(poly)]
            e = (b - a) / np.hypot(*(b - a))
            depth = np.minimum(depth, np.abs((p[:, 0] - a[0]) * e[1] - (p[:, 1] - a[1]) * e[0]))
        j = int(np.argmax(depth))
        if depth[j] > out["deepest"]:
            out["deepest"] = float(depth[j])
            out["worst"] = (t, int(ids[ins][j]), float(p[j, 0]), float(p[j, 1]), float(depth[j]),
                            int(phase[ins][j]))
    if out["times"] < min_times:
        raise RuntimeError(f"{case}: only {out['times']} saved times (expected at least {min_times})")
    return out


def wedge_penetration(case, breadth, beta_deg, dx, min_times=1, body="wedge", label=""):
    """The regression tests' check that no fluid particle enters a wedge (tolerance 0), with a
    control that can see a crossing: fluid_inside_body with the wedge's triangle
    (wedge_corners), and with the triangle grown about its centroid so that its faces lie 1 dx
    further out (by 1 + dx / inradius), which must hold the fluid wetting the faces.
    Returns (ok, lines): ok when nothing is inside and the control finds fluid; lines say what
    was found (label prefixes the first)."""
    corners = lambda x, y, th: wedge_corners(x, y, th, breadth, beta_deg)  # noqa: E731
    r = fluid_inside_body(case, body, corners, min_times)
    hw = 0.5 * breadth * np.tan(np.radians(beta_deg))
    grow = 1.0 + dx / (breadth * hw / (breadth + 2.0 * np.hypot(0.5 * breadth, hw)))
    big = fluid_inside_body(case, body, lambda x, y, th: (
        lambda q: np.array([x, y]) + grow * (q - np.array([x, y])))(corners(x, y, th)))
    lines = [f"{label}{r['times']} written times, {r['inside']} fluid particle-times inside the wedge, "
             f"deepest {r['deepest'] / dx:.3f} dx (tolerance 0)"]
    ok = True
    if r["inside"]:
        t, pid, x, y, depth, phase = r["worst"]
        lines.append(f"  FAIL: particle {pid} (phase {phase}) {depth / dx:.3f} dx inside the wedge at t = {t:g} s, "
                     f"({x:.4f}, {y:.4f})")
        ok = False
    lines.append(f"  control, faces 1 dx further out: {big['inside']} fluid particle-times inside")
    if not big["inside"]:
        lines.append("  FAIL: the control finds no fluid next to the wedge: the check cannot see a crossing")
        ok = False
    return ok, lines
