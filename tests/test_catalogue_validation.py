"""Validation: bad scenario or fragment files (written to tmp_path) fail with a message naming
the file, the key and the allowed values."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from dyncomp import DyncompInputError
from dyncomp.catalogue import check_fragments, resolve_file
from dyncomp.catalogue.scenario import FRAGMENT_DIR, RUN_DIR


def _setup(tmp_path: Path, run: str = "RUN_9C") -> tuple[Path, Path]:
    frag = tmp_path / "fragments"
    shutil.copytree(FRAGMENT_DIR, frag)
    runs = tmp_path / "runs"
    runs.mkdir()
    shutil.copy(RUN_DIR / f"{run}.toml", runs / f"{run}.toml")
    return runs / f"{run}.toml", frag


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, f"test set-up: {old!r} not in {path}"
    path.write_text(text.replace(old, new, 1))


def _fails(path: Path, frag: Path) -> str:
    with pytest.raises(DyncompInputError) as exc:
        resolve_file(path, frag)
    msg = str(exc.value)
    print(msg)
    return msg


def test_copy_of_the_catalogue_resolves(tmp_path):
    path, frag = _setup(tmp_path)
    sc = resolve_file(path, frag)
    print(sc, sc.sha256())
    assert sc.id == "RUN_9C"


def test_unknown_top_level_key(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, "title = ", 'colour = "red"\ntitle = ')
    msg = _fails(path, frag)
    assert str(path) in msg and "'colour'" in msg and "unknown key" in msg
    assert "test_case" in msg and "differences" in msg  # the allowed keys are listed


def test_unknown_models_key(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, "rotation = true", "rotation = true\nsolar_pressure = true")
    msg = _fails(path, frag)
    assert str(path) in msg and "models.solar_pressure" in msg and "gravity_degree" in msg


def test_wrong_type(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, "gravity_degree = 0", 'gravity_degree = "8x8"')
    msg = _fails(path, frag)
    assert str(path) in msg and "models.gravity_degree" in msg and "integer" in msg


def test_unknown_test_case(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, 'test_case = "TC9"', 'test_case = "TC11"')
    msg = _fails(path, frag)
    assert "'test_case'" in msg and "TC11" in msg and "TC1, TC2" in msg and "FULL" in msg


def test_unknown_fragment_name(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, 'mass = "iss"', 'mass = "hubble"')
    msg = _fails(path, frag)
    assert str(path) in msg and "use.mass" in msg and "hubble" in msg
    assert "cylinder, iss, sphere" in msg


def test_unknown_wrench(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, '"x_force"', '"y_force"')
    msg = _fails(path, frag)
    assert "use.wrenches[1]" in msg and "y_force" in msg and "roll_torque" in msg


def test_negative_mass(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(frag / "mass.toml", "mass_kg = 400000.0", "mass_kg = -400000.0")
    msg = _fails(path, frag)
    assert str(frag / "mass.toml") in msg and "iss.mass_kg" in msg and "positive" in msg


def test_non_symmetric_inertia(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(frag / "mass.toml", "[-6.96e6, 0.91e8, 5.90e5]", "[-6.95e6, 0.91e8, 5.90e5]")
    msg = _fails(path, frag)
    assert str(frag / "mass.toml") in msg and "iss.inertia_body_kgm2" in msg and "symmetric" in msg


def test_inertia_not_physical(tmp_path):
    path, frag = _setup(tmp_path, "RUN_10A")
    _edit(
        frag / "mass.toml", "[[500.0, 0.0, 0.0], [0.0, 12250.0", "[[500.0, 0.0, 0.0], [0.0, 1225.0"
    )
    msg = _fails(path, frag)
    assert "cylinder.inertia_body_kgm2" in msg and "triangle inequality" in msg


def test_inertia_wrong_shape(tmp_path):
    path, frag = _setup(tmp_path, "RUN_10A")
    _edit(frag / "mass.toml", "[[500.0, 0.0, 0.0], ", "[[500.0, 0.0], ")
    msg = _fails(path, frag)
    assert "cylinder.inertia_body_kgm2[0]" in msg and "3 finite numbers" in msg


def test_unknown_euler_sequence(tmp_path):
    path, frag = _setup(tmp_path, "RUN_9B")  # uses attitude tea_lvlh_rate
    _edit(frag / "attitude.toml", 'sequence = "yaw_pitch_roll"', 'sequence = "roll_yaw_roll"')
    msg = _fails(path, frag)
    assert str(frag / "attitude.toml") in msg and "tea_lvlh_rate.sequence" in msg
    assert "roll_yaw_roll" in msg
    assert "yaw_pitch_roll, roll_pitch_yaw, pitch_yaw_roll" in msg


def test_unknown_logged_euler_sequence(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(frag / "logging.toml", 'euler_lvlh = "pitch_yaw_roll"', 'euler_lvlh = "pyr"')
    msg = _fails(path, frag)
    assert "jeod_8h.euler_lvlh" in msg and "pitch_yaw_roll" in msg


def test_t_off_not_after_t_on(tmp_path):
    path, frag = _setup(tmp_path)
    text = (frag / "wrenches.toml").read_text()
    a = text.index("[x_force]")
    text = text[:a] + text[a:].replace("t_off_s = 2000.0", "t_off_s = 1000.0", 1)
    (frag / "wrenches.toml").write_text(text)
    msg = _fails(path, frag)
    assert str(frag / "wrenches.toml") in msg and "x_force.t_off_s" in msg
    assert "must be greater than t_on_s" in msg


def test_id_must_match_file_name(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, 'id = "RUN_9C"', 'id = "RUN_9X"')
    msg = _fails(path, frag)
    assert "'id'" in msg and "RUN_9X" in msg and "RUN_9C" in msg


def test_gg_torque_needs_gradient(tmp_path):
    path, frag = _setup(tmp_path, "RUN_10A")
    _edit(path, "gravity_gradient = true", "gravity_gradient = false")
    msg = _fails(path, frag)
    assert "models.gravity_gradient" in msg and "gravity_gradient_torque" in msg


def test_unknown_difference_key(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(path, '"D12"', '"D99"')
    msg = _fails(path, frag)
    assert "differences[2]" in msg and "D99" in msg and "D1" in msg


def test_bad_solar_and_drag(tmp_path):
    path, frag = _setup(tmp_path, "RUN_6B")
    _edit(frag / "drag.toml", "cd = 0.02", "cd = -0.02")
    msg = _fails(path, frag)
    assert "ballistic_atmosphere.cd" in msg and "> 0" in msg
    path, frag = _setup(tmp_path / "b", "RUN_5A")
    _edit(frag / "solar.toml", "ap = 0.0", "ap = -1.0")
    msg = _fails(path, frag)
    assert "min.ap" in msg


def test_log_interval_must_divide_duration(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(frag / "logging.toml", "log_interval_s = 60.0", "log_interval_s = 7.0")
    msg = _fails(path, frag)
    assert "jeod_8h.log_interval_s" in msg and "multiple" in msg


def test_epoch_must_be_utc_datetime(tmp_path):
    path, frag = _setup(tmp_path)
    _edit(frag / "time.toml", "epoch_utc = 2007-11-20T00:00:00Z", 'epoch_utc = "20 Nov 2007"')
    msg = _fails(path, frag)
    assert "jeod_2007.epoch_utc" in msg and "2007-11-20T00:00:00Z" in msg


def test_not_toml(tmp_path):
    path, frag = _setup(tmp_path)
    path.write_text("id = \n")
    msg = _fails(path, frag)
    assert str(path) in msg and "not valid TOML" in msg


def test_every_fragment_table_validates():
    counts = check_fragments()
    print("fragment tables checked:", counts)
    assert counts["mass"] == 3 and counts["orbit"] == 3 and counts["wrenches"] == 5
    assert counts["test_cases"] == 11 and counts["differences"] == 15


def test_unused_bad_fragment_is_found(tmp_path):
    _path, frag = _setup(tmp_path)
    _edit(frag / "attitude.toml", 'sequence = "roll_pitch_yaw"', 'sequence = "xyz"')
    with pytest.raises(DyncompInputError) as exc:
        check_fragments(frag)
    print(exc.value)
    assert "gg_offset_lvlh_rate.sequence" in str(exc.value)
