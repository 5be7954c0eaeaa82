"""The result of one diagnosis candidate, and the fixed vocabulary of kinds (docs/diagnosis.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

#: kind -> one line (the vocabulary of docs/diagnosis.md; nothing else is emitted)
KINDS: dict[str, str] = {
    # conventions (a log transform undoes them exactly)
    "quaternion_conjugate": "quaternion logged as its conjugate (Hamilton vs JEOD convention)",
    "quaternion_scalar_last": "quaternion [x, y, z, s] in the [s, x, y, z] columns",
    "attitude_matrix_transposed": "T_j2000_body logged transposed (= as its inverse)",
    "rnp_transposed": "P, N, R, T_j2000_to_ecef logged transposed (= as their inverses)",
    "euler_sequence": "Euler angles of another sequence than the metadata names",
    "degrees_vs_radians": "angles in degrees in *_rad columns",
    "km_vs_m": "positions in km in *_m columns",
    "body_rate_frame": "body rate logged in J2000 axes instead of body axes",
    # signatures (a fitted model removes them)
    "time_tag_offset": "constant time-tag offset: B(t) = A(t + Δt)",
    "mu_difference": "another Earth GM: secular in-track drift from the same initial state",
    "initial_state_error": "initial position/velocity error (Clohessy–Wiltshire fit)",
    "ut1_offset": "constant Earth rotation angle offset about Z (ΔUT1 = Δθ / GMST rate)",
    "gmst_rate": "Earth rotation angle offset growing linearly in time",
    "eqeq_iers1996": "equation of the equinoxes with the IERS 1996 complementary terms",
    "earth_frame_rotation": "constant rotation of the Earth-fixed frame (tilt and spin)",
    "frame_bias": "constant inertial rotation equal to the ICRS/J2000 frame bias",
    "inertial_frame_rotation": "constant inertial rotation other than the frame bias",
    "switch_time_offset": "force/torque window switched Δt late (+) or early (−)",
    "drag_scale": "drag scaled (Cd, area/mass or density): in-track drift ∝ ∫∫ρ",
    "third_body": "Sun/Moon attraction scaled or missing (response to a_grav_3body)",
    "tai_utc_offset": "ephemeris time off by whole seconds (TAI−UTC, leap second)",
    "ephemeris_time_offset": "Sun/Moon positions evaluated at another time (not whole seconds)",
    # attribution by reruns: the reference rerun with one change reproduces B
    "rerun": "the reference rerun with one model or setting changed reproduces B",
}


@dataclass
class Cause:
    kind: str
    estimate: float | str
    unit: str
    residual: dict[str, float]
    score: float
    evidence: str
    uncertainty: float | None = None
    nparams: int = 1
    details: dict[str, Any] = field(default_factory=dict)
    #: max over the groups beyond their tolerance (else over those above their floor) of
    #: residual / difference before the correction
    fraction_left: float | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:  # pragma: no cover - a programming error
            raise ValueError(f"kind {self.kind!r} is not in the vocabulary")

    @property
    def explains(self) -> bool:
        """Every group within its tolerance after the correction."""
        return self.score <= 1.0

    @property
    def dominant(self) -> bool:
        """At least 99 % of the difference removed in every group (a linearised model's
        residual can stay above a tight tolerance: ``--rerun`` confirms)."""
        return self.explains or (self.fraction_left is not None and self.fraction_left <= 0.01)

    def rank_key(self) -> float:
        """Residual score, with a mild preference for the simpler model (fewer parameters)."""
        return max(self.score, 1e-6) * (1.0 + 0.25 * (self.nparams - 1))

    def to_dict(self) -> dict[str, Any]:
        def clean(x: Any) -> Any:
            if isinstance(x, float):
                return x if math.isfinite(x) else str(x)
            if isinstance(x, dict):
                return {k: clean(v) for k, v in x.items()}
            if isinstance(x, (list, tuple)):
                return [clean(v) for v in x]
            if hasattr(x, "tolist"):
                return clean(x.tolist())
            return x

        return clean(
            {
                "kind": self.kind,
                "description": KINDS[self.kind],
                "estimate": self.estimate,
                "unit": self.unit,
                "uncertainty": self.uncertainty,
                "residual": self.residual,
                "score": self.score,
                "explains": self.explains,
                "fraction_left": self.fraction_left,
                "dominant": self.dominant,
                "evidence": self.evidence,
                "details": self.details,
            }
        )
