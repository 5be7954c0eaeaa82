"""Comparison engine: align two federate logs and evaluate the paper's criteria."""

from dyncomp.compare.engine import (
    FAIL,
    INFO,
    NOT_COMPARABLE,
    PASS,
    ComparisonResult,
    CriterionResult,
    compare_logs,
)
from dyncomp.results import Comparison, Finding, ResultSet, Verdict

__all__ = [
    "FAIL",
    "INFO",
    "NOT_COMPARABLE",
    "PASS",
    "Comparison",
    "ComparisonResult",
    "CriterionResult",
    "Finding",
    "ResultSet",
    "Verdict",
    "compare_logs",
]
