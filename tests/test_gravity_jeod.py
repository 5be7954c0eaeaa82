"""Gravity kernels against the accelerations JEOD logged (data/reference/jeod).

JEOD's `derivs.trans_accel` of RUN_3B (GGM05C 8x8 only) and RUN_7A (GGM05C 4x4 + DE405 Sun
and Moon point masses) is recomputed from the logged J2000 position, JEOD's own logged
J2000 -> Earth-fixed matrix (RUN_6B Earth RNP file; RNP depends on time only, SCENARIOS.md
sec. 12), and, for RUN_7A, DE405 positions from jplephem at TT (SCENARIOS.md sec. 2, 5).
Neither run has drag, so the logged acceleration is gravity only (ng = 0 on every row).
"""

from __future__ import annotations

import csv

import numpy as np
import pytest

from dyncomp import _core

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

JD_TT0 = 2454424.500742870  # SCENARIOS.md sec. 2: TT Julian date at t = 0
MU_SUN = 1.32712440e20  # SCENARIOS.md sec. 4
MU_MOON = 4.902801076e12


def _rnp(data):
    out = {}
    with open(data / "jeod/RUN_6B_log_Earth_RNP_ascii.csv") as f:
        for row in csv.DictReader(f):
            out[float(row["t"])] = np.array(
                [[float(row[f"Tpfix{i}{j}"]) for j in range(3)] for i in range(3)]
            )
    return out


def _rows(data, run):
    with open(data / f"jeod/RUN_{run}_log_state_ASCII.csv") as f:
        for row in csv.DictReader(f):
            t = float(row["t"])
            if t == 0.0:  # JEOD logs derivatives before computing them at t = 0
                continue
            r = np.array([float(row[k]) for k in ("r_x", "r_y", "r_z")])
            a = np.array([float(row[k]) for k in ("a_x", "a_y", "a_z")])
            ng = np.array([float(row[k]) for k in ("ng_x", "ng_y", "ng_z")])
            assert not ng.any(), f"RUN_{run} t={t}: non-gravitational acceleration present"
            yield t, r, a


def _earth_j2000(model, t_j2000_to_ecef, r_j2000):
    a_ecef = np.array(model.accel(list(t_j2000_to_ecef @ r_j2000)))
    return t_j2000_to_ecef.T @ a_ecef


def test_run_3b_ggm05c_8x8_matches_jeod(data):
    rnp = _rnp(data)
    ggm = _core.SphericalHarmonics(str(data / "gravity/GGM05C_8x8_truncated.gfc"), 8, 8)
    gem = _core.SphericalHarmonics(str(data / "gravity/GEMT1.gfc"), 8, 8)
    worst_ggm = 0.0
    best_gem = np.inf
    n = 0
    for t, r, a in _rows(data, "3B"):
        if t not in rnp:
            continue
        tm = rnp[t]
        n += 1
        worst_ggm = max(worst_ggm, np.linalg.norm(_earth_j2000(ggm, tm, r) - a) / np.linalg.norm(a))
        best_gem = min(best_gem, np.linalg.norm(_earth_j2000(gem, tm, r) - a) / np.linalg.norm(a))
    print(
        f"RUN_3B, {n} rows: GGM05C 8x8 vs JEOD trans_accel max rel err {worst_ggm:.2e}; "
        f"GEM-T1 8x8 (not the as-built field) min rel diff {best_gem:.2e}"
    )
    assert n >= 30
    assert worst_ggm <= 1e-12
    assert best_gem > 1e-8


def test_run_7a_ggm05c_4x4_sun_moon_matches_jeod(data):
    import de405  # a project dependency; a missing package fails the test
    from jplephem import Ephemeris

    eph = Ephemeris(de405)
    rnp = _rnp(data)
    ggm = _core.SphericalHarmonics(str(data / "gravity/GGM05C_8x8_truncated.gfc"), 4, 4)
    worst = worst_no3 = 0.0
    worst_direct = 0.0
    n = 0
    for t, r, a in _rows(data, "7A"):
        if t not in rnp:
            continue
        n += 1
        jd = JD_TT0 + t / 86400.0
        moon = np.ravel(eph.position("moon", jd)) * 1e3  # geocentric, km -> m
        emb = np.ravel(eph.position("earthmoon", jd)) * 1e3
        sun = np.ravel(eph.position("sun", jd)) * 1e3
        earth = emb - moon / (1.0 + eph.EMRAT)
        sun_g = sun - earth
        a_earth = _earth_j2000(ggm, rnp[t], r)
        a3 = np.array(_core.accel_third_body(list(r), list(sun_g), MU_SUN)) + np.array(
            _core.accel_third_body(list(r), list(moon), MU_MOON)
        )
        a3d = np.array(_core.accel_third_body_direct(list(r), list(sun_g), MU_SUN)) + np.array(
            _core.accel_third_body_direct(list(r), list(moon), MU_MOON)
        )
        na = np.linalg.norm(a)
        worst = max(worst, np.linalg.norm(a_earth + a3 - a) / na)
        worst_direct = max(worst_direct, np.linalg.norm(a_earth + a3d - a) / na)
        worst_no3 = max(worst_no3, np.linalg.norm(a_earth - a) / na)
    print(
        f"RUN_7A, {n} rows: GGM05C 4x4 + Sun + Moon vs JEOD trans_accel max rel err {worst:.2e} "
        f"(Battin form), {worst_direct:.2e} (direct form); without third bodies {worst_no3:.2e}"
    )
    assert n >= 30
    assert worst <= 1e-12 and worst_direct <= 1e-12
    assert worst_no3 > 5e-8
