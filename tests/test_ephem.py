"""DE405 geocentric Sun and Moon (dyncomp._core.de405_sun_moon) vs jplephem.

The reference is jplephem's ``Ephemeris`` reading the same installed ``de405`` package
(an independent reader and Chebyshev evaluation), with the geocentric states formed the
way JEOD forms them: Earth = EMB - Moon / (1 + EMRAT), Sun_geo = Sun - Earth (the DE405
Moon is already geocentric).

Test dates are two-part Julian dates whose small part is a multiple of 2**-30 day, so that
jplephem's date arithmetic ``(jd1 - jalpha) + jd2`` is exact and both readers evaluate the
Chebyshev series at the same normalised time: the comparison measures the evaluation only.
"""

from __future__ import annotations

import os
import shutil
import warnings

import numpy as np
import pytest

import dyncomp._core as core

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

# Deprecated module of jplephem that reads the de405 .npy layout: importing it may warn.
with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    import de405
    from jplephem.ephem import Ephemeris

DE405_DIR = os.path.dirname(de405.__file__)
M_PER_KM = 1000.0
S_PER_DAY = 86400.0
# 2007-11-20 00:00:00 UTC = 00:01:04.184 TT (TAI-UTC 32 s), the SIM_dyncomp epoch.
JD_EPOCH = 2454424.5
QUANTUM = 2.0**-30  # day


def _quantise(frac: np.ndarray) -> np.ndarray:
    return np.round(frac / QUANTUM) * QUANTUM


@pytest.fixture(scope="module")
def eph() -> Ephemeris:
    return Ephemeris(de405)


def _jplephem_geocentric(eph: Ephemeris, jd1: np.ndarray, jd2: np.ndarray) -> dict:
    """Geocentric Sun and Moon [m, m/s] from jplephem (km, km/day).

    The combination Sun - EMB + Moon/(1+EMRAT) cancels ~1.5e8 km; it is done in numpy
    longdouble so that only jplephem's own evaluation error remains in the reference.
    """
    ld = np.longdouble
    r_sun, v_sun = (np.asarray(a, dtype=ld) for a in eph.position_and_velocity("sun", jd1, jd2))
    r_emb, v_emb = (
        np.asarray(a, dtype=ld) for a in eph.position_and_velocity("earthmoon", jd1, jd2)
    )
    r_moon, v_moon = (np.asarray(a, dtype=ld) for a in eph.position_and_velocity("moon", jd1, jd2))
    earth_share = ld(1) / (ld(1) + ld(eph.EMRAT))
    r_earth = r_emb - r_moon * earth_share
    v_earth = v_emb - v_moon * earth_share
    return {
        "r_sun_m": ((r_sun - r_earth) * M_PER_KM).T,
        "v_sun_mps": ((v_sun - v_earth) * M_PER_KM / S_PER_DAY).T,
        "r_moon_m": (r_moon * M_PER_KM).T,
        "v_moon_mps": (v_moon * M_PER_KM / S_PER_DAY).T,
    }


def _ours(jd1: np.ndarray, jd2: np.ndarray) -> dict:
    out = core.de405_sun_moon(DE405_DIR, jd1, jd2)
    return {k: np.asarray(out[k]) for k in ("r_sun_m", "v_sun_mps", "r_moon_m", "v_moon_mps")}


def _compare(eph: Ephemeris, jd1: np.ndarray, jd2: np.ndarray, label: str) -> dict:
    ref = _jplephem_geocentric(eph, jd1, jd2)
    got = _ours(jd1, jd2)
    err = {}
    for k in ref:
        assert got[k].shape == (len(jd1), 3)
        err[k] = float(np.max(np.abs(got[k].astype(np.longdouble) - ref[k])))
    print(
        f"{label} ({len(jd1)} dates) max |ours - jplephem|: "
        f"Sun {err['r_sun_m']:.3e} m, {err['v_sun_mps']:.3e} m/s; "
        f"Moon {err['r_moon_m']:.3e} m, {err['v_moon_mps']:.3e} m/s"
    )
    return err


def _check(err: dict) -> None:
    assert err["r_sun_m"] <= 1e-4, err
    assert err["r_moon_m"] <= 1e-6, err
    # Velocity: 1e-4 m / 1 day scale of the series; DE405 velocities are ~30 km/s, 1 km/s.
    assert err["v_sun_mps"] <= 1e-10, err
    assert err["v_moon_mps"] <= 1e-11, err


def test_matches_jplephem_around_the_epoch(eph: Ephemeris) -> None:
    rng = np.random.default_rng(20071120)
    days = np.sort(rng.uniform(-30.0, 30.0, 500))
    jd1 = JD_EPOCH + np.floor(days)
    jd2 = _quantise(days - np.floor(days))
    _check(_compare(eph, jd1, jd2, "2007-11-20 +- 30 d"))


def test_matches_jplephem_over_the_whole_span(eph: Ephemeris) -> None:
    start, end = core.de405_span(DE405_DIR)
    assert (start, end) == (eph.jalpha, eph.jomega)
    rng = np.random.default_rng(405)
    days = np.sort(rng.uniform(0.0, end - start, 500))
    jd1 = start + np.floor(days)
    jd2 = _quantise(days - np.floor(days))
    # Include both ends of the span exactly.
    jd1 = np.concatenate(([start, end - 1.0], jd1))
    jd2 = np.concatenate(([0.0, 1.0], jd2))
    _check(_compare(eph, jd1, jd2, "whole span 1599-12-09 .. 2201-02-20"))


def _longdouble_chebyshev_m(
    eph: Ephemeris, name: str, jd1: np.ndarray, jd2: np.ndarray
) -> np.ndarray:
    """Position [m], shape (3, n): the Chebyshev sum evaluated term by term in numpy
    longdouble (64-bit mantissa), from the coefficients as jplephem loads them."""
    ld = np.longdouble
    coef = eph.load(name)
    n_sets, _, n_coef = coef.shape
    days = (eph.jomega - eph.jalpha) / n_sets
    x = (jd1 - eph.jalpha) + jd2  # exact for the quantised test dates
    idx = np.minimum(np.floor(x / days).astype(int), n_sets - 1)
    t = ld(2) * (x - idx * days).astype(ld) / ld(days) - ld(1)
    cheb = [np.ones_like(t), t]
    for _ in range(2, n_coef):
        cheb.append(2 * t * cheb[-1] - cheb[-2])
    return np.einsum("nak,kn->an", coef[idx].astype(ld), np.array(cheb)) * ld(M_PER_KM)


def test_positions_are_correctly_rounded_vs_extended_precision(eph: Ephemeris) -> None:
    """Against an extended-precision evaluation: the Sun's geocentric position is ~1.5e11 m,
    whose double spacing is 3.05e-5 m, so 0.5 ulp = 1.5e-5 m is the best a double can do;
    jplephem's float64 evaluation of the EMB series alone is off by up to ~3 ulp."""
    ld = np.longdouble
    assert np.finfo(ld).nmant >= 63, "this check needs an 80-bit numpy longdouble (x86)"
    rng = np.random.default_rng(1997)
    days = np.sort(rng.uniform(0.0, eph.jomega - eph.jalpha, 1000))
    jd1 = eph.jalpha + np.floor(days)
    jd2 = _quantise(days - np.floor(days))
    es = ld(1) / (ld(1) + ld(eph.EMRAT))
    moon = _longdouble_chebyshev_m(eph, "moon", jd1, jd2)
    earth = _longdouble_chebyshev_m(eph, "earthmoon", jd1, jd2) - moon * es
    sun = _longdouble_chebyshev_m(eph, "sun", jd1, jd2) - earth
    got = _ours(jd1, jd2)
    e_sun = float(np.max(np.abs(got["r_sun_m"].T.astype(ld) - sun)))
    e_moon = float(np.max(np.abs(got["r_moon_m"].T.astype(ld) - moon)))
    ref = _jplephem_geocentric(eph, jd1, jd2)
    j_sun = float(np.max(np.abs(ref["r_sun_m"].T - sun)))
    j_moon = float(np.max(np.abs(ref["r_moon_m"].T - moon)))
    print(
        f"vs longdouble Chebyshev sum (1000 dates): ours Sun {e_sun:.3e} m, Moon {e_moon:.3e} m; "
        f"jplephem Sun {j_sun:.3e} m, Moon {j_moon:.3e} m"
    )
    assert e_sun <= 2.0e-5
    assert e_moon <= 1.0e-7


def test_scalar_dates_give_3_vectors(eph: Ephemeris) -> None:
    out = core.de405_sun_moon(DE405_DIR, JD_EPOCH, 64.184 / S_PER_DAY)
    assert len(out["r_sun_m"]) == 3 and len(out["v_moon_mps"]) == 3
    # A single float date: jplephem at the same (jd1, jd2). The small part is not a
    # multiple of 2**-30, so jplephem's rounding of (jd1 - jalpha) + jd2 to 1.5e-11 day
    # (1.3 us; 4 cm of Sun motion) bounds the difference.
    ref = _jplephem_geocentric(eph, np.array([JD_EPOCH]), np.array([64.184 / S_PER_DAY]))
    e_sun = float(
        np.max(np.abs(np.asarray(out["r_sun_m"], dtype=np.longdouble) - ref["r_sun_m"][0]))
    )
    e_moon = float(
        np.max(np.abs(np.asarray(out["r_moon_m"], dtype=np.longdouble) - ref["r_moon_m"][0]))
    )
    print(
        f"SIM epoch 2007-11-20 00:01:04.184 TT: |ours - jplephem| Sun {e_sun:.3e} m, Moon {e_moon:.3e} m"
    )
    assert e_sun <= 0.05 and e_moon <= 2e-3
    print(f"emrat {out['emrat']}, au {out['au_m']} m")
    assert out["emrat"] == eph.EMRAT and out["au_m"] == eph.AU * M_PER_KM


def test_two_part_dates_keep_sub_microsecond_resolution() -> None:
    # The same instant split two ways; the time resolution of a single JD float near
    # 2.45e6 is 40 us (1.2 m of Sun motion), that of the offset into a granule ~1e-15 day.
    frac = 64.184 / S_PER_DAY
    a = _ours(np.array([JD_EPOCH]), np.array([frac]))
    b = _ours(np.array([JD_EPOCH + 0.5]), np.array([frac - 0.5]))
    c = _ours(np.array([JD_EPOCH + frac]), np.array([0.0]))
    d_split = float(np.max(np.abs(a["r_sun_m"] - b["r_sun_m"])))
    d_single = float(np.max(np.abs(a["r_sun_m"] - c["r_sun_m"])))
    # Independent bound: the Sun moves at |v| ~ 30 km/s; 1 ulp of frac (8e-21 day).
    print(
        f"Sun position, split (jd, f) vs (jd+0.5, f-0.5): {d_split:.3e} m; vs single float: {d_single:.3e} m"
    )
    assert d_split <= 1e-4
    assert d_single <= 1.5  # one float JD: 0.5 ulp = 2.3e-10 day * 30 km/s


def test_magnitudes_are_physical() -> None:
    start, end = core.de405_span(DE405_DIR)
    jd = np.linspace(start, end, 5001)
    got = _ours(jd, np.zeros_like(jd))
    au = 149_597_870_700.0  # IAU 2012 B2
    r_sun_au = np.linalg.norm(got["r_sun_m"], axis=1) / au
    r_moon_km = np.linalg.norm(got["r_moon_m"], axis=1) / 1e3
    v_sun = np.linalg.norm(got["v_sun_mps"], axis=1)
    print(
        f"Sun {r_sun_au.min():.5f}..{r_sun_au.max():.5f} au, {v_sun.min():.0f}..{v_sun.max():.0f} m/s; "
        f"Moon {r_moon_km.min():.0f}..{r_moon_km.max():.0f} km"
    )
    # Earth orbit eccentricity 0.0167 -> 1 au +- 1.7 %; lunar perigee/apogee extremes.
    assert np.all(np.abs(r_sun_au - 1.0) <= 0.017)
    assert np.all((r_moon_km >= 356_000.0) & (r_moon_km <= 407_000.0))
    # Circular-orbit speed 2 pi au / year = 29.8 km/s, +- e and the lunar wobble (12 m/s).
    assert np.all(np.abs(v_sun / 29_785.0 - 1.0) <= 0.018)


def test_out_of_range_dates_name_the_span() -> None:
    with pytest.raises(core.DyncompError, match=r"2305424\.5 to 2525008\.5"):
        core.de405_sun_moon(DE405_DIR, 2_200_000.5, 0.0)
    with pytest.raises(core.DyncompError, match=r"outside the span"):
        core.de405_sun_moon(DE405_DIR, np.array([JD_EPOCH, 2_600_000.5]), 0.0)


@pytest.mark.parametrize(
    "victim", ["constants.npy", "jpl-sun.npy", "jpl-moon.npy", "jpl-earthmoon.npy"]
)
def test_missing_or_garbled_files_name_the_file(tmp_path, victim: str) -> None:
    for name in ("constants.npy", "jpl-sun.npy", "jpl-moon.npy", "jpl-earthmoon.npy"):
        shutil.copy(os.path.join(DE405_DIR, name), tmp_path / name)
    garbled = tmp_path / "garbled"
    shutil.copytree(tmp_path, garbled, ignore=shutil.ignore_patterns("garbled"))
    (tmp_path / victim).unlink()
    with pytest.raises(core.DyncompError, match=victim.replace(".", r"\.")) as e_missing:
        core.de405_sun_moon(str(tmp_path), JD_EPOCH, 0.0)
    data = (garbled / victim).read_bytes()
    (garbled / victim).write_bytes(data[: len(data) // 3])
    with pytest.raises(core.DyncompError, match=victim.replace(".", r"\.")) as e_garbled:
        core.de405_sun_moon(str(garbled), JD_EPOCH, 0.0)
    print(f"missing: {e_missing.value}\ngarbled: {e_garbled.value}")


def test_date_parts_broadcast(eph: Ephemeris) -> None:
    jd1 = JD_EPOCH + np.arange(5.0)
    frac = 0.375
    a = _ours(jd1, np.full(5, frac))
    b = _ours(jd1, frac)  # scalar small part broadcasts
    c = _ours(np.float64(JD_EPOCH), frac + np.arange(5.0))  # scalar big part broadcasts
    ref = _jplephem_geocentric(eph, jd1, np.full(5, frac))
    e_ref = float(np.max(np.abs(a["r_moon_m"].astype(np.longdouble) - ref["r_moon_m"])))
    d_bc = max(float(np.max(np.abs(a[k] - b[k]))) for k in a)
    d_split = max(float(np.max(np.abs(a[k] - c[k]))) for k in a)
    print(
        f"broadcast: Moon vs jplephem {e_ref:.3e} m; array/scalar {d_bc:.3e}; resplit {d_split:.3e}"
    )
    assert e_ref <= 1e-6
    assert d_bc == 0.0
    # (jd, 0.375 + k) vs (jd + k, 0.375): same instant, offsets equal to ~1e-15 day.
    assert float(np.max(np.abs(a["r_sun_m"] - c["r_sun_m"]))) <= 1e-4
    with pytest.raises(ValueError, match="5 dates but jd_tt2 has 3"):
        core.de405_sun_moon(DE405_DIR, jd1, np.zeros(3))
