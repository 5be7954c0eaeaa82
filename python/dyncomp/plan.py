"""The test plan a participating team receives (Markdown), rendered from the catalogue.

``render_plan()`` returns the whole document: purpose, epoch and time conventions, frames and
conventions, every setting of every scenario (a table per test case and a section per
scenario), the success criteria, the log format and how to submit a log. Everything comes
from the catalogue's TOML data and from :mod:`dyncomp.logio` (the log schema), so the plan and
the runs cannot drift apart.
"""

from __future__ import annotations

import math
from typing import Any

from dyncomp.catalogue import differences, list_scenarios, load_scenario, test_cases

_SEQ_SHORT = {"yaw_pitch_roll": "YPR", "roll_pitch_yaw": "RPY", "pitch_yaw_roll": "PYR"}


def fmt_num(x: float) -> str:
    """Short, exact-enough text of a number: repr digits, no trailing '.0' noise."""
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int):
        return str(x)
    if x == 0.0:
        return "0"
    big_round = abs(x) >= 1e6 and x == int(x) and int(x) % 1000 == 0
    if big_round or abs(x) >= 1e16 or abs(x) < 1e-3:
        m, e = f"{x:.15e}".split("e")
        m = m.rstrip("0").rstrip(".")
        return f"{m}e{int(e)}"
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def fmt_tol(x: float) -> str:
    """Tolerances as the paper writes them: powers of ten as 1e-3, others plainly."""
    if x > 0:
        e = math.log10(x)
        if abs(e - round(e)) < 1e-12 and (x < 0.01 or x > 100):
            return f"1e{round(e)}"
    return fmt_num(x)


def _vec(v: list[float]) -> str:
    return "[" + ", ".join(fmt_num(x) for x in v) + "]"


def _mat(m: list[list[float]]) -> str:
    return "[" + ", ".join(_vec(r) for r in m) + "]"


def _onoff(b: bool) -> str:
    return "on" if b else "off"


def _gravity_short(g: dict[str, Any]) -> str:
    return "spherical" if g["spherical"] else f"{g['degree']}x{g['order']}"


def _drag_short(d: dict[str, Any]) -> str:
    if not d["enabled"]:
        return "off"
    rho = (
        f"constant rho {fmt_num(d['constant_density_kgpm3'])} kg/m^3"
        if d["density"] == "constant"
        else "model rho"
    )
    return f"on, {rho}, Cd {fmt_num(d['cd'])}, A {fmt_num(d['area_m2'])} m^2"


def _attitude_short(st: dict[str, Any]) -> str:
    seq = _SEQ_SHORT[st["attitude_sequence"]]
    rate = (
        "LVLH rate"
        if st["rate_reference"] == "lvlh" and not any(st["rate_body_degps"])
        else f"rate rel. {st['rate_reference'].upper()} {_vec(st['rate_body_degps'])} deg/s"
    )
    return (
        f"{seq} {_vec(st['attitude_angles_deg'])} deg wrt {st['attitude_reference'].upper()}; "
        f"{rate}"
    )


def _wrench_short(ws: list[dict[str, Any]]) -> str:
    if not ws:
        return "none"
    parts = []
    for w in ws:
        items = []
        if any(w["force_struct_n"]):
            items.append(f"F {_vec(w['force_struct_n'])} N")
        if any(w["torque_struct_nm"]):
            items.append(f"T {_vec(w['torque_struct_nm'])} N m")
        parts.append(f"{' '.join(items)} [{fmt_num(w['t_on_s'])}, {fmt_num(w['t_off_s'])}) s")
    return "; ".join(parts)


def _solar_short(a: dict[str, Any]) -> str:
    return (
        f"{a['model'].upper()} {a['solar_activity']} "
        f"({fmt_num(a['f107_sfu'])}/{fmt_num(a['f107_avg_sfu'])}/Ap {fmt_num(a['ap'])})"
    )


def _case_table(ids: list[str]) -> list[str]:
    head = (
        "| scenario | Earth gravity (field) | grad | Sun/Moon | GG torque | atmosphere "
        "(F10.7/avg/Ap) | drag | mass | orbit | initial attitude / rate | forces / torques "
        "(structural) | duration / log |"
    )
    lines = [head, "|" + "---|" * 12]
    for sid in ids:
        s = load_scenario(sid).settings
        g = s["gravity"]
        lines.append(
            "| "
            + " | ".join(
                [
                    sid,
                    f"{_gravity_short(g)} ({g['field']})",
                    _onoff(g["gradient"]),
                    _onoff(g["sun"] or g["moon"]),
                    _onoff(s["gravity_gradient_torque"]),
                    _solar_short(s["atmosphere"]),
                    _drag_short(s["drag"]),
                    s["mass"]["config"],
                    s["initial_state"]["orbit"],
                    _attitude_short(s["initial_state"]),
                    _wrench_short(s["wrenches"]),
                    f"{fmt_num(s['logging']['duration_s'])} s / "
                    f"{fmt_num(s['logging']['log_interval_s'])} s",
                ]
            )
            + " |"
        )
    return lines


def _criteria_lines(tc_id: str, tc: dict[str, Any], ids: list[str]) -> list[str]:
    lines = [
        "| test case | scenarios | compared quantity | tolerance | note |",
        "|---|---|---|---|---|",
    ]
    for c in tc["criteria"]:
        unit = "" if c["unit"] in ("-", "relative") else f" {c['unit']}"
        tol = fmt_tol(c["tolerance"]) + unit
        if c["unit"] == "relative":
            tol = f"relative {fmt_tol(c['tolerance'])}"
        q = c["quantity"]
        if c.get("sequence"):
            q += f" ({_SEQ_SHORT[c['sequence']]})"
        lines.append(f"| {tc_id} | {', '.join(ids)} | {q} | {tol} | {c.get('note', '')} |")
    return lines


def _scenario_section(sid: str) -> list[str]:
    sc = load_scenario(sid)
    s = sc.settings
    g, e, t, a, d = s["gravity"], s["earth"], s["time"], s["atmosphere"], s["drag"]
    m, st, lg = s["mass"], s["initial_state"], s["logging"]
    out = [
        f"### {sid}: {s['title']}",
        "",
        f"* Test case: {s['test_case']} ({s['test_case_title']}, paper sec. {s['paper_section']})",
        f"* Source: {s['source']}",
        f"* Definition hash (sha256 of the canonical resolved settings): `{sc.sha256()}`",
        f"* Models required: {', '.join(sc.required_models())}"
        + (
            f"; computed and logged only (no effect on the dynamics): "
            f"{', '.join(sc.logged_only_models())}"
            if sc.logged_only_models()
            else ""
        ),
        f"* Epoch {t['epoch_utc']}; TAI-UTC {fmt_num(t['tai_minus_utc_s'])} s; UT1-TAI "
        f"{fmt_num(t['ut1_minus_tai_s'])} s (UT1-UTC {fmt_num(t['ut1_minus_utc_s'])} s); TT-TAI "
        f"{fmt_num(t['tt_minus_tai_s'])} s",
        f"* Earth: r_eq {fmt_num(e['r_eq_m'])} m, 1/f {fmt_num(e['flattening_inv'])}, omega "
        f"{fmt_num(e['omega_radps'])} rad/s; polar motion "
        + (
            "none"
            if e["polar_motion_xp_yp_arcsec"] is None
            else f"{_vec(e['polar_motion_xp_yp_arcsec'])} arcsec"
        )
        + f"; RNP {e['rnp_model']}, full update every {fmt_num(e['rnp_update_interval_s'])} s",
        f"* Gravity: field {g['field']} (mu {fmt_num(g['mu_earth_m3ps2'])} m^3/s^2, R "
        f"{fmt_num(g['r_ref_m'])} m, {g['tide_system']}), "
        + (
            "point mass (spherical)"
            if g["spherical"]
            else f"degree {g['degree']} order {g['order']}"
        )
        + f"; gravity-gradient matrix {_onoff(g['gradient'])}; Sun {_onoff(g['sun'])}, Moon "
        f"{_onoff(g['moon'])} (mu {fmt_num(g['mu_sun_m3ps2'])}, {fmt_num(g['mu_moon_m3ps2'])} "
        f"m^3/s^2)" + (f", ephemeris {g['ephemeris']}" if g["ephemeris"] else ""),
        f"* Atmosphere: {a['model']} {a['solar_activity']}: F10.7 {fmt_num(a['f107_sfu'])}, "
        f"F10.7 average {fmt_num(a['f107_avg_sfu'])}, Ap {fmt_num(a['ap'])}",
        f"* Drag: {_drag_short(d)}; wind: {d['wind']}, scale {fmt_num(d['wind_scale'])} "
        f"({fmt_num(d['wind_omega_radps'])} rad/s)",
        f"* Mass '{m['config']}': {fmt_num(m['mass_kg'])} kg, CM (structural) "
        f"{_vec(m['cm_struct_m'])} m, inertia about CM (body axes) {_mat(m['inertia_body_kgm2'])} "
        f"kg m^2, structure-to-body {_mat(m['t_struct_to_body'])}",
        f"* Initial state '{st['orbit']}' ({st['orbit_derivation']}): r_J2000 "
        f"{_vec(st['r_j2000_m'])} m, v_J2000 {_vec(st['v_j2000_mps'])} m/s",
        f"* Initial attitude '{st['attitude']}': {st['attitude_sequence']} "
        f"{_vec(st['attitude_angles_deg'])} deg w.r.t. {st['attitude_reference'].upper()}; body "
        f"rate relative to {st['rate_reference'].upper()} {_vec(st['rate_body_degps'])} deg/s "
        "(body axes)",
        f"* Rotational propagation: {_onoff(s['rotation'])}; gravity-gradient torque: "
        f"{_onoff(s['gravity_gradient_torque'])}",
        f"* Forces/torques (structural frame, active on [t_on, t_off)): {_wrench_short(s['wrenches'])}",
        f"* Duration {fmt_num(lg['duration_s'])} s, log every {fmt_num(lg['log_interval_s'])} s "
        f"({lg['n_records']} records); logged Euler sequences: LVLH {lg['euler_sequences']['lvlh']}, "
        f"J2000 {lg['euler_sequences']['j2000']}",
    ]
    if s["differences"]:
        out += ["", "Paper vs JEOD differences that apply:", ""]
        out += [f"* {x['key']}: {x['text']}" for x in s["differences"]]
    if s["notes"]:
        out += ["", "Notes:", ""]
        out += [f"* {n}" for n in s["notes"]]
    out.append("")
    return out


def _log_format() -> list[str]:
    from dyncomp import logio

    out = [
        "One table per federate run, Parquet (metadata as JSON under the key `dyncomp` of the "
        "file's key-value metadata) or CSV with the metadata in a sidecar `<name>.meta.json`. "
        "SI units are part of every column name; rows sorted by `t_s`, strictly increasing. A "
        "federate may omit columns it does not produce: that criterion is then reported as "
        "'not comparable', never as passed. Extra columns must start with "
        f"`{logio.EXTRA_PREFIX}`.",
        "",
        f"Metadata (schema version {logio.SCHEMA_VERSION}), required: "
        + ", ".join(f"`{k}`" for k in logio.REQUIRED_META)
        + "; optional: "
        + ", ".join(f"`{k}`" for k in logio.OPTIONAL_META)
        + ". `constants` (and `constants_end`, the values at the end of the run) holds "
        + ", ".join(f"`{k}`" for k in logio.CONSTANT_KEYS)
        + ". `euler_sequences` names the sequences of the logged Euler angles, e.g. "
        '`{"lvlh": "pitch_yaw_roll", "j2000": "roll_pitch_yaw"}`; `epoch_utc` is ISO 8601 with Z.',
        "",
        "| group (paper Appendix A) | columns | unit | frame / convention |",
        "|---|---|---|---|",
    ]
    for group, names, unit, frame in logio.SCHEMA_GROUPS:
        out.append(f"| {group} | {', '.join(f'`{n}`' for n in names)} | {unit} | {frame} |")
    return out


def render_plan() -> str:
    """The complete test plan (Markdown)."""
    scen = list_scenarios()
    tcs = test_cases()
    diffs = differences()
    by_case: dict[str, list[str]] = {}
    for info in scen:
        by_case.setdefault(info.test_case, []).append(info.id)
    s0 = load_scenario("RUN_2").settings
    t0 = s0["time"]

    L: list[str] = [
        "# Dynamics comparison test plan",
        "",
        "Generated by `dyncomp plan` from the dyncomp scenario catalogue. It implements NASA JSC's "
        "process for comparing the dynamics of distributed space simulations (Crues, Jackson, "
        "Morris: *A Process for Comparing Dynamics of Distributed Space Systems Simulations*) "
        "with the run settings of JEOD's `verif/SIM_dyncomp`.",
        "",
        "## 1. Purpose",
        "",
        "Each participating federate propagates the same vehicle from the same initial conditions "
        "with the same models, in a sequence of test cases of increasing complexity (Earth "
        "constants, Earth orientation and Kepler propagation, gravity field, ephemeris, "
        "atmosphere, external forces, combined translation, torque-free and torque-driven "
        "rotation, gravity-gradient torque, integrated 6-DOF). Its logs are compared with those "
        "of the other federates and of the dyncomp reference federate; each test case has "
        "success criteria (section 6). The order lets differences be traced to a single model.",
        "",
        "Scenario ids `RUN_*` reproduce JEOD 5.x SIM_dyncomp as built (Earth gravity GGM05C, "
        "whose constants JEOD's logged rows show); `RUN_6C_VAL` is JEOD's validation variant of "
        "RUN_6C (48 s burn); `PAPER_10A` is the paper's sec. 5 gravity-gradient example and "
        "`FULL` the paper's integrated 6-DOF test (both with GEM-T1, as the paper).",
        "",
        "## 2. Epoch and time conventions",
        "",
        f"* Epoch (t = 0): {t0['epoch_utc']} (UTC) in every scenario.",
        f"* TAI - UTC = {fmt_num(t0['tai_minus_utc_s'])} s, constant; UT1 = TAI "
        f"{fmt_num(t0['ut1_minus_tai_s'])} s (UT1 - UTC = {fmt_num(t0['ut1_minus_utc_s'])} s), "
        f"constant; TT = TAI + {fmt_num(t0['tt_minus_tai_s'])} s. These are the JEOD overrides, "
        "not the real 2007 values: use them, not IERS data. No polar motion.",
        "* Simulation time `t_s` is seconds since the epoch on a uniform (TAI) clock; log rows "
        "at 0, dt, 2 dt, ... up to and including the duration.",
        "* The DE405 ephemeris is evaluated with TT as its time argument (no TDB). GMST is the "
        "IAU-1982 formula in UT1.",
        "* Scheduled forces/torques act on the half-open window [t_on, t_off).",
        "",
        "## 3. Frames and conventions",
        "",
        "* J2000: Earth-centred, mean equator and equinox of J2000.0 (the integration frame).",
        "* Earth orientation (RNP, IAU-76/FK5): P = R3(-z) R2(theta) R3(-zeta) (IAU-1976 "
        "precession), N = R1(-eps) R3(-dpsi) R1(eps_bar) (IAU-1980 nutation, 106 terms), "
        "R = R3(GAST) with GAST = GMST + dpsi cos(eps) (classical equation of the equinoxes). "
        "T_J2000->ECEF = R N P. P, N and the equation of the equinoxes are updated every "
        f"{fmt_num(s0['earth']['rnp_update_interval_s'])} s in JEOD, GAST at every derivative "
        "evaluation; dyncomp's reference computes all of it exactly at every evaluation (its "
        "parity mode follows JEOD's schedule); either meets the criteria. No frame bias: J2000 "
        "is not EME2000-of-GCRF, and the equation of the equinoxes has no IERS 1996 "
        "complementary terms (section 10). Logged matrices are the conventional ones (JEOD logs P, N, R transposed).",
        "* Rotation matrices R1, R2, R3 are passive (frame) rotations, e.g. R1(a) = "
        "[[1,0,0],[0,c,s],[0,-s,c]].",
        "* LVLH: z = -r/|r| (nadir), y = -h/|h| (negative orbit normal), x = y x z; its "
        "angular velocity w.r.t. inertial in LVLH axes is [0, -|h|/r^2, 0].",
        "* Euler angles: stored in the order of the sequence; parent->body matrix T = "
        "M3(a3) M2(a2) M1(a1) of passive rotations about the sequence's axes: yaw_pitch_roll = "
        "Z-Y-X, roll_pitch_yaw = X-Y-Z, pitch_yaw_roll = Y-Z-X. Logged: LVLH->body in "
        "pitch_yaw_roll, J2000->body in roll_pitch_yaw (JEOD).",
        "* Quaternion: scalar first, left transformation (JEOD): a body frame obtained by "
        "rotating J2000 by angle theta about unit axis u has q = [cos(theta/2), -sin(theta/2) u]; "
        "T_J2000->body maps J2000 components to body components (v_body = T v_J2000).",
        "* Initial body rate is relative to the named frame (LVLH or J2000), in body axes: "
        "'LVLH rate' means the body initially rotates with LVLH.",
        "* Structural vs body frame: structure-to-body is the identity for all three mass "
        "configurations; forces act through the centre of mass, torques about it.",
        "* Drag: F = -1/2 rho |v_rel|^2 Cd A v_rel/|v_rel|, v_rel = v_J2000 - omega z x r (the "
        "atmosphere co-rotates about the J2000 Z axis at the Earth rate).",
        "",
        "## 4. Test cases and their scenarios",
        "",
    ]
    for tc_id, tc in tcs.items():
        ids = by_case.get(tc_id, [])
        L += [
            f"### {tc_id}: {tc['title']} (paper sec. {tc['paper_section']})",
            "",
            f"Purpose: {tc['purpose']}.",
            "",
        ]
        L += _case_table(ids)
        L += ["", "Success criteria:", ""]
        L += _criteria_lines(tc_id, tc, ids)
        L.append("")
    L += ["## 5. Every setting of every scenario", ""]
    for info in scen:
        L += _scenario_section(info.id)
    L += [
        "## 6. Success criteria",
        "",
        "'At any point along the trajectory' means the maximum over all common log times of "
        "the difference between two federates. Positions and velocities: norm of the vector "
        "difference. Attitude per axis: the largest absolute difference of each Euler angle of "
        "the stated sequence (wrapped to +-180 deg); the single rotation angle between the two "
        "attitudes is reported beside it.",
        "",
        "| test case | scenarios | compared quantity | tolerance | note |",
        "|---|---|---|---|---|",
    ]
    for tc_id, tc in tcs.items():
        L += _criteria_lines(tc_id, tc, by_case.get(tc_id, []))[2:]
    L += [
        "",
        "Analytic checks: test case 2 against Keplerian two-body propagation with the scenario's "
        "mu (semi-major axis constant); test case 5 positions equal across 5A-5C (drag off); 6C/"
        "6D ideal end states (inclination 51.6 -> 31.4 deg, speed 7,673 -> 10,800 m/s); 8A "
        "inertial attitude constant, 8B LVLH attitude nearly constant; 9C equals 9A and 9D "
        "equals 9B in rotation; test case 10 libration periods T_orb/sqrt(3k) (pitch) and "
        "T_orb/(2 sqrt(k)) (out of plane), k = (I_t - I_a)/I_t.",
        "",
        "## 7. Paper vs JEOD differences",
        "",
    ]
    L += [f"* {k}: {v}" for k, v in diffs.items()]
    L += ["", "## 8. Log format", ""]
    L += _log_format()
    L += [
        "",
        "## 9. How to submit a log",
        "",
        "1. Run each scenario with exactly the settings of section 5 (or state every deviation "
        "in the metadata `notes`).",
        "2. Write one file per scenario run in the format of section 8, named "
        "`<SCENARIO>.<federate>.parquet` (or `.csv` plus `.meta.json`), with `scenario` set to "
        "the scenario id and, if you can, `scenario_sha256` to the hash of section 5.",
        "3. Check it: `dyncomp validate <your log>` checks the metadata against the catalogue, "
        "the time grid, the consistency of the attitude and Earth-orientation columns and the "
        "values at t = 0 against the reference (section 11), and names the convention trap of "
        "section 10 behind a difference (`dyncomp import` converts JEOD/Trick CSV first).",
        "4. Send the files to the comparison coordinator; the comparison is `dyncomp compare "
        "<your log> <reference log>`, against the criteria of section 6.",
        "",
        "## 10. Conventions guide: the traps, with their measured effect",
        "",
    ]
    from dyncomp.conventions import guide_markdown, t0_reference_markdown

    L += guide_markdown()
    L += ["## 11. Reference values at t = 0", ""]
    L += t0_reference_markdown()
    return "\n".join(L)
