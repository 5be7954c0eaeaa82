"""The data files that ship with dyncomp, and the registry that says where each came from.

Every data file the product or its tests use is listed in ``registry.toml`` beside this module:
its path (relative to this folder), sha256, size, what it is, its source (with commit or
version), its licence or terms, and what reads it. ``dyncomp data`` prints the registry and
verifies every hash; the product checks a registered file's hash once per process when it
first loads it (:func:`verified_path`), so a damaged installation is refused by name instead
of giving wrong numbers.

Folders: ``gravity/`` (ICGEM fields of the catalogue), ``jeod/`` (rows JEOD logged, used by
``dyncomp suite`` by default), ``met/`` (MET verification tables and the memorandum's
sample), ``rnp/`` (JEOD's copy of the IAU 1980 nutation series), ``trick/`` (a real Trick data
recording), ``spice/`` (NAIF's pck00011.tpc for the Basilisk federate's SPICE Earth frame). DE405 is not here: it comes from the ``de405`` package on PyPI.
"""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass
from functools import cache
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from dyncomp import DyncompInputError

DATA_DIR = Path(__file__).resolve().parent
REGISTRY = DATA_DIR / "registry.toml"
_FIELDS = ("path", "sha256", "size", "source", "version", "licence", "used_by")


class DataIntegrityError(DyncompInputError):
    """A registered data file is missing or its bytes are not the registered ones."""


@dataclass(frozen=True)
class DataFile:
    """One entry of the data registry."""

    path: str
    sha256: str
    size: int
    source: str
    version: str
    licence: str
    used_by: str
    what: str = ""
    test_only: bool = False

    @property
    def location(self) -> Path:
        return (DATA_DIR / self.path).resolve()

    @property
    def label(self) -> str:
        """How logs name the file: name and hash, never the machine path."""
        return f"{Path(self.path).name} sha256:{self.sha256}"


def data_dir() -> Path:
    """The package's data folder."""
    return DATA_DIR


@cache
def registry() -> tuple[DataFile, ...]:
    """Every registered data file (``[[file]]`` and, for the tests, ``[[test_file]]``)."""
    try:
        doc = tomllib.loads(REGISTRY.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise DataIntegrityError(f"{REGISTRY}: data registry unreadable: {exc}") from None
    out: list[DataFile] = []
    for table, test_only in (("file", False), ("test_file", True)):
        for i, e in enumerate(doc.get(table, [])):
            missing = [k for k in _FIELDS if k not in e]
            if missing:
                raise DataIntegrityError(
                    f"{REGISTRY}: [[{table}]] entry {i + 1} lacks {', '.join(missing)}"
                )
            out.append(
                DataFile(**{k: e[k] for k in (*_FIELDS, "what") if k in e}, test_only=test_only)
            )
    return tuple(out)


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def check(entry: DataFile) -> str | None:
    """None when the file is present with the registered bytes, else what is wrong."""
    p = entry.location
    if not p.is_file():
        return f"{entry.path}: missing (expected at {p})"
    got = _sha256(p)
    if got != entry.sha256:
        return (
            f"{entry.path}: sha256 {got} is not the registered {entry.sha256} "
            f"(size {p.stat().st_size}, registered {entry.size}): the file was changed or damaged"
        )
    return None


def entry_for(path: str | Path) -> DataFile | None:
    """The registry entry of a file inside the data folder, or None (a user's own file)."""
    try:
        rel = Path(path).resolve().relative_to(DATA_DIR)
    except ValueError:
        return None
    for e in registry():
        if Path(e.path) == rel:
            return e
    return None


_verified: set[str] = set()


def verified_path(path: str | Path) -> Path:
    """``path``, after checking its hash once per process when it is a registered file;
    :class:`DataIntegrityError` naming the file when its bytes are not the registered ones.
    Files outside the data folder (a user's own) are returned unchecked."""
    p = Path(path)
    e = entry_for(p)
    if e is None or e.path in _verified:
        return p
    problem = check(e)
    if problem is not None:
        raise DataIntegrityError(f"data file {problem}; reinstall dyncomp or restore the file")
    _verified.add(e.path)
    return p


def label(path: str | Path) -> str:
    """How a log names a data file: the registry's name and sha256 for a registered file,
    else the file name and its sha256 (no machine path)."""
    e = entry_for(path)
    if e is not None:
        return e.label
    p = Path(path)
    return f"{p.name} sha256:{_sha256(p)}"


def ephemeris_label() -> str:
    """The DE405 package as logs name it, e.g. ``de405 1997.1``."""
    try:
        return f"de405 {version('de405')}"
    except PackageNotFoundError:
        return "de405 (version unknown)"
