"""Explain differences between two federate logs (``dyncomp explain``; docs/diagnosis.md):
decompositions, signature fits, convention detectors, ranking, attribution by reruns and the
fingerprint table."""

from dyncomp.diagnose.cause import KINDS, Cause
from dyncomp.diagnose.explain import Explanation, explain, likely_causes

__all__ = ["KINDS", "Cause", "Explanation", "explain", "likely_causes"]
