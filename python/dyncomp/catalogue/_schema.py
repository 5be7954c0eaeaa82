"""Minimal schema checking for the catalogue's TOML files.

A schema is a dict ``key -> Field``. Errors are :class:`dyncomp.DyncompInputError` whose message
names the file, the dotted key and what is allowed.
"""

from __future__ import annotations

import datetime as _dt
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dyncomp import DyncompInputError

EULER_SEQUENCES = ("yaw_pitch_roll", "roll_pitch_yaw", "pitch_yaw_roll")
FRAMES = ("lvlh", "j2000")


@dataclass(frozen=True)
class Field:
    """One key: ``kind`` in str, float, int, bool, vec3, mat3, datetime, str_list, enum;
    ``choices`` for enum; ``required`` unless optional."""

    kind: str
    required: bool = True
    choices: tuple[str, ...] = ()


def fail(file: Path | str, key: str, problem: str, allowed: str | None = None) -> DyncompInputError:
    msg = f"{file}: key '{key}': {problem}"
    if allowed:
        msg += f"; allowed: {allowed}"
    return DyncompInputError(msg)


def _is_number(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool)


def _finite_list(file: Path | str, key: str, value: Any, n: int) -> list[float]:
    """`value` as a list of `n` finite floats, or the error naming the key."""
    if (
        not isinstance(value, list)
        or len(value) != n
        or not all(_is_number(x) and math.isfinite(float(x)) for x in value)
    ):
        raise fail(file, key, f"expected a list of {n} finite numbers, got {value!r}")
    return [float(x) for x in value]


def _check_value(file: Path | str, key: str, value: Any, f: Field) -> Any:
    k = f.kind
    if k == "str":
        if not isinstance(value, str):
            raise fail(file, key, f"expected a string, got {type(value).__name__} {value!r}")
        return value
    if k == "enum":
        if not isinstance(value, str) or value not in f.choices:
            raise fail(file, key, f"unknown value {value!r}", ", ".join(f.choices))
        return value
    if k == "bool":
        if not isinstance(value, bool):
            raise fail(file, key, f"expected true or false, got {value!r}")
        return value
    if k == "int":
        if not isinstance(value, int) or isinstance(value, bool):
            raise fail(file, key, f"expected an integer, got {value!r}")
        return value
    if k == "float":
        if not _is_number(value) or not math.isfinite(float(value)):
            raise fail(file, key, f"expected a finite number, got {value!r}")
        return float(value)
    if k == "vec3":
        return _finite_list(file, key, value, 3)
    if k == "mat3":
        if not isinstance(value, list) or len(value) != 3:
            raise fail(file, key, f"expected a 3x3 matrix (3 rows of 3 numbers), got {value!r}")
        return [
            _check_value(file, f"{key}[{i}]", row, Field("vec3")) for i, row in enumerate(value)
        ]
    if k == "datetime":
        if not isinstance(value, _dt.datetime):
            raise fail(
                file, key, f"expected a TOML date-time such as 2007-11-20T00:00:00Z, got {value!r}"
            )
        if value.tzinfo is None or value.utcoffset() != _dt.timedelta(0):
            raise fail(file, key, "the epoch must be a UTC date-time ending in Z")
        return value
    if k == "table":
        if not isinstance(value, dict):
            raise fail(file, key, f"expected a table [{key}], got {type(value).__name__}")
        return value
    if k == "list":
        if not isinstance(value, list):
            raise fail(file, key, f"expected a list, got {type(value).__name__}")
        return value
    if k == "list2":
        return _finite_list(file, key, value, 2)
    if k == "str_list":
        if not isinstance(value, list) or not all(isinstance(x, str) for x in value):
            raise fail(file, key, f"expected a list of strings, got {value!r}")
        return list(value)
    raise AssertionError(f"unknown field kind {k}")  # pragma: no cover


def check_table(
    file: Path | str, prefix: str, table: Any, schema: dict[str, Field]
) -> dict[str, Any]:
    """Validate ``table`` against ``schema``; return the checked (converted) values."""
    if not isinstance(table, dict):
        raise fail(file, prefix, f"expected a table, got {type(table).__name__}")
    out: dict[str, Any] = {}
    for key in table:
        if key not in schema:
            raise fail(
                file, _join(prefix, key), "unknown key", ", ".join(sorted(schema)) or "(none)"
            )
    for key, f in schema.items():
        if key not in table:
            if f.required:
                raise fail(file, _join(prefix, key), "missing required key")
            continue
        out[key] = _check_value(file, _join(prefix, key), table[key], f)
    return out


def _join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key
