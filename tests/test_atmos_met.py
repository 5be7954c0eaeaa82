"""MET V2.0 atmosphere (dyncomp._core.met_atmosphere*) against independent references.

References: JEOD's MET verification tables (every row), the sample calculation printed in
NASA/TM-2002-211786 sec. 4.3, pyerfa's Sun position, and an independent pure-Python
evaluation of the TM's equations with adaptive (scipy) quadrature.
"""

from __future__ import annotations

import csv
import datetime as dt
import math

import erfa
import numpy as np
import pytest
from scipy.integrate import quad

from dyncomp import _core

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

# JEOD verification runs: UTC 2000-01-01 01:31:48.0, F10.7 = F10.7avg = 230, Ap = 20.3.
TJT_VERIF = 11544.0 + (1 * 3600 + 31 * 60 + 48.0) / 86400.0
TABLES = ["met_t01_gram", "met_t01_jac", "met_t02_gram", "met_t02_jac"]


def _rows(data, name):
    path = data / "met" / f"{name}.csv"
    with open(path, newline="") as fh:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]
    assert rows, f"{path} has no rows"
    return rows


@pytest.mark.parametrize("name", TABLES)
def test_every_jeod_row(data, name):
    rows = _rows(data, name)
    out = _core.met_atmosphere_vec(
        [r["alt"] for r in rows],
        [r["lat"] for r in rows],
        [r["lon"] for r in rows],
        [TJT_VERIF],
        230.0,
        230.0,
        20.3,
    )
    rho = np.array(out["density_kgpm3"])
    temp = np.array(out["temperature_k"])
    rho_ref = np.array([r["rho"] for r in rows])
    t_ref = np.array([r["temp"] for r in rows])
    rel_rho = np.abs(rho / rho_ref - 1.0)
    abs_rho = np.abs(rho - rho_ref)
    rel_t = np.abs(temp / t_ref - 1.0)
    print(
        f"{name}: {len(rows)} rows, max rel rho {rel_rho.max():.3e}, "
        f"max abs rho {abs_rho.max():.3e} kg/m3, max rel T {rel_t.max():.3e}"
    )
    # Required 1e-6 rel / 1e-13 kg/m3 / 1e-6 rel; the JEOD flavour is held 100x tighter.
    bad = np.flatnonzero((rel_rho > 1e-8) | (abs_rho > 1e-13) | (rel_t > 1e-8))
    assert bad.size == 0, [(rows[i]["t"], rows[i]["alt"], rel_rho[i], rel_t[i]) for i in bad]


def _sample(data):
    vals = {}
    path = data / "met" / "MET_V2_TM_sample_calculation.txt"
    for line in path.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        key, val = line.split()[:2]
        vals[key] = val
    return vals


def _ulp(s: str) -> float:
    """One unit in the last printed place of a number as printed."""
    mant, _, exp = s.upper().partition("E")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 10.0 ** (int(exp or 0) - decimals)


def test_tm_sample_calculation(data):
    v = _sample(data)
    # 1969-01-20 19:11 UTC; JD 2440241.5 (1969-01-20 0h) is TJT 241.
    tjt = 241.0 + (float(v["hour_utc"]) * 60 + float(v["minute_utc"])) / 1440.0
    out = _core.met_atmosphere(
        float(v["altitude_km"]) * 1e3,
        math.radians(float(v["latitude_deg"])),
        math.radians(float(v["longitude_deg"])),
        tjt,
        float(v["f10_7_previous_day"]),
        float(v["f10_7_average_162day"]),
        float(v["geomagnetic_activity_index"]),
        flavor="tm",
    )
    pairs = {
        "exospheric_temperature_K": "exospheric_temp_k",
        "temperature_K": "temperature_k",
        "N2_number_density_m-3": "n_n2_m3",
        "O2_number_density_m-3": "n_o2_m3",
        "O_number_density_m-3": "n_o_m3",
        "A_number_density_m-3": "n_ar_m3",
        "He_number_density_m-3": "n_he_m3",
        "H_number_density_m-3": "n_h_m3",
        "average_molecular_weight": "mean_molecular_weight",
        "total_mass_density_kg_m-3": "density_kgpm3",
        "log10_mass_density": "log10_density",
        "total_pressure_Pa": "pressure_pa",
        "local_gravity_m_s-2": "gravity_mps2",
        "ratio_specific_heats": "ratio_specific_heats",
        "pressure_scale_height_m": "pressure_scale_height_m",
        "specific_heat_cp": "cp",
        "specific_heat_cv": "cv",
    }
    worst = 0.0
    for key, ours in pairs.items():
        printed = v[key]
        err = out[ours] - float(printed)
        ulps = abs(err) / _ulp(printed)
        worst = max(worst, ulps)
        print(f"TM sample {key:28s} printed {printed:>11s} ours {out[ours]:.7e} ({ulps:.2f} ulp)")
        # The TM gives each value to its printed precision (the program is REAL*4):
        # compare within one unit of the last printed digit.
        assert ulps <= 1.0, (key, printed, out[ours])
    print(f"TM sample: worst {worst:.2f} units of the last printed digit")


def _sun_erfa(tjt_utc: float, lon: float):
    """Apparent-of-date solar declination and local hour angle from pyerfa (UT1 ~ UTC)."""
    jd1, jd2 = 2440000.5, tjt_utc
    tai1, tai2 = erfa.utctai(jd1, jd2)
    tt1, tt2 = erfa.taitt(tai1, tai2)
    pvh, _ = erfa.epv00(tt1, tt2)
    sun_gcrs = -np.asarray(pvh[0] if pvh.dtype.names is None else pvh["p"])
    rnpb = erfa.pnm06a(tt1, tt2)
    s = rnpb @ sun_gcrs
    ra = math.atan2(s[1], s[0])
    dec = math.atan2(s[2], math.hypot(s[0], s[1]))
    gast = erfa.gst06a(jd1, jd2, tt1, tt2)
    ha = (gast + lon - ra + math.pi) % (2 * math.pi) - math.pi
    return dec, ha


@pytest.mark.parametrize("flavor,tol_deg", [("tm", 0.02), ("jeod", 0.05)])
def test_solar_angles_against_erfa(flavor, tol_deg):
    # 1950..2050, every ~37 days and 5 h: the low-precision solar series of the TM
    # (Astronomical Almanac, ~0.01 deg) and of the 1988 program must track the true Sun.
    rng = np.random.default_rng(7)
    tjts = np.linspace(-6700.0, 29900.0, 997) + rng.uniform(0, 1, 997)
    lon = 0.7
    out = _core.met_atmosphere_vec([400e3], [0.2], [lon], list(tjts), 150.0, 150.0, 15.0, flavor)
    d_dec = []
    d_ha = []
    for t, dec, ha in zip(
        tjts, out["solar_declination_rad"], out["solar_hour_angle_rad"], strict=True
    ):
        dec_r, ha_r = _sun_erfa(float(t), lon)
        d_dec.append(abs(dec - dec_r))
        d_ha.append(abs((ha - ha_r + math.pi) % (2 * math.pi) - math.pi))
    mdd, mdh = math.degrees(max(d_dec)), math.degrees(max(d_ha))
    print(f"{flavor}: max |dec - erfa| {mdd:.4f} deg, max |hour angle - erfa| {mdh:.4f} deg")
    assert mdd < tol_deg and mdh < tol_deg


# ---- independent evaluation of the TM equations (TM eqs. 1-29) with adaptive quadrature ----

_MW = {"N2": 28.0134, "O2": 31.9988, "O": 15.9994, "Ar": 39.948, "He": 4.0026, "H": 1.00797}
_NA = 6.02257e26
_R = 8314.32
_CM = [28.15204, -0.085586, 1.284e-4, -1.0056e-5, -1.021e-5, 1.5044e-6, 9.9826e-8]


def _tm_density(z, lat, tinf, dec, eps, doy):
    """Density [kg/m^3] at z [km] for a given T_inf from TM eqs. 1-18, 26-31 (TM flavour)."""
    tx = 444.3807 + 0.02385 * tinf - 392.8292 * math.exp(-0.0021357 * tinf)
    d = tx - 183.0

    def temp(h):
        u = h - 125.0
        if u <= 0:
            return tx + 1.9 * d / 35 * u - 1.7 * d / 35**3 * u**3 - 0.8 * d / 35**4 * u**4
        a = 2 / math.pi * (tinf - tx)
        return tx + a * math.atan(1.9 * d / 35 * u * (1 + 4.5e-6 * u**2.5) / a)

    def mol(h):
        return sum(c * (h - 100.0) ** k for k, c in enumerate(_CM))

    def g(h):
        return 9.80665 / (1 + h / 6356.766) ** 2

    kw = dict(epsabs=0.0, epsrel=1e-12, limit=200)
    z1 = min(z, 105.0)
    i1 = quad(lambda h: mol(h) * g(h) / temp(h), 90.0, z1, **kw)[0] * 1e3 / _R
    rho1 = 3.46e-6 * 183.0 / 28.878 * mol(z1) / temp(z1) * math.exp(-i1)
    m1 = mol(z1)
    f = rho1 * _NA
    n = {
        "N2": 0.78110 * f / 28.96,
        "Ar": 0.009343 * f / 28.96,
        "He": 1.289e-5 * f / 28.96,
        "O": 2 * f / m1 * (1 - m1 / 28.96),
        "O2": f / m1 * (m1 / 28.96 * 1.20955 - 1),
        "H": 1e6,
    }
    rho = rho1
    if z > 105.0:
        i2 = quad(lambda h: g(h) / temp(h), 105.0, z, **kw)[0] * 1e3 / _R
        for s in ("N2", "O2", "O", "Ar", "He"):
            a = -0.38 if s == "He" else 0.0
            n[s] *= (temp(105.0) / temp(z)) ** (1 + a) * math.exp(-_MW[s] * i2)
        if z > 500.0:
            lt = math.log10(tinf)
            i3 = quad(lambda h: g(h) / temp(h), 500.0, z, **kw)[0] * 1e3 / _R
            n["H"] = 10 ** (73.13 - 39.40 * lt + 5.5 * lt * lt) * 1e6
            n["H"] *= temp(500.0) / temp(z) * math.exp(-_MW["H"] * i3)
        rho = sum(_MW[s] * v for s, v in n.items()) / _NA
    if z <= 170.0:
        dz = z - 90.0
        s_z = 0.014 * dz * math.exp(-0.0013 * dz * dz)
        p = math.sin(2 * math.pi * (doy + 100) / 365.2422)
        rho *= 10 ** (math.copysign(1.0, lat) * s_z * p * math.sin(lat) ** 2)
    elif z > 440.0:
        sgn = 1.0 if dec >= 0 else -1.0
        dhe = 0.65 * abs(dec / eps) * (math.sin(math.pi / 4 - lat / 2 * sgn) ** 3 - 0.5**1.5)
        rho2 = rho + n["He"] * (10**dhe - 1) * _MW["He"] / _NA
        c = math.cos(math.radians(1.5 * (z - 440.0))) ** 2 if z < 500 else 0.0
        rho = 10 ** (c * math.log10(rho) + (1 - c) * math.log10(rho2))
    return rho


@pytest.mark.parametrize("f107,ap", [(70.0, 0.0), (128.8, 15.7), (250.0, 25.0)])
def test_density_against_independent_tm_quadrature(f107, ap):
    # Same T_inf and solar angles, independent density integration (adaptive quadrature,
    # 1e-12) versus the MET program's 7-digit Gauss-Legendre cells: agreement at 5e-6.
    alts = [90.5, 100.0, 104.9, 105.1, 130.0, 169.0, 250.0, 400.0, 450.0, 499.0, 501.0, 800.0]
    alts += [1499.0, 1501.0, 2400.0]
    lat, lon, tjt = -0.61, 2.3, 14321.37  # 2007-08-13 08:52 UTC, southern mid-latitude
    out = _core.met_atmosphere_vec(
        [a * 1e3 for a in alts], [lat], [lon], [tjt], f107, f107, ap, "tm"
    )
    date = dt.date(1968, 5, 24) + dt.timedelta(days=math.floor(tjt))  # TJT 0 = 1968-05-24
    doy = float(date.timetuple().tm_yday)
    worst = 0.0
    for k, z in enumerate(alts):
        ref = _tm_density(
            z,
            lat,
            out["exospheric_temp_k"][k],
            out["solar_declination_rad"][k],
            math.radians(23.439 - 4e-7 * (tjt + 2440000.5 - 2451545.0)),
            doy,
        )
        rel = abs(out["density_kgpm3"][k] / ref - 1)
        worst = max(worst, rel)
        assert rel < 5e-6, (z, out["density_kgpm3"][k], ref)
    print(f"F10.7={f107} Ap={ap}: max rel density diff vs adaptive quadrature {worst:.3e}")


def test_out_of_range_raises_naming_input():
    ok = dict(
        alt_m=400e3,
        lat_rad=0.3,
        lon_rad=1.0,
        tjt_utc=TJT_VERIF,
        f107=150.0,
        f107_avg=150.0,
        ap=15.0,
    )
    _core.met_atmosphere(**ok)
    for key, bad, name in [
        ("alt_m", 50e3, "alt_geodetic_m"),
        ("f107", 500.0, "f107"),
        ("f107_avg", 300.0, "f107_avg"),
        ("ap", 401.0, "ap"),
        ("lat_rad", 2.0, "lat_geodetic_rad"),
    ]:
        with pytest.raises(_core.DyncompError, match=name) as exc:
            _core.met_atmosphere(**{**ok, key: bad})
        print(exc.value)
    with pytest.raises(_core.DyncompError, match="flavor"):
        _core.met_atmosphere(**ok, flavor="msis")


def _geodetic(x, y, z, a=6378137.0, f=1 / 298.257223563):
    """Geodetic latitude, longitude, height on JEOD's Earth ellipsoid (SCENARIOS sec. 4)."""
    e2 = f * (2 - f)
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1 - e2))
    for _ in range(10):
        n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
        h = p / math.cos(lat) - n
        lat = math.atan2(z, p * (1 - e2 * n / (n + h)))
    n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
    return lat, lon, p / math.cos(lat) - n


def test_jeod_run_6b_logged_density(data):
    # RUN_6B: epoch 2007-11-20 00:00:00 UTC (TJT 14424.0, SCENARIOS sec. 2, no leap second
    # in the run), mean solar level F10.7 = F10.7avg = 128.8, Ap = 15.7 (sec. 6). Vehicle
    # position from JEOD's aero log, Earth-fixed via JEOD's logged T_pfix at the same time.
    ref = data / "jeod"
    with open(ref / "RUN_6B_log_aero.csv", newline="") as fh:
        aero = list(csv.DictReader(fh))
    with open(ref / "RUN_6B_log_Earth_RNP_ascii.csv", newline="") as fh:
        rnp = {r["t"]: r for r in csv.DictReader(fh)}
    alt, lat, lon, tjt, rho_ref = [], [], [], [], []
    for r in aero:
        if r["t"] not in rnp:
            continue
        q = rnp[r["t"]]
        t_pfix = np.array([[float(q[f"Tpfix{i}{j}"]) for j in range(3)] for i in range(3)])
        x = t_pfix @ np.array([float(r["r_x"]), float(r["r_y"]), float(r["r_z"])])
        la, lo, h = _geodetic(*x)
        alt.append(h)
        lat.append(la)
        lon.append(lo)
        tjt.append(14424.0 + float(r["t"]) / 86400.0)
        rho_ref.append(float(r["rho"]))
    assert len(rho_ref) > 50, "RUN_6B aero and RNP logs share too few rows"
    out = _core.met_atmosphere_vec(alt, lat, lon, tjt, 128.8, 128.8, 15.7)
    rel = np.abs(np.array(out["density_kgpm3"]) / np.array(rho_ref) - 1)
    absd = np.abs(np.array(out["density_kgpm3"]) - np.array(rho_ref))
    print(
        f"RUN_6B: {len(rel)} rows, alt {min(alt) / 1e3:.1f}-{max(alt) / 1e3:.1f} km, "
        f"max rel rho {rel.max():.3e}, max abs {absd.max():.3e} kg/m3"
    )
    assert rel.max() < 1e-8 and absd.max() < 1e-13
