"""CCSDS OEM/AEM importer on files written by Orekit (python/dyncomp/data/ccsds, written by
scripts/make_ccsds_samples.py with Orekit's own writers) and on edited copies of them.

Independent references: dyncomp's analytic (Kepler + pyerfa) and reference federates, pyerfa's
IAU 2000 frame-bias matrix, and Orekit's own attitude (the AEM files carry the attitude at t = 0
of our reference run, written by Orekit as quaternions and as Euler angles).
"""

from __future__ import annotations

from pathlib import Path

import erfa
import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.cli import main
from dyncomp.compare import NOT_COMPARABLE, compare_logs
from dyncomp.federates import run_federate
from dyncomp.importers.ccsds import import_ccsds, read_message


@pytest.fixture(scope="module")
def ccsds(data: Path) -> Path:
    d = data / "ccsds"
    if not (d / "RUN_2_orekit_gcrf.oem.kvn").is_file():
        raise FileNotFoundError(f"the Orekit CCSDS samples are missing: {d}")
    return d


@pytest.fixture(scope="module")
def run2() -> dict:
    return {"ref": run_federate("RUN_2", "reference"), "ana": run_federate("RUN_2", "analytic")}


@pytest.fixture(scope="module")
def run8a():
    return run_federate("RUN_8A", "reference")


def test_oem_kvn_and_xml_give_one_log(ccsds: Path) -> None:
    kvn = import_ccsds(ccsds / "RUN_2_orekit_gcrf.oem.kvn", "RUN_2")
    xml = import_ccsds(ccsds / "RUN_2_orekit_gcrf.oem.xml", "RUN_2")
    assert len(kvn) == 481
    assert np.array_equal(kvn.t, np.arange(481) * 60.0)  # TAI labels -> exact t_s
    assert set(kvn.columns) == set(xml.columns)
    for name in kvn.columns:
        assert np.array_equal(kvn.columns[name], xml.columns[name]), name
    imp = kvn.meta["import"]
    assert imp["frame"] == "GCRF" and imp["time_system"] == "TAI"
    assert imp["frame_bias"].startswith("none")
    assert imp["interpolation"] == [{"INTERPOLATION": "LAGRANGE", "INTERPOLATION_DEGREE": "7"}]
    assert any("km -> m" in c for c in imp["conversions"])
    # the printed digits are kept: 5139.356569999999 km -> 5139356.569999999 m
    assert kvn.columns["r_j2000_z_m"][0] == 5139356.569999999
    assert kvn.meta["federate"] == "dyncomp make_ccsds_samples.py (Orekit)"


def test_orekit_oem_compares_with_reference_as_analytic_log_does(ccsds: Path, run2) -> None:
    imp = import_ccsds(ccsds / "RUN_2_orekit_gcrf.oem.xml", "RUN_2")
    dr = np.max(np.linalg.norm(imp.vec("r_j2000", "m") - run2["ana"].vec("r_j2000", "m"), axis=1))
    print(f"Orekit Keplerian OEM vs dyncomp analytic (Kepler): max |dr| = {dr:.3e} m")
    assert dr < 1e-6
    direct = {r.criterion.id: r for r in compare_logs(run2["ref"], run2["ana"]).results}
    via = {r.criterion.id: r for r in compare_logs(run2["ref"], imp).results}
    compared = 0
    for cid, r in via.items():
        if r.status == NOT_COMPARABLE:
            assert "column" in r.reason or "missing" in r.reason, (cid, r.reason)
            continue
        d = direct[cid]
        tol = r.criterion.tolerance
        print(
            f"{cid}: reference vs Orekit OEM {r.value_si:.4e}, vs analytic {d.value_si:.4e}"
            f" (tolerance {tol}) -> {r.status} / {d.status}"
        )
        assert r.status == d.status
        if tol is not None:
            assert abs(r.value_si - d.value_si) <= 1e-4 * tol
        compared += 1
    assert compared >= 2  # pos_j2000 and vel_j2000


def test_eme2000_file_differs_by_the_frame_bias_and_says_so(ccsds: Path) -> None:
    gcrf = import_ccsds(ccsds / "RUN_2_orekit_gcrf.oem.kvn", "RUN_2")
    eme = import_ccsds(ccsds / "RUN_2_orekit_eme2000.oem.kvn", "RUN_2")
    assert "frame bias" in eme.meta["import"]["frame_bias"]
    assert "not converted" in eme.meta["import"]["frame_bias"]
    n = len(eme)
    r_g = gcrf.vec("r_j2000", "m")[:n]
    r_e = eme.vec("r_j2000", "m")
    rb, _rp, _rbp = erfa.bp00(2451545.0, 0.0)  # IAU 2000 frame bias GCRS -> mean J2000
    resid = np.max(np.linalg.norm(r_e - r_g @ rb.T, axis=1))
    shift = np.max(np.linalg.norm(r_e - r_g, axis=1))
    print(
        f"EME2000 - GCRF position: {shift:.3f} m (frame bias); after erfa.bp00 bias: {resid:.2e} m"
    )
    assert 0.3 < shift < 1.0
    assert resid < 1e-6


def test_aem_quaternions_and_euler_angles_match_the_reference_attitude(ccsds: Path, run8a) -> None:
    T_ref = run8a.mat("T_j2000_body")
    q_ref = np.column_stack([run8a.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
    for name in (
        "RUN_8A_orekit_gcrf.aem.kvn",
        "RUN_8A_orekit_gcrf.aem.xml",
        "RUN_8A_orekit_gcrf_euler_zyx.aem.kvn",
    ):
        log = import_ccsds(ccsds / name, "RUN_8A")
        n = len(log)
        dT = np.max(np.abs(log.mat("T_j2000_body") - T_ref[:n]))
        q = np.column_stack([log.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
        dq = np.max(np.abs(q - q_ref[:n]))
        print(f"{name}: max |dT| = {dT:.2e}, max |dq| = {dq:.2e} vs the reference run")
        assert dT < 1e-14 and dq < 1e-14
        assert any("J2000 -> body" in a for a in log.meta["import"]["attitude"])


def test_oem_and_aem_of_one_run_merge_and_pass(ccsds: Path, run8a) -> None:
    log = import_ccsds(
        [ccsds / "RUN_8A_orekit_gcrf.oem.kvn", ccsds / "RUN_8A_orekit_gcrf.aem.xml"], "RUN_8A"
    )
    assert len(log) == 481
    assert log.has("r_j2000_x_m", "q_j2000_body_s", "T_j2000_body_22")
    res = compare_logs(run8a, log)
    passed = [r for r in res.results if r.status == "PASS"]
    for r in res.results:
        print(f"{r.criterion.id}: {r.status} {r.value_si}")
    assert passed and not [r for r in res.results if r.status == "FAIL"]


def test_cli_import_ccsds(ccsds: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "r8.parquet"
    rc = main(
        [
            "import",
            "ccsds",
            str(ccsds / "RUN_8A_orekit_gcrf.oem.kvn"),
            str(ccsds / "RUN_8A_orekit_gcrf.aem.kvn"),
            "--scenario",
            "RUN_8A",
            "--out",
            str(out),
        ]
    )
    assert rc == 0 and out.is_file()


# --------------------------------------------------------------------------------------
# conventions on edited copies of the real files
# --------------------------------------------------------------------------------------


def _edit(src: Path, dst: Path, *pairs: tuple[str, str]) -> Path:
    text = src.read_text()
    for old, new in pairs:
        assert old in text, old
        text = text.replace(old, new, 1)
    dst.write_text(text)
    return dst


def test_aem_direction_b2a_and_swapped_frames_give_the_same_attitude(
    ccsds: Path, tmp_path: Path
) -> None:
    src = ccsds / "RUN_8A_orekit_gcrf.aem.kvn"
    base = import_ccsds(src, "RUN_8A")
    text = src.read_text()
    # the inverse rotation written with B2A: Q -> conjugate, same attitude
    lines = text.splitlines()
    out = []
    for ln in lines:
        if ln.startswith("2007-"):
            e, q1, q2, q3, qc = ln.split()
            ln = " ".join([e, str(-float(q1)), str(-float(q2)), str(-float(q3)), qc])
        out.append(ln)
    inv = "\n".join(out).replace("ATTITUDE_TYPE", "ATTITUDE_DIR              = B2A\nATTITUDE_TYPE")
    p = tmp_path / "b2a.aem"
    p.write_text(inv)
    log = import_ccsds(p, "RUN_8A")
    assert np.max(np.abs(log.mat("T_j2000_body") - base.mat("T_j2000_body"))) < 1e-15
    # the same inverse rotation as A2B with A = body, B = GCRF
    swapped = (
        "\n".join(out)
        .replace("REF_FRAME_A               = GCRF", "REF_FRAME_A = SC_BODY_1")
        .replace("REF_FRAME_B               = SC_BODY_1", "REF_FRAME_B = GCRF")
    )
    p.write_text(swapped)
    log = import_ccsds(p, "RUN_8A")
    assert np.max(np.abs(log.mat("T_j2000_body") - base.mat("T_j2000_body"))) < 1e-15


def test_aem_version_1_quaternion_type_first(ccsds: Path, tmp_path: Path) -> None:
    src = ccsds / "RUN_8A_orekit_gcrf.aem.kvn"
    base = import_ccsds(src, "RUN_8A")
    out = []
    for ln in src.read_text().splitlines():
        if ln.startswith("2007-"):
            e, q1, q2, q3, qc = ln.split()
            ln = " ".join([e, qc, q1, q2, q3])
        out.append(ln)
    text = "\n".join(out).replace("CCSDS_AEM_VERS            = 2.0", "CCSDS_AEM_VERS = 1.0")
    text = text.replace(
        "ATTITUDE_TYPE", "ATTITUDE_DIR = A2B\nQUATERNION_TYPE = FIRST\nATTITUDE_TYPE"
    )
    p = tmp_path / "v1.aem"
    p.write_text(text)
    log = import_ccsds(p, "RUN_8A")
    assert np.array_equal(log.mat("T_j2000_body"), base.mat("T_j2000_body"))
    assert any("FIRST" in c for c in log.meta["import"]["conversions"])
    p.write_text(text.replace("QUATERNION_TYPE = FIRST\n", ""))
    with pytest.raises(DyncompInputError, match="QUATERNION_TYPE missing"):
        import_ccsds(p, "RUN_8A")


def test_time_systems_segments_covariance_useable(ccsds: Path, tmp_path: Path) -> None:
    src = ccsds / "RUN_2_orekit_gcrf.oem.kvn"
    text = src.read_text()
    head, _, body = text.partition("META_START")
    meta, _, data = body.partition("META_STOP")
    rows = [ln for ln in data.splitlines() if ln.startswith("2007-")][:4]

    # the same instants labelled in TT (TAI + 32.184 s) and GPS (TAI - 19 s)
    def shift(ln: str, ds: float) -> str:
        e, rest = ln.split(" ", 1)
        mm, ss = int(e[14:16]), float(e[17:]) + ds
        mm += int(ss // 60)
        ss -= 60 * int(ss // 60)
        return f"{e[:14]}{mm:02d}:{ss:06.3f} {rest}"

    tt_rows = [shift(ln, 32.184) for ln in rows]
    gps_rows = [shift(ln, -19.0) for ln in rows]
    seg1 = (
        "META_START"
        + meta.replace("TIME_SYSTEM               = TAI", "TIME_SYSTEM = TT")
        + "META_STOP\n"
        + "\n".join(tt_rows[:3])
        + "\nCOVARIANCE_START\nEPOCH = "
        "2007-11-20T00:01:04.184\nCOV_REF_FRAME = GCRF\n1.0\n0.1 1.0\nCOVARIANCE_STOP\n"
    )
    seg2 = (
        "META_START"
        + meta.replace("TIME_SYSTEM               = TAI", "TIME_SYSTEM = TT")
        + "META_STOP\n"
        + "\n".join(tt_rows[2:])
        + "\n"
    )
    p = tmp_path / "tt.oem"
    p.write_text(head + seg1 + seg2)
    log = import_ccsds(p, "RUN_2")
    assert np.array_equal(log.t, [0.0, 60.0, 120.0, 180.0])
    notes = " ".join(log.meta["import"]["notes"])
    assert "covariance matrices ignored" in notes and "repeated at segment boundaries" in notes
    # GPS labels, and a USEABLE_STOP_TIME that drops the last row
    m2 = meta.replace("TIME_SYSTEM               = TAI", "TIME_SYSTEM = GPS").replace(
        "STOP_TIME", "USEABLE_STOP_TIME = 2007-11-20T00:01:13.000\nSTOP_TIME"
    )
    p.write_text(head + "META_START" + m2 + "META_STOP\n" + "\n".join(gps_rows) + "\n")
    log = import_ccsds(p, "RUN_2")
    assert np.array_equal(log.t, [0.0, 60.0])
    # TDB: the label is TT + TDB - TT (erfa.dtdb, about -0.4 ms on this date)
    m3 = meta.replace("TIME_SYSTEM               = TAI", "TIME_SYSTEM = TDB")
    p.write_text(head + "META_START" + m3 + "META_STOP\n" + "\n".join(tt_rows[:1]) + "\n")
    log = import_ccsds(p, "RUN_2")
    jd_tt = erfa.cal2jd(2007, 11, 20)
    tt = (jd_tt[0] - 2451545.0 + jd_tt[1]) * 86400 + 32.184 + 32.0
    want = -erfa.dtdb(2451545.0, tt / 86400, 0, 0, 0, 0)
    print(f"TDB label of t = 0 read as t = {log.t[0]:.6e} s (erfa.dtdb: {want:.6e} s)")
    assert abs(log.t[0] - want) < 1e-9


@pytest.mark.parametrize(
    ("old", "new", "match"),
    [
        ("CENTER_NAME               = EARTH", "CENTER_NAME = MOON", r"line 9: CENTER_NAME 'MOON'"),
        ("REF_FRAME                 = GCRF", "REF_FRAME = TEME", r"line 10: REF_FRAME 'TEME'"),
        ("TIME_SYSTEM               = TAI", "TIME_SYSTEM = MET", r"line 11: TIME_SYSTEM 'MET'"),
        ("META_STOP\n", "\n", r"META_STOP missing|inside a metadata block"),
        (" 955.16847 ", " 955.1.6847 ", r"line 18: field Y: '955.1.6847' is not"),
        ("2007-11-20T00:01:32.000 ", "2007-11-20T00:61:32.000 ", r"line 19: EPOCH:"),
        (" -0.006619549991284245\n", "\n", r"line 18: OEM data line has 8 values"),
        ("CENTER_NAME               = EARTH\n", "", r"required keyword CENTER_NAME missing"),
    ],
)
def test_oem_kvn_refusals_name_line_and_field(ccsds, tmp_path, old, new, match) -> None:
    p = _edit(ccsds / "RUN_2_orekit_gcrf.oem.kvn", tmp_path / "bad.oem", (old, new))
    with pytest.raises(DyncompInputError, match=match):
        import_ccsds(p, "RUN_2")


@pytest.mark.parametrize(
    ("old", "new", "match"),
    [
        (
            '<X units="km">-4292.65341</X>',
            '<X units="m">-4292.65341</X>',
            r"line 25: field X: units 'm'",
        ),
        (
            '<Y_DOT units="km/s">-7.527726490000001</Y_DOT>',
            "",
            r"line 23: <stateVector> "
            "without <Y_DOT>",
        ),
        ("</stateVector>", "</stateVectr>", r"line \d+: not well-formed XML"),
        ("<REF_FRAME>GCRF</REF_FRAME>", "<REF_FRAME>TOD</REF_FRAME>", r"line 14: REF_FRAME"),
    ],
)
def test_oem_xml_refusals_name_line_and_field(ccsds, tmp_path, old, new, match) -> None:
    p = _edit(ccsds / "RUN_2_orekit_gcrf.oem.xml", tmp_path / "bad.xml", (old, new))
    with pytest.raises(DyncompInputError, match=match):
        import_ccsds(p, "RUN_2")


def test_aem_refusals(ccsds: Path, tmp_path: Path) -> None:
    src = ccsds / "RUN_8A_orekit_gcrf.aem.kvn"
    p = _edit(
        src,
        tmp_path / "a.aem",
        ("0.7173117043670277 -0.6140880728910786", "0.8173117043670277 -0.6140880728910786"),
    )
    with pytest.raises(DyncompInputError, match=r"line 18: quaternion norm"):
        import_ccsds(p, "RUN_8A")
    p = _edit(
        src, tmp_path / "a.aem", ("ATTITUDE_TYPE             = QUATERNION", "ATTITUDE_TYPE = SPIN")
    )
    with pytest.raises(DyncompInputError, match=r"line 13: ATTITUDE_TYPE 'SPIN'"):
        import_ccsds(p, "RUN_8A")
    p = _edit(
        src, tmp_path / "a.aem", ("REF_FRAME_B               = SC_BODY_1", "REF_FRAME_B = ITRF")
    )
    with pytest.raises(DyncompInputError, match=r"REF_FRAME_B 'ITRF'"):
        import_ccsds(p, "RUN_8A")
    with pytest.raises(DyncompInputError, match="two AEM files"):
        import_ccsds([src, src], "RUN_8A")


def test_cli_refusal_exit_2_without_traceback(ccsds, tmp_path, capsys) -> None:
    p = _edit(
        ccsds / "RUN_2_orekit_gcrf.oem.kvn",
        tmp_path / "bad.oem",
        ("REF_FRAME                 = GCRF", "REF_FRAME = TEME"),
    )
    rc = main(
        ["import", "ccsds", str(p), "--scenario", "RUN_2", "--out", str(tmp_path / "x.parquet")]
    )
    err = capsys.readouterr().err
    assert rc == 2
    assert "line 10: REF_FRAME 'TEME'" in err and "Traceback" not in err
    assert not (tmp_path / "x.parquet").exists()


def test_read_message_detects_encoding_and_kind(ccsds: Path) -> None:
    for name, kind, enc in (
        ("RUN_2_orekit_gcrf.oem.xml", "OEM", "XML"),
        ("RUN_8A_orekit_gcrf.aem.kvn", "AEM", "KVN"),
    ):
        msg = read_message(ccsds / name)
        assert (msg.kind, msg.encoding, len(msg.segments)) == (kind, enc, 1)
