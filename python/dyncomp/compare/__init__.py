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

__all__ = [
    "FAIL",
    "INFO",
    "NOT_COMPARABLE",
    "PASS",
    "ComparisonResult",
    "CriterionResult",
    "compare_logs",
]
