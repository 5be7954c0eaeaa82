"""The JUnit XML report of a :class:`~dyncomp.results.ResultSet`: one testsuite per
comparison (a testcase per criterion), one for the analytic checks, one for the scenarios not
run and the parts that failed."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

from dyncomp.logio import atomic_write_bytes
from dyncomp.report.details import cause_lines, rnp_text
from dyncomp.report.terminal import g
from dyncomp.results import Comparison, ResultSet, Verdict, federate_of, format_number

#: characters XML 1.0 cannot hold (a reason may quote a file's bytes)
_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def x(text: object) -> str:
    """Text made safe for XML 1.0 (characters it cannot hold become U+FFFD)."""
    return _NOT_XML.sub("\ufffd", str(text))


def _suite(
    root: ET.Element, name: str, *, tests: int, failures: int, errors: int, skipped: int
) -> ET.Element:
    return ET.SubElement(
        root,
        "testsuite",
        name=x(name),
        tests=str(tests),
        failures=str(failures),
        errors=str(errors),
        skipped=str(skipped),
    )


def _case(suite: ET.Element, classname: str, name: str) -> ET.Element:
    return ET.SubElement(suite, "testcase", classname=x(classname), name=x(name))


def _failure(tc: ET.Element, description: str, msg: str) -> None:
    """A tolerance <failure>: `msg` as its message, with `description` as text."""
    ET.SubElement(tc, "failure", message=x(msg), type="tolerance").text = x(f"{description}: {msg}")


def _comparison(root: ET.Element, r: Comparison) -> None:
    fails = sum(c.verdict == Verdict.FAIL for c in r.findings)
    skips = sum(c.verdict in (Verdict.NOT_COMPARABLE, Verdict.INFO) for c in r.findings)
    errs = sum(c.verdict == Verdict.NOT_COMPARABLE and c.binding for c in r.findings)
    suite = _suite(
        root,
        f"{r.scenario} [{r.criteria_set}] {r.label_a} vs {r.label_b}",
        tests=len(r.findings),
        failures=fails,
        errors=errs,
        skipped=skips - errs,
    )
    pair = f"{federate_of(r.label_a)} vs {federate_of(r.label_b)}"
    causes = "\n".join(cause_lines(r))
    for c in r.findings:
        tc = _case(suite, f"{r.scenario}.{r.criteria_set}.{pair}", c.id)
        msg = (
            f"max {format_number(c.value)} {c.unit} at t = {g(c.t_of_max_s)} s; tolerance "
            f"{g(c.tolerance)} {c.unit}; margin {format_number(c.margin)}"
        )
        if rnp_text(c):
            msg += f"; by matrix: {rnp_text(c)}"
        if c.reason and c.verdict != Verdict.NOT_COMPARABLE:
            msg += f"; {c.reason}"
        if c.verdict == Verdict.FAIL:
            _failure(tc, c.description, msg)
            if causes:
                tc[-1].text = (tc[-1].text or "") + "\n" + x(causes)
        elif c.verdict == Verdict.NOT_COMPARABLE and c.binding:
            ET.SubElement(
                tc, "error", message=x(f"not comparable: {c.reason}"), type="NC"
            ).text = x(
                f"{c.description}: not comparable ({c.reason}); the comparison is incomplete"
            )
        elif c.verdict == Verdict.NOT_COMPARABLE:
            ET.SubElement(tc, "skipped", message=x(f"not comparable (info): {c.reason}"))
        elif c.verdict == Verdict.INFO:
            ET.SubElement(tc, "skipped", message=x(f"informational: {msg}"))
        ET.SubElement(tc, "system-out").text = x(msg)


def _checks(root: ET.Element, rs: ResultSet) -> None:
    checks = rs.checks or []
    suite = _suite(
        root,
        "analytic checks",
        tests=len(checks),
        failures=sum(c.verdict == Verdict.FAIL for c in checks),
        errors=0,
        skipped=sum(c.verdict == Verdict.INFO for c in checks),
    )
    for c in checks:
        tc = _case(suite, f"{c.scenario}.{c.federate}", c.id)
        msg = (
            f"value {c.value} {c.unit}; expected {c.expected}; |error| {c.error}; tolerance "
            f"{c.tolerance}"
        )
        if c.verdict == Verdict.FAIL:
            _failure(tc, c.description, msg)
        elif c.verdict == Verdict.INFO:
            ET.SubElement(tc, "skipped", message=x(f"informational: {msg}"))
        ET.SubElement(tc, "system-out").text = x(f"{c.description}: {msg}")


def _problems(root: ET.Element, rs: ResultSet) -> None:
    """The scenarios not run and the failed parts, each an <error> testcase."""
    n = len(rs.not_run) + len(rs.failures)
    suite = _suite(root, "not run and failed parts", tests=n, failures=0, errors=n, skipped=0)
    for sid, why in rs.not_run:
        tc = _case(suite, f"{sid}.plan", "not run")
        ET.SubElement(tc, "error", message=x(f"not run: {why}"), type="NOT_RUN").text = x(why)
    for f in rs.failures:
        tc = _case(suite, f"{f.scenario or f.subject}.{f.stage}", f.subject)
        kind = "INPUT" if f.exit_code == 2 else "FAILURE"
        ET.SubElement(tc, "error", message=x(f.line()), type=kind).text = x(f.message)


def write_junit(results: ResultSet | Sequence[Comparison], path: str | Path) -> None:
    """One testsuite per comparison, one testcase per criterion; failures and skipped (not
    comparable / informational) elements carry the numbers (inf, nan written as such); the
    analytic checks, when run, one more testsuite "analytic checks"; the scenarios not run and
    the failed parts a testsuite "not run and failed parts" of errors; atomic."""
    rs = ResultSet.of(results)
    root = ET.Element("testsuites", name="dyncomp")
    for r in rs.comparisons:
        _comparison(root, r)
    if rs.checks:
        _checks(root, rs)
    if rs.not_run or rs.failures:
        _problems(root, rs)
    atomic_write_bytes(path, ET.tostring(root, encoding="utf-8", xml_declaration=True))
