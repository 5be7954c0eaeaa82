"""The federate-adapter interface: how dyncomp runs another team's simulator as a federate.

An adapter runs its tool *as that tool is*. It states what the tool can model
(:meth:`PeerAdapter.capabilities`), and :meth:`PeerAdapter.configure` either refuses a scenario
whose models the tool lacks (:class:`ScenarioRefused`, with the reason) or returns a
:class:`PeerConfiguration` that records every setting made and every substitution (e.g.
"DE440 instead of DE405"). A substitution is only allowed when the user asked for it
(``allow_substitutes=True``); it is then written into the log metadata
(``meta["peer"]["substitutions"]``) and shown on every verdict it touches. :meth:`PeerAdapter.run`
executes the tool in its own process (a federate is a separate program; it also keeps a JVM or a
crash out of ours) and returns a :class:`~dyncomp.logio.FederateLog` in the interchange format.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field
from typing import Any

from dyncomp import DyncompInputError
from dyncomp.catalogue import Scenario
from dyncomp.logio import FederateLog


class ScenarioRefused(DyncompInputError):
    """The tool cannot model what the scenario needs; the message says what and why."""


class PeerUnavailable(RuntimeError):
    """The tool (or its runtime: a JVM, a Python 3.12 interpreter, data) is not installed; the
    message says how to install it."""


@dataclass(frozen=True)
class Capabilities:
    """What a tool can honour. Names are the catalogue's model names (``translational_models``
    and ``rotational_models`` of a scenario, e.g. ``"spherical_harmonics"``, ``"third_body"``,
    ``"met_drag"``) and the criteria's test-case keys (``"tc01"`` … ``"tc10"``, ``"full"``)."""

    models: frozenset[str]
    criteria: frozenset[str]
    notes: tuple[str, ...] = ()


@dataclass
class Substitution:
    """A model the tool replaces by another, with its measured or stated effect."""

    wanted: str
    used: str
    effect: str

    def as_dict(self) -> dict[str, str]:
        return {"wanted": self.wanted, "used": self.used, "effect": self.effect}


@dataclass
class PeerConfiguration:
    """Everything an adapter decided for one scenario: the tool's settings (name -> value, as
    set in the tool), the substitutions, and free-text notes. Written into the log metadata
    under ``peer``."""

    scenario_id: str
    tool: str
    tool_version: str
    settings: dict[str, Any] = field(default_factory=dict)
    substitutions: list[Substitution] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def as_meta(self) -> dict[str, Any]:
        return {
            "tool": self.tool,
            "tool_version": self.tool_version,
            "settings": {k: _jsonable(v) for k, v in self.settings.items()},
            "substitutions": [s.as_dict() for s in self.substitutions],
            "notes": list(self.notes),
        }


def _jsonable(v: Any) -> Any:
    if isinstance(v, str | int | float | bool) or v is None:
        return v
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return str(v)


class PeerAdapter(abc.ABC):
    """One peer tool as a federate. Subclasses set ``name`` (the federate name used on the
    command line and in logs, e.g. ``"orekit"``) and implement the four methods."""

    name: str = ""

    @abc.abstractmethod
    def tool_version(self) -> str:
        """The installed tool's version; :class:`PeerUnavailable` when it is not installed."""

    @abc.abstractmethod
    def capabilities(self) -> Capabilities:
        """What the tool can model and which criteria it can be judged on."""

    @abc.abstractmethod
    def configure(self, scenario: Scenario, allow_substitutes: bool = False) -> PeerConfiguration:
        """The tool's configuration for ``scenario``, or :class:`ScenarioRefused`."""

    @abc.abstractmethod
    def run(self, config: PeerConfiguration, scenario: Scenario) -> FederateLog:
        """Run the tool (in its own process) and return its log in the interchange format."""
