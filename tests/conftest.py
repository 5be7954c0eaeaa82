"""Shared test fixtures.

Reference data lives in ``../shared`` beside the repository (or wherever ``DYNCOMP_SHARED``
points). It is never copied into the repo; a test that needs it and cannot find it fails
with the reason, it does not skip.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def shared_dir() -> Path:
    """The shared reference-data folder; raises with a reason when it is missing."""
    p = Path(os.environ.get("DYNCOMP_SHARED", REPO.parent / "shared")).resolve()
    if not (p / "reference").is_dir():
        raise FileNotFoundError(
            f"reference data folder not found at {p}: set DYNCOMP_SHARED to the folder "
            "holding reference/, data/ and spec/ (the project's shared/ folder)"
        )
    return p


@pytest.fixture(scope="session")
def shared() -> Path:
    return shared_dir()


@pytest.fixture(scope="session", autouse=True)
def _data_search_path() -> None:
    """Point the gravity-field search path at ../shared/data/gravity for the tests."""
    os.environ.setdefault("DYNCOMP_DATA", str(shared_dir() / "data" / "gravity"))
