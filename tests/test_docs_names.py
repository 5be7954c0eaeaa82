"""Docs name only identifiers that exist: every code-like name quoted in docs/models (a
snake_case, dotted or CamelCase identifier, optionally called `()`), every repository path and
every `dyncomp` subcommand must be found in the code, the data files, pyerfa or the CLI."""

from __future__ import annotations

import re
from pathlib import Path

import erfa

from dyncomp.cli import build_parser

REPO = Path(__file__).resolve().parents[1]
IDENT = re.compile(r"^(?:[A-Za-z_][A-Za-z0-9_]*)(?:(?:\.|::)[A-Za-z_][A-Za-z0-9_]*)*(?:\(\))?$")
SOURCES = ("crates", "python", "tests", "scripts", "benchmarks")
SUFFIXES = {".rs", ".py", ".toml", ".gfc", ".csv", ".txt", ".json", ".pyi"}


def _corpus() -> set[str]:
    words: set[str] = set()
    for top in SOURCES:
        for p in (REPO / top).rglob("*"):
            if p.suffix in SUFFIXES and p.is_file() and "target" not in p.parts:
                words.update(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", p.read_text(errors="replace")))
    return words


def _code_like(s: str) -> bool:
    if not IDENT.match(s):
        return False
    core = s.removesuffix("()")
    return "_" in core or "." in core or "::" in core or bool(re.search(r"[a-z][A-Z]", core))


def test_code_names_in_docs_models_exist():
    words = _corpus()
    subcommands = set(build_parser()._subparsers._group_actions[0].choices)
    missing = []
    n = 0
    for md in sorted((REPO / "docs" / "models").glob("*.md")):
        for span in re.findall(r"`([^`\n]+)`", md.read_text(encoding="utf-8")):
            span = span.strip()
            if span.startswith("dyncomp ") and " " in span:
                n += 1
                if span.split()[1] not in subcommands:
                    missing.append(f"{md.name}: {span} (no such subcommand)")
                continue
            if "/" in span and not span.startswith(("http", "/")) and " " not in span:
                if re.match(r"^[\w./-]+\.\w+$", span) and not span.startswith("."):
                    n += 1
                    if (
                        not (REPO / span).exists()
                        and not any(
                            (REPO / top / span).exists()
                            for top in ("crates", "python", "python/dyncomp/data")
                        )
                        and not list(REPO.glob(f"crates/*/{span}"))
                    ):
                        missing.append(f"{md.name}: {span} (no such file)")
                continue
            if not _code_like(span):
                continue
            n += 1
            parts = re.split(r"\.|::", span.removesuffix("()"))
            if all(p in words or hasattr(erfa, p) for p in parts[-1:]):
                continue
            missing.append(f"{md.name}: {span}")
    print(f"{n} names checked, {len(missing)} missing")
    for m in missing:
        print("  ", m)
    assert missing == []
