"""dyncomp: dynamics comparison for distributed space simulations.

The reference federate's physics lives in the Rust extension ``dyncomp._core``; this
package holds the scenario catalogue, log IO, importers, the comparison engine, reports
and the command line.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("dyncomp")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0"


class DyncompInputError(ValueError):
    """Bad user input: unknown scenario, malformed log, wrong units... The message names
    the file, row and column (or key) at fault and what is allowed."""


def __getattr__(name: str):
    # lazy: dyncomp.logio imports this module; dyncomp.Simulation needs the catalogue and the
    # extension, which the package import does not load
    if name == "FederateLog":
        from dyncomp.logio import FederateLog

        return FederateLog
    if name == "Simulation":
        from dyncomp.simulation import Simulation

        return Simulation
    raise AttributeError(f"module 'dyncomp' has no attribute {name!r}")


__all__ = ["DyncompInputError", "FederateLog", "Simulation", "__version__"]
