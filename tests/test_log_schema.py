"""The log schema as data (python/dyncomp/log_schema.toml): agrees with the spec's column table,
covers every column ``dyncomp run`` writes; the typed LogMeta; to_pandas / to_xarray."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.cli import main
from dyncomp.logio import (
    COLUMN_INFO,
    COLUMNS,
    SCHEMA,
    SCHEMA_GROUPS,
    LogMeta,
    read_log,
    validate_meta,
)

SCHEMA_FILE = Path(__file__).resolve().parents[1] / "python" / "dyncomp" / "log_schema.toml"


def test_schema_file_is_complete_and_unique():
    doc = tomllib.loads(SCHEMA_FILE.read_text())
    names = [c for g in doc["group"] for c in g["columns"]]
    assert len(names) == len(set(names)), "a column appears twice"
    for g in doc["group"]:
        assert set(g) == {"quantity", "columns", "unit", "pint_unit", "frame", "description"}
        assert all(isinstance(g[k], str) and g[k] for k in g if k != "columns")
    assert names == list(COLUMNS) and len(SCHEMA) == len(SCHEMA_GROUPS) == len(doc["group"])
    print(f"{len(doc['group'])} groups, {len(names)} columns")


def test_schema_units_are_pint_units_matching_the_name_suffix():
    import pint

    ureg = pint.UnitRegistry()
    suffix_dim = {"m": "[length]", "mps": "[length] / [time]", "s": "[time]", "K": "[temperature]"}
    for g in SCHEMA:
        u = ureg.Unit(g.pint_unit)
        for c in g.columns:
            suf = c.rsplit("_", 1)[-1]
            if suf in suffix_dim and g.unit != "1":
                assert (
                    u.dimensionality
                    == ureg.parse_units(
                        {"m": "m", "mps": "m/s", "s": "s", "K": "K"}[suf]
                    ).dimensionality
                ), (c, g.pint_unit)
        assert ureg.Quantity(1.0, g.pint_unit).to_base_units().magnitude == 1.0, g.pint_unit


def test_schema_matches_the_spec_column_table(spec):
    """Every full column name in LOG_SCHEMA.md's table is a schema column, and every schema
    group's first column (or its stem) is named in the table: the interchange names stay."""
    text = (spec / "LOG_SCHEMA.md").read_text()
    table = text[text.index("| group (Appendix A)") :]
    table = table[: table.index("\n\n")]
    ticked = re.findall(r"`([^`]+)`", table)
    full = [t for t in ticked if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", t)]
    not_columns = {"epoch_utc", "euler_sequences", "T_j2000_to_ecef"}
    missing = [t for t in full if t not in COLUMNS and t not in not_columns]
    assert not missing, missing
    for g in SCHEMA:
        first = g.columns[0]
        stem = re.sub(r"_(x|00|1)(_[A-Za-z0-9]+)?$", "", first)
        assert first in table or stem in table, (g.quantity, first)
    print(f"{len(full)} spec names checked, {len(SCHEMA)} groups found in the spec table")


@pytest.mark.parametrize("federate", ["reference", "reference-parity", "analytic"])
def test_every_column_dyncomp_run_writes_is_in_the_schema(tmp_path, federate, capsys):
    assert main(["run", "RUN_2", "--federate", federate, "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    (out,) = tmp_path.glob("*.parquet")
    log = read_log(out)
    outside = [c for c in log.columns if c not in COLUMN_INFO]
    print(f"{federate}: {len(log.columns)} columns, not in the schema: {outside}")
    assert not outside
    assert log.log_meta.scenario_sha256 is not None  # checked against the catalogue on read


def _meta() -> dict:
    return {
        "schema_version": 1,
        "federate": "t",
        "federate_version": "0",
        "scenario": "RUN_2",
        "epoch_utc": "2007-11-20T00:00:00.5Z",
        "tai_minus_utc_s": 33,
        "ut1_minus_utc_s": -0.469,
        "models": {},
        "euler_sequences": {"lvlh": "pitch_yaw_roll"},
        "constants": {"mu_earth_m3ps2": 3.986004415e14},
        "import": {
            "source_format": "x",
            "conversions": ["a"],
            "unset_at_t0": {"time_s": 0.0, "columns": ["a_j2000_x_mps2"]},
        },
    }


def test_log_meta_is_typed():
    lm = validate_meta(_meta())
    assert isinstance(lm, LogMeta)
    assert lm.epoch.isoformat() == "2007-11-20T00:00:00.500000+00:00"
    assert lm.tai_minus_utc_s == 33.0 and isinstance(lm.tai_minus_utc_s, float)
    assert lm.imported is not None and lm.imported.unset_at_t0.columns == ("a_j2000_x_mps2",)
    assert lm.time_references["epoch_utc"] == "2007-11-20T00:00:00.5Z"
    assert lm.frames["position"].startswith("Earth-centred J2000")


@pytest.mark.parametrize(
    "key,value,want",
    [
        ("tai_minus_utc_s", 320.0, "outside 0..100"),
        ("ut1_minus_utc_s", -32.469, "outside -1..1"),
        ("epoch_utc", "2007-11-20T23:59:60Z", "leap-second"),
        ("epoch_utc", "1066-10-14T09:00:00Z", "year 1066"),
        ("federate", " ", "non-empty string"),
        ("constants", {"mu_earth_m3ps2": -1.0}, "must be positive"),
        ("constants", {"mu_earth_m3ps2": 10**400}, "not a finite number"),
        ("scenario_sha256", "abc", "64 lower-case hex"),
    ],
)
def test_meta_ranges_and_types(key, value, want):
    m = _meta()
    m[key] = value
    with pytest.raises(DyncompInputError, match=re.escape(want)) as ei:
        validate_meta(m, "f.parquet")
    print(ei.value)
    assert str(ei.value).startswith("f.parquet: ")


@pytest.fixture()
def small_log():
    from dyncomp.logio import FederateLog

    t = np.arange(4) * 60.0
    cols = {
        "t_s": t,
        "r_j2000_x_m": t + 7e6,
        "r_j2000_y_m": t * 0,
        "r_j2000_z_m": -t,
        "rho_kgpm3": t * 1e-12,
        "x_note": t * 2,
    }
    m = _meta()
    del m["import"]
    return FederateLog(columns=cols, meta=m, source="mem")


def test_to_pandas_carries_units_frames_and_meta(small_log):
    df = small_log.to_pandas()
    assert df.index.name == "t_s" and list(df.index) == list(small_log.t)
    assert df.attrs["units"]["r_j2000_x_m"] == "m" and df.attrs["units"]["rho_kgpm3"] == "kg/m^3"
    assert df.attrs["frames"]["r_j2000_x_m"] == "Earth-centred J2000, vehicle CM"
    assert df.attrs["units"]["x_note"] == "unknown"
    assert df.attrs["meta"]["scenario"] == "RUN_2"
    assert np.array_equal(df["r_j2000_x_m"].to_numpy(), small_log.columns["r_j2000_x_m"])


def test_to_xarray_carries_units_frames_and_meta(small_log):
    import json

    ds = small_log.to_xarray()
    assert ds["r_j2000_x_m"].attrs["units"] == "m"
    assert ds["r_j2000_x_m"].attrs["frame"] == "Earth-centred J2000, vehicle CM"
    assert ds["rho_kgpm3"].attrs["quantity"] == "atmosphere"
    assert ds["t_s"].attrs["units"] == "s"
    assert json.loads(ds.attrs["dyncomp_meta"]) == small_log.meta
    assert ds.attrs["scenario"] == "RUN_2"
    assert np.array_equal(ds["rho_kgpm3"].values, small_log.columns["rho_kgpm3"])
