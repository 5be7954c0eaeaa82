"""The JSON report: the :class:`~dyncomp.results.ResultSet` document (summary.json)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from dyncomp.logio import atomic_write_text
from dyncomp.results import Comparison, ResultSet


def results_to_dict(results: ResultSet | Sequence[Comparison]) -> dict[str, Any]:
    """The JSON document of :meth:`ResultSet.to_dict`: ``overview``, ``passed``, ``verdict``,
    ``exit_code``, ``scenarios`` -> comparisons with their criteria (and difference series)
    and the likely causes of a FAIL, ``analytic_checks`` (when run), ``not_run``,
    ``failures``, ``notes``, ``refused``; and ``matrix`` (:func:`dyncomp.matrix.matrix_doc`)
    when a scenario has three or more federates or a federate did not run one."""
    return ResultSet.of(results).to_dict()


def write_json(results: ResultSet | Sequence[Comparison], path: str | Path) -> None:
    """:func:`results_to_dict` as one JSON document, inf and NaN as strings; atomic."""
    atomic_write_text(path, ResultSet.of(results).to_json())
