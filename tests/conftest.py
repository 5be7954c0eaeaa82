"""Shared test fixtures.

Reference data lives in the repository: the package's data folder ``python/dyncomp/data``
(gravity fields, JEOD's logged rows, MET tables, the nutation table, the Trick sample; each
file listed with its provenance and sha256 in ``python/dyncomp/data/registry.toml``) and the
spec tables the catalogue is checked against in ``tests/data/spec``. A test that needs a file
and cannot find it fails with the reason, it does not skip.
"""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "python" / "dyncomp" / "data"
SPEC = REPO / "tests" / "data" / "spec"


def data_dir() -> Path:
    """The repository's data folder; raises with a reason when it is missing."""
    if not (DATA / "jeod").is_dir():
        raise FileNotFoundError(f"the repository's data folder is missing: {DATA}")
    return DATA


def spec_dir() -> Path:
    """The spec tables (SCENARIOS.md, CRITERIA.md, LOG_SCHEMA.md) the tests check against."""
    if not (SPEC / "SCENARIOS.md").is_file():
        raise FileNotFoundError(f"the spec tables are missing: {SPEC}")
    return SPEC


@pytest.fixture(scope="session")
def data() -> Path:
    """``python/dyncomp/data``: gravity/, jeod/, met/, rnp/, trick/."""
    return data_dir()


@pytest.fixture(scope="session")
def spec() -> Path:
    return spec_dir()
