"""Mapped CSV / Parquet importer and FederateLog.from_arrays, on a real reference run (RUN_8A)
rewritten in another tool's units and conventions: km, minutes, ISO UTC labels, a scalar-last
body -> J2000 quaternion, a transposed attitude matrix. Importing must give the run back."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError, FederateLog
from dyncomp.cli import main
from dyncomp.federates import run_federate
from dyncomp.importers.builder import label_of, scenario_info
from dyncomp.importers.mapped import import_mapped


@pytest.fixture(scope="module")
def ref() -> FederateLog:
    return run_federate("RUN_8A", "reference")


def _foreign_table(ref: FederateLog) -> dict[str, list]:
    """The run as a tool with other conventions would write it (values computed here with
    numpy, independently of the importer)."""
    info = scenario_info("RUN_8A")
    q = np.column_stack([ref.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
    q_b2j = np.column_stack([-q[:, 1], -q[:, 2], -q[:, 3], q[:, 0]])  # conjugate, scalar last
    T = ref.mat("T_j2000_body")
    return {
        "utc": [label_of(t, "UTC", info) for t in ref.t],
        "minutes": list(ref.t / 60.0),
        "x_km": list(ref.columns["r_j2000_x_m"] / 1000.0),
        "y_km": list(ref.columns["r_j2000_y_m"] / 1000.0),
        "z_km": list(ref.columns["r_j2000_z_m"] / 1000.0),
        "vx_fps": list(ref.columns["v_j2000_x_mps"] / 0.3048),
        "qa": list(q_b2j[:, 0]),
        "qb": list(q_b2j[:, 1]),
        "qc": list(q_b2j[:, 2]),
        "qd": list(q_b2j[:, 3]),
        **{f"m{i}{j}": list(T[:, j, i]) for i in range(3) for j in range(3)},  # body -> J2000
        "rate_dps": list(np.degrees(ref.columns["w_body_z_radps"])),
        "temp_C": list(np.full(len(ref.t), 20.0)),
    }


MAP = """scenario = "RUN_8A"
federate = "other-tool"
federate_version = "2.1"

[time]
{time}

[columns]
r_j2000_x_m = {{ column = "x_km", unit = "km" }}
r_j2000_y_m = {{ column = "y_km", unit = "km" }}
r_j2000_z_m = {{ column = "z_km", unit = "km" }}
x_vx_mps = {{ column = "vx_fps", unit = "ft/s" }}
x_wz_radps = {{ column = "rate_dps", unit = "deg/s" }}
temp_K = {{ column = "temp_C", unit = "degC" }}
{matrix}

[attitude]
quaternion_columns = ["qa", "qb", "qc", "qd"]
quaternion_order = "scalar_last"
quaternion_maps = "body_to_j2000"
matrix_maps = "body_to_j2000"
"""
MATRIX = "\n".join(
    f'T_j2000_body_{i}{j} = {{ column = "m{i}{j}" }}' for i in range(3) for j in range(3)
)


def _write_csv(path: Path, table: dict[str, list]) -> None:
    names = list(table)
    rows = [",".join(names)]
    for i in range(len(table[names[0]])):
        rows.append(
            ",".join(
                str(table[n][i]) if isinstance(table[n][i], str) else repr(float(table[n][i]))
                for n in names
            )
        )
    path.write_text("\n".join(rows) + "\n")


def _check(log: FederateLog, ref: FederateLog, exact_t: bool) -> None:
    if exact_t:
        assert np.array_equal(log.t, ref.t)
    else:
        assert np.max(np.abs(log.t - ref.t)) <= 1e-11
    dr = np.max(np.abs(log.vec("r_j2000", "m") - ref.vec("r_j2000", "m")))
    dT = np.max(np.abs(log.mat("T_j2000_body") - ref.mat("T_j2000_body")))
    q = np.column_stack([log.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
    qr = np.column_stack([ref.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
    dq = np.max(np.abs(q - qr))
    dv = np.max(np.abs(log.columns["x_vx_mps"] - ref.columns["v_j2000_x_mps"]))
    dw = np.max(np.abs(log.columns["x_wz_radps"] - ref.columns["w_body_z_radps"]))
    print(
        f"mapped import vs reference: |dr| {dr:.1e} m, |dv| {dv:.1e} m/s, |dT| {dT:.1e}, "
        f"|dq| {dq:.1e}, |dw| {dw:.1e} rad/s"
    )
    assert dr <= 2e-9 and dv <= 2e-12 and dT == 0.0 and dq == 0.0 and dw <= 1e-19
    assert np.allclose(log.columns["temp_K"], 293.15, rtol=0, atol=1e-12)
    conv = " ".join(log.meta["import"]["conversions"])
    assert "km -> m" in conv and "conjugated" in conv and "transposed" in conv


def test_mapped_csv_iso_utc(tmp_path: Path, ref: FederateLog) -> None:
    csv_p = tmp_path / "other.csv"
    _write_csv(csv_p, _foreign_table(ref))
    m = tmp_path / "map.toml"
    m.write_text(MAP.format(time='column = "utc"\nformat = "iso"\nscale = "UTC"', matrix=MATRIX))
    log = import_mapped(csv_p, m)
    _check(log, ref, exact_t=True)
    assert log.meta["federate"] == "other-tool" and log.meta["federate_version"] == "2.1"
    out = tmp_path / "out.parquet"
    assert main(["import", "csv", str(csv_p), "--map", str(m), "--out", str(out)]) == 0


def test_mapped_parquet_minutes(tmp_path: Path, ref: FederateLog) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = _foreign_table(ref)
    pq.write_table(pa.table(table), tmp_path / "other.parquet")
    m = tmp_path / "map.toml"
    m.write_text(MAP.format(time='column = "minutes"\nunit = "min"', matrix=MATRIX))
    log = import_mapped(tmp_path / "other.parquet", m)
    _check(log, ref, exact_t=False)


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (
            (
                'r_j2000_x_m = { column = "x_km", unit = "km" }',
                'r_j2000_x_km = { column = "x_km", unit = "km" }',
            ),
            r"\[columns\] 'r_j2000_x_km' is "
            "not a schema column",
        ),
        (
            ('column = "x_km", unit = "km"', 'column = "nope", unit = "km"'),
            r"map \[columns\] r_j2000_x_m: column 'nope' not in the file",
        ),
        (
            ('column = "x_km", unit = "km"', 'column = "x_km", unit = "kg"'),
            r"\[columns\] r_j2000_x_m \(column 'x_km'\): unit 'kg' cannot be converted to 'm'",
        ),
        (
            ('column = "x_km", unit = "km"', 'column = "x_km", unit = "furlongz"'),
            "unit 'furlongz' is not a unit pint knows",
        ),
        (
            ('quaternion_order = "scalar_last"', 'quaternion_order = "last"'),
            "quaternion_order 'last'",
        ),
        (('federate = "other-tool"', 'federate = ""'), "key 'federate'"),
    ],
)
def test_map_refusals(tmp_path: Path, ref: FederateLog, edit, match) -> None:
    csv_p = tmp_path / "other.csv"
    _write_csv(csv_p, _foreign_table(ref))
    m = tmp_path / "map.toml"
    m.write_text(
        MAP.format(time='column = "utc"\nformat = "iso"\nscale = "UTC"', matrix=MATRIX).replace(
            *edit
        )
    )
    with pytest.raises(DyncompInputError, match=match):
        import_mapped(csv_p, m)


def test_cell_and_label_refusals_name_line_and_column(tmp_path: Path, ref, capsys) -> None:
    table = _foreign_table(ref)
    table["x_km"][4] = "12,3"  # a broken cell -> the row has one cell too many
    csv_p = tmp_path / "other.csv"
    _write_csv(csv_p, table)
    m = tmp_path / "map.toml"
    m.write_text(MAP.format(time='column = "utc"\nformat = "iso"\nscale = "UTC"', matrix=MATRIX))
    rc = main(["import", "csv", str(csv_p), "--map", str(m), "--out", str(tmp_path / "o.csv")])
    err = capsys.readouterr().err
    assert rc == 2 and "line 6" in err and "cells, expected" in err and "Traceback" not in err
    table = _foreign_table(ref)
    table["x_km"][4] = "1.2.3"
    table["utc"][7] = "2007-11-20T25:00:00"
    _write_csv(csv_p, table)
    with pytest.raises(DyncompInputError, match=r"line 9, column 'utc': .*out of range"):
        import_mapped(csv_p, m)
    table["utc"][7] = table["utc"][6].replace("00:06", "00:07")
    _write_csv(csv_p, table)
    with pytest.raises(DyncompInputError, match=r"line 6, column 'x_km': '1.2.3' is not a number"):
        import_mapped(csv_p, m)


def test_from_arrays(ref: FederateLog) -> None:
    q = np.column_stack([ref.columns[f"q_j2000_body_{c}"] for c in "sxyz"])
    q_last_b2j = np.column_stack([-q[:, 1], -q[:, 2], -q[:, 3], q[:, 0]])
    log = FederateLog.from_arrays(
        "RUN_8A",
        "notebook",
        t_s=ref.t,
        r_j2000_m=ref.vec("r_j2000", "m"),
        v_j2000_x_mps=ref.columns["v_j2000_x_mps"],
        v_j2000_y_mps=ref.columns["v_j2000_y_mps"],
        v_j2000_z_mps=ref.columns["v_j2000_z_mps"],
        q_j2000_body=q_last_b2j,
        T_j2000_body=np.transpose(ref.mat("T_j2000_body"), (0, 2, 1)),
        conventions={
            "quaternion_order": "scalar_last",
            "quaternion_maps": "body_to_j2000",
            "matrix_maps": "body_to_j2000",
        },
    )
    for n in (
        "r_j2000_x_m",
        "v_j2000_z_mps",
        "q_j2000_body_s",
        "q_j2000_body_y",
        "T_j2000_body_01",
    ):
        assert np.array_equal(log.columns[n], ref.columns[n]), n
    assert log.meta["epoch_utc"] == "2007-11-20T00:00:00Z" and log.meta["tai_minus_utc_s"] == 32.0
    conv = log.meta["import"]["conversions"]
    assert any("scalar-last" in c for c in conv) and any("transposed" in c for c in conv)
    with pytest.raises(DyncompInputError, match=r"column 'r_j2000_x_m': 3 values, expected"):
        FederateLog.from_arrays("RUN_8A", "nb", t_s=ref.t, r_j2000_m=ref.vec("r_j2000", "m")[:3])
    with pytest.raises(DyncompInputError, match="unknown convention"):
        FederateLog.from_arrays("RUN_8A", "nb", t_s=ref.t, conventions={"frame": "EME2000"})
    with pytest.raises(DyncompInputError, match="not in the catalogue"):
        FederateLog.from_arrays("RUN_99", "nb", t_s=ref.t)
    with pytest.raises(DyncompInputError, match=r"row 3 .* decreasing|row 3, column 't_s'"):
        FederateLog.from_arrays("RUN_8A", "nb", t_s=np.array([0.0, 2.0, 1.0]))
