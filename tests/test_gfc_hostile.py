"""Hostile .gfc input (issue 8, D10-D12) through the CLI: `dyncomp run RUN_3B` with
DYNCOMP_DATA pointing at a temporary folder that holds a mutated copy of the repository's GGM05C
file exits 2 with the file and the line in the message, without a traceback, and writes no log.
Header checks of the catalogue (read_gfc_header) and of the Rust reader agree line for line.

The expected line numbers are found by the test in the unmutated file, not taken from the code
under test.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

from dyncomp import DyncompInputError, _core
from dyncomp.catalogue import read_gfc_header

GGM05C = "gravity/GGM05C_8x8_truncated.gfc"


def _line_of(lines: list[str], *prefix: str) -> int:
    """1-based number of the first line at or after begin_of_head starting with `prefix`."""
    start = next(i for i, t in enumerate(lines) if t.startswith("begin_of_head"))
    for i in range(start, len(lines)):
        if tuple(lines[i].split()[: len(prefix)]) == prefix:
            return i + 1
    raise AssertionError(f"no line starting with {prefix}")


def _replace(lines: list[str], prefix: tuple[str, ...], new: str | None) -> list[str]:
    k = _line_of(lines, *prefix) - 1
    return lines[:k] + ([] if new is None else [new]) + lines[k + 1 :]


# Each case: (id, mutation of the lines, expected line as a function of the original lines,
# text the message must contain).
Mutation = Callable[[list[str]], list[str]]
CASES: list[tuple[str, Mutation, Callable[[list[str]], int], str]] = [
    (
        "D10-deleted-C20",
        lambda ls: _replace(ls, ("gfc", "2", "0"), None),
        lambda ls: _line_of(ls, "gfc", "2", "0"),
        "(2, 0) is missing",
    ),
    (
        "D10-cut-before-5-3",
        lambda ls: ls[: _line_of(ls, "gfc", "5", "3") - 1],
        lambda ls: _line_of(ls, "max_degree"),
        "the first missing coefficient is (5, 3)",
    ),
    (
        "D10-duplicate",
        lambda ls: [*ls, ls[_line_of(ls, "gfc", "3", "1") - 1]],
        lambda ls: len(ls) + 1,
        "duplicate coefficient (3, 1)",
    ),
    (
        "D10-nan",
        lambda ls: _replace(ls, ("gfc", "4", "2"), "gfc 4 2 NaN 6.6e-07"),
        lambda ls: _line_of(ls, "gfc", "4", "2"),
        "C value `NaN` is not a finite number",
    ),
    (
        "D10-S20-nonzero",
        lambda ls: _replace(ls, ("gfc", "2", "0"), "gfc 2 0 -4.84e-04 1e-12"),
        lambda ls: _line_of(ls, "gfc", "2", "0"),
        "S value `1e-12` must be 0",
    ),
    (
        "D10-norm-missing",
        lambda ls: _replace(ls, ("norm",), None),
        lambda ls: _line_of(ls, "end_of_head") - 1,
        "lacks norm",
    ),
    (
        "D10-gm-in-km3",
        lambda ls: _replace(ls, ("earth_gravity_constant",), "earth_gravity_constant 398600.4415"),
        lambda ls: _line_of(ls, "earth_gravity_constant"),
        "surface gravity",
    ),
    (
        "D11-max-degree-1e9",
        lambda ls: _replace(ls, ("max_degree",), "max_degree 1000000000"),
        lambda ls: _line_of(ls, "max_degree"),
        "header max_degree 1000000000 disagrees",
    ),
    (
        "D11-max-degree-1e5-with-a-line",
        lambda ls: [*_replace(ls, ("max_degree",), "max_degree 100000"), "gfc 100000 0 1e-9 0"],
        lambda ls: _line_of(ls, "max_degree"),
        "too incomplete",
    ),
    (
        "D12-1e308",
        lambda ls: _replace(ls, ("gfc", "5", "5"), "gfc 5 5 1e308 0.0"),
        lambda ls: _line_of(ls, "gfc", "5", "5"),
        "(5, 5): C = 1e308 is implausible",
    ),
]


def _write(tmp: Path, data: Path, mutate: Mutation) -> tuple[Path, list[str]]:
    lines = (data / GGM05C).read_text(encoding="utf-8").splitlines()
    path = tmp / "GGM05C.gfc"
    path.write_text("\n".join(mutate(lines)) + "\n", encoding="utf-8")
    return path, lines


@pytest.mark.parametrize(
    ("mutate", "line", "needle"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_cli_refuses_hostile_gfc(tmp_path, data, mutate, line, needle):
    folder = tmp_path / "fields"
    folder.mkdir()
    path, lines = _write(folder, data, mutate)
    out = tmp_path / "out"
    env = {**os.environ, "DYNCOMP_DATA": str(folder)}
    cli = [sys.executable, "-c", "import sys; from dyncomp.cli import main; sys.exit(main())"]
    proc = subprocess.run(
        [*cli, "run", "RUN_3B", "--out", str(out)],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    print(f"exit {proc.returncode}: {proc.stderr.strip()}")
    assert proc.returncode == 2
    assert f"{path}:{line(lines)}:" in proc.stderr
    assert needle in proc.stderr
    assert "Traceback" not in proc.stderr
    assert not out.exists() or not any(out.iterdir()), "a log was written for a refused field"


def test_rust_reader_refuses_missing_c20_at_the_degree_used(tmp_path, data):
    path, lines = _write(tmp_path, data, CASES[0][1])
    f = _core.load_gfc(str(path))  # loads: completeness is checked at the truncation used
    assert f["max_degree"] == 8
    assert _core.SphericalHarmonics(str(path), 1, 1).degree == 1
    with pytest.raises(_core.DyncompError) as e:
        _core.SphericalHarmonics(str(path), 8, 8)
    print(e.value)
    assert f"{path}:{_line_of(lines, 'gfc', '2', '0')}: gfc coefficient (2, 0) is missing" in str(
        e.value
    )


HEADER_EDITS: list[tuple[tuple[str, ...], str | None]] = [
    (("max_degree",), None),
    (("norm",), None),
    (("radius",), None),
    (("earth_gravity_constant",), None),
    (("norm",), "norm 4pi"),
    (("max_degree",), "max_degree 8.0"),
    (("max_degree",), "max_degree -8"),
    (("max_degree",), "max_degree 1_0"),
    (("radius",), "radius 6378.1363"),
    (("radius",), "radius 6378136.3\nradius 6378137.0"),
    (("earth_gravity_constant",), "earth_gravity_constant nan"),
    (("earth_gravity_constant",), "earth_gravity_constant 3.986004415e+14 extra words"),
    (("earth_gravity_constant",), "earth_gravity_constant 3.986004415D+14"),
    (("radius",), "radius 1e308"),
    (("end_of_head",), None),
]


@pytest.mark.parametrize(("key", "new"), HEADER_EDITS, ids=[f"{k[0]}={n}" for k, n in HEADER_EDITS])
def test_catalogue_header_check_agrees_with_the_rust_reader(tmp_path, data, key, new):
    path, _ = _write(tmp_path, data, lambda ls: _replace(ls, key, new))
    try:
        rust = _core.load_gfc(str(path))
        rust_err = None
    except _core.DyncompError as exc:
        rust_err = str(exc)
    try:
        py = read_gfc_header(path)
        py_err = None
    except DyncompInputError as exc:
        py_err = str(exc)
    print(f"rust: {rust_err}\npython: {py_err}")
    if rust_err is None:
        assert py_err is None
        assert (py.max_degree, py.earth_gravity_constant, py.radius, py.norm) == (
            rust["max_degree"],
            rust["mu_m3ps2"],
            rust["r_ref_m"],
            rust["norm_in_file"],
        )
    else:
        assert py_err is not None, f"the catalogue accepts a header the reader refuses: {rust_err}"
        # same file, same line
        assert py_err.split(": ", 1)[0] == rust_err.split(": ", 1)[0]
        assert py_err.startswith(f"{path}:")


def test_valid_headers_read_as_before(data):
    for rel, want in [
        (GGM05C, (8, 3.986004415e14, 6378136.3, "fully_normalized", "zero_tide")),
        ("gravity/GEMT1.gfc", (36, 3.98600436e14, 6378137.0, "fully_normalized", "tide_free")),
    ]:
        h = read_gfc_header(data / rel)
        got = (h.max_degree, h.earth_gravity_constant, h.radius, h.norm, h.tide_system)
        print(rel, got)
        assert got == want
