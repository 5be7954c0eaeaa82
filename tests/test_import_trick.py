"""Trick data-recording readers on the real Trick recording (python/dyncomp/data/trick: the same
group written by Trick's DRBinary and DRAscii writers): the .trk reader must reproduce the CSV's
values to the CSV's printed digits. Other endianness, Trick-07 headers, bitfields and HDF5 files
are built here from the format facts of Trick's documentation; the builder is first checked to
reproduce the real .trk byte for byte from the CSV's values."""

from __future__ import annotations

import re
import struct
from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.cli import main
from dyncomp.importers.jeod import import_jeod_csv
from dyncomp.importers.trick import (
    JEOD_PRESET,
    import_trick,
    read_trick,
    read_trick_csv,
    read_trick_hdf5,
    read_trk,
)

# the recorded variables of the sample (README: one of each type), Trick-10 and Trick-07 codes,
# size in bytes on the LP64 machine that wrote it, struct format
VARS = [
    ("sys.exec.out.time", "s", 11, 10, 8, "d"),
    ("drx.drt.a", "1", 1, 0, 1, "b"),
    ("drx.drt.b", "1", 2, 1, 1, "B"),
    ("drx.drt.c", "1", 4, 3, 2, "h"),
    ("drx.drt.d", "1", 5, 4, 2, "H"),
    ("drx.drt.e", "1", 6, 5, 4, "i"),
    ("drx.drt.f", "1", 7, 6, 4, "I"),
    ("drx.drt.g", "1", 8, 7, 8, "q"),
    ("drx.drt.h", "1", 9, 8, 8, "Q"),
    ("drx.drt.i", "1", 10, 9, 4, "f"),
    ("drx.drt.j", "1", 11, 10, 8, "d"),
    ("drx.drt.k", "1", 14, 13, 8, "q"),
    ("drx.drt.l", "1", 15, 14, 8, "Q"),
    ("drx.drt.m", "1", 17, 17, 1, "?"),
    ("drx.drt.n", "1", 21, None, 4, "i"),
]


def build_trk(version: str, endian: str, variables, rows) -> bytes:
    """A .trk file per Trick's documented DRBinary layout (magic, count, descriptors, records)."""
    e = "<" if endian == "L" else ">"
    out = bytearray(f"Trick-{version}-{endian}".encode())
    out += struct.pack(e + "i", len(variables))
    for name, unit, code, size, _fmt in variables:
        out += struct.pack(e + "i", len(name)) + name.encode()
        out += struct.pack(e + "i", len(unit)) + unit.encode()
        out += struct.pack(e + "ii", code, size)
    fmt = e + "".join(v[4] for v in variables)
    for row in rows:
        out += struct.pack(fmt, *row)
    return bytes(out)


def _csv_rows(data: Path) -> list[list[str]]:
    lines = (data / "trick" / "log_DR_typesASCII_Master.csv").read_text().splitlines()
    return [[c.strip() for c in ln.split(",")] for ln in lines[1:] if ln.strip()]


def _typed(cells: list[str]) -> list:
    vals = []
    for (_n, _u, _c10, _c07, _s, f), c in zip(VARS, cells, strict=False):
        if f in "df":
            vals.append(float(c))
        elif f == "?":
            vals.append(c not in ("0", "false"))
        elif f == "b" and not re.fullmatch(r"-?\d+", c):
            vals.append(ord(c))
        else:
            vals.append(int(c))
    return vals


@pytest.fixture(scope="module")
def real(data: Path):
    return read_trk(data / "trick" / "log_DR_typesBINARY.trk")


def test_builder_reproduces_the_real_file_byte_for_byte(data: Path) -> None:
    rows = [_typed(r) for r in _csv_rows(data)]
    built = build_trk("10", "L", [(n, u, c10, s, f) for n, u, c10, _c07, s, f in VARS], rows)
    real_bytes = (data / "trick" / "log_DR_typesBINARY.trk").read_bytes()
    assert built == real_bytes


def test_trk_reproduces_the_csv_to_its_printed_digits(data: Path, real) -> None:
    csv_rows = _csv_rows(data)
    head = (data / "trick" / "log_DR_typesASCII_Master.csv").read_text().splitlines()[0]
    units = dict(re.findall(r"([^,{]+?) \{([^}]*)\}", head))
    assert real.num_rows == len(csv_rows) == 11
    checked = 0
    for j, name in enumerate(real.column_names):
        field = real.schema.field(name)
        assert field.metadata[b"units"].decode() == units[name]
        values = real.column(name).to_pylist()
        for i, v in enumerate(values):
            cell = csv_rows[i][j]
            if name == "drx.drt.a":  # char: Trick's ASCII writer prints the character
                assert chr(v) == cell
            elif isinstance(v, bool):
                assert str(int(v)) == cell
            elif isinstance(v, int):
                assert str(v) == cell
            else:  # float/double: the binary value printed with the CSV's digits
                digits = len(re.sub(r"[^0-9]", "", cell.lstrip("-0.")).rstrip()) or 1
                assert f"{v:.{digits}g}" == cell, (name, v, cell)
            checked += 1
    print(
        f".trk vs CSV: {checked} cells of {real.num_columns} variables equal to the printed digits"
    )
    # the ASCII reader gives the same numbers (as float64)
    a = read_trick_csv(data / "trick" / "log_DR_typesASCII_Master.csv")
    for name in real.column_names:
        if name != "drx.drt.i":
            assert np.array_equal(
                np.asarray(a.column(name), dtype=float), np.asarray(real.column(name), dtype=float)
            ), name


@pytest.mark.parametrize(("version", "endian"), [("10", "B"), ("07", "L"), ("07", "B")])
def test_other_headers_and_endianness(tmp_path: Path, data: Path, real, version, endian) -> None:
    rows = [_typed(r) for r in _csv_rows(data)]
    if version == "07":  # Trick 07 has no enum type: record n as an int (code 5)
        variables = [(n, u, c07 if c07 is not None else 5, s, f) for n, u, _c10, c07, s, f in VARS]
    else:
        variables = [(n, u, c10, s, f) for n, u, c10, _c07, s, f in VARS]
    p = tmp_path / "x.trk"
    p.write_bytes(build_trk(version, endian, variables, rows))
    t = read_trk(p)
    assert t.column_names == real.column_names
    for name in real.column_names:
        assert t.column(name).to_pylist() == real.column(name).to_pylist(), name
    assert t.schema.metadata[b"trick_format"] == f"Trick-{version}-{endian} binary".encode()


def test_bitfields(tmp_path: Path) -> None:
    variables = [
        ("sys.exec.out.time", "s", 11, 8, "d"),
        ("x.bf", "1", 12, 4, "i"),
        ("x.ubf", "1", 13, 4, "I"),
        ("x.ubf2", "1", 13, 2, "H"),
    ]
    p = tmp_path / "bf.trk"
    p.write_bytes(build_trk("10", "B", variables, [(0.0, -3, 5, 7), (0.5, 2, 4095, 65535)]))
    t = read_trk(p)
    assert t.column("x.bf").to_pylist() == [-3, 2]
    assert t.column("x.ubf").to_pylist() == [5, 4095]
    assert t.column("x.ubf2").to_pylist() == [7, 65535]
    assert "unsigned bitfield" in t.schema.field("x.ubf").metadata[b"trick_type"].decode()


def test_hdf5_reader(tmp_path: Path, real) -> None:
    import h5py

    p = tmp_path / "log_x.h5"
    with h5py.File(p, "w") as f:
        h = f.create_group("header")
        names = real.column_names
        h["param_names"] = np.array([n.encode() for n in names])
        h["param_units"] = np.array([real.schema.field(n).metadata[b"units"] for n in names])
        h["param_types"] = np.array([b"x"] * len(names))
        h["file_names"] = np.array([b"log_x"] * len(names))
        for n in names:
            f[n] = real.column(n).to_numpy()
    t = read_trick(p)
    assert t.schema.metadata[b"trick_format"] == b"Trick HDF5"
    for n in real.column_names:
        assert t.column(n).to_pylist() == real.column(n).to_pylist(), n
    with h5py.File(tmp_path / "not_trick.h5", "w") as f:
        f["a"] = np.zeros(3)
    with pytest.raises(DyncompInputError, match="param_names"):
        read_trick_hdf5(tmp_path / "not_trick.h5")


def test_trk_refusals(tmp_path: Path, data: Path) -> None:
    raw = (data / "trick" / "log_DR_typesBINARY.trk").read_bytes()
    p = tmp_path / "bad.trk"
    p.write_bytes(raw[:-5])
    with pytest.raises(DyncompInputError, match=r"byte 1122: record 11 is truncated \(66 of 71"):
        read_trk(p)
    p.write_bytes(b"Trick-10-B" + raw[10:])  # wrong endianness
    with pytest.raises(DyncompInputError, match=r"byte 10: .* impossible"):
        read_trk(p)
    p.write_bytes(b"Trick-09-L" + raw[10:])
    with pytest.raises(DyncompInputError, match="version '09'"):
        read_trk(p)
    p.write_bytes(b"TRICK" + raw[5:])
    with pytest.raises(DyncompInputError, match="byte 0: magic"):
        read_trk(p)
    strings = [("sys.exec.out.time", "s", 11, 8, "d"), ("x.s", "1", 3, 8, "q")]
    p.write_bytes(build_trk("10", "L", strings, [(0.0, 0)]))
    with pytest.raises(DyncompInputError, match=r"'x.s': type string"):
        read_trk(p)
    bad = [("sys.exec.out.time", "s", 11, 3, "d")]
    p.write_bytes(build_trk("10", "L", bad, []))
    with pytest.raises(DyncompInputError, match="size 3 is impossible for a double"):
        read_trk(p)


# --------------------------------------------------------------------------------------
# JEOD preset: JEOD's logged rows under their Trick variable names
# --------------------------------------------------------------------------------------

_SHORT_TO_TRICK = {
    "t": ("sys.exec.out.time", "s"),
    **{
        f"r_{c}": (f"vehicle.dyn_body.composite_body.state.trans.position[{k}]", "m")
        for k, c in enumerate("xyz")
    },
    **{
        f"v_{c}": (f"vehicle.dyn_body.composite_body.state.trans.velocity[{k}]", "m/s")
        for k, c in enumerate("xyz")
    },
    "q_s": ("vehicle.dyn_body.composite_body.state.rot.Q_parent_this.scalar", "1"),
    **{
        f"q_{c}": (f"vehicle.dyn_body.composite_body.state.rot.Q_parent_this.vector[{k}]", "1")
        for k, c in enumerate("xyz")
    },
    **{
        f"T{i}{j}": (f"vehicle.dyn_body.composite_body.state.rot.T_parent_this[{i}][{j}]", "1")
        for i in range(3)
        for j in range(3)
    },
    **{
        f"w_{c}": (f"vehicle.dyn_body.composite_body.state.rot.ang_vel_this[{k}]", "r/s")
        for k, c in enumerate("xyz")
    },
    **{
        f"a_{c}": (f"vehicle.dyn_body.derivs.trans_accel[{k}]", "m/s2") for k, c in enumerate("xyz")
    },
    **{
        f"ng_{c}": (f"vehicle.dyn_body.derivs.non_grav_accel[{k}]", "m/s2")
        for k, c in enumerate("xyz")
    },
    **{
        f"ang_{c}": (f"vehicle.dyn_body.derivs.rot_accel[{k}]", "r/s2") for k, c in enumerate("xyz")
    },
}


def test_jeod_preset_on_jeod_rows(tmp_path: Path, data: Path) -> None:
    src = data / "jeod" / "RUN_8A_log_state_ASCII.csv"
    lines = src.read_text().splitlines()
    head = lines[0].split(",")
    assert all(h in _SHORT_TO_TRICK for h in head)
    assert all(_SHORT_TO_TRICK[h][0] in JEOD_PRESET for h in head)
    csv_p = tmp_path / "log_state.csv"
    csv_p.write_text(
        ",".join(f"{_SHORT_TO_TRICK[h][0]} {{{_SHORT_TO_TRICK[h][1]}}}" for h in head)
        + "\n"
        + "\n".join(lines[1:])
        + "\n"
    )
    via_jeod = import_jeod_csv(src, "RUN_8A")
    values = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    trk_p = tmp_path / "log_state.trk"
    trk_p.write_bytes(
        build_trk(
            "10",
            "L",
            [(_SHORT_TO_TRICK[h][0], _SHORT_TO_TRICK[h][1], 11, 8, "d") for h in head],
            values.tolist(),
        )
    )
    for p in (csv_p, trk_p):
        log = import_trick(p, "RUN_8A", preset="jeod")
        assert set(log.columns) == set(via_jeod.columns)
        for n in log.columns:
            # jeod-csv enforces quaternion sign continuity within stretches as well; compare
            # the quaternion up to sign
            a, b = log.columns[n], via_jeod.columns[n]
            if n.startswith("q_j2000_body"):
                a, b = np.abs(a), np.abs(b)
            assert np.array_equal(a, b), (p.suffix, n)
    # CLI, and a refusal (a map and a preset together is a usage error, exit 2)
    out = tmp_path / "x.parquet"
    assert (
        main(
            [
                "import",
                "trick",
                str(trk_p),
                "--scenario",
                "RUN_8A",
                "--preset",
                "jeod",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert (
        main(
            [
                "import",
                "trick",
                str(trk_p),
                "--scenario",
                "RUN_8A",
                "--preset",
                "jeod",
                "--map",
                "m.toml",
                "--out",
                str(out),
            ]
        )
        == 2
    )


def test_trick_with_a_map_any_simulation(tmp_path: Path, data: Path, capsys) -> None:
    m = tmp_path / "map.toml"
    m.write_text(
        'federate = "trick-test"\n[time]\ncolumn = '
        '"sys.exec.out.time"\nunit = "s"\n[columns]\nx_c_1 = { column = "drx.drt.c" }\n'
        'alt_geodetic_m = { column = "drx.drt.j", unit = "km" }\n'
    )
    log = import_trick(data / "trick" / "log_DR_typesBINARY.trk", "RUN_2", map_path=m)
    assert np.array_equal(log.columns["x_c_1"], np.full(11, -1234.0))
    assert np.allclose(log.columns["alt_geodetic_m"], -1234567.89, rtol=1e-15)
    assert "drx.drt.a" in log.meta["import"]["unmapped_variables"]
    m.write_text(m.read_text().replace('unit = "km"', 'unit = "kg"'))
    rc = main(
        [
            "import",
            "trick",
            str(data / "trick" / "log_DR_typesBINARY.trk"),
            "--scenario",
            "RUN_2",
            "--map",
            str(m),
            "--out",
            str(tmp_path / "y.parquet"),
        ]
    )
    err = capsys.readouterr().err
    assert rc == 2 and "alt_geodetic_m" in err and "'kg' cannot be converted" in err
