"""Review findings on the command line: file-system errors exit 2 with one line naming the
path; an engine failure (failed integration) is not bad input: DyncompRunError, exit 3."""

from __future__ import annotations

from pathlib import Path

import pytest

from dyncomp import DyncompInputError, _core
from dyncomp.cli import EXIT_ENGINE, EXIT_INPUT, main
from dyncomp.federates import DyncompRunError, run_federate


@pytest.fixture()
def a_file(tmp_path: Path) -> Path:
    f = tmp_path / "file"
    f.write_text("a regular file, not a folder\n")
    return f


@pytest.mark.parametrize(
    "argv",
    [
        ["plan", "--out", "{f}/x.md"],
        ["run", "RUN_2", "--federate", "analytic", "--out", "{f}/logs"],
        ["suite", "--out", "{f}/out", "--scenarios", "RUN_2"],
    ],
)
def test_os_errors_exit_2_naming_the_path(a_file: Path, argv: list[str], capsys):
    args = [a.format(f=a_file) for a in argv]
    assert main(args) == EXIT_INPUT
    cap = capsys.readouterr()
    err = cap.err.strip()
    print(f"{argv[0]}: {err}")
    assert len(err.splitlines()) == 1 and "Traceback" not in cap.err
    assert err.startswith(f"dyncomp {argv[0]}: error: ") and str(a_file) in err


def _fail_with(monkeypatch, message: str, exc_type=None) -> None:
    exc_type = exc_type or _core.DyncompError

    def boom(*_a, **_k):
        raise exc_type(message)

    monkeypatch.setattr(_core, "run_scenario", boom)


def test_integration_failure_is_an_engine_error(monkeypatch, tmp_path: Path, capsys):
    msg = "scenario RUN_2: integration failed at t = 1234.5 s: step size underflow"
    _fail_with(monkeypatch, msg, _core.DyncompRunError)
    with pytest.raises(DyncompRunError) as ei:
        run_federate("RUN_2", "reference")
    print(ei.value)
    assert not isinstance(ei.value, DyncompInputError) and msg in str(ei.value)
    assert main(["run", "RUN_2", "--out", str(tmp_path)]) == EXIT_ENGINE == 3
    err = capsys.readouterr().err
    print(err.strip())
    assert "engine failure" in err and "integration failed at t = 1234.5 s" in err
    assert list(tmp_path.iterdir()) == []


def test_bad_configuration_stays_an_input_error(monkeypatch, capsys, tmp_path: Path):
    _fail_with(monkeypatch, "scenario RUN_2: invalid setting integrator.step_s: must be > 0")
    with pytest.raises(DyncompInputError, match="invalid setting"):
        run_federate("RUN_2", "reference")
    assert main(["run", "RUN_2", "--out", str(tmp_path)]) == EXIT_INPUT
    assert "invalid setting integrator.step_s" in capsys.readouterr().err


def test_engine_raises_its_run_error_on_a_real_failed_integration():
    """A vehicle at rest at the Earth's centre (the point-mass singularity, drag and MET off): the
    engine itself reports a failed integration as DyncompRunError (not a configuration error)."""
    import json

    from dyncomp.catalogue import load_scenario

    cfg = load_scenario("RUN_2").to_engine_config("reference-parity")
    cfg["initial_state"]["r_j2000_m"] = [0.0, 0.0, 0.0]
    cfg["initial_state"]["v_j2000_mps"] = [0.0, 0.0, 0.0]
    cfg["initial_state"]["attitude_reference"] = "j2000"
    cfg["initial_state"]["rate_reference"] = "j2000"
    cfg["atmosphere"]["model"] = "none"
    with pytest.raises(_core.DyncompRunError) as ei:
        _core.run_scenario(json.dumps(cfg))
    print(ei.value)
    assert "integration failed" in str(ei.value)
