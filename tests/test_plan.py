"""The rendered test plan: every scenario, every criterion of CRITERIA.md (tolerance and
scenarios), the log columns, the conventions; and that it is written atomically."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from dyncomp.catalogue import differences, list_scenarios, load_scenario, write_text_atomic
from dyncomp.plan import render_plan

SPEC_DIR = Path(__file__).resolve().parent / "data" / "spec"


@pytest.fixture(scope="module")
def plan() -> str:
    return render_plan()


def _criteria_md(data: Path) -> list[dict]:
    text = (SPEC_DIR / "CRITERIA.md").read_text()
    rows = []
    tc = scen = None
    for line in text.splitlines():
        if not line.startswith("|") or line.startswith("|---") or "test case" in line:
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0]:
            first = cells[0].split()[0]
            tc = "FULL" if first == "integrated" else f"TC{first}"
            scen = cells[1]
        quantities = [q.strip() for q in cells[2].split(";")]
        tols = [t.strip() for t in cells[3].split(";")]
        if len(tols) == 1 and len(quantities) > 1:
            quantities = [cells[2]]
        for q, t in zip(quantities, tols, strict=True):
            rows.append({"tc": tc, "scenarios": scen, "quantity": q, "tolerance": t})
    assert len(rows) >= 17, f"CRITERIA.md: only {len(rows)} criteria parsed"
    return rows


def _expand(scen: str) -> list[str]:
    out = []
    for part in scen.split(","):
        p = part.strip()
        if p == "full":
            out.append("FULL")
        elif "-" in p:
            a, b = p.split("-")
            num = a[:-1]
            out += [f"RUN_{num}{chr(c)}" for c in range(ord(a[-1]), ord(b[-1]) + 1)]
        else:
            out.append(f"RUN_{p}")
    return out


def _norm(s: str) -> str:
    s = s.replace("→", "->").replace("μ", "mu").lower()
    return re.sub(r"[,]", "", s)


def _first_number(s: str) -> float:
    return float(re.findall(r"\d+(?:\.\d+)?(?:e-?\d+)?", s)[0])


def _unit(s: str) -> str:
    s = s.replace("kg/m³", "kg/m^3").replace("°", " deg")
    for u in ("kg/m^3", "deg", "m"):
        if re.search(rf"(^|\s|\d){re.escape(u)}\b", s) or s.endswith(u):
            return u
    return ""


def test_every_scenario_has_a_section(plan):
    for info in list_scenarios():
        sc = load_scenario(info.id)
        assert f"### {info.id}: {info.title}" in plan, info.id
        assert sc.sha256() in plan, info.id
    print(
        f"plan: {len(plan)} characters, {plan.count(chr(10))} lines, "
        f"{len(list_scenarios())} scenario sections"
    )


def test_every_criterion_of_criteria_md(plan, data):
    sec6 = plan[plan.index("## 6. Success criteria") : plan.index("## 7.")]
    lines = [ln for ln in sec6.splitlines() if ln.startswith("| ")]
    for c in _criteria_md(data):
        tol = _first_number(c["tolerance"])
        unit = _unit(c["tolerance"])
        words = " ".join(_norm(c["quantity"]).split("(")[0].split()[:2])
        seq = re.search(r"\((RPY|PYR)\)", c["quantity"])
        hits = []
        for ln in lines:
            cells = [x.strip() for x in ln.strip().strip("|").split("|")]
            if cells[0] != c["tc"] or words not in _norm(cells[2]):
                continue
            if seq and f"({seq.group(1)})" not in cells[2]:
                continue
            if c["tc"] == "FULL" and "attitude" in words:
                if "(PYR)" not in cells[2]:  # paper 4.11: Euler angles (PYR)
                    continue
            got_tol = _first_number(cells[3])
            got_unit = _unit(cells[3])
            if got_tol == tol and got_unit == unit:
                scen = [s.strip() for s in cells[1].split(",")]
                missing = [s for s in _expand(c["scenarios"]) if s not in scen]
                assert not missing, f"{c}: scenarios {missing} missing in plan row {ln}"
                hits.append(ln)
        print(f"{c['tc']:5s} {c['quantity'][:45]:45s} {c['tolerance']:28s} -> {len(hits)} row(s)")
        assert hits, f"criterion not in the plan: {c}"


def test_conventions_log_format_and_differences(plan):
    from dyncomp import logio

    for name in logio.COLUMNS:
        assert f"`{name}`" in plan, name
    for key in logio.REQUIRED_META:
        assert f"`{key}`" in plan, key
    for k, text in differences().items():
        assert f"* {k}: {text}" in plan, k
    for phrase in (
        "2007-11-20T00:00:00Z",
        "TAI - UTC = 32 s",
        "UT1 = TAI -32.469 s",
        "TT = TAI + 32.184 s",
        "q = [cos(theta/2), -sin(theta/2) u]",
        "z = -r/|r| (nadir), y = -h/|h|",
        "T = M3(a3) M2(a2) M1(a1)",
        "T_J2000->ECEF = R N P",
        "## 9. How to submit a log",
    ):
        assert phrase in plan, phrase
    print(
        f"{len(logio.COLUMNS)} log columns, {len(logio.REQUIRED_META)} metadata keys, "
        f"{len(differences())} differences present"
    )


def test_settings_numbers_in_the_plan(plan):
    # spot-check: RUN_9C's section carries its numbers
    sec = plan[plan.index("### RUN_9C:") : plan.index("### RUN_9D:")]
    for s in (
        "400000 kg",
        "[-3, -1.5, 4] m",
        "[1.02e8, -6.96e6, -5.48e6]",
        "F [10, 0, 0] N",
        "T [10, 0, 0] N m [1000, 2000) s",
        "-4292653.41",
        "-7527.72649",
        "[0, -11.6, 0] deg",
        "rate relative to J2000 [0, 0, 0] deg/s",
    ):
        assert s in sec, s
    print("RUN_9C section:", sec[:300].replace("\n", " | "))


def test_plan_written_atomically(tmp_path, plan):
    out = tmp_path / "plan.md"
    write_text_atomic(out, plan)
    assert out.read_text(encoding="utf-8") == plan
    assert [p.name for p in tmp_path.iterdir()] == ["plan.md"]
    print(f"wrote {out.stat().st_size} bytes")
