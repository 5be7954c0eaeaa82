"""`dyncomp explain` on the peer adapters' logs (the peer tier: `pytest -m peers`, after
`pip install -e ".[dev,orekit,basilisk]"`): the real differences of issue 12 explained."""

from __future__ import annotations

import importlib.util
import math

import pytest

from dyncomp.catalogue import load_scenario
from dyncomp.diagnose import explain
from dyncomp.federates import run_reference

pytestmark = pytest.mark.peers
ARCSEC = math.pi / 648000


@pytest.mark.parametrize("tool", ["orekit", "gmat"])
def test_run_2_is_the_iers1996_eqeq(tool: str) -> None:
    """Orekit's and GMAT's IERS 1996 GAST: RNP 5.7e-9 (R only), explained as the EqEq terms
    first (scale of the IERS 1996 − dyncomp GAST change within 1 %)."""
    from dyncomp.peers.base import PeerUnavailable

    if tool == "orekit":
        from dyncomp.peers.orekit import OrekitAdapter as Adapter
    else:
        from dyncomp.peers.gmat import GmatAdapter as Adapter
    a = Adapter()
    try:
        a.tool_version()
    except PeerUnavailable as exc:
        pytest.fail(str(exc))
    sc = load_scenario("RUN_2")
    peer = a.run(a.configure(sc), sc)
    e = explain(run_reference(sc, "reference"), peer)
    print(e.render(3))
    top = e.causes[0]
    assert top.kind == "eqeq_iers1996" and e.status == "EXPLAINED"
    assert abs(top.details["scale"] - 1) < 0.01


def test_basilisk_run_3b_is_iau_earth(data, monkeypatch) -> None:
    """Basilisk's SPICE IAU_EARTH: 6.8 km planet-fixed, explained as another Earth-fixed frame
    with spin −207″ and pole tilt 8.4″ (the trajectory change it causes, 8.5 m, stays)."""
    from dyncomp.peers import basilisk as bsk_peer

    if importlib.util.find_spec("Basilisk") is None:
        pytest.fail(f"Basilisk is not installed: {bsk_peer.INSTALL_HINT}")
    monkeypatch.setenv("DYNCOMP_DATA", str(data / "gravity"))
    a = bsk_peer.BasiliskAdapter()
    sc = load_scenario("RUN_3B")
    peer = a.run(a.configure(sc), sc)
    e = explain(run_reference(sc, "reference"), peer)
    print(e.render(2))
    top = e.causes[0]
    spin, tilt = top.details["spin_rad"] / ARCSEC, top.details["tilt_rad"] / ARCSEC
    print(f"spin {spin:.4g}″ (−207), tilt {tilt:.3g}″ (8.4)")
    assert top.kind == "earth_frame_rotation"
    assert abs(spin + 207) < 1 and abs(tilt - 8.4) < 0.2
    # what stays planet-fixed is the J2000 trajectory difference (8.5 m), not the 6.8 km
    print(f"r_ecef {e.difference['r_ecef']:.4g} m -> {top.residual['r_ecef']:.4g} m")
    assert top.residual["r_ecef"] < 1.1 * e.difference["r_j2000"]
