#!/usr/bin/env bash
# CLI test of chebyshevFilter: -help, bad command lines (exit 2), bad input
# (exit 1 naming the file or the line), a probe file round trip through
# stdin, a two-block stream, -output, irregular input, and the real
# pipeline probeParticles -stdout | chebyshevFilter on a small synthetic case.
# Checked values and tolerances:
#   round trip: p = 1000 + 50 sin(2 pi 2 t) Pa + white noise (sigma 10 Pa,
#     seed 1), 20 s at 1 kHz, the paper's filter (-passband 10 -stopband 20
#     -ripple 1: order 5), zero-phase. Noise (output minus |H(2 Hz)|^2 x the
#     clean sine, over 2 s .. 18 s) reduced by a factor between 6 and 10: the
#     white-noise factor of |H|^2 from eq. (A1), 1/sqrt(mean |H|^4 over
#     0 .. Nyquist) = 7.8, within the scatter of a std estimate over ~110
#     independent output samples (+-10 %) and with margin. The 2 Hz amplitude
#     is |H(2 Hz)|^2 x 50 within 0.5 % (the noise left in the passband
#     moves a least-squares amplitude by ~0.1 %); the mean over the window
#     equals the input's within 0.02 Pa (DC gain 1; the noise's own mean
#     there is ~0.08 Pa, so 1000 itself is no fair reference).
#   pipeline: hydrostatic p = rho g (H(t) - y) at a probe, H(t) = 0.15 + 0.01
#     sin(2 pi t) + noise (sigma 1 mm), saved every 0.01 s for 3 s; order 2
#     cutoff 5 Hz, zero-phase: the noise (vs rho g (H_clean - y) with the
#     1 Hz part scaled by |H(1 Hz)|^2) is reduced at least 2x (white-noise
#     factor of |H|^2 from eq. (A1): 3.25; 2x leaves room for the scatter of
#     a std over ~30 independent samples in 2 s).
# Run by ctest as: bash chebyshevFilter.sh <binDir> <sourceDir>; exit 0 = pass.
set -euo pipefail

binDir="$(cd "${1:?usage: chebyshevFilter.sh <binDir> <sourceDir>}" && pwd -P)"
app="$binDir/chebyshevFilter"
python=/usr/bin/python3   # Debian's, with numpy (not the pyenv one first on PATH)

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

if [ ! -x "$app" ]; then
    echo "FAIL: $app not built" >&2
    exit 1
fi

#------------------------------------------------------------------------------
# Command line
run "$app" -help
check "-help exits 0" test "$status" -eq 0
check "-help prints the usage" contains "$out" "chebyshevFilter (-order N -cutoff HZ"
check "-help says zero-phase is the default" contains "$out" "Zero-phase is the default"
check "-help says the output is on the uniform grid" contains "$out" "The output is then on that"
check "-help cites the paper's appendix" contains "$out" "appendix"
check "-help lists -skipNaN" contains "$out" "-skipNaN"
run "$app" -bogus
check "unknown option exits 2" test "$status" -eq 2
check "unknown option is named" contains "$err" "bogus"
run "$app" -order 5
check "-order without -cutoff exits 2" test "$status" -eq 2
check "-order without -cutoff: message" contains "$err" "-order needs -cutoff"
run "$app" "$tmp/a" "$tmp/b" -order 5 -cutoff 10
check "two input files exit 2" test "$status" -eq 2
check "two input files: message" contains "$err" "at most one input file"
run "$app" -order 5 -cutoff 10 -passband 10 -stopband 20
check "both designs exit 2" test "$status" -eq 2
run "$app" -order five -cutoff 10
check "non-integer -order exits 2" test "$status" -eq 2
run "$app" -order 5 -cutoff 10 -dt -1
check "negative -dt exits 2" test "$status" -eq 2
run "$app" -order 5 -cutoff 10 -attenuation 30
check "-attenuation with the -order design exits 2" test "$status" -eq 2

#------------------------------------------------------------------------------
# Bad input
run "$app" -order 5 -cutoff 10 "$tmp/noSuchFile"
check "missing file exits 1" test "$status" -eq 1
check "missing file is named" contains "$err" "$tmp/noSuchFile"

printf '# Time p\n0 1\n0.001 2\n0.002 3\n0.0015 4\n0.003 5\n' > "$tmp/backwards"
run "$app" -order 5 -cutoff 10 "$tmp/backwards"
check "non-monotonic time exits 1" test "$status" -eq 1
check "non-monotonic time names the line" contains "$err" "$tmp/backwards:5: time 0.0015 is not after the previous time 0.002 (line 4)"
check "nothing on stdout on an error" test -z "$out"

printf '# Time p\n0 1\n0.001 nan\n0.002 3\n' > "$tmp/nan"
run "$app" -order 5 -cutoff 10 "$tmp/nan"
check "NaN exits 1" test "$status" -eq 1
check "NaN names the line, -fillNaN and -skipNaN" contains "$err" \
    "$tmp/nan:3: column 'p' is NaN (a dry probe: use -fillNaN VALUE to read it as VALUE, e.g. 0 Pa gauge, or -skipNaN"
run "$app" -order 5 -cutoff 10 -fillNaN 0 -skipNaN "$tmp/nan"
check "-fillNaN with -skipNaN is a usage error" test "$status" -eq 2
check "-fillNaN with -skipNaN says not both" contains "$err" "not both"

"$python" -c "
for i in range(100): print('%.10g %.10g' % (i * 1e-3, i))" > "$tmp/short"
run "$app" -passband 10 -stopband 20 "$tmp/short"
check "too few samples exits 1" test "$status" -eq 1
check "too few samples says how many are needed" contains "$err" "100 samples on the grid (step 0.001 s), the filter (Type-I Chebyshev low-pass, order 5, cutoff 10 Hz, ripple 1 dB) needs at least 820"
run "$app" -order 5 -cutoff 600 "$tmp/short"
check "cutoff above Nyquist exits 1" test "$status" -eq 1
check "cutoff above Nyquist gives the Nyquist frequency" contains "$err" "cutoff 600 Hz is at or above the Nyquist frequency 500 Hz"

#------------------------------------------------------------------------------
# Round trip through stdin: a probe file with a noisy sine
"$python" - "$tmp/probe" <<'PY'
import sys, numpy as np
fs, T = 1000.0, 20.0
t = np.arange(int(T * fs) + 1) / fs
rng = np.random.default_rng(1)
p0 = 1000 + 50 * np.sin(2 * np.pi * 2 * t) + 10 * rng.standard_normal(t.size)
p1 = -0.25 + 0 * t
with open(sys.argv[1], "w") as f:
    f.write("# Probe 0 (3.22 0.16)\n# Probe 1 (3.22 0.5)\n# Time              0                 1\n")
    for a, b, c in zip(t, p0, p1):
        f.write("%-18.10g%-18.10g%.10g\n" % (a, b, c))
PY
stdin="$tmp/probe" run "$app" -passband 10 -stopband 20 -ripple 1
check "stdin round trip exits 0" test "$status" -eq 0
printf '%s\n' "$out" > "$tmp/probe.filtered"
check "designed order 5 reported on stderr" contains "$err" "designed order 5"
check "grid step reported on stderr" contains "$err" "grid step 0.001 s (regular input)"
check "log ends with End" test "$(tail -n 1 <<< "$err")" = "End"
check "header comments kept" test "$(grep '^#' "$tmp/probe.filtered" | grep -v chebyshevFilter)" = "$(grep '^#' "$tmp/probe")"
check "one comment line added, before the column line" \
    test "$(sed -n 3p "$tmp/probe.filtered" | cut -c1-20)" = "# chebyshevFilter: T"
check "added comment names the mode and grid step" contains "$(sed -n 3p "$tmp/probe.filtered")" "zero-phase (forward-backward: magnitude |H|^2), grid step 0.001 s"
check "same number of rows" test "$(grep -vc '^#' "$tmp/probe.filtered")" -eq "$(grep -vc '^#' "$tmp/probe")"
"$python" - "$tmp/probe" "$tmp/probe.filtered" <<'PY' && pass "noise reduced 6-10x, 2 Hz amplitude and mean kept" || failed "noise reduction (see above)"
import sys, numpy as np
a = np.loadtxt(sys.argv[1]); b = np.loadtxt(sys.argv[2])
assert a.shape == b.shape, (a.shape, b.shape)
assert np.array_equal(a[:, 0], b[:, 0]), "times changed"
fs = 1000.0
eps = np.sqrt(10 ** 0.1 - 1)
def H2(f):   # eq. (A1) at the pre-warped frequency, squared (zero-phase)
    x = np.tan(np.pi * f / fs) / np.tan(np.pi * 10 / fs)
    T = np.cos(5 * np.arccos(x)) if x <= 1 else np.cosh(5 * np.arccosh(x))
    return 1 / (1 + eps ** 2 * T ** 2)
t = a[:, 0]; s = 50 * np.sin(2 * np.pi * 2 * t)
i = (t >= 2) & (t <= 18)
nIn = np.std(a[i, 1] - 1000 - s[i]); nOut = np.std(b[i, 1] - 1000 - H2(2) * s[i])
G = np.c_[np.sin(2 * np.pi * 2 * t[i]), np.cos(2 * np.pi * 2 * t[i]), np.ones(i.sum())]
c = np.linalg.lstsq(G, b[i, 1], rcond=None)[0]
amp = np.hypot(c[0], c[1])
mIn = np.linalg.lstsq(G, a[i, 1], rcond=None)[0][2]
print("measured: noise %.3f -> %.3f Pa (factor %.2f, expected 7.8), 2 Hz amplitude %.4f (expected %.4f), mean %.4f (input %.4f)"
      % (nIn, nOut, nIn / nOut, amp, 50 * H2(2), c[2], mIn))
assert 6 < nIn / nOut < 10, "noise reduction factor %.2f" % (nIn / nOut)
assert abs(amp / (50 * H2(2)) - 1) < 5e-3, amp
assert abs(c[2] - mIn) < 0.02, (c[2], mIn)
assert np.allclose(b[:, 2], -0.25, atol=1e-9), "a constant column changed"
PY

# -output FILE (atomic), -causal
run "$app" -passband 10 -stopband 20 -causal -output "$tmp/out.dat" "$tmp/probe"
check "-output exits 0" test "$status" -eq 0
check "-output: nothing on stdout" test -z "$out"
check "-output writes the file" test -s "$tmp/out.dat"
check "-output leaves no temporary" test -z "$(ls "$tmp" | grep '\.tmp\.' || true)"
check "-causal is named in the comment" grep -q "causal (one forward pass)" "$tmp/out.dat"
check "-causal output differs from zero-phase" bash -c "! cmp -s '$tmp/out.dat' '$tmp/probe.filtered'"
run "$app" -passband 10 -stopband 20 -output "$tmp/noSuchDir/out.dat" "$tmp/probe"
check "-output into a missing directory exits 1" test "$status" -eq 1

#------------------------------------------------------------------------------
# A two-block stream (as probeParticles -stdout writes), different steps
"$python" - "$tmp/twoBlocks" <<'PY'
import sys, numpy as np
with open(sys.argv[1], "w") as f:
    for name, dt, n in (("wallPressure p", 1e-3, 3000), ("gauges height", 2e-3, 2000)):
        f.write("# %s\n# Probe 0 (1 2)\n# Time              0\n" % name)
        t = np.arange(n) * dt
        for a, b in zip(t, np.sin(2 * np.pi * t) + 0.1 * np.sin(2 * np.pi * 100 * t)):
            f.write("%-18.10g%.10g\n" % (a, b))
        f.write("\n")
PY
stdin="$tmp/twoBlocks" run "$app" -passband 10 -stopband 20 -
check "two-block stream exits 0" test "$status" -eq 0
printf '%s\n' "$out" > "$tmp/twoBlocks.filtered"
check "two-block stream: both block headers kept" \
    test "$(grep -c -e '^# wallPressure p$' -e '^# gauges height$' "$tmp/twoBlocks.filtered")" -eq 2
check "two-block stream: one comment per block" test "$(grep -c '^# chebyshevFilter' "$tmp/twoBlocks.filtered")" -eq 2
check "two-block stream: each block on its own step" \
    bash -c "grep '^# chebyshevFilter' '$tmp/twoBlocks.filtered' | sed -n 1p | grep -q 'grid step 0.001 s' && grep '^# chebyshevFilter' '$tmp/twoBlocks.filtered' | sed -n 2p | grep -q 'grid step 0.002 s'"
check "two-block stream: stderr names block 2" contains "$err" "block 2 (gauges height)"
"$python" - "$tmp/twoBlocks.filtered" <<'PY' && pass "two-block stream: 100 Hz removed in both blocks, 1 Hz kept" || failed "two-block stream values"
import sys, numpy as np
blocks, cur = [], None
for line in open(sys.argv[1]):
    if line.startswith("#"):
        if cur is None or cur["rows"]: cur = {"rows": []}; blocks.append(cur)
    elif line.strip():
        cur["rows"].append([float(v) for v in line.split()])
assert len(blocks) == 2, len(blocks)
for b, n in zip(blocks, (3000, 2000)):
    r = np.array(b["rows"]); assert r.shape == (n, 2), r.shape
    t, y = r[:, 0], r[:, 1]
    i = (t > 1) & (t < t[-1] - 1)
    # 1 Hz: |H|^2 ~ 1 within the squared 1 dB ripple; the 100 Hz part (0.1) is gone
    err = np.max(np.abs(y[i] - np.sin(2 * np.pi * t[i]) * np.mean(y[i] * np.sin(2 * np.pi * t[i])) / np.mean(np.sin(2 * np.pi * t[i]) ** 2)))
    print("measured: block of %d rows, residual after the 1 Hz fit %.2e" % (n, err))
    assert err < 1e-3, err
PY

#------------------------------------------------------------------------------
# Irregular input: resampled onto the median step, -dt, -skipNaN
"$python" - "$tmp/irregular" <<'PY'
import sys, numpy as np
rng = np.random.default_rng(2)
t = np.cumsum(np.r_[0, 1e-3 * (1 + 0.3 * rng.uniform(-1, 1, 3999))])
with open(sys.argv[1], "w") as f:
    f.write("# Time p\n")
    for i, a in enumerate(t):
        f.write("%.10g %s\n" % (a, "nan" if 1000 <= i < 1005 else "%.10g" % np.sin(2 * np.pi * a)))
PY
run "$app" -passband 10 -stopband 20 "$tmp/irregular"
check "irregular input with NaN exits 1 without -skipNaN" test "$status" -eq 1
check "the NaN's line is named" contains "$err" "$tmp/irregular:1002: column 'p' is NaN"
run "$app" -passband 10 -stopband 20 -skipNaN "$tmp/irregular"
check "irregular input with -skipNaN exits 0" test "$status" -eq 0
check "irregular input: resampling reported on stderr" contains "$err" "resampled by linear interpolation: irregular input, median interval"
printf '%s\n' "$out" > "$tmp/irregular.filtered"
"$python" - "$tmp/irregular.filtered" <<'PY' && pass "irregular input: output on a uniform grid, sine kept" || failed "irregular input output"
import sys, numpy as np
r = np.loadtxt(sys.argv[1]); t, y = r[:, 0], r[:, 1]
d = np.diff(t)
assert np.ptp(d) < 1e-9 * 1e3, "grid not uniform: %g" % np.ptp(d)
assert abs(d[0] - 1e-3) < 3e-5, d[0]   # the median of +-30 % jitter: 1 ms within 3 %
fs = 1 / d[0]; eps = np.sqrt(10 ** 0.1 - 1)
x = np.tan(np.pi * 1 / fs) / np.tan(np.pi * 10 / fs)
H2 = 1 / (1 + eps ** 2 * np.cos(5 * np.arccos(x)) ** 2)   # |H(1 Hz)|^2, eq. (A1), zero-phase
i = (t > 1) & (t < t[-1] - 1)
e = np.max(np.abs(y[i] - H2 * np.sin(2 * np.pi * t[i])))
print("measured: grid step %.6g s, max |y - |H(1 Hz)|^2 sin| %.2e (|H|^2 = %.4f)" % (d[0], e, H2))
# interpolation errors ~1e-5 (jitter) and 2e-4 (the 6 ms NaN gap), edge transients ~1e-4 at 1 s
assert e < 2e-3, e
PY
run "$app" -passband 10 -stopband 20 -skipNaN -dt 0.0005 "$tmp/irregular"
check "-dt: grid step 0.0005 s reported" contains "$err" "grid step 0.0005 s (resampled by linear interpolation onto -dt)"

#------------------------------------------------------------------------------
# The real pipeline: probeParticles -stdout | chebyshevFilter
probe="$binDir/probeParticles"
if [ ! -x "$probe" ]; then
    failed "probeParticles not built: pipeline not tested"
else
    c="$tmp/case"
    mkdir -p "$c/system" "$c/constant"
    header() {
        printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object %s;\n}\n' "$1"
    }
    { header sphSchemes; printf 'particleSpacing 0.01;\nhByDx 1.3;\nkernel cubicSpline;\n'; } > "$c/system/sphSchemes"
    { header phaseProperties; printf 'phases (water);\nwater\n{\n    rho0 1000;\n    c0 20;\n}\n'; } \
        > "$c/constant/phaseProperties"
    { header g; printf 'dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81);\n'; } > "$c/constant/g"
    { header functions; printf 'wallPressure\n{\n    type probes;\n    fields (p U);\n    probeLocations ((0.1 0.05));\n}\n'; } \
        > "$c/system/functions"
    "$python" - "$c" <<'PY'
import os, sys, numpy as np, h5py
case = sys.argv[1]
dx, rho0, g = 0.01, 1000.0, 9.81
nx, ny = 20, 15
fx, fy = np.meshgrid((np.arange(nx) + 0.5) * dx, (np.arange(ny) + 0.5) * dx)
x, y = fx.ravel(), fy.ravel()
n = x.size
rng = np.random.default_rng(3)
for k in range(301):
    t = 0.01 * k
    H = 0.15 + 0.01 * np.sin(2 * np.pi * t) + 0.001 * rng.standard_normal()
    f = {q: np.zeros(n) for q in "x y u v rho p ax ay drho m nx ny wx wy".split()}
    f["x"], f["y"] = x, y
    f["rho"][:] = rho0
    f["m"][:] = rho0 * dx * dx
    f["p"] = rho0 * g * (H - y)
    d = os.path.join(case, "%g" % t)
    os.makedirs(d, exist_ok=True)
    with h5py.File(os.path.join(d, "particles.h5"), "w") as h:
        h.attrs["format"] = "twoPhaseSph particles 1"
        h.attrs["nParticles"] = np.int64(n)
        h.attrs["time"] = t
        h.attrs["step"] = np.int64(k)
        h.attrs["dt"] = 1e-4
        h.attrs["dx"] = dx
        h.attrs["h"] = 1.3 * dx
        h.attrs.create("phaseNames", ["water"], dtype=h5py.string_dtype())
        h.attrs.create("groupNames", ["walls"], dtype=h5py.string_dtype())
        p = h.create_group("particles")
        for q, a in f.items():
            p.create_dataset(q, data=a.astype(np.float64))
        p.create_dataset("phase", data=np.zeros(n, dtype=np.int32))
        p.create_dataset("layer", data=-np.ones(n, dtype=np.int32))
        p.create_dataset("group", data=-np.ones(n, dtype=np.int32))
        p.create_dataset("kind", data=np.zeros(n, dtype=np.uint8))
        p.create_dataset("id", data=np.arange(n, dtype=np.int64))
PY
    status=0
    "$probe" -case "$c" -func wallPressure -stdout 2> "$tmp/probe.err" | tee "$tmp/pipe.raw" \
        | "$app" -order 2 -cutoff 5 > "$tmp/pipe.out" 2> "$tmp/pipe.err" || status=$?
    [ "$status" -eq 0 ] || cat "$tmp/probe.err" "$tmp/pipe.err" >&2
    check "pipeline probeParticles | chebyshevFilter exits 0" test "$status" -eq 0
    check "pipeline: two blocks (p and U) filtered" test "$(grep -c '^# chebyshevFilter' "$tmp/pipe.out")" -eq 2
    check "pipeline: block headers kept" grep -q '^# wallPressure p$' "$tmp/pipe.out"
    "$python" - "$tmp/pipe.raw" "$tmp/pipe.out" <<'PY' && pass "pipeline: probe noise reduced at least 2x" || failed "pipeline noise reduction"
import sys, numpy as np
def pBlock(file):   # the rows of the first block (field p)
    rows, block = [], 0
    for line in open(file):
        if line.startswith("# wallPressure"): block += 1
        elif not line.startswith("#") and line.strip() and block == 1:
            rows.append([float(v) for v in line.split()])
    return np.array(rows)
raw, r = pBlock(sys.argv[1]), pBlock(sys.argv[2])
t, p = r[:, 0], r[:, 1]
assert len(t) == 301 and np.allclose(raw[:, 0], t, atol=1e-9), (len(t), raw.shape)
fs = 100.0; eps = np.sqrt(10 ** 0.1 - 1)
x = np.tan(np.pi * 1 / fs) / np.tan(np.pi * 5 / fs); T2 = (2 * x * x - 1) ** 2
H2 = 1 / (1 + eps ** 2 * T2)   # |H(1 Hz)|^2, eq. (A1), n = 2
clean = 1000 * 9.81 * (0.15 - 0.05) + H2 * 1000 * 9.81 * 0.01 * np.sin(2 * np.pi * t)
i = (t > 0.5) & (t < 2.5)
nIn = np.std(raw[i, 1] - 1000 * 9.81 * (0.1 + 0.01 * np.sin(2 * np.pi * t[i])))
nOut = np.std(p[i] - clean[i])
print("measured: pipeline noise %.2f -> %.2f Pa (factor %.2f)" % (nIn, nOut, nIn / nOut))
assert nIn / nOut > 2, nIn / nOut
PY
fi

if [ "$nFail" -ne 0 ]; then
    echo "$nFail check(s) failed" >&2
    exit 1
fi
echo "All checks passed"
