"""Reports never crash on numbers: random findings with finite, infinite and NaN values,
tolerances, times and series (and text with control characters) always render in every
reporter, and the files parse (strict JSON, XML, HTML)."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path
from tempfile import TemporaryDirectory

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dyncomp.report import format_checks, render_terminal, write_html, write_json, write_junit
from dyncomp.results import Comparison, Failure, Finding, ResultSet, Verdict

EDGE = [math.inf, -math.inf, math.nan, 0.0, -0.0, 5.7e306, 1.7976931348623157e308, 5e-324]
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from(EDGE))
maybe = st.one_of(st.none(), numbers)
text = st.one_of(st.text(st.characters(codec="utf-8"), max_size=16), st.just("$\\frac{a}{$ 10%"))


@st.composite
def findings(draw, origin: str) -> Finding:
    n = draw(st.integers(0, 6))
    times = draw(st.lists(numbers, min_size=n, max_size=n))
    series = draw(st.lists(numbers, min_size=n, max_size=n))
    details = {}
    if draw(st.booleans()):
        details["per_axis_series_rad"] = {"roll": series, "pitch": list(reversed(series))}
    traces = {"pitch [deg]": np.asarray(series, float)} if origin == "check" else {}
    return Finding(
        id=draw(st.text(min_size=1, max_size=10)),
        description=draw(text),
        verdict=draw(st.sampled_from(list(Verdict))),
        unit=draw(st.sampled_from(["m", "deg", "rad", "1", "m/s"])),
        value=draw(maybe),
        expected=draw(maybe) if origin == "check" else None,
        tolerance=draw(maybe),
        binding=draw(st.booleans()),
        origin=origin,
        t_of_max_s=draw(maybe),
        reason=draw(text),
        scenarios=("RUN_8A",) if origin == "check" else (),
        federate="reference" if origin == "check" else "",
        details=details,
        times_s=np.asarray(times, float),
        series=np.asarray(series, float),
        traces=traces,
    )


@st.composite
def result_sets(draw) -> ResultSet:
    comps = [
        Comparison(
            "RUN_8A",
            "TC8",
            draw(text),
            "dyncomp-reference",
            draw(st.sampled_from(["jeod", "jeod state+RNP", "dyncomp-reference-parity"])),
            {"method": "exact", "n_common": draw(st.integers(0, 481))},
            draw(st.lists(findings("criterion"), max_size=3)),
            notes=draw(st.lists(text, max_size=2)),
            peer=draw(st.booleans()),
        )
        for _ in range(draw(st.integers(1, 2)))
    ]
    return ResultSet(
        comps,
        checks=draw(st.lists(findings("check"), max_size=2)),
        not_run=draw(st.lists(st.tuples(st.just("RUN_3A"), text), max_size=1)),
        failures=draw(
            st.lists(st.builds(Failure, st.just("import"), text, text, st.sampled_from([2, 3])))
        ),
        title="property test",
    )


class _Html(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.imgs = 0

    def handle_starttag(self, tag, attrs):
        self.imgs += tag == "img"


def _strict(text: str):
    def refuse(tok):
        raise ValueError(f"non-JSON number token {tok}")

    return json.loads(text, parse_constant=refuse)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(result_sets())
def test_random_findings_render_in_every_reporter(rs: ResultSet):
    assert render_terminal(rs) and format_checks(rs)
    with TemporaryDirectory() as tmp:
        d = Path(tmp)
        write_json(rs, d / "r.json")
        write_junit(rs, d / "r.xml")
        write_html(rs, d / "r.html")
        doc = _strict((d / "r.json").read_text(encoding="utf-8"))
        back = ResultSet.from_dict(doc)
        assert back.to_dict() == doc
        assert doc["exit_code"] == rs.exit_code()
        ET.parse(d / "r.xml")
        page = (d / "r.html").read_text(encoding="utf-8")
    parser = _Html()
    parser.feed(page)
    plotted = sum(f.times_s.size > 0 for c in rs.comparisons for f in c.findings)
    assert "could not be drawn" not in page
    assert parser.imgs >= plotted


def test_inf_and_nan_are_shown_as_such(tmp_path: Path):
    """inf and nan appear as words in the terminal, JSON, JUnit and HTML reports."""
    f = Finding(
        "pos_j2000",
        "position",
        Verdict.FAIL,
        "m",
        value=math.inf,
        tolerance=0.1,
        t_of_max_s=60.0,
        reason="the difference overflows (inf) on 1 row(s), first at t = 60 s",
        times_s=np.array([0.0, 60.0, 120.0]),
        series=np.array([0.0, math.inf, math.nan]),
    )
    rs = ResultSet([Comparison("RUN_3B", "TC3", "t", "a", "b", {}, [f])])
    term = render_terminal(rs)
    print(term)
    assert "inf m" in term and "FAIL" in term
    write_json(rs, tmp_path / "r.json")
    write_junit(rs, tmp_path / "r.xml")
    write_html(rs, tmp_path / "r.html")
    doc = _strict((tmp_path / "r.json").read_text())
    c = doc["scenarios"]["RUN_3B"][0]["criteria"][0]
    assert (c["value"], c["margin"], c["series"]) == ("inf", 0.0, [0.0, "inf", "nan"])
    fail = ET.parse(tmp_path / "r.xml").getroot().find(".//failure")
    assert fail is not None and "max inf m" in fail.get("message")
    page = (tmp_path / "r.html").read_text()
    assert "<td>inf m</td>" in page and "max inf m at t = 60 s" in page
    assert page.count("<img") == 1
