"""Today's numbers, frozen: every catalogue scenario on both reference federates (fast gauss_jackson and
JEOD-parity RK4), column by column bit for bit against ``tests/baseline/baseline.json``
(``scripts/make_baseline.py``), and the suite's verdicts and figures against its summary.

A column that is not bit-identical fails unless it is of a kind the redesign issue bounds
(position <= 1e-9 m, velocity <= 1e-12 m/s, quaternion and matrix elements <= 1e-14, density
<= 1e-15 relative) and its difference is within the bound; the failure message names the column,
its max difference and the bound. The max difference is exact when ``DYNCOMP_BASELINE_LOGS``
points at the logs kept by ``make_baseline.py --logs DIR``; otherwise it is the larger of the
changes of the column's max |x| and last value (a lower bound of the max difference), reported
as such.
"""

from __future__ import annotations

import importlib.util
import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("make_baseline", REPO / "scripts/make_baseline.py")
make_baseline = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_baseline)

pytestmark = pytest.mark.slow

#: (pattern of column names, bound, relative?) from the redesign issue (#9, section 0)
BOUNDS = [
    (re.compile(r"^(r_\w+_m|alt_geodetic_m|sma_m)$"), 1e-9, False),
    (re.compile(r"^v_\w+_mps$"), 1e-12, False),
    (
        re.compile(r"^(q_j2000_body_[sxyz]|(T_j2000_body|T_j2000_to_ecef|P|N|R)_[0-2][0-2])$"),
        1e-14,
        False,
    ),
    (re.compile(r"^rho_kgpm3$"), 1e-15, True),
]


def bound_of(column: str) -> tuple[float, bool] | None:
    for pat, b, rel in BOUNDS:
        if pat.match(column):
            return b, rel
    return None


@pytest.fixture(scope="module")
def rerun(tmp_path_factory) -> dict:
    baseline = json.loads(make_baseline.BASELINE.read_text())
    out = tmp_path_factory.mktemp("suite")
    make_baseline.run(out)
    return {"baseline": baseline, "now": make_baseline.collect(out), "out": out}


def _old_column(scenario: str, federate: str, column: str) -> np.ndarray | None:
    logs = os.environ.get("DYNCOMP_BASELINE_LOGS")
    if not logs:
        return None
    from dyncomp.logio import read_log

    return read_log(Path(logs) / "logs" / f"{scenario}.{federate}.parquet").columns[column]


def _difference(scenario, federate, column, old, new_log_dir, rel) -> tuple[float, bool]:
    """(max difference, exact?) of a column that changed."""
    from dyncomp.logio import read_log

    a = _old_column(scenario, federate, column)
    b = read_log(new_log_dir / "logs" / f"{scenario}.{federate}.parquet").columns[column]
    if a is not None:
        d = np.abs(b - a)
        if rel:
            d = d / np.maximum(np.abs(a), np.finfo(float).tiny)
        return float(np.nanmax(d)), True
    _, max_abs, last = old
    bm = float(np.nanmax(np.abs(b)))
    lower = max(
        abs(bm - max_abs) if max_abs is not None else math.inf,
        abs(b[-1] - last) if last is not None else math.inf,
    )
    if rel:
        lower /= max(abs(max_abs or 0.0), np.finfo(float).tiny)
    return lower, False


def test_every_column_bit_identical_or_within_its_bound(rerun):
    base, now = rerun["baseline"]["columns"], rerun["now"]["columns"]
    assert sorted(now) == sorted(base), "the set of scenarios changed"
    identical = total = 0
    problems: list[str] = []
    explained: list[str] = []
    for sc in sorted(base):
        for fed, cols in base[sc].items():
            got = now[sc].get(fed)
            assert got is not None, f"{sc} {fed}: no log"
            assert got["rows"] == cols["rows"], (
                f"{sc} {fed}: {got['rows']} rows, was {cols['rows']}"
            )
            names_old = [c for c in cols if c != "rows"]
            names_new = [c for c in got if c != "rows"]
            if names_new != names_old:
                problems.append(
                    f"{sc} {fed}: columns changed: missing {sorted(set(names_old) - set(names_new))},"
                    f" new {sorted(set(names_new) - set(names_old))}"
                )
            for c in names_old:
                if c not in got:
                    continue
                total += 1
                if got[c][0] == cols[c][0]:
                    identical += 1
                    continue
                b = bound_of(c)
                diff, exact = _difference(sc, fed, c, cols[c], rerun["out"], bool(b and b[1]))
                what = "max difference" if exact else "max difference >="
                line = f"{sc} {fed} {c}: {what} {diff:.3e}" + (
                    f" ({'relative ' if b[1] else ''}bound {b[0]:.0e})" if b else " (no bound)"
                )
                if b is not None and diff <= b[0]:
                    explained.append(line)
                else:
                    problems.append(line)
    print(f"\nbaseline: {identical} of {total} columns bit-identical")
    for line in explained:
        print("  within bound:", line)
    assert not problems, "columns differ from the baseline:\n" + "\n".join(problems)


def _same_figure(a, b) -> bool:
    if a == b:
        return True
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return abs(a - b) <= 1e-9 * max(abs(a), abs(b), 1.0)
    return False


def test_suite_verdicts_and_figures_unchanged(rerun):
    base, now = rerun["baseline"]["summary"], rerun["now"]["summary"]
    assert now["passed"] == base["passed"]
    key = lambda c: (c["scenario"], c["a"], c["b"])  # noqa: E731
    old = {key(c): c for c in base["comparisons"]}
    new = {key(c): c for c in now["comparisons"]}
    assert sorted(new) == sorted(old), "the set of comparisons changed"
    diffs, exact, n = [], 0, 0
    for k, c in old.items():
        d = new[k]
        if d["status"] != c["status"]:
            diffs.append(f"{k}: verdict {d['status']}, was {c['status']}")
        for cid, cr in c["criteria"].items():
            n += 1
            dr = d["criteria"].get(cid)
            if (
                dr is None
                or dr["status"] != cr["status"]
                or not _same_figure(dr["value"], cr["value"])
            ):
                diffs.append(f"{k} {cid}: {dr}, was {cr}")
            exact += dr is not None and dr["value"] == cr["value"]
    checks_old = [(c["id"], c["federate"], c["status"]) for c in base["analytic_checks"]]
    checks_new = [(c["id"], c["federate"], c["status"]) for c in now["analytic_checks"]]
    if checks_new != checks_old:
        diffs.append(f"analytic check verdicts changed: {checks_new} vs {checks_old}")
    for co, cn in zip(base["analytic_checks"], now["analytic_checks"], strict=False):
        n += 1
        if not _same_figure(co["value"], cn["value"]):
            diffs.append(
                f"check {co['id']} {co['federate']}: value {cn['value']}, was {co['value']}"
            )
        exact += co["value"] == cn["value"]
    print(f"\nsuite summary: {exact} of {n} figures identical, {len(diffs)} differences")
    assert not diffs, "\n".join(diffs)
