"""Earth orientation and attitude conventions vs the rows JEOD logged (data/reference/jeod).

RUN_6B_log_Earth_RNP_ascii.csv: P, N, R are stored transposed, Tpfix conventional, eq_equi in
seconds of time (COLUMNS.md). Epoch 2007-11-20 00:00 UTC, TAI-UTC 32 s, UT1-TAI -32.469 s,
TT-TAI 32.184 s (SCENARIOS.md sec. 2).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from dyncomp import _core

# tier 2: against an independent reference
pytestmark = pytest.mark.tier2

DEG = math.pi / 180.0
TYPICAL_R = [-4292653.41, 955168.47, 5139356.57]
TYPICAL_V = [109.649663, -7527.726490, 1484.521489]
ELLIPTICAL_R = [-4315967.74, 960356.20, 5167269.53]
ELLIPTICAL_V = [129.091037, -7491.513855, 1452.515654]


def _rows(path: Path) -> list[dict[str, float]]:
    if not path.is_file():
        raise FileNotFoundError(f"JEOD reference rows missing: {path}")
    with path.open() as fh:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(fh)]


def _mat(row: dict[str, float], prefix: str) -> np.ndarray:
    return np.array([[row[f"{prefix}{i}{j}"] for j in range(3)] for i in range(3)])


@pytest.fixture(scope="module")
def rnp_rows(data: Path) -> list[dict[str, float]]:
    rows = _rows(data / "jeod/RUN_6B_log_Earth_RNP_ascii.csv")
    assert len(rows) >= 80
    return rows


def _jd(t: float) -> tuple[tuple[float, float], tuple[float, float]]:
    ts = _core.time_scales(t)
    return ts["tt"], ts["ut1"]


def test_exact_mode_vs_jeod(rnp_rows) -> None:
    e_pn = e_ang = e_r = e_t = e_gast = 0.0
    for row in rnp_rows:
        (tt1, tt2), (u1, u2) = _jd(row["t"])
        eo = _core.earth_orientation(tt1, tt2, u1, u2)
        e_pn = max(
            e_pn,
            np.abs(np.array(eo["p"]) - _mat(row, "P").T).max(),
            np.abs(np.array(eo["n"]) - _mat(row, "N").T).max(),
        )
        e_ang = max(
            e_ang,
            abs(eo["dpsi"] - row["nut_lon"]),
            abs(eo["deps"] - row["nut_obl"]),
            abs(eo["eqeq"] - row["eq_equi"] * math.pi / 43200.0),
        )
        e_r = max(e_r, np.abs(np.array(eo["r"]) - _mat(row, "R").T).max())
        e_t = max(e_t, np.abs(np.array(eo["t_j2000_to_ecef"]) - _mat(row, "Tpfix")).max())
        e_gast = max(e_gast, abs(eo["gast"] - row["theta_gast"]))
    print(
        f"exact vs JEOD ({len(rnp_rows)} rows): P,N {e_pn:.2e}; dpsi/deps/eqeq {e_ang:.2e} rad; "
        f"R {e_r:.2e}; Tpfix {e_t:.2e}; GAST {e_gast:.2e} rad"
    )
    assert e_pn <= 1e-15 and e_ang <= 1e-17
    # The ~2.3e-10 rad left in R/Tpfix is JEOD's GMST constant 0.7790572733 rev (= 67310.548413 s)
    # vs the IAU 1982 67310.54841 s (docs/models/earth_orientation.md).
    assert e_r <= 1e-9 and e_t <= 1e-9 and e_gast <= 1e-9


def test_parity_mode_vs_jeod(rnp_rows) -> None:
    e_r = e_t = e_gast = e_r2 = 0.0
    for row in rnp_rows:
        t = row["t"]
        eo = _core.parity_earth_orientation_sim(t, t)
        e_r = max(e_r, np.abs(np.array(eo["r"]) - _mat(row, "R").T).max())
        e_t = max(e_t, np.abs(np.array(eo["t_j2000_to_ecef"]) - _mat(row, "Tpfix")).max())
        e_gast = max(e_gast, abs(eo["gast"] - row["theta_gast"]))
        (tt1, tt2), (u1, u2) = _jd(t)
        eo2 = _core.parity_earth_orientation(tt1, tt2, u1, u2)
        e_r2 = max(e_r2, np.abs(np.array(eo2["t_j2000_to_ecef"]) - _mat(row, "Tpfix")).max())
    print(
        f"parity (JEOD time chain) vs JEOD: R {e_r:.2e}; Tpfix {e_t:.2e}; GAST {e_gast:.2e} rad; "
        f"parity from two-part UT1: Tpfix {e_r2:.2e}"
    )
    # JEOD printed 16 significant digits (4.4e-16 near 2 pi): parity is at that resolution.
    assert e_r <= 5e-16 and e_t <= 5e-16 and e_gast <= 5e-16 and e_r2 <= 1e-10


def test_pyerfa_single_double_jd_explains_readme_gap(rnp_rows) -> None:
    """The README's 2.3e-9 pyerfa-vs-JEOD gap: UT1 packed into one JD double (ulp 4.7e-10 d)."""
    import erfa

    e_two = e_one = 0.0
    for row in rnp_rows:
        _, (u1, u2) = _jd(row["t"])
        g_log = row["theta_gast"] - row["eq_equi"] * math.pi / 43200.0
        d2 = (erfa.gmst82(u1, u2) - g_log + math.pi) % (2 * math.pi) - math.pi
        d1 = (erfa.gmst82(u1 + u2, 0.0) - g_log + math.pi) % (2 * math.pi) - math.pi
        e_two, e_one = max(e_two, abs(d2)), max(e_one, abs(d1))
    print(f"erfa.gmst82 vs JEOD GMST: two-part UT1 {e_two:.2e} rad, one-double UT1 {e_one:.2e} rad")
    assert e_two < 3e-10 < 1e-9 < e_one


def test_nutation_table_term_by_term(data: Path) -> None:
    path = data / "rnp/nutation_iau1980_106terms.txt"
    if not path.is_file():
        raise FileNotFoundError(f"nutation table missing: {path}")
    ref = [ln.split() for ln in path.read_text().splitlines() if ln.strip() and ln[0] != "#"]
    ours = _core.nutation_table()
    assert len(ref) == 106 and len(ours) == 106
    # Our table follows the standard's order (decreasing amplitude); the shared copy another
    # order, and a term may appear with all arguments negated (then the sine coefficients flip
    # sign): match terms by their multipliers of (l, l', F, D, Omega).
    by_mult = {tuple(int(x) for x in r[1:6]): tuple(float(x) for x in r[6:10]) for r in ref}
    assert len(by_mult) == 106
    mismatches = 0
    for o in ours:
        m, (a, b, c, d) = tuple(int(x) for x in o[:5]), o[5:9]
        if m not in by_mult:
            m, a, b = tuple(-x for x in m), -a, -b
        want = by_mult.pop(m, None)
        if want != (a, b, c, d):
            mismatches += 1
            print(f"term {m}: ours {(a, b, c, d)} shared {want}")
    print(
        f"nutation table: 106 terms, {mismatches} coefficient mismatches, {len(by_mult)} unmatched"
    )
    assert mismatches == 0 and not by_mult


STATE_RUNS = [
    "RUN_3B",
    "RUN_5C",
    "RUN_6B",
    "RUN_6C",
    "RUN_7A",
    "RUN_8A",
    "RUN_9A",
    "RUN_9C",
    "RUN_10A",
]


@pytest.mark.parametrize("run", STATE_RUNS)
def test_logged_quaternions_match_matrices(data: Path, run: str) -> None:
    rows = _rows(data / f"jeod/{run}_log_state_ASCII.csv")
    e_t = e_q = 0.0
    for row in rows:
        q = [row["q_s"], row["q_x"], row["q_y"], row["q_z"]]
        t_log = _mat(row, "T")
        e_t = max(e_t, np.abs(np.array(_core.quat_to_matrix(q)) - t_log).max())
        qm = np.array(_core.quat_from_matrix(t_log.tolist()))
        qs = np.array(q) * (1.0 if q[0] >= 0 else -1.0)
        e_q = max(e_q, np.abs(qm - qs).max())
    print(f"{run}: {len(rows)} rows, T(q) vs logged T {e_t:.2e}; q(T) vs logged q {e_q:.2e}")
    assert e_t <= 1e-15 and e_q <= 1e-15


@pytest.mark.parametrize(
    ("run", "r", "v", "seq", "angles_deg"),
    [
        ("RUN_3B", TYPICAL_R, TYPICAL_V, "yaw_pitch_roll", [0.0, -11.6, 0.0]),
        ("RUN_5C", ELLIPTICAL_R, ELLIPTICAL_V, "yaw_pitch_roll", [0.0, -11.6, 0.0]),
        ("RUN_6C", TYPICAL_R, TYPICAL_V, "yaw_pitch_roll", [0.0, 0.0, 0.0]),
        ("RUN_10A", TYPICAL_R, TYPICAL_V, "roll_pitch_yaw", [0.0, 85.0, 1.0]),
    ],
)
def test_initial_attitude_from_lvlh(data: Path, run, r, v, seq, angles_deg) -> None:
    row = _rows(data / f"jeod/{run}_log_state_ASCII.csv")[0]
    assert row["t"] == 0.0
    t_j2l = np.array(_core.lvlh_from_rv(r, v))
    t_l2b = np.array(_core.euler_to_matrix(seq, [a * DEG for a in angles_deg]))
    t_j2b = t_l2b @ t_j2l
    err = np.abs(t_j2b - _mat(row, "T")).max()
    w_body = t_l2b @ np.array(_core.lvlh_angular_velocity(r, v))
    w_log = np.array([row["w_x"], row["w_y"], row["w_z"]])
    e_w = np.abs(w_body - w_log).max()
    print(f"{run}: initial T_j2000_body error {err:.2e}; body rate error {e_w:.2e} rad/s")
    assert err <= 1e-14
    assert e_w <= 1e-17
