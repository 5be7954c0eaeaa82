"""Step the reference federate through a scenario: :class:`Simulation`.

The batch run (:func:`dyncomp.federates.run_reference`) is a loop of
:meth:`Simulation.advance_to` and :meth:`Simulation.log_row` over the log times; stepping to the
log times reproduces it bit for bit. The engine releases the GIL while it steps, so other Python
threads keep running.

>>> sim = Simulation("RUN_2", mode="reference")      # doctest: +SKIP
>>> sim.advance_to(600.0)                            # doctest: +SKIP
>>> sim.state()[:3]                                  # r_j2000 [m]   # doctest: +SKIP
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from dyncomp import DyncompInputError

#: names of the 13 state components returned by :meth:`Simulation.state`
STATE_NAMES = (
    "r_j2000_x_m",
    "r_j2000_y_m",
    "r_j2000_z_m",
    "v_j2000_x_mps",
    "v_j2000_y_mps",
    "v_j2000_z_mps",
    "q_j2000_body_s",
    "q_j2000_body_x",
    "q_j2000_body_y",
    "q_j2000_body_z",
    "w_body_x_radps",
    "w_body_y_radps",
    "w_body_z_radps",
)


class Simulation:
    """A stepping run of the reference federate.

    Parameters
    ----------
    scenario
        Scenario id of the catalogue (e.g. ``"RUN_6B"``) or a loaded
        :class:`dyncomp.catalogue.Scenario`.
    mode
        ``"reference"`` (gauss_jackson, automatic step) or ``"reference-parity"`` (JEOD-parity RK4).
    policies
        Optional evaluation policies of the contract: a preset name (``"jeod_parity"``,
        ``"exact"``, ``"fast"``) or a dict with ``earth_orientation`` (``"exact"``,
        ``{"refresh": {"interval_s": 60.0}}`` or ``{"interpolated": {"window_s": 3600.0}}``),
        ``third_body`` (``"battin"``, ``"direct_minus_indirect"``), ``drag_inputs``
        (``"each_evaluation"``, ``"step_start"``), ``quaternion_normalisation``
        (``"every_step"``, ``"at_restarts"``), ``ephemeris`` (``"exact"`` or
        ``{"interpolated": {"window_s": 3600.0}}``) and ``atmosphere`` (``"exact"``,
        ``"fast"``). Default: the preset of the mode's integrator.
    gravity_field
        Optional gravity field overriding the scenario's (as ``dyncomp run --gravity-field``).
    """

    def __init__(
        self,
        scenario: Any,
        mode: str = "reference",
        *,
        policies: str | dict | None = None,
        gravity_field: str | None = None,
    ) -> None:
        from dyncomp.catalogue import load_scenario
        from dyncomp.federates import check_models

        sc = load_scenario(scenario) if isinstance(scenario, str) else scenario
        check_models(sc)
        contract = sc.to_engine_config(mode, gravity_field=gravity_field)
        if policies is not None:
            contract["policies"] = policies
        self.scenario_id: str = sc.id
        self._init(contract)

    @classmethod
    def from_contract(cls, contract: dict) -> Simulation:
        """A simulation of a resolved contract (the dict ``Scenario.to_engine_config`` makes;
        its JSON Schema is ``python/dyncomp/contract.schema.json``)."""
        self = cls.__new__(cls)
        self.scenario_id = str(contract.get("id", "?"))
        self._init(contract)
        return self

    def _init(self, contract: dict) -> None:
        from dyncomp import _core
        from dyncomp.federates import engine_error

        self.contract = contract
        try:
            self._sim = _core.Simulation(json.dumps(contract))
        except _core.DyncompError as exc:
            raise engine_error(exc) from exc

    def _call(self, name: str, *args: Any) -> Any:
        from dyncomp import _core
        from dyncomp.federates import engine_error

        try:
            return getattr(self._sim, name)(*args)
        except _core.DyncompError as exc:
            raise engine_error(exc) from exc

    def advance_to(self, t_s: float) -> None:
        """Integrate to ``t_s`` [s] (not before the current time, not after the end; on the
        0.03125-s step grid in parity mode)."""
        if not np.isfinite(t_s):
            raise DyncompInputError(f"advance_to({t_s}): the time must be a finite number")
        self._call("advance_to", float(t_s))

    def state(self) -> np.ndarray:
        """The state at the current time, 13 values in the order of :data:`STATE_NAMES`."""
        return np.asarray(self._sim.state(), dtype=float)

    def log_row(self) -> dict[str, float]:
        """The log row of the current time ({column: value}, the interchange column names)."""
        return dict(self._call("log_row"))

    @property
    def t(self) -> float:
        """Current simulation time [s]."""
        return float(self._sim.t)

    @property
    def t_end(self) -> float:
        """End of the scenario [s]."""
        return float(self._sim.t_end)

    def log_times(self) -> np.ndarray:
        """The scenario's log times [s]."""
        return np.asarray(self._sim.log_times(), dtype=float)

    def models(self) -> dict[str, str]:
        """What the run uses ({key: description}, as in the log metadata)."""
        return dict(self._sim.models())

    def stats(self) -> dict[str, int]:
        """Work counters so far (steps, derivative evaluations, rejected steps)."""
        return dict(self._sim.stats())

    def __repr__(self) -> str:
        return f"Simulation({self.scenario_id!r}, t={self.t} s of {self.t_end} s)"
