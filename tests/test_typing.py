"""Typing of the public API: mypy passes on the public modules, and the stub of the Rust
extension (python/dyncomp/_core.pyi) names exactly what the built module exports."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import dyncomp
from dyncomp import _core

ROOT = Path(__file__).resolve().parents[1]
PKG = Path(dyncomp.__file__).parent


def test_mypy_passes_on_the_public_api():
    # the file list and the settings are [tool.mypy] of pyproject.toml
    proc = subprocess.run(
        [sys.executable, "-m", "mypy", "--config-file", str(ROOT / "pyproject.toml")],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    out = (proc.stdout + proc.stderr).strip()
    print(out.splitlines()[-1] if out else "(no output)")
    assert proc.returncode == 0, f"mypy failed:\n{out}"


def _stub_names() -> set[str]:
    tree = ast.parse((PKG / "_core.pyi").read_text(encoding="utf-8"))
    names = set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return {n for n in names if not n.startswith("_") or n == "__version__"}


def test_the_stub_names_what_the_extension_exports():
    exported = {n for n in dir(_core) if not n.startswith("_") or n == "__version__"}
    stub = _stub_names()
    print(f"_core exports {len(exported)} names; the stub declares {len(stub)}")
    assert exported - stub == set(), f"missing in _core.pyi: {sorted(exported - stub)}"
    assert stub - exported == set(), f"in _core.pyi but not exported: {sorted(stub - exported)}"


def test_the_stub_methods_match_the_classes():
    tree = ast.parse((PKG / "_core.pyi").read_text(encoding="utf-8"))
    checked = 0
    for node in tree.body:
        if not isinstance(node, ast.ClassDef) or not issubclass(getattr(_core, node.name), object):
            continue
        cls = getattr(_core, node.name)
        if issubclass(cls, BaseException):
            continue
        declared = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} - {"__init__"}
        actual = {n for n in dir(cls) if not n.startswith("_")}
        assert declared == actual, f"{node.name}: stub {sorted(declared)} vs {sorted(actual)}"
        checked += 1
    print(f"{checked} classes: stub methods and properties = the class's")
    assert checked >= 2
