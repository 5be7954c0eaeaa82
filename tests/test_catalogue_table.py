"""Every number of SCENARIOS.md (the shared spec, an independent transcription of JEOD's inputs)
against the catalogue's resolved settings: the per-run table of sec. 12 row by row, with the
vectors of sec. 8 (mass), 9 (forces), 10.1 (orbits), 4 (constants), 6 (solar) and 2 (time)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from dyncomp.catalogue import load_scenario

SPEC_DIR = Path(__file__).resolve().parent / "data" / "spec"


def _spec() -> str:
    return (SPEC_DIR / "SCENARIOS.md").read_text()


def _section(text: str, start: str, end: str) -> str:
    return text[text.index(start) : text.index(end, text.index(start) + len(start))]


def _rows(sec: str) -> list[list[str]]:
    out = []
    for line in sec.splitlines():
        if line.startswith("|") and not line.startswith("|---"):
            out.append([c.strip() for c in line.strip().strip("|").split("|")])
    return out


def _clean(s: str) -> str:
    return s.replace("**", "").replace("`", "").strip()


def _nums(s: str) -> list[float]:
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", s)]


def _brackets(s: str) -> list[list[float]]:
    s = _clean(s)
    return [[float(x) for x in m.split(",")] for m in re.findall(r"\[([^\[\]]+)\]", s)]


@pytest.fixture(scope="module")
def spec():
    return _spec()


@pytest.fixture(scope="module")
def run_table(spec) -> dict[str, dict[str, str]]:
    sec = _section(spec, "## 12. Per-run table", "### Checkpoint")
    rows = _rows(sec)
    head = rows[0]
    table = {}
    for r in rows[1:]:
        if r[0].startswith("RUN_"):
            table[r[0]] = dict(zip(head, r, strict=True))
    assert len(table) == 26, f"SCENARIOS.md sec. 12: expected 26 runs, found {len(table)}"
    return table


@pytest.fixture(scope="module")
def masses(spec) -> dict[str, dict]:
    rows = _rows(_section(spec, "## 8. Mass properties", "## 9."))
    out = {}
    for r in rows[1:]:
        name = r[0].split()[0].lower()
        inertia_txt = r[3]
        if inertia_txt.startswith("[["):
            inertia = ast.literal_eval(inertia_txt)
        else:
            d = _nums(inertia_txt.split(")")[0])
            inertia = [[d[0], 0, 0], [0, d[1], 0], [0, 0, d[2]]]
        out[name] = {"mass": float(r[1]), "cm": ast.literal_eval(r[2]), "inertia": inertia}
    assert set(out) == {"iss", "cylinder", "sphere"}
    return out


@pytest.fixture(scope="module")
def orbits(spec) -> dict[str, tuple[list[float], list[float]]]:
    rows = _rows(_section(spec, "### 10.1", "Derived here"))
    out = {}
    for r in rows[1:]:
        out[r[0].split('"')[1]] = (ast.literal_eval(r[1]), ast.literal_eval(r[2]))
    assert set(out) == {"typical", "elliptical"}
    return out


@pytest.fixture(scope="module")
def solar(spec) -> dict[str, list[float]]:
    rows = _rows(_section(spec, "## 6. Atmosphere", "* Inputs taken"))
    out = {}
    for r in rows[1:]:
        level = r[0].split()[0]
        out[level] = [float(r[1]), float(r[2]), float(r[3])]
    assert set(out) == {"mean", "min", "max"}
    return out


def test_every_run_row_of_sec_12(run_table, masses, orbits, solar):
    for run, row in run_table.items():
        s = load_scenario(run).settings
        g, d, st = s["gravity"], s["drag"], s["initial_state"]
        checked = []
        # title
        assert s["title"] == row["title (`SET_test/RUN_*/Title`)"], run
        checked.append("title")
        # Earth gravity
        grav = _clean(row["Earth grav"])
        exp_deg = {"spherical": 0, "4x4": 4, "8x8": 8}[grav]
        assert (g["degree"], g["order"]) == (exp_deg, exp_deg), run
        assert g["field"] == "GGM05C" and g["mu_earth_m3ps2"] == 3.986004415e14, run
        checked.append(f"gravity {grav}")
        # gradient, Sun/Moon, GG torque
        assert g["gradient"] == (_clean(row["grad"]) == "on"), run
        sm = _clean(row["Sun/Moon"]) == "on"
        assert g["sun"] == sm and g["moon"] == sm, run
        assert s["gravity_gradient_torque"] == (_clean(row["GG torque"]) == "on"), run
        checked.append(f"grad/SunMoon/GG {row['grad']}/{sm}/{row['GG torque']}")
        # atmosphere level and its numbers
        atm = _clean(row["atmos (solar)"])
        level = "min" if "min" in atm else "max" if "max" in atm else "mean"
        a = s["atmosphere"]
        got = [a["f107_sfu"], a["f107_avg_sfu"], a["ap"]]
        assert a["model"] == "met2" and a["solar_activity"] == level, run
        assert got == solar[level], run
        if "(" in atm and _nums(atm.split("(")[1]):  # the row repeats the numbers
            assert got == _nums(atm.split("(")[1]), run
        checked.append(f"solar {level} {got}")
        # drag
        drag = _clean(row["drag"])
        if drag == "off":
            assert not d["enabled"], run
        else:
            assert d["enabled"], run
            cd_a = _nums(drag.split("Cd")[1])
            assert [d["cd"], d["area_m2"]] == cd_a[:2], run
            if "constant" in drag:
                rho = _nums(drag.split("=")[1])[0]
                assert d["density"] == "constant" and d["constant_density_kgpm3"] == rho, run
            else:
                assert d["density"] == "atmosphere" and d["constant_density_kgpm3"] is None
        assert d["wind_omega_radps"] == 7.292115146706388e-5
        checked.append(f"drag {drag}")
        # mass (sec. 8 numbers)
        mname = _clean(row["mass"]).lower()
        m = s["mass"]
        assert m["config"] == mname, run
        assert m["mass_kg"] == masses[mname]["mass"], run
        assert m["cm_struct_m"] == masses[mname]["cm"], run
        assert m["inertia_body_kgm2"] == masses[mname]["inertia"], run
        assert m["t_struct_to_body"] == [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
        checked.append(f"mass {mname} {m['mass_kg']}")
        # orbit (sec. 10.1 vectors)
        oname = _clean(row["orbit"])
        assert st["orbit"] == oname, run
        assert (st["r_j2000_m"], st["v_j2000_mps"]) == (
            list(orbits[oname][0]),
            list(orbits[oname][1]),
        )
        checked.append(f"orbit {oname}")
        # attitude and rate
        att = _clean(row["initial attitude / rate"])
        br = _brackets(att)
        if att.startswith("RPY"):
            seq, angles = "roll_pitch_yaw", br[0]
        elif att.startswith("YPR"):
            seq, angles = "yaw_pitch_roll", br[0]
        else:  # "default"
            seq, angles = "yaw_pitch_roll", [0.0, -11.6, 0.0]
        assert st["attitude_reference"] == "lvlh", run
        assert st["attitude_sequence"] == seq and st["attitude_angles_deg"] == angles, run
        if "inertial rate" in att:
            rate_ref, rate = "j2000", br[-1]
        elif "rate rel. LVLH" in att:
            rate_ref, rate = "lvlh", br[-1]
        else:  # LVLH rate
            rate_ref, rate = "lvlh", [0.0, 0.0, 0.0]
        assert st["rate_reference"] == rate_ref and st["rate_body_degps"] == rate, run
        checked.append(f"attitude {seq} {angles} rate {rate_ref} {rate}")
        # forces / torques
        ft = _clean(row["forces / torques"])
        if ft == "none":
            assert s["wrenches"] == [], run
        else:
            t_on, t_off = _nums(ft.rsplit(",", 1)[1].replace("-", " "))
            force = [0.0, 0.0, 0.0]
            torque = [0.0, 0.0, 0.0]
            for part in ft.split(" and "):
                vec = _brackets(part)[0]
                if part.strip().startswith("F"):
                    force = vec
                else:
                    torque = vec
            tot_f = [sum(w["force_struct_n"][i] for w in s["wrenches"]) for i in range(3)]
            tot_t = [sum(w["torque_struct_nm"][i] for w in s["wrenches"]) for i in range(3)]
            assert tot_f == force and tot_t == torque, run
            for w in s["wrenches"]:
                assert (w["t_on_s"], w["t_off_s"]) == (t_on, t_off), run
        checked.append(f"wrenches {ft}")
        # duration / log
        dl = _clean(row["duration / log"])
        dur, dt = _nums(dl)[:2]
        assert (s["logging"]["duration_s"], s["logging"]["log_interval_s"]) == (dur, dt), run
        assert s["logging"]["euler_sequences"] == {
            "lvlh": "pitch_yaw_roll",
            "j2000": "roll_pitch_yaw",
        }
        checked.append(f"duration {dur} / {dt}")
        # models implied by the row
        req = set(load_scenario(run).required_models())
        assert ("spherical_harmonics" in req) == (exp_deg > 0), run
        assert ("third_body" in req) == sm and ("ephemeris_de405" in req) == sm, run
        assert ("drag" in req) == (drag != "off"), run
        assert ("wrenches" in req) == (ft != "none"), run
        assert ("gravity_gradient_torque" in req) == s["gravity_gradient_torque"], run
        print(f"{run}: ok: " + "; ".join(checked))


def test_forces_table_of_sec_9_and_the_6c_validation_variant(spec):
    rows = _rows(_section(spec, "## 9. Forces and torques", "With the 1000 kg"))
    by_run = {r[0]: r for r in rows[1:]}
    six_c = by_run["6C"]
    assert "1093.0" in six_c[4] and "1048.0" in six_c[4]
    w = load_scenario("RUN_6C").settings["wrenches"]
    wv = load_scenario("RUN_6C_VAL").settings["wrenches"]
    print("RUN_6C", w, "\nRUN_6C_VAL", wv)
    assert [(x["t_on_s"], x["t_off_s"]) for x in w] == [(1000.0, 1093.0)]
    assert [(x["t_on_s"], x["t_off_s"]) for x in wv] == [(1000.0, 1048.0)]
    assert w[0]["force_struct_n"] == wv[0]["force_struct_n"] == _brackets(six_c[1])[0]
    val_notes = " ".join(load_scenario("RUN_6C_VAL").settings["notes"])
    assert "validation" in val_notes and "1048" in val_notes
    # apart from the burn window, RUN_6C_VAL is RUN_6C
    a, b = load_scenario("RUN_6C").settings, load_scenario("RUN_6C_VAL").settings
    for k in ("gravity", "atmosphere", "drag", "mass", "initial_state", "logging", "rotation"):
        assert a[k] == b[k], k
    # delta-v of the burns with the 1000 kg cylinder (sec. 9: 2697 m/s, 3187.2 m/s)
    for sid, dv in (("RUN_6C", 2697.0), ("RUN_6D", 3187.2)):
        s = load_scenario(sid).settings
        x = s["wrenches"][0]
        got = (
            max(abs(f) for f in x["force_struct_n"])
            * (x["t_off_s"] - x["t_on_s"])
            / s["mass"]["mass_kg"]
        )
        print(f"{sid}: delta-v {got} m/s (SCENARIOS.md {dv})")
        assert abs(got - dv) < 0.05


def test_constants_and_time_of_sec_2_and_4(spec):
    s = load_scenario("RUN_1").settings
    e, g, t = s["earth"], s["gravity"], s["time"]
    sec4 = _section(spec, "## 4. Planetary constants", "## 5.")
    assert "`r_eq` = 6378137.0" in sec4 and e["r_eq_m"] == 6378137.0
    assert "`flat_inv` = 298.257223563" in sec4 and e["flattening_inv"] == 298.257223563
    assert "7.292115146706388e-5" in sec4 and e["omega_radps"] == 7.292115146706388e-5
    assert "1.32712440E+20" in sec4 and g["mu_sun_m3ps2"] == float("1.32712440E+20")
    assert "4.902801076E+12" in sec4 and g["mu_moon_m3ps2"] == float("4.902801076E+12")
    assert "3.986004415E+14" in sec4 and g["mu_earth_m3ps2"] == 3.986004415e14
    assert "6378136.3 m (GGM05C)" in sec4 and g["r_ref_m"] == 6378136.3
    pg = load_scenario("PAPER_10A").settings["gravity"]
    assert (pg["mu_earth_m3ps2"], pg["r_ref_m"]) == (3.98600436e14, 6378137.0)
    sec2 = _section(spec, "## 2. Epoch and time scales", "## 3.")
    assert "2007-11-20 00:00:00.0 UTC" in sec2 and t["epoch_utc"] == "2007-11-20T00:00:00Z"
    assert "| TAI - UTC | **32 s**" in sec2 and "**UT1 = TAI - 32.469 s**" in sec2
    assert "TT = TAI + 32.184 s exactly" in sec2
    assert t["tai_minus_utc_s"] == 32.0 and t["ut1_minus_tai_s"] == -32.469
    assert t["tt_minus_tai_s"] == 32.184 and abs(t["ut1_minus_utc_s"] - (-0.469)) < 1e-12
    assert e["polar_motion_xp_yp_arcsec"] is None
    assert e["rnp_update_interval_s"] == 60.0
    # RUN_1 logs 1 s at 1 s (records at 0 and 1)
    assert (s["logging"]["duration_s"], s["logging"]["n_records"]) == (1.0, 2)
    print("constants, epoch and offsets match SCENARIOS.md sec. 2 and 4:", t, e["omega_radps"])
    # JD(UTC) of the epoch, SCENARIOS.md sec. 2: 2454424.5 (independent: datetime ordinal)
    import datetime as dt

    ep = dt.datetime.fromisoformat(t["epoch_utc"].replace("Z", "+00:00"))
    jd = ep.toordinal() + 1721424.5 + (ep.hour * 3600 + ep.minute * 60 + ep.second) / 86400.0
    print(f"JD(UTC) at t = 0: {jd}")
    assert jd == 2454424.5
