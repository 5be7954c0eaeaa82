"""The contract between the catalogue and the engine has a JSON Schema generated from the Rust
types (``python/dyncomp/contract.schema.json``; ``cargo run -p dyncomp_sim --example
contract_schema`` writes it, and a Rust test checks the committed file is current). Every
catalogue scenario's contract, in both modes, validates against it; contracts the engine refuses
to parse fail it too.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import jsonschema
import pytest

import dyncomp
from dyncomp import _core
from dyncomp.catalogue import list_scenarios, load_scenario

SCHEMA_PATH = Path(dyncomp.__file__).parent / "contract.schema.json"


@pytest.fixture(scope="module")
def validator() -> jsonschema.protocols.Validator:
    schema = json.loads(SCHEMA_PATH.read_text())
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


def test_committed_schema_is_the_engines():
    assert json.loads(SCHEMA_PATH.read_text()) == json.loads(_core.contract_schema()), (
        f"{SCHEMA_PATH} is stale: regenerate it with `cargo run -p dyncomp_sim --example "
        "contract_schema > python/dyncomp/contract.schema.json`"
    )


@pytest.mark.parametrize("mode", ["reference", "reference-parity"])
def test_every_catalogue_contract_validates(validator, mode):
    ids = [s.id for s in list_scenarios()]
    errors = {}
    for sid in ids:
        cfg = load_scenario(sid).to_engine_config(mode)
        errs = [f"{'.'.join(map(str, e.path))}: {e.message}" for e in validator.iter_errors(cfg)]
        if errs:
            errors[sid] = errs
    print(f"{mode}: {len(ids) - len(errors)} of {len(ids)} scenario contracts valid")
    assert len(ids) >= 29
    assert not errors


def test_explicit_policies_validate_and_bad_values_do_not(validator):
    cfg = load_scenario("RUN_3B").to_engine_config("reference")
    good = copy.deepcopy(cfg)
    good["policies"] = {
        "earth_orientation": {"refresh": {"interval_s": 60.0}},
        "third_body": "battin",
        "drag_inputs": "each_evaluation",
        "quaternion_normalisation": "at_restarts",
        "ephemeris": "exact",
        "atmosphere": "exact",
    }
    validator.validate(good)
    preset = dict(cfg, policies="jeod_parity")
    validator.validate(preset)
    for key, bad in [
        (("policies",), "fastest"),
        (("integrator", "method"), "euler"),
        (("atmosphere", "model"), "msis"),
        (("initial_state", "attitude_reference"), "ecef"),
        (("mass", "mass_kg"), "heavy"),
    ]:
        c = copy.deepcopy(cfg)
        d = c
        for k in key[:-1]:
            d = d[k]
        d[key[-1]] = bad
        assert not validator.is_valid(c), f"{'.'.join(key)} = {bad!r} passed the schema"
        with pytest.raises(_core.DyncompError):
            _core.run_scenario(json.dumps(c))
    c = copy.deepcopy(cfg)
    c["unknown_key"] = 1
    assert not validator.is_valid(c)
