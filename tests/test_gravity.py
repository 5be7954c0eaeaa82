"""Gravity kernels of dyncomp._core against independent references.

The reference potential is a direct sum of fully normalised associated Legendre functions in
mpmath (30 digits), written here in spherical form and differentiated by mpmath.diff; the
Legendre functions are cross-checked against mpmath.legenp. Nothing here reuses the Rust
recursion or its coefficients.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

import mpmath as mp
import pytest

from dyncomp import _core

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

SPEC_DIR = Path(__file__).resolve().parent / "data" / "spec"

mp.mp.dps = 30

GEMT1 = "gravity/GEMT1.gfc"
GGM05C = "gravity/GGM05C_8x8_truncated.gfc"


# ---------------------------------------------------------------- independent reference


def _pbar_over_u(nmax: int, mmax: int, t):
    """Fully normalised Pbar_nm(t) divided by u^m (u = sqrt(1 - t^2)), in mpmath.

    Factoring u^m out keeps the potential polynomial in Cartesian coordinates, so the
    reference is exact at the poles. Recursion: Heiskanen & Moritz (1967) eq. 1-62 with the
    normalisation of eq. 1-73; validated against mpmath.legenp in test_reference_legendre.
    """
    q = {}
    q[(0, 0)] = mp.mpf(1)
    for m in range(1, mmax + 1):
        f = mp.sqrt(mp.mpf(3)) if m == 1 else mp.sqrt(mp.mpf(2 * m + 1) / (2 * m))
        q[(m, m)] = f * q[(m - 1, m - 1)]
    for m in range(mmax + 1):
        for n in range(m + 1, nmax + 1):
            a = mp.sqrt(mp.mpf((2 * n - 1) * (2 * n + 1)) / ((n - m) * (n + m)))
            v = a * t * q[(n - 1, m)]
            if n >= m + 2:
                b = mp.sqrt(
                    mp.mpf((2 * n + 1) * (n + m - 1) * (n - m - 1))
                    / ((2 * n - 3) * (n + m) * (n - m))
                )
                v -= b * q[(n - 2, m)]
            q[(n, m)] = v
    return q


def _potential(field, nmax, mmax):
    """U(x, y, z) = mu/r sum (R/r)^n Pbar_nm(sin phi) (C cos m lam + S sin m lam), mpmath."""
    mu = mp.mpf(field["mu_m3ps2"])
    rr = mp.mpf(field["r_ref_m"])
    c = [[mp.mpf(v) for v in row] for row in field["c"]]
    s = [[mp.mpf(v) for v in row] for row in field["s"]]

    def u(x, y, z):
        r = mp.sqrt(x * x + y * y + z * z)
        t = z / r
        q = _pbar_over_u(nmax, mmax, t)
        # u^m cos(m lam) = Re((x + i y)^m) / r^m, u^m sin(m lam) = Im(...)/r^m
        w = mp.mpc(x, y) / r
        wm = [mp.mpc(1)]
        for _ in range(mmax):
            wm.append(wm[-1] * w)
        total = mp.mpf(0)
        ratio = rr / r
        for n in range(nmax + 1):
            sn = mp.mpf(0)
            for m in range(min(n, mmax) + 1):
                sn += q[(n, m)] * (c[n][m] * wm[m].real + s[n][m] * wm[m].imag)
            total += ratio**n * sn
        return mu / r * total

    return u


def _ref_accel(upot, r):
    x, y, z = (mp.mpf(v) for v in r)
    return [
        mp.diff(upot, (x, y, z), (1, 0, 0)),
        mp.diff(upot, (x, y, z), (0, 1, 0)),
        mp.diff(upot, (x, y, z), (0, 0, 1)),
    ]


def _points(radii, latlons):
    pts = []
    for rad in radii:
        for lat, lon in latlons:
            if abs(lat) == 90.0:
                pts.append((lat, lon, rad, [0.0, 0.0, math.copysign(rad, lat)]))
            else:
                la, lo = math.radians(lat), math.radians(lon)
                pts.append(
                    (
                        lat,
                        lon,
                        rad,
                        [
                            rad * math.cos(la) * math.cos(lo),
                            rad * math.cos(la) * math.sin(lo),
                            rad * math.sin(la),
                        ],
                    )
                )
    return pts


LATLONS = [
    (90.0, 0.0),
    (-90.0, 0.0),
    (89.9999, 45.0),
    (-89.99, -130.0),
    (0.0, 0.0),
    (0.0, 97.0),
    (51.6, -42.0),
    (-28.5, 170.0),
]


def _rel(a, b):
    num = math.sqrt(sum((float(ai) - float(bi)) ** 2 for ai, bi in zip(a, b, strict=True)))
    den = math.sqrt(sum(float(bi) ** 2 for bi in b))
    return num / den


def _write_gfc(path: Path, name, mu, radius, nmax, coeffs, norm="fully_normalized"):
    lines = [
        "synthetic test field",
        "begin_of_head ====",
        f"modelname {name}",
        f"earth_gravity_constant {mu!r}",
        f"radius {radius!r}",
        f"max_degree {nmax}",
        f"norm {norm}",
        "tide_system tide_free",
        "errors no",
        "end_of_head ====",
    ]
    for (n, m), (cv, sv) in sorted(coeffs.items()):
        lines.append(f"gfc {n} {m} {cv!r} {sv!r}")
    path.write_text("\n".join(lines) + "\n")
    return path


# ---------------------------------------------------------------- tests


def test_reference_legendre_matches_mpmath_legenp():
    t = mp.mpf("0.3719")
    u = mp.sqrt(1 - t * t)
    q = _pbar_over_u(12, 12, t)
    worst = 0.0
    for n in range(13):
        for m in range(n + 1):
            norm = mp.sqrt(
                (1 if m == 0 else 2) * (2 * n + 1) * mp.factorial(n - m) / mp.factorial(n + m)
            )
            # mpmath.legenp carries the Condon-Shortley phase (-1)^m; geodesy does not.
            want = norm * (-1) ** m * mp.legenp(n, m, t)
            got = q[(n, m)] * u**m
            worst = max(worst, float(abs(got - want) / max(abs(want), mp.mpf(1e-30))))
    print(f"reference Pbar_nm vs mpmath.legenp (n <= 12): max rel err {worst:.2e}")
    assert worst < 1e-25


@pytest.mark.parametrize(
    ("fname", "nmax", "tol"),
    [(GGM05C, 8, 1e-13), (GEMT1, 36, 1e-13)],
)
def test_sph_accel_vs_mpmath_direct_sum(data, fname, nmax, tol):
    path = data / fname
    field = _core.load_gfc(str(path))
    upot = _potential(field, nmax, nmax)
    model = _core.SphericalHarmonics(str(path), nmax, nmax)
    pts = _points([6.56e6, 6.778e6, 7.5e6, 4.2164e7], LATLONS)
    if nmax > 8:
        pts = pts[::2] + [p for p in pts[1::2] if abs(p[0]) == 90.0]
    worst = (0.0, None)
    for lat, lon, rad, r in pts:
        ref = _ref_accel(upot, r)
        got = model.accel(r)
        e = _rel(got, ref)
        if e > worst[0]:
            worst = (e, (lat, lon, rad))
        # the path form gives the same numbers
    same = _core.sph_accel(str(path), nmax, nmax, pts[0][3])
    assert same == model.accel(pts[0][3])
    print(
        f"{field['name']} {nmax}x{nmax}: {len(pts)} points incl. both poles, max rel accel err "
        f"vs mpmath {worst[0]:.2e} at (lat, lon, r) = {worst[1]}"
    )
    assert worst[0] <= tol


def test_sph_accel_degree70_synthetic_vs_mpmath(tmp_path):
    rng = random.Random(20261213)
    nmax = 70
    coeffs = {(0, 0): (1.0, 0.0)}
    for n in range(2, nmax + 1):
        sigma = 1e-5 / n**2  # Kaula's rule of thumb for the size of fully normalised terms
        for m in range(n + 1):
            coeffs[(n, m)] = (rng.gauss(0, sigma), 0.0 if m == 0 else rng.gauss(0, sigma))
    coeffs[(2, 0)] = (-4.8416945732e-4, 0.0)
    path = _write_gfc(tmp_path / "rand70.gfc", "RAND70", 3.986004415e14, 6378136.3, nmax, coeffs)
    field = _core.load_gfc(str(path))
    upot = _potential(field, nmax, nmax)
    model = _core.SphericalHarmonics(str(path), nmax, nmax)
    pts = _points(
        [6.5e6, 7.0e6], [(90.0, 0.0), (-90.0, 0.0), (89.999, 10.0), (0.0, 33.0), (37.0, -120.0)]
    )
    worst = 0.0
    for _, _, _, r in pts:
        worst = max(worst, _rel(model.accel(r), _ref_accel(upot, r)))
    many = model.accel_many([p[3] for p in pts])
    assert many == [model.accel(p[3]) for p in pts]
    print(
        f"synthetic 70x70 (Kaula-size random coefficients): {len(pts)} points incl. poles, "
        f"max rel accel err vs mpmath {worst:.2e}"
    )
    assert worst <= 1e-13


def test_gradient_vs_mpmath_hessian_and_fd(data):
    path = data / GGM05C
    field = _core.load_gfc(str(path))
    upot = _potential(field, 8, 8)
    model = _core.SphericalHarmonics(str(path), 8, 8)
    pts = _points([6.778e6, 2.0e7], [(90.0, 0.0), (-90.0, 0.0), (0.0, 12.0), (45.0, -60.0)])
    worst_mp = worst_fd = worst_sym = worst_tr = 0.0
    for _, _, _, r in pts:
        a, g = model.accel_gradient(r)
        gscale = field["mu_m3ps2"] / math.sqrt(sum(v * v for v in r)) ** 3
        x, y, z = (mp.mpf(v) for v in r)
        for i in range(3):
            for j in range(3):
                order = [0, 0, 0]
                order[i] += 1
                order[j] += 1
                ref = mp.diff(upot, (x, y, z), tuple(order))
                worst_mp = max(worst_mp, abs(g[i][j] - float(ref)) / gscale)
        h = 1e-6 * math.sqrt(sum(v * v for v in r))
        for j in range(3):
            rp = list(r)
            rm = list(r)
            rp[j] += h
            rm[j] -= h
            ap, am = model.accel(rp), model.accel(rm)
            for i in range(3):
                worst_fd = max(worst_fd, abs((ap[i] - am[i]) / (2 * h) - g[i][j]) / gscale)
        worst_sym = max(
            worst_sym, max(abs(g[i][j] - g[j][i]) for i in range(3) for j in range(3)) / gscale
        )
        worst_tr = max(worst_tr, abs(g[0][0] + g[1][1] + g[2][2]) / gscale)
        assert _rel(a, model.accel(r)) == 0.0
    many_a, many_g = model.accel_gradient_many([p[3] for p in pts])
    assert [list(x) for x in many_g] == [list(model.accel_gradient(p[3])[1]) for p in pts]
    assert many_a == [model.accel(p[3]) for p in pts]
    assert _core.sph_accel_gradient(model, 8, 8, pts[0][3]) == model.accel_gradient(pts[0][3])
    assert _core.sph_accel_gradient_many(str(path), 8, 8, [pts[1][3]]) == (
        [model.accel(pts[1][3])],
        [model.accel_gradient(pts[1][3])[1]],
    )
    with pytest.raises(_core.DyncompError, match="handle is 8x8"):
        _core.sph_accel(model, 4, 4, pts[0][3])
    print(
        f"GGM05C 8x8 gradient (relative to mu/r^3): vs mpmath Hessian {worst_mp:.2e}, vs central "
        f"FD of accel {worst_fd:.2e}, asymmetry {worst_sym:.2e}, trace {worst_tr:.2e}"
    )
    assert worst_mp < 1e-13
    assert worst_fd < 1e-8
    assert worst_sym == 0.0 and worst_tr < 1e-14


def test_j2_only_field_vs_analytic(tmp_path):
    c20 = -4.84164990600e-04
    mu, rr = 3.98600436e14, 6378137.0
    path = _write_gfc(
        tmp_path / "j2.gfc", "J2", mu, rr, 2, {(0, 0): (1.0, 0.0), (2, 0): (c20, 0.0)}
    )
    j2 = -mp.sqrt(5) * mp.mpf(c20)
    worst = 0.0
    for _, _, _, r in _points([6.6e6, 7.0e6, 4.2e7], LATLONS):
        x, y, z = (mp.mpf(v) for v in r)
        rn = mp.sqrt(x * x + y * y + z * z)
        z2 = (z / rn) ** 2
        k = -mp.mpf(1.5) * j2 * mu * rr * rr / rn**5
        c = -mp.mpf(mu) / rn**3
        want = [
            c * x + k * x * (1 - 5 * z2),
            c * y + k * y * (1 - 5 * z2),
            c * z + k * z * (3 - 5 * z2),
        ]
        worst = max(worst, _rel(_core.sph_accel(str(path), 2, 0, r), want))
    print(
        f"C20-only field vs analytic J2 acceleration (J2 = -sqrt(5) C20): max rel err {worst:.2e}"
    )
    assert worst <= 1e-14


def test_gfc_headers_match_scenarios_spec(data):
    spec = (SPEC_DIR / "SCENARIOS.md").read_text()
    g = _core.load_gfc(str(data / GEMT1))
    m = _core.load_gfc(str(data / GGM05C))
    # SCENARIOS.md sec. 0 table (the strings are checked to be there, then compared as numbers)
    for text in (
        "3.98600436E+14",
        "6378137.0",
        "-4.84164990600E-04",
        "3.986004415E+14",
        "6378136.30",
        "-4.8416945732000E-04",
    ):
        assert text in spec, f"{text} not in SCENARIOS.md: spec changed, update this test"
    assert g["mu_m3ps2"] == float("3.98600436E+14")
    assert g["r_ref_m"] == 6378137.0
    assert g["c"][2][0] == float("-4.84164990600E-04")
    assert g["max_degree"] == 36 and g["tide_system"] == "tide_free"
    assert m["mu_m3ps2"] == float("3.986004415E+14")
    assert m["r_ref_m"] == 6378136.30
    assert m["c"][2][0] == float("-4.8416945732000E-04")
    assert m["max_degree"] == 8
    # spot values from data/gravity/README.md
    assert g["c"][36][36] == 1.48368460000e-10 and g["s"][20][13] == 4.89132920000e-09
    assert m["c"][5][5] == 1.7481435046942e-07 and m["s"][8][8] == 1.2054023904735e-07
    print(
        f"GEM-T1: mu {g['mu_m3ps2']!r} R {g['r_ref_m']!r} C20 {g['c'][2][0]!r}; "
        f"GGM05C: mu {m['mu_m3ps2']!r} R {m['r_ref_m']!r} C20 {m['c'][2][0]!r}"
    )


def test_malformed_gfc_errors_name_file_and_line(tmp_path):
    good = _write_gfc(tmp_path / "ok.gfc", "OK", 3.986e14, 6.378e6, 2, {(0, 0): (1.0, 0.0)})
    lines = good.read_text().splitlines()
    bad = tmp_path / "bad.gfc"
    bad.write_text("\n".join([*lines, "gfc 2 0 -4.84Q-04 0.0"]) + "\n")
    with pytest.raises(_core.DyncompError) as e:
        _core.load_gfc(str(bad))
    print(e.value)
    assert "bad.gfc:12:" in str(e.value)
    tv = tmp_path / "tv.gfc"
    tv.write_text("\n".join([*lines, "gfct 2 0 -4.84e-04 0.0 20000101.0000"]) + "\n")
    with pytest.raises(_core.DyncompError, match=r"tv\.gfc:12: time-variable"):
        _core.load_gfc(str(tv))
    nohead = tmp_path / "nohead.gfc"
    nohead.write_text("gfc 0 0 1 0\n")
    with pytest.raises(_core.DyncompError, match=r"nohead\.gfc"):
        _core.load_gfc(str(nohead))
    with pytest.raises(_core.DyncompError, match="max_degree 2"):
        _core.SphericalHarmonics(str(good), 3, 3)


def test_unnormalized_gfc_converted(tmp_path):
    # Unnormalised C_nm = N_nm Cbar_nm, N_nm = sqrt((2 - d_m0)(2n+1)(n-m)!/(n+m)!).
    vals = {
        (0, 0): (1.0, 0.0),
        (2, 0): (-1.08262668e-3, 0.0),
        (3, 3): (1.0e-7, 2.0e-7),
        (4, 1): (-5.0e-7, 3.0e-7),
    }
    path = _write_gfc(tmp_path / "u.gfc", "U", 3.986e14, 6.378e6, 4, vals, norm="unnormalized")
    f = _core.load_gfc(str(path))
    worst = 0.0
    for (n, m), (cv, sv) in vals.items():
        nf = mp.sqrt((1 if m == 0 else 2) * (2 * n + 1) * mp.factorial(n - m) / mp.factorial(n + m))
        for got, raw in ((f["c"][n][m], cv), (f["s"][n][m], sv)):
            if raw:
                worst = max(worst, float(abs(mp.mpf(got) - raw / nf) / abs(raw / nf)))
    print(f"unnormalised -> fully normalised conversion: max rel err {worst:.2e}")
    assert f["norm_in_file"] == "unnormalized"
    assert worst < 1e-15


def test_third_body_sun_vs_mpmath():
    mu_sun = 1.32712440e20
    au = 1.495978707e11
    cases = [
        ([6.778e6, 0.0, 0.0], [au, 0.0, 0.0]),
        ([1200.0e3, -6.6e6, 1.5e6], [0.3 * au, -0.9 * au, -0.39 * au]),
        ([4.2164e7, 1.0e3, -2.0e3], [-0.6 * au, 0.7 * au, 0.3 * au]),
    ]
    worst_b = worst_d = 0.0
    for rv, rs in cases:
        with mp.workdps(50):
            r = [mp.mpf(v) for v in rv]
            s = [mp.mpf(v) for v in rs]
            d = [ri - si for ri, si in zip(r, s, strict=True)]
            dn = mp.sqrt(sum(v * v for v in d))
            sn = mp.sqrt(sum(v * v for v in s))
            want = [-mu_sun * (di / dn**3 + si / sn**3) for di, si in zip(d, s, strict=True)]
        worst_b = max(worst_b, _rel(_core.accel_third_body(rv, rs, mu_sun), want))
        worst_d = max(worst_d, _rel(_core.accel_third_body_direct(rv, rs, mu_sun), want))
    # Tidal direction: a vehicle on the Earth-Sun line, sunward, is pulled towards the Sun.
    a = _core.accel_third_body([6.778e6, 0, 0], [au, 0, 0], mu_sun)
    assert a[0] > 0
    print(
        f"Sun third body at 1 AU vs mpmath: Battin f(q) max rel err {worst_b:.2e}, "
        f"direct subtraction {worst_d:.2e}"
    )
    assert worst_b <= 1e-14
    assert worst_d <= 1e-9


def test_point_mass_and_third_body_gradient():
    mu = 3.986004415e14
    r = [5.0e6, -3.0e6, 2.5e6]
    g = _core.gradient_point_mass(r, mu)
    rn = math.sqrt(sum(v * v for v in r))
    worst = 0.0
    for i in range(3):
        for j in range(3):
            with mp.workdps(30):
                want = mu * (3 * mp.mpf(r[i]) * r[j] - (rn**2 if i == j else 0)) / mp.mpf(rn) ** 5
            worst = max(worst, abs(g[i][j] - float(want)) / (mu / rn**3))
    a = _core.accel_point_mass(r, mu)
    ea = _rel(a, [-mu * v / rn**3 for v in r])
    gt = _core.gradient_third_body(r, [0.0, 0.0, 0.0], mu)
    assert gt == g
    print(f"point mass: accel rel err {ea:.2e}, gradient rel err {worst:.2e}")
    assert worst < 1e-15 and ea < 1e-15
