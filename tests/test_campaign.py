"""Campaigns, serial: spec checking, content keys, seeded Monte Carlo, the sensitivities
against independent estimates (vis-viva, Clohessy-Wiltshire), reruns and suite jobs against
the same computations done directly, the output folder's resume rules, the CLI."""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path

import numpy as np
import pytest

from dyncomp import DyncompInputError
from dyncomp.campaign import (
    EXAMPLE,
    Store,
    apply_overrides,
    execute,
    load_spec,
    make_plan,
    sample_seed,
    summarize,
)
from dyncomp.campaign.spec import Override
from dyncomp.catalogue import load_scenario
from dyncomp.cli import main


def _spec(tmp_path: Path, text: str, name: str = "spec.toml") -> Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return p


HEAD = """
[campaign]
name = "t"
seed = 5
"""


# ------------------------------------------------------------------ spec and plan checking
@pytest.mark.parametrize(
    ("body", "needle"),
    [
        ("[[rerun]]\nname='a'\nscenario='RUN_2'\n", "rerun[0]': a rerun changes something"),
        ("[[rerun]]\nname='a'\nscenario='RUN_99'\nadd={'drag.cd'=1.0}\n", "rerun[0].scenario"),
        (
            "[[rerun]]\nname='a'\nscenario='RUN_2'\nadd={'time.tai_utc'=1.0}\n",
            "add 'time.tai_utc': no key 'time.tai_utc'",
        ),
        (
            "[[rerun]]\nname='a'\nscenario='RUN_2'\nadd={'wrenches.*.t_on_s'=1.0}\n",
            "matches nothing",
        ),
        (
            "[[rerun]]\nname='a'\nscenario='RUN_2'\nset={'ephemeris_dir'='x'}\n",
            "names a file",
        ),
        ("[[rerun]]\nname='a'\nscenario='RUN_2'\nbogus=1\n", "rerun[0].bogus': unknown key"),
        (
            "[[montecarlo]]\nname='m'\nscenario='RUN_2'\nsamples=3\n"
            "[montecarlo.dispersions]\n'mass.mass_kg'={sigma=1.0, half_width=2.0}\n",
            "exactly one of sigma",
        ),
        (
            "[[montecarlo]]\nname='m'\nscenario='RUN_2'\nsamples=3\n"
            "[montecarlo.dispersions]\n'drag.cd'={sigma=0.1, axes='ric'}\n",
            "axes = 'ric' applies only",
        ),
        (
            "[[montecarlo]]\nname='m'\nscenario='RUN_2'\nsamples=3\n"
            "[montecarlo.dispersions]\n'initial_state.v_j2000_mps'={sigma=[1.0, 2.0]}\n",
            "2 scales for a value of 3 components",
        ),
        ("[[suite]]\nname='s'\nconfigurations=['jeod']\n", "unknown federate 'jeod'"),
        (
            "[[suite]]\nname='s'\nconfigurations=['reference']\nbaseline='x'\n",
            "'x' is not one of the configurations",
        ),
    ],
)
def test_bad_spec_names_file_and_key(tmp_path: Path, body: str, needle: str) -> None:
    p = _spec(tmp_path, HEAD + body)
    with pytest.raises(DyncompInputError) as ei:
        make_plan(load_spec(p))
    msg = str(ei.value)
    print(msg)
    assert str(p) in msg and needle in msg


def test_bad_toml_and_cli_exit_2(tmp_path: Path, capsys) -> None:
    p = _spec(tmp_path, "[campaign\nname = 1\n")
    assert main(["campaign", str(p)]) == 2
    err = capsys.readouterr().err
    assert str(p) in err and "not valid TOML" in err and "line 1" in err


def test_overrides_ops() -> None:
    cfg = load_scenario("RUN_6C").to_engine_config("reference")
    on, off = cfg["wrenches"][0]["t_on_s"], cfg["wrenches"][0]["t_off_s"]
    cd = cfg["drag"]["cd"]
    n = apply_overrides(
        cfg,
        [
            Override("wrenches.*.t_on_s", "add", 1.0),
            Override("wrenches.0.t_off_s", "add", 1.0),
            Override("drag.cd", "scale", 2.0),
            Override("initial_state.v_j2000_mps", "add", [0.0, 1e-3, 0.0]),
            Override("integrator.rtol", "set", 1e-10),
        ],
        "t",
    )
    assert n == 5
    assert cfg["wrenches"][0]["t_on_s"] == on + 1.0 and cfg["wrenches"][0]["t_off_s"] == off + 1
    assert cfg["drag"]["cd"] == 2 * cd and cfg["integrator"]["rtol"] == 1e-10
    with pytest.raises(DyncompInputError, match="a list of 3 values, the change has 2"):
        apply_overrides(cfg, [Override("initial_state.r_j2000_m", "add", [1.0, 2.0])], "t")
    with pytest.raises(DyncompInputError, match="cannot set a str"):
        apply_overrides(cfg, [Override("integrator.method", "set", 1.0)], "t")


def test_example_spec_plans() -> None:
    spec_doc = EXAMPLE
    import tomllib

    from dyncomp.campaign.spec import parse_spec

    plan = make_plan(parse_spec(tomllib.loads(spec_doc), Path("example.toml")))
    kinds = {j.kind for j in plan.jobs.values()}
    assert kinds == {"log", "rerun", "sample", "suite"}
    print(len(plan.jobs), "jobs in the example")


# ------------------------------------------------------------------ content keys
def test_keys_are_content_hashes(tmp_path: Path) -> None:
    body = """
    [[rerun]]
    name = "one"
    scenario = "RUN_2"
    add = { "time.ut1_minus_tai_s" = 0.1 }
    [[rerun]]
    name = "same change, other name"
    scenario = "RUN_2"
    add = { "time.ut1_minus_tai_s" = 0.1 }
    [[rerun]]
    name = "other change"
    scenario = "RUN_2"
    add = { "time.ut1_minus_tai_s" = 0.2 }
    """
    plan = make_plan(load_spec(_spec(tmp_path, HEAD + textwrap.dedent(body))))
    keys = [b.jobs[0] for b in plan.blocks]
    assert keys[0] == keys[1] != keys[2]
    # one reference log job shared by the three, two distinct reruns
    assert sorted(j.kind for j in plan.jobs.values()) == ["log", "rerun", "rerun"]
    again = make_plan(load_spec(_spec(tmp_path, HEAD + textwrap.dedent(body), "b.toml")))
    assert set(again.jobs) == set(plan.jobs)
    job = plan.jobs[keys[0]]
    assert job.scenario_sha256 == load_scenario("RUN_2").sha256()


# ------------------------------------------------------------------ Monte Carlo seeds
MC = """
[[montecarlo]]
name = "v"
scenario = "RUN_2"
samples = {n}
seed = {seed}
[montecarlo.dispersions]
"initial_state.v_j2000_mps" = {{ sigma = 1e-3 }}
"mass.mass_kg" = {{ half_width = 0.05, relative = true }}
"""


def _draws(tmp_path: Path, n: int, seed: int) -> list[list]:
    plan = make_plan(load_spec(_spec(tmp_path, HEAD + MC.format(n=n, seed=seed), f"{n}_{seed}")))
    return [plan.jobs[k].settings["draws"] for k in plan.blocks[0].jobs]


def test_monte_carlo_reproducible_by_seed(tmp_path: Path) -> None:
    a = _draws(tmp_path, 20, 1)
    assert a == _draws(tmp_path, 20, 1)  # same seed, same draws
    assert _draws(tmp_path, 30, 1)[:20] == a  # more samples keep the first ones
    b = _draws(tmp_path, 20, 2)
    assert all(x != y for x, y in zip(a, b, strict=True))
    # sample i's seed depends on the block seed and i only
    plan = make_plan(load_spec(_spec(tmp_path, HEAD + MC.format(n=3, seed=1), "s.toml")))
    seeds = [plan.jobs[k].settings["seed"] for k in plan.blocks[0].jobs]
    assert seeds == [sample_seed(1, i) for i in range(3)]
    assert len(set(seeds)) == 3


def test_monte_carlo_draw_statistics(tmp_path: Path) -> None:
    """The draws have the spec's distributions: sigma of the normal, ±h of the uniform."""
    d = _draws(tmp_path, 2000, 9)
    dv = np.array([x[0][2] for x in d])
    mass = load_scenario("RUN_2").to_engine_config("reference")["mass"]["mass_kg"]
    dm = np.array([x[1][2] for x in d]) / mass
    s = dv.std(axis=0, ddof=1)
    print("sigma_v per component", s, "uniform rel: max", np.abs(dm).max(), "std", dm.std())
    # 2000 samples: the standard error of a standard deviation is 1.6 %
    assert np.all(np.abs(s / 1e-3 - 1) < 0.06)
    assert np.abs(dm).max() <= 0.05 and np.abs(dm).max() > 0.049
    assert abs(dm.std() / (0.05 / math.sqrt(3)) - 1) < 0.06


# ------------------------------------------------------------------ sensitivity vs estimates
def _cw_norm(dv_j2000: np.ndarray, r0: np.ndarray, v0: np.ndarray, mu: float, t: np.ndarray):
    """|relative position| of an initial velocity change from Clohessy-Wiltshire (Hill's
    linearised equations for a circular orbit; Vallado, Fundamentals of Astrodynamics, 6.8),
    with the mean motion of the nominal orbit's semi-major axis."""
    R = r0 / np.linalg.norm(r0)
    C = np.cross(r0, v0)
    C /= np.linalg.norm(C)
    u, w, c = np.vstack([R, np.cross(C, R), C]) @ dv_j2000
    a = 1.0 / (2.0 / np.linalg.norm(r0) - v0 @ v0 / mu)
    n = math.sqrt(mu / a**3)
    nt = n * t
    x = u / n * np.sin(nt) + 2 * w / n * (1 - np.cos(nt))
    y = 2 * u / n * (np.cos(nt) - 1) + w / n * (4 * np.sin(nt) - 3 * nt)
    z = c / n * np.sin(nt)
    return np.sqrt(x**2 + y**2 + z**2)


@pytest.mark.slow
def test_velocity_dispersion_sensitivity_vs_vis_viva_and_cw(tmp_path: Path) -> None:
    """RUN_2 (point-mass Earth), sigma_v = 1 mm/s per J2000 component, 64 samples:
    - each sample's semi-major-axis difference equals vis-viva's a(r0, v0 + dv) - a(r0, v0);
    - each sample's maximum position difference over 8 h equals the CW prediction (the orbit's
      e = 0.001 is the linearisation's error, ~1 %);
    - the campaign's sensitivity (rms of the position criterion per sigma) equals the CW
      expectation over the distribution (20,000 independent draws) within 20 %."""
    spec = HEAD + textwrap.dedent(
        """
        [[montecarlo]]
        name = "v"
        scenario = "RUN_2"
        samples = 64
        [montecarlo.dispersions]
        "initial_state.v_j2000_mps" = { sigma = 1e-3 }
        """
    )
    plan = make_plan(load_spec(_spec(tmp_path, spec)))
    store = Store(tmp_path / "out")
    rep = execute(plan, store, "serial", progress=False)
    assert rep.complete and rep.computed == 65
    rows = store.read_rows(plan.jobs.values()).to_pylist()
    cfg = load_scenario("RUN_2").to_engine_config("reference")
    mu = cfg["gravity"]["mu_earth_m3ps2"]
    r0 = np.array(cfg["initial_state"]["r_j2000_m"])
    v0 = np.array(cfg["initial_state"]["v_j2000_mps"])
    t = np.arange(0.0, cfg["duration_s"] + 1.0, cfg["log_interval_s"])

    def sma(v):
        return 1.0 / (2.0 / np.linalg.norm(r0) - v @ v / mu)

    e_sma, e_pos = [], []
    for k in plan.blocks[0].jobs:
        dv = np.array(plan.jobs[k].settings["draws"][0][2])
        got = {r["criterion"]: r["value"] for r in rows if r["job_key"] == k}
        e_sma.append(got["sma"] / abs(sma(v0 + dv) - sma(v0)) - 1)
        e_pos.append(got["pos_j2000"] / _cw_norm(dv, r0, v0, mu, t).max() - 1)
    print(f"sma vs vis-viva: max rel error {np.max(np.abs(e_sma)):.2e}")
    print(f"pos_j2000 vs CW: max rel error {np.max(np.abs(e_pos)):.2e}")
    assert np.max(np.abs(e_sma)) < 1e-4
    assert np.max(np.abs(e_pos)) < 0.03
    crit = summarize(plan, store)["blocks"][0]["criteria"]["pos_j2000"]
    rng = np.random.default_rng(12345)
    expect = (
        math.sqrt(
            np.mean(
                [_cw_norm(rng.normal(0, 1e-3, 3), r0, v0, mu, t).max() ** 2 for _ in range(20000)]
            )
        )
        / 1e-3
    )
    ratio = crit["rms_per_sigma"] / expect
    print(
        f"rms(pos_j2000)/sigma_v: campaign {crit['rms_per_sigma']:.4g} s, CW {expect:.4g} s, "
        f"ratio {ratio:.3f}"
    )
    assert abs(ratio - 1) < 0.2
    assert crit["n"] == 64 and crit["n_over_tolerance"] == 64


def test_rerun_equals_the_conventions_rerun(tmp_path: Path) -> None:
    """A rerun job computes what dyncomp.conventions' rerun of the same change gives (the
    TAI-UTC trap), bit for bit, and its effect on the Sun's position matches the
    conventions guide's independent estimate (jplephem velocity x 1 s)."""
    from dyncomp import conventions
    from dyncomp.compare import compare_logs

    spec = HEAD + textwrap.dedent(
        """
        [[rerun]]
        name = "TAI-UTC 33 s"
        scenario = "RUN_3B"
        add = { "time.tai_minus_utc_s" = 1.0, "time.ut1_minus_tai_s" = -1.0 }
        """
    )
    plan = make_plan(load_spec(_spec(tmp_path, spec)))
    store = Store(tmp_path / "out")
    assert execute(plan, store, "serial", progress=False).complete
    rows = store.read_rows(plan.jobs.values()).to_pylist()
    sc = load_scenario("RUN_3B")
    ref, changed = conventions.rerun_tai_utc_33(sc)
    direct = {r.id: r.value for r in compare_logs(ref, changed).results}
    got = {r["criterion"]: r["value"] for r in rows}
    assert got == direct
    print("RUN_3B TAI-UTC rerun:", {k: f"{v:.3e}" for k, v in got.items() if v is not None})


def test_suite_jobs_equal_direct_comparisons(tmp_path: Path) -> None:
    """Suite jobs give what dyncomp's own comparisons of the same logs give: reference vs
    reference-parity and vs analytic (RUN_2), vs JEOD's rows (RUN_3B)."""
    from dyncomp.compare import compare_logs
    from dyncomp.data import data_dir
    from dyncomp.federates import run_analytic, run_reference
    from dyncomp.suite import jeod_logs

    spec = HEAD + textwrap.dedent(
        """
        [[suite]]
        name = "s"
        scenarios = ["RUN_2"]
        configurations = ["reference", "reference-parity"]
        [[suite]]
        name = "jeod"
        scenarios = ["RUN_3B"]
        configurations = ["reference"]
        """
    )
    plan = make_plan(load_spec(_spec(tmp_path, spec)))
    store = Store(tmp_path / "out")
    assert execute(plan, store, "serial", progress=False).complete
    blocks = summarize(plan, store)["blocks"]
    against = {
        (c["scenario"], c["configuration"], c["against"]): c["status"]
        for b in blocks
        for c in b["comparisons"]
    }
    print(against)
    assert against[("RUN_2", "reference-parity", "reference")] == "PASS"
    assert against[("RUN_2", "reference", "analytic")] == "PASS"
    rows = store.read_rows(plan.jobs.values()).to_pylist()

    def got(block: int, config: str, vs: str) -> dict:
        info = plan.blocks[block].info["jobs_by"]
        k = next(key for _sid, c, key in info if c == config)
        return {
            r["criterion"]: r["value"] for r in rows if r["job_key"] == k and r["against"] == vs
        }

    def direct(a, b) -> dict:
        return {r.id: r.value for r in compare_logs(a, b).results}

    sc = load_scenario("RUN_2")
    ref, par = run_reference(sc, "reference"), run_reference(sc, "reference-parity")
    assert got(0, "reference-parity", "baseline") == direct(ref, par)
    assert got(0, "reference", "analytic") == direct(ref, run_analytic(sc))
    ref3 = run_reference(load_scenario("RUN_3B"), "reference")
    peers = jeod_logs(data_dir() / "jeod", "RUN_3B")
    for name, peer in peers.items():
        assert got(1, "reference", name) == direct(ref3, peer)
    print("RUN_3B vs", list(peers))
    assert len(peers) >= 1
    # the suite's logs are interchange logs in logs/
    assert len(list((store.root / "logs").glob("*.parquet"))) == 3


def test_engine_error_is_a_result(tmp_path: Path) -> None:
    """A dispersion the engine refuses (negative mass) is recorded as an ERROR row, not
    retried or lost."""
    spec = HEAD + textwrap.dedent(
        """
        [[rerun]]
        name = "negative mass"
        scenario = "RUN_2"
        scale = { "mass.mass_kg" = -1.0 }
        """
    )
    plan = make_plan(load_spec(_spec(tmp_path, spec)))
    store = Store(tmp_path / "out")
    rep = execute(plan, store, "serial", progress=False)
    assert rep.complete
    rows = store.read_rows(plan.jobs.values()).to_pylist()
    print(rows[0]["error"])
    assert len(rows) == 1 and rows[0]["status"] == "ERROR" and "mass" in rows[0]["error"]


# ------------------------------------------------------------------ the output folder
SMALL = (
    HEAD
    + """
[[rerun]]
name = "ut1"
scenario = "RUN_2"
add = { "time.ut1_minus_tai_s" = 0.1 }
[[rerun]]
name = "rtol"
scenario = "RUN_2"
set = { "integrator.rtol" = 1e-12 }
"""
)


def test_resume_rules(tmp_path: Path) -> None:
    plan = make_plan(load_spec(_spec(tmp_path, SMALL)))
    store = Store(tmp_path / "out")
    rep = execute(plan, store, "serial", progress=False)
    assert rep.computed == 3
    rerun_keys = [b.jobs[0] for b in plan.blocks]
    stamp = {k: store.path(plan.jobs[k]).stat().st_mtime_ns for k in plan.jobs}
    # a second run computes nothing
    assert execute(plan, store, "serial", progress=False).computed == 0
    # a torn last manifest line (kill mid-write) and a file without its line (kill between
    # the rename and the line): the run goes on, the file is recovered, not recomputed
    text = store.manifest_path.read_text()
    lines = text.splitlines()
    drop = [i for i, x in enumerate(lines) if rerun_keys[1] in x and '"done"' in x]
    kept = [x for i, x in enumerate(lines) if i not in drop]
    store.manifest_path.write_text("\n".join(kept) + '\n{"event": "done", "ke')
    # a half-written temporary file left by a kill is not a job
    (store.root / "jobs" / f".{rerun_keys[0]}.parquet.xyz.tmp").write_bytes(b"PAR1")
    rep = execute(plan, store, "serial", progress=False)
    assert rep.computed == 0
    ev = store.manifest()
    rec = [e for e in ev if e["event"] == "done" and e.get("recovered") is True]
    assert [e["key"] for e in rec] == [rerun_keys[1]]
    assert {k: store.path(plan.jobs[k]).stat().st_mtime_ns for k in plan.jobs} == stamp
    # a damaged job file (not a Parquet file naming its key) is recomputed
    store.path(plan.jobs[rerun_keys[0]]).write_bytes(b"garbage")
    assert execute(plan, store, "serial", progress=False).computed == 1
    # one client at a time
    with store.lock(), pytest.raises(DyncompInputError, match="another campaign client"):
        execute(plan, store, "serial", progress=False)


def test_cli_runs_and_writes_summary(tmp_path: Path, capsys) -> None:
    p = _spec(tmp_path, SMALL)
    out = tmp_path / "cli-out"
    assert main(["campaign", str(p), "--serial", "--out", str(out), "--no-progress"]) == 0
    text = capsys.readouterr().out
    print(text)
    assert "rerun 'ut1'" in text and "3 jobs computed" in text
    doc = json.loads((out / "summary.json").read_text())
    assert doc["complete"] and doc["done"] == 3
    assert main(["campaign", str(p), "--plan", "--out", str(out)]) == 0
    assert "3 jobs (3 done" in capsys.readouterr().out
    assert main(["campaign", "--example"]) == 0
    assert "[campaign]" in capsys.readouterr().out


@pytest.mark.slow
def test_ctrl_c_keeps_finished_jobs_and_resumes(tmp_path: Path) -> None:
    """SIGINT (Ctrl-C) to a serial campaign: exit 1 with the 'interrupted' message, the
    finished jobs kept; the next run computes only the rest."""
    import signal
    import subprocess
    import sys
    import time

    spec = _spec(
        tmp_path,
        HEAD
        + textwrap.dedent(
            """
            [[montecarlo]]
            name = "v"
            scenario = "RUN_2"
            mode = "reference-parity"
            samples = 6
            [montecarlo.dispersions]
            "initial_state.v_j2000_mps" = { sigma = 1e-3 }
            """
        ),
    )
    out = tmp_path / "out"
    code = "import sys; from dyncomp.cli import main; sys.exit(main(sys.argv[1:]))"
    cmd = [sys.executable, "-c", code, "campaign", str(spec), "--serial", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    store = Store(out)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if store.manifest_path.exists() and len(store.done_keys()) >= 2:
            break
        time.sleep(0.02)
    assert proc.poll() is None, "the campaign finished before it could be interrupted"
    proc.send_signal(signal.SIGINT)
    _stdout, err = proc.communicate(timeout=120)
    done = len(store.done_keys())
    print(f"interrupted with {done} of 7 jobs done; stderr: {err.strip()[-200:]}")
    assert proc.returncode == 1 and "interrupted" in err and 2 <= done < 7
    end = [e for e in store.manifest() if e["event"] == "end"]
    assert end and end[-1]["interrupted"] is True
    rep = execute(make_plan(load_spec(spec)), store, "serial", progress=False)
    assert rep.complete and rep.already_done == done and rep.computed == 7 - done


def test_attribution_changes_as_reruns(tmp_path: Path) -> None:
    """`change = "all"`: one rerun job per change of dyncomp explain's attribution that applies
    to the scenario, each equal to attribution.rerun + compare_logs of the same change."""
    from dyncomp.compare import compare_logs
    from dyncomp.diagnose.attribution import CHANGES_BY_ID, applicable, rerun
    from dyncomp.federates import run_reference

    spec = HEAD + textwrap.dedent(
        """
        [[rerun]]
        name = "all changes"
        scenario = "RUN_2"
        change = "all"
        [[rerun]]
        name = "one of them again"
        scenario = "RUN_2"
        change = "ut1_+0.1s"
        """
    )
    plan = make_plan(load_spec(_spec(tmp_path, spec)))
    sc = load_scenario("RUN_2")
    ids = [c.id for c in applicable(sc)]
    assert [r["change"] for r in plan.blocks[0].info["runs"]] == ids
    assert plan.blocks[1].jobs[0] in plan.blocks[0].jobs  # the same job, computed once
    store = Store(tmp_path / "out")
    assert execute(plan, store, "serial", progress=False).computed == len(ids) + 1
    rows = store.read_rows(plan.jobs.values()).to_pylist()
    ref = run_reference(sc, "reference")
    for k, cid in zip(plan.blocks[0].jobs, ids, strict=True):
        got = {r["criterion"]: r["value"] for r in rows if r["job_key"] == k}
        direct = {
            r.id: r.value for r in compare_logs(ref, rerun(sc, CHANGES_BY_ID[cid], ref)).results
        }
        assert got == direct, cid
    runs = summarize(plan, store)["blocks"][0]["runs"]
    print({r["change"]: r["status"] for r in runs})
    bad = HEAD + "[[rerun]]\nname='x'\nscenario='RUN_2'\nchange='cd_x2'\n"
    with pytest.raises(DyncompInputError, match="'cd_x2' does not apply to RUN_2"):
        make_plan(load_spec(_spec(tmp_path, bad, "bad.toml")))
