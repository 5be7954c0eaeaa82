"""The one atomic-file-write helper of dyncomp (catalogue, logs, reports).

A file is written to a temporary file in the target's folder (same file system), flushed and
fsynced, then renamed over the target with ``os.replace``: a reader sees the old file or the
new one, never a partial one. The new file gets the target's old mode when it existed, else
the mode a plain ``open()`` would give (0o666 minus the process umask, read without changing
it). Missing parent folders are created. Temporary files left by a killed writer are removed
on the next write to that folder (:func:`clean_stale_temps`).
"""

from __future__ import annotations

import os
import re
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path


def _current_umask() -> int:
    """The process umask without flipping it (Linux: /proc/self/status); 0o022 if unknown."""
    try:
        with open("/proc/self/status", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    return 0o022


#: a temporary file of ours: ".<target name>.<pid>.<8 random characters>.tmp"
_TMP_RE = re.compile(r"^\..+\.(?P<pid>\d+)\.[A-Za-z0-9_]{8}\.tmp$")
#: the naming before the pid was added (".<target name>.<8 random>.tmp"): removed when older
_LEGACY_TMP_RE = re.compile(r"^\..+\.[A-Za-z0-9_]{8}\.tmp$")
LEGACY_TMP_AGE_S = 3600.0


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, OSError):
        return True  # exists (another user's) or cannot tell: keep the file
    return True


def clean_stale_temps(folder: Path) -> list[Path]:
    """Remove the temporary files of atomic writes in ``folder`` whose writer is gone (killed
    mid-write: its pid no longer runs; files of the older naming after an hour). Only files
    of our own naming are touched; returns the paths removed."""
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    now = time.time()
    for e in entries:
        if not (e.name.startswith(".") and e.name.endswith(".tmp")):
            continue
        try:
            if not e.is_file(follow_symlinks=False):
                continue
            m = _TMP_RE.match(e.name)
            if m is not None:
                stale = not _pid_alive(int(m.group("pid")))
            else:
                stale = bool(_LEGACY_TMP_RE.match(e.name)) and (
                    now - e.stat(follow_symlinks=False).st_mtime > LEGACY_TMP_AGE_S
                )
            if stale:
                os.unlink(e.path)
                removed.append(Path(e.path))
        except OSError:
            continue
    return removed


def _fsync_file(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; when the block succeeds the temporary file is
    fsynced, given its final mode and renamed over ``path``; on error it is removed.

    For writers that need a file name (e.g. ``pyarrow.parquet.write_table``)."""
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    folder.mkdir(parents=True, exist_ok=True)
    clean_stale_temps(folder)
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{target.name}.{os.getpid()}.", suffix=".tmp", dir=folder
    )
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        try:
            mode = target.stat().st_mode & 0o7777
        except FileNotFoundError:
            mode = 0o666 & ~_current_umask()
        os.chmod(tmp, mode)
        _fsync_file(tmp)
        os.replace(tmp, target)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_bytes_atomic(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (see the module docstring); returns the path."""
    return _write_with(path, lambda tmp: tmp.write_bytes(data))


def write_text_atomic(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` (UTF-8, ``\\n`` line ends) to ``path`` atomically; returns the resolved
    path."""
    return _write_with(path, lambda tmp: tmp.write_bytes(text.encode("utf-8"))).resolve()


def _write_with(path: str | os.PathLike[str], writer: Callable[[Path], object]) -> Path:
    with atomic_path(path) as tmp:
        writer(tmp)
    return Path(path)


__all__ = ["atomic_path", "clean_stale_temps", "write_bytes_atomic", "write_text_atomic"]
