"""The public API of dyncomp, re-exported at the package root (``dyncomp.run``, ...).

Four functions cover a notebook session: :func:`load_scenario` (a scenario of the catalogue),
:func:`run` (one federate on one scenario, a :class:`~dyncomp.logio.FederateLog`),
:func:`read_log` (a log file written by any federate) and :func:`compare` (two logs under the
paper's criteria, a :class:`~dyncomp.results.Comparison`). :class:`dyncomp.Simulation` steps the
reference federate. docs/example.md walks through them.

This module is the top layer of the package (tests/test_layers.py): it may import anything,
nothing imports it but the package root.
"""

from __future__ import annotations

import os
from pathlib import Path

from dyncomp.catalogue import Scenario
from dyncomp.catalogue import load_scenario as _load_scenario
from dyncomp.compare import compare
from dyncomp.logio import FederateLog
from dyncomp.logio import read_log as _read_log

__all__ = ["compare", "load_scenario", "read_log", "run"]

#: a path of a log file
PathLike = str | os.PathLike[str]


def load_scenario(scenario_id: str) -> Scenario:
    """Load, validate and resolve a scenario of the catalogue.

    Parameters
    ----------
    scenario_id : str
        The scenario's id, e.g. ``"RUN_2"`` (``dyncomp list`` shows them all).

    Returns
    -------
    Scenario
        The resolved scenario (SI units): ``.id``, ``.test_case``, ``.title``, the vehicle,
        the initial state, the models and the log times, and ``.to_engine_config(mode)``, the
        contract the reference federate runs.

    Raises
    ------
    DyncompInputError
        The id is not in the catalogue (the message lists the known ids), or its TOML is
        invalid (the message names the file and key).
    """
    return _load_scenario(scenario_id)


def run(
    scenario: str | Scenario,
    federate: str = "reference",
    *,
    gravity_field: str | None = None,
    out: PathLike | None = None,
) -> FederateLog:
    """Run one federate on one scenario and return its log.

    Parameters
    ----------
    scenario : str or Scenario
        A scenario id of the catalogue (``"RUN_2"``) or a scenario from :func:`load_scenario`.
    federate : str, default "reference"
        ``"reference"`` (the Rust engine, adaptive DOP853 with dense output),
        ``"reference-parity"`` (the same engine, JEOD-parity RK4 at 0.03125 s with JEOD's
        update schedule) or ``"analytic"`` (Keplerian two-body with pyerfa Earth orientation).
    gravity_field : str, optional
        A gravity field replacing the scenario's (as ``dyncomp run --gravity-field``); the log
        records the deviation.
    out : str or os.PathLike, optional
        Also write the log there (``.parquet``, or ``.csv`` with a ``.meta.json`` sidecar);
        written to a temporary file, then renamed.

    Returns
    -------
    FederateLog
        The columns (interchange names of LOG_SCHEMA.md, float64 arrays) and the metadata
        (federate, version, scenario hash, models, constants, run statistics).

    Raises
    ------
    DyncompInputError
        Unknown scenario or federate, or a model the federate cannot run.
    DyncompRunError
        The engine failed on a valid scenario (e.g. the integration failed).
    """
    from dyncomp.federates import FEDERATES

    if federate not in FEDERATES:
        from dyncomp import DyncompInputError

        raise DyncompInputError(
            f"unknown federate {federate!r}; choose one of {', '.join(FEDERATES)}"
        )
    sc = _load_scenario(scenario) if isinstance(scenario, str) else scenario
    log = FEDERATES[federate].run(sc, gravity_field)
    if out is not None:
        from dyncomp.logio import write_log

        write_log(log, Path(out))
    return log


def read_log(path: PathLike) -> FederateLog:
    """Read and validate a federate log.

    Parameters
    ----------
    path : str or os.PathLike
        A ``.parquet`` log, or a ``.csv`` log with its ``<stem>.meta.json`` sidecar, in the
        interchange schema (``dyncomp import`` converts other formats).

    Returns
    -------
    FederateLog
        The log; ``.source`` is the path.

    Raises
    ------
    DyncompInputError
        The file is missing or malformed; the message names the file, row and column at fault.
    """
    return _read_log(Path(path))
