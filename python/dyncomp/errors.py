"""Error messages shared by the commands (a lower layer than :mod:`dyncomp.cli`, so that each
package's ``cli`` module and the suite use them without importing the top-level parser).

The error type of bad input, :class:`dyncomp.DyncompInputError`, is defined in the package root.
"""

from __future__ import annotations


def os_error_line(exc: OSError, target: str | None = None) -> str:
    """One line for a failed file operation: the path at fault, the reason, the target."""
    path = exc.filename if exc.filename is not None else target
    reason = exc.strerror or str(exc)
    if isinstance(exc, (FileExistsError, NotADirectoryError)):
        reason += " (a part of the path is a regular file, not a folder)"
    line = f"{path}: {reason}" if path is not None else reason
    if exc.filename2 is not None:
        line += f" (-> {exc.filename2})"
    if target is not None and str(target) != str(path):
        line += f" (while writing {target})"
    return line
