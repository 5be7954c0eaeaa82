"""IAU-1976/1980 Earth orientation computed with pyerfa: an independent check of the reference
federate's RNP (and the Earth-fixed and geodetic columns of the analytic federate).

P = pmat76 (Lieske et al. 1977), N from nut80 (Wahr 1981, 106 terms) with obl80, GMST = gmst82
(Aoki et al. 1982) in UT1, classical equation of the equinoxes dpsi cos(eps) (no complementary
terms, as SIM_dyncomp), R = R3(GAST), T_j2000_to_ecef = R N P (no polar motion).
"""

from __future__ import annotations

from dataclasses import dataclass

import erfa
import numpy as np

SECONDS_PER_DAY = 86400.0


@dataclass(frozen=True)
class FixedOffsetTime:
    """Time scales with fixed offsets, as a SIM_dyncomp scenario defines them.

    ``jd_utc0`` is the UTC Julian date of 0h of the epoch's day (a half day, exact in one
    double) and ``epoch_utc_sod_s`` the UTC seconds of day of t = 0; simulation time t runs
    uniformly with TAI. Two-part dates (day, fraction) keep full precision.
    """

    jd_utc0: float
    epoch_utc_sod_s: float
    tai_minus_utc_s: float
    ut1_minus_tai_s: float
    tt_minus_tai_s: float

    @classmethod
    def from_calendar(
        cls,
        ymdhm: tuple[int, int, int, int, int],
        sec: float,
        tai_minus_utc_s: float,
        ut1_minus_tai_s: float,
        tt_minus_tai_s: float,
    ) -> FixedOffsetTime:
        """From the UTC calendar epoch; the Julian day number comes from erfa.cal2jd."""
        y, mo, d, h, mi = ymdhm
        djm0, djm = erfa.cal2jd(y, mo, d)
        return cls(
            float(djm0 + djm),
            h * 3600.0 + mi * 60.0 + sec,
            tai_minus_utc_s,
            ut1_minus_tai_s,
            tt_minus_tai_s,
        )

    def _two_part(self, t_s: np.ndarray, offset_s: float) -> tuple[np.ndarray, np.ndarray]:
        seconds = t_s + (self.epoch_utc_sod_s + offset_s)
        return np.full_like(t_s, self.jd_utc0), seconds / SECONDS_PER_DAY

    def jd_tt(self, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self._two_part(t_s, self.tai_minus_utc_s + self.tt_minus_tai_s)

    def jd_ut1(self, t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self._two_part(t_s, self.tai_minus_utc_s + self.ut1_minus_tai_s)


def earth_orientation(time: FixedOffsetTime, t_s: np.ndarray) -> dict[str, np.ndarray]:
    """P, N, R, T (conventional, (n, 3, 3)), dpsi, deps, eqeq, gast [rad] at times t_s."""
    t_s = np.asarray(t_s, dtype=float)
    tt1, tt2 = time.jd_tt(t_s)
    ut1, ut2 = time.jd_ut1(t_s)
    p = erfa.pmat76(tt1, tt2)
    dpsi, deps = erfa.nut80(tt1, tt2)
    epsa = erfa.obl80(tt1, tt2)
    n = erfa.numat(epsa, dpsi, deps)
    eqeq = dpsi * np.cos(epsa + deps)
    gast = np.mod(erfa.gmst82(ut1, ut2) + eqeq, 2.0 * np.pi)
    c, s = np.cos(gast), np.sin(gast)
    r = np.zeros((t_s.size, 3, 3))
    r[:, 0, 0] = c
    r[:, 0, 1] = s
    r[:, 1, 0] = -s
    r[:, 1, 1] = c
    r[:, 2, 2] = 1.0
    t = r @ n @ p
    return {"P": p, "N": n, "R": r, "T": t, "dpsi": dpsi, "deps": deps, "eqeq": eqeq, "gast": gast}


def rnp_columns(eo: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Log columns P_ij, N_ij, R_ij, T_j2000_to_ecef_ij, dpsi_rad, deps_rad, eqeq_rad, gast_rad."""
    cols: dict[str, np.ndarray] = {}
    for name, key in (("P", "P"), ("N", "N"), ("R", "R"), ("T_j2000_to_ecef", "T")):
        for i in range(3):
            for j in range(3):
                cols[f"{name}_{i}{j}"] = eo[key][:, i, j]
    for k in ("dpsi", "deps", "eqeq", "gast"):
        cols[f"{k}_rad"] = eo[k]
    return cols


def ecef_and_geodetic(
    t_j2000_to_ecef: np.ndarray, r_j2000: np.ndarray, r_eq_m: float, flattening_inv: float
) -> dict[str, np.ndarray]:
    """Earth-fixed position and geodetic altitude, latitude, longitude (erfa.gc2gde)."""
    r_ecef = np.einsum("nij,nj->ni", t_j2000_to_ecef, r_j2000)
    lon, lat, alt = erfa.gc2gde(r_eq_m, 1.0 / flattening_inv, r_ecef)
    cols = {f"r_ecef_{ax}_m": r_ecef[:, i] for i, ax in enumerate("xyz")}
    cols.update({"alt_geodetic_m": alt, "lat_geodetic_rad": lat, "lon_rad": lon})
    return cols
