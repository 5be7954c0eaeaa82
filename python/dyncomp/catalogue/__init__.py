"""The scenario catalogue: every run of the dynamics-comparison process as validated data.

Scenario files are TOML (``dyncomp/scenarios``, format in ``docs/scenario_format.md``)::

    from dyncomp.catalogue import list_scenarios, load_scenario
    sc = load_scenario("RUN_2")
    sc.resolved                       # the typed ResolvedScenario (SI, no machine paths)
    sc.settings                       # resolved, human-facing settings
    sc.required_models()              # e.g. ["point_mass_gravity", "earth_orientation", ...]
    sc.to_engine_config("reference")  # the dict of crates/dyncomp_sim/src/config.rs
"""

from dyncomp.catalogue.contract import DataLocator, LocatedData, to_contract
from dyncomp.catalogue.datapath import (
    GfcHeader,
    data_search_path,
    find_gravity_file,
    read_gfc_header,
    register_data_dir,
)
from dyncomp.catalogue.io import write_text_atomic
from dyncomp.catalogue.resolved import ResolvedScenario
from dyncomp.catalogue.scenario import (
    MODEL_VOCABULARY,
    MODES,
    TEST_CASES,
    Scenario,
    ScenarioInfo,
    canonical_json,
    check_fragments,
    differences,
    list_scenarios,
    load_scenario,
    resolve_file,
    scenario_ids,
    test_cases,
)

__all__ = [
    "MODEL_VOCABULARY",
    "MODES",
    "TEST_CASES",
    "DataLocator",
    "GfcHeader",
    "LocatedData",
    "ResolvedScenario",
    "Scenario",
    "ScenarioInfo",
    "canonical_json",
    "check_fragments",
    "data_search_path",
    "differences",
    "find_gravity_file",
    "list_scenarios",
    "load_scenario",
    "read_gfc_header",
    "register_data_dir",
    "resolve_file",
    "scenario_ids",
    "test_cases",
    "to_contract",
    "write_text_atomic",
]
