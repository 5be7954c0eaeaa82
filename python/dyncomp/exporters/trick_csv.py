"""Our logs as Trick-style ASCII CSV (``name {unit},...``), read back by
``dyncomp import trick FILE --preset jeod``.

Columns that JEOD's SIM_dyncomp records get JEOD's Trick variable names (the ``jeod`` preset of
:mod:`dyncomp.importers.trick`; P, N, R under JEOD's transposed storage); every other column
keeps its schema name. Units are Trick unit strings; values are the shortest repr of each
double, so the import gives the log back bit for bit.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from dyncomp import DyncompInputError
from dyncomp.logio import COLUMNS, FederateLog, _ordered, atomic_write_text

#: schema unit -> Trick unit string
TRICK_UNITS = {
    "s": "s",
    "m": "m",
    "m/s": "m/s",
    "m/s^2": "m/s2",
    "rad": "r",
    "rad/s": "r/s",
    "rad/s^2": "r/s2",
    "kg/m^3": "kg/m3",
    "K": "K",
    "N": "N",
    "N m": "N*m",
    "1": "1",
}


def export_trick_csv(log: FederateLog, path: str | Path) -> Path:
    """Write ``log`` as a Trick ASCII data-recording CSV."""
    from dyncomp.importers.trick import JEOD_PRESET

    path = Path(path)
    # JEOD's recorded P, N, R element [i][j] is the conventional (j, i): the preset maps it to
    # P_ji, so the inverse map writes the log's P_ji under JEOD's name [i][j]
    by_schema = {schema: trick_name for trick_name, schema in JEOD_PRESET.items()}
    header, cols = [], []
    for name in _ordered(log.columns):
        unit = COLUMNS[name][1] if name in COLUMNS else "1"
        tu = TRICK_UNITS.get(unit)
        if tu is None:  # pragma: no cover - every schema unit is listed
            raise DyncompInputError(f"{path}: no Trick unit for {unit!r} ({name})")
        header.append(f"{by_schema.get(name, name)} {{{tu}}}")
        cols.append(np.asarray(log.columns[name], dtype=float))
    lines = [",".join(header)]
    for row in zip(*cols, strict=True):
        lines.append(",".join(repr(float(v)) for v in row))
    atomic_write_text(path, "\n".join(lines) + "\n")
    return path


__all__ = ["TRICK_UNITS", "export_trick_csv"]
