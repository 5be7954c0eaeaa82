"""The DOP853 coefficients of crates/dyncomp_dynamics/src/dop853_tableau.rs against an
independent copy: scipy.integrate._ivp.dop853_coefficients (SciPy's own transcription of the
Dormand-Prince order-8 method, Hairer, Norsett & Wanner, Solving ODEs I, sec. II.5/II.6).

The Rust source is parsed as text (no binding needed): every constant is read as the decimal
strings it is written with. Besides the comparison with SciPy, the row sums are checked in
exact rational arithmetic on those strings, which tests the transcription to ~30 digits.
"""

from __future__ import annotations

import re
from fractions import Fraction
from pathlib import Path

import numpy as np
import scipy.integrate._ivp.dop853_coefficients as ref

TABLEAU = Path(__file__).resolve().parents[1] / "crates/dyncomp_dynamics/src/dop853_tableau.rs"
NUMBER = re.compile(r"-?\d+\.\d*(?:e[+-]?\d+)?|-?\d+e[+-]?\d+", re.IGNORECASE)


def _constant(name: str) -> list[str]:
    """The numbers of `pub const NAME: [...] = [ ... ];`, as written, in order."""
    text = TABLEAU.read_text()
    m = re.search(rf"pub const {name}: [^=]+= \[(.*?)\];", text, re.DOTALL)
    if m is None:
        raise AssertionError(f"constant {name} not found in {TABLEAU}")
    body = re.sub(r"//[^\n]*", "", m.group(1))
    return NUMBER.findall(body)


def _floats(name: str, shape: tuple[int, ...]) -> np.ndarray:
    values = np.array([float(x) for x in _constant(name)])
    assert values.size == int(np.prod(shape)), f"{name}: {values.size} numbers, want {shape}"
    return values.reshape(shape)


def _max_ulps(ours: np.ndarray, theirs: np.ndarray) -> float:
    """Largest difference in units of the last place of the larger magnitude (0 = equal)."""
    ulp = np.spacing(np.maximum(np.abs(ours), np.abs(theirs)))
    ulp[ulp == 0] = np.spacing(1.0)
    return float(np.max(np.abs(ours - theirs) / ulp))


def test_coefficients_match_scipy() -> None:
    nodes = _floats("NODES", (16,))
    a = _floats("STAGE_MATRIX", (16, 16))
    w3 = _floats("WEIGHTS_ORDER3", (12,))
    e5 = _floats("ERROR_WEIGHTS_ORDER5", (12,))
    dense = _floats("DENSE_WEIGHTS", (4, 16))
    b = a[12, :12]
    pairs = {
        "nodes c": (nodes, ref.C),
        "stage matrix a (stages 0..=11)": (a[: ref.N_STAGES], ref.A[: ref.N_STAGES]),
        "weights b": (b, ref.B),
        "extra dense stages a (13..=15)": (a[13:], ref.A[13:]),
        "order-5 error weights": (e5, ref.E5[:12]),
        "order-3 error weights b - w3": (b - w3, ref.E3[:12]),
        "dense-output weights": (dense, ref.D),
    }
    assert ref.E5[12] == 0.0 and ref.E3[12] == 0.0
    assert not a[12, 12:].any(), "row 12 (the weights b) must end in zeros"
    worst = 0.0
    for name, (ours, theirs) in pairs.items():
        assert ours.shape == theirs.shape, name
        ulps = _max_ulps(ours, theirs)
        err = float(np.max(np.abs(ours - theirs)))
        print(f"{name}: max |ours - scipy| = {err:.1e} ({ulps:.1f} ulp)")
        worst = max(worst, ulps)
        assert ulps <= 1.0, name
    print(f"all DOP853 coefficients vs scipy: max {worst:.1f} ulp")


def test_row_sums_exact_in_the_written_digits() -> None:
    nodes = [Fraction(x) for x in _constant("NODES")]
    a = [Fraction(x) for x in _constant("STAGE_MATRIX")]
    worst = Fraction(0)
    for i in range(1, 16):
        row_sum = sum(a[16 * i : 16 * (i + 1)])
        worst = max(worst, abs(row_sum - nodes[i]))
    print(f"row sums - c_i in exact arithmetic on the written decimals: max {float(worst):.1e}")
    assert worst < Fraction(1, 10**26)
