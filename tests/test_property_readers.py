"""Property tests (hypothesis) of the log readers: valid logs round-trip bit for bit; any bytes,
any metadata tree, any epoch text give a log or a DyncompInputError (nothing else); a Parquet
file with a flipped byte is refused or reads back exactly; whatever a reader accepts can be
compared without an exception. A few seconds in the normal test run; the fuzz lane
(benchmarks/fuzz.py) runs the same readers over 100,000 inputs."""

from __future__ import annotations

import datetime as dt
import json
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dyncomp import DyncompInputError
from dyncomp.compare.engine import compare_logs
from dyncomp.importers.jeod import import_jeod_csv
from dyncomp.logio import FederateLog, parse_epoch, read_log, sidecar_path, validate_meta, write_log

FAST = settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
SCALARS = ["rho_kgpm3", "alt_geodetic_m", "sma_m", "ecc", "x_extra", "temp_K"]
finite = st.floats(allow_nan=False, allow_infinity=False, width=64)


def _meta() -> dict:
    return {
        "schema_version": 1,
        "federate": "prop",
        "federate_version": "0",
        "scenario": "RUN_2",
        "epoch_utc": "2007-11-20T00:00:00Z",
        "tai_minus_utc_s": 32.0,
        "ut1_minus_utc_s": -0.469,
        "models": {},
        "euler_sequences": {"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"},
        "constants": {"mu_earth_m3ps2": 3.986004415e14},
    }


@st.composite
def logs(draw) -> FederateLog:
    n = draw(st.integers(1, 12))
    steps = draw(st.lists(st.floats(1e-3, 1e4), min_size=n, max_size=n))
    t = np.cumsum(steps) - steps[0] + draw(st.floats(-1e3, 1e3))
    cols = {"t_s": t}
    for name in draw(st.lists(st.sampled_from(SCALARS), unique=True, max_size=4)):
        cols[name] = np.array(draw(st.lists(finite, min_size=n, max_size=n)))
    if draw(st.booleans()):
        for c in "xyz":
            cols[f"r_j2000_{c}_m"] = np.array(draw(st.lists(finite, min_size=n, max_size=n)))
    if draw(st.booleans()):
        q = np.array(
            draw(
                st.lists(st.lists(st.floats(-1, 1), min_size=4, max_size=4), min_size=n, max_size=n)
            )
        )
        norm = np.linalg.norm(q, axis=1)
        q[norm < 1e-3] = [1.0, 0.0, 0.0, 0.0]
        q = q / np.linalg.norm(q, axis=1)[:, None]
        for k, c in enumerate("sxyz"):
            cols[f"q_j2000_body_{c}"] = q[:, k]
    return FederateLog(columns=cols, meta=_meta())


@FAST
@given(log=logs(), suffix=st.sampled_from([".csv", ".parquet"]))
def test_valid_logs_round_trip_bit_for_bit(log, suffix):
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / f"l{suffix}"
        write_log(log, p)
        back = read_log(p)
    assert back.meta == log.meta and set(back.columns) == set(log.columns)
    for c, v in log.columns.items():
        assert np.array_equal(v.view(np.uint64), back.columns[c].view(np.uint64)), c


@FAST
@given(log=logs())
def test_accepted_logs_compare_without_exception(log):
    try:
        res = compare_logs(log, log, "AUTO")
    except DyncompInputError:
        return
    res.to_dict()
    assert all(r.status != "FAIL" for r in res.results), [r.to_dict(False) for r in res.results]


@FAST
@given(body=st.binary(max_size=400), header=st.sampled_from(["t_s,rho_kgpm3", "t_s", "", "x"]))
def test_csv_reader_any_bytes_is_log_or_input_error(body, header):
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "l.csv"
        p.write_bytes(header.encode() + b"\n" + body)
        sidecar_path(p).write_text(json.dumps(_meta()))
        try:
            read_log(p)
        except DyncompInputError as e:
            assert str(p) in str(e)


@pytest.fixture(scope="module")
def parquet_bytes() -> tuple[bytes, FederateLog]:
    t = np.arange(6) * 60.0
    log = FederateLog({"t_s": t, "rho_kgpm3": 1e-12 * (t + 1), "sma_m": 7e6 + t}, _meta())
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "l.parquet"
        write_log(log, p)
        return p.read_bytes(), read_log(p)


@FAST
@given(data=st.data())
def test_parquet_with_a_changed_byte_is_refused_or_identical(parquet_bytes, data):
    raw, ref = parquet_bytes
    pos = data.draw(st.integers(0, len(raw) - 1))
    val = data.draw(st.integers(0, 255))
    b = bytearray(raw)
    b[pos] = val
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "l.parquet"
        p.write_bytes(bytes(b))
        try:
            back = read_log(p)
        except DyncompInputError:
            return
    for c, v in ref.columns.items():
        assert np.array_equal(v, back.columns[c]), (pos, val, c)
    assert back.meta == ref.meta


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=12),
    lambda kids: (
        st.lists(kids, max_size=3) | st.dictionaries(st.text(max_size=8), kids, max_size=3)
    ),
    max_leaves=12,
)


@settings(FAST, max_examples=25)
@given(
    key=st.sampled_from([*_meta(), "import", "constants_end", "scenario_sha256", "notes"]),
    value=json_values,
)
def test_metadata_any_value_is_typed_meta_or_input_error(key, value):
    m = _meta()
    m[key] = value
    try:
        lm = validate_meta(m, "m.json")
    except DyncompInputError as e:
        assert str(e).startswith("m.json: ")
        return
    assert lm.schema_version == 1 and isinstance(lm.epoch, dt.datetime)


@FAST
@given(when=st.datetimes(min_value=dt.datetime(1900, 1, 1), max_value=dt.datetime(2200, 12, 31)))
def test_every_real_epoch_parses_back(when):
    text = (
        when.strftime("%Y-%m-%dT%H:%M:%S")
        + (f".{when.microsecond:06d}" if when.microsecond else "")
        + "Z"
    )
    assert parse_epoch(text).replace(tzinfo=None) == when


@FAST
@given(
    text=st.text(max_size=30)
    | st.from_regex(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?Z", fullmatch=True)
)
def test_any_epoch_text_parses_or_is_input_error(text):
    try:
        parse_epoch(text)
    except DyncompInputError:
        pass


@pytest.fixture(scope="module")
def jeod_lines(data) -> list[str]:
    return (data / "jeod" / "RUN_6B_log_state_ASCII.csv").read_text().splitlines()


@FAST
@given(data=st.data())
def test_jeod_reader_edited_file_is_log_or_input_error(jeod_lines, data):
    lines = list(jeod_lines[:8])
    i = data.draw(st.integers(0, len(lines) - 1))
    cells = lines[i].split(",")
    j = data.draw(st.integers(0, len(cells) - 1))
    cells[j] = data.draw(
        st.sampled_from(["nan", "inf", "", "1e308", "-0", "1_0", "x", "r_x {km}", "0"])
        | st.text(max_size=6)
    )
    lines[i] = ",".join(cells)
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "RUN_6B_log_state_ASCII.csv"
        p.write_text("\n".join(lines) + "\n", encoding="utf-8", errors="surrogateescape")
        try:
            import_jeod_csv(p, "RUN_6B")
        except DyncompInputError as e:
            assert str(p) in str(e)
