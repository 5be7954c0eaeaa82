"""Import contract: every module of ``dyncomp`` imports only from layers below its own.

The layers of the current layout are data (``LAYERS``, bottom first; docs/architecture.md shows
the same map and the target layout). A unit is a package or a module; a module is placed by the
longest unit name that is a prefix of its dotted name, so a module of a package can sit in another
layer than its package (``dyncomp.compare.cli`` is a command, not the comparison engine).

An import is an edge (importer unit -> imported unit); module-level and function-level imports
(``import x``, ``from x import y``, relative imports) are parsed with :mod:`ast`. An edge inside one
unit is free; an edge to a unit of a lower layer is allowed; an edge sideways (another unit of the
same layer) or up fails, naming file, line and both units. ``ALLOWED`` lists the edges that are
kept on purpose, each with its reason.
"""

from __future__ import annotations

import ast
from pathlib import Path

import dyncomp

PKG = Path(dyncomp.__file__).parent

#: bottom first: (layer name, units)
LAYERS: list[tuple[str, tuple[str, ...]]] = [
    # pure data and pure functions: the error type, the extension, the data files, results as
    # data, rotation and time-grid helpers
    # dyncomp/__init__.py at module level: DyncompInputError, __version__
    ("root", ("dyncomp",)),
    (
        "base",
        (
            "dyncomp._core",
            "dyncomp.data",
            "dyncomp.results",
            "dyncomp.rotations",
            "dyncomp.timegrid",
            "dyncomp.errors",
        ),
    ),
    ("catalogue", ("dyncomp.catalogue", "dyncomp.criteria", "dyncomp.scenarios")),
    ("io", ("dyncomp.logio",)),
    ("importers", ("dyncomp.importers",)),
    ("exporters", ("dyncomp.exporters",)),
    # independent references (Kepler, pyerfa orientation, libration, drag hold) and checks
    ("references", ("dyncomp.analytic",)),
    ("compare", ("dyncomp.compare",)),
    ("federates", ("dyncomp.federates",)),
    ("simulation", ("dyncomp.simulation",)),
    ("peers", ("dyncomp.peers",)),
    ("conventions", ("dyncomp.conventions",)),
    ("validate/diagnose/plan", ("dyncomp.validate", "dyncomp.diagnose", "dyncomp.plan")),
    ("report", ("dyncomp.report",)),
    ("matrix", ("dyncomp.matrix",)),
    ("suite", ("dyncomp.suite",)),
    ("campaign", ("dyncomp.campaign",)),
    # the commands: each package's cli module, then the top-level parser and the public facade
    (
        "commands",
        (
            "dyncomp.compare.cli",
            "dyncomp.importers.cli",
            "dyncomp.exporters.cli",
            "dyncomp.campaign.cli",
        ),
    ),
    ("cli", ("dyncomp.cli",)),
    ("main", ("dyncomp.__main__",)),
    # the public API (dyncomp.run, ...): dyncomp/api.py, and dyncomp/__init__.py's lazy imports
    # (in functions and under `if TYPE_CHECKING:`)
    ("api", ("dyncomp.api",)),
]

#: (importer unit, imported unit): why the edge is kept
ALLOWED: dict[tuple[str, str], str] = {
    (
        "dyncomp.logio",
        "dyncomp.importers",
    ): "FederateLog.from_arrays is the documented convenience constructor; it forwards (lazily) "
    "to dyncomp.importers.builder.from_arrays, where the conversions live",
    ("dyncomp.results", "dyncomp.matrix"): "ResultSet.to_dict embeds the federate x federate "
    "matrix (a view of its comparisons) so that summary.json reads back to itself; lazy import. "
    "To fold: move matrix_doc and its RNP-split cells below the results layer",
    ("dyncomp.report", "dyncomp.matrix"): "the reporters draw the matrix view (matrix_doc, "
    "anchor, wants_matrix); lazy imports. Same fold as above",
}

LAYER_OF = {unit: i for i, (_, units) in enumerate(LAYERS) for unit in units}


def unit_of(module: str) -> str | None:
    """The unit of a dotted module name (longest prefix in LAYER_OF), None if outside dyncomp."""
    parts = module.split(".")
    for n in range(len(parts), 0, -1):
        name = ".".join(parts[:n])
        if name in LAYER_OF:
            return name
    return None


def module_name(path: Path) -> str:
    rel = path.relative_to(PKG.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def imports_of(path: Path) -> list[tuple[int, str, bool]]:
    """(line, imported module, at module level) of every import of a file."""
    mod = module_name(path)
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    top = {id(n) for n in tree.body}
    # imports under a module-level `if TYPE_CHECKING:` are for the type checker only
    for n in tree.body:
        if isinstance(n, ast.If) and "TYPE_CHECKING" in ast.unparse(n.test):
            top -= {id(m) for m in n.body}
    out: list[tuple[int, str, bool]] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name, id(node) in top) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            # `from dyncomp import x` may name a submodule (x) or an attribute of the package
            for a in node.names:
                sub = f"{target}.{a.name}"
                name = sub if unit_of(sub) not in (None, unit_of(target)) else target
                out.append((node.lineno, name, id(node) in top))
    return out


def edges() -> list[tuple[str, int, str, str]]:
    """(file, line, importer unit, imported unit) of every import of one dyncomp unit by
    another (imports of the package root's lazy API count as imports of dyncomp.api)."""
    found = []
    for path in sorted(PKG.rglob("*.py")):
        mod = module_name(path)
        for line, target, module_level in imports_of(path):
            if not (target == "dyncomp" or target.startswith("dyncomp.")):
                continue
            src = unit_of(mod)
            if mod == "dyncomp" and not module_level:
                src = "dyncomp.api"
            dst = unit_of(target)
            assert src is not None, f"{path}: module {mod} is in no layer; add it to LAYERS"
            assert dst is not None, f"{path}:{line}: {target} is in no layer; add it to LAYERS"
            if src != dst:
                found.append((str(path.relative_to(PKG.parent)), line, src, dst))
    return found


def test_every_module_is_in_a_layer():
    missing = [module_name(p) for p in PKG.rglob("*.py") if unit_of(module_name(p)) is None]
    assert not missing, f"modules in no layer of tests/test_layers.py: {missing}"


def test_imports_go_down_the_layers():
    print("\nlayer map (bottom first):")
    for i, (name, units) in enumerate(LAYERS):
        print(f"  {i:2d} {name:24s} {', '.join(units)}")
    found = edges()
    bad = []
    used_allowed = set()
    for file, line, src, dst in found:
        if LAYER_OF[dst] < LAYER_OF[src]:
            continue
        if (src, dst) in ALLOWED:
            used_allowed.add((src, dst))
            continue
        how = "sideways" if LAYER_OF[dst] == LAYER_OF[src] else "up"
        bad.append(
            f"{file}:{line}: {src} ({LAYERS[LAYER_OF[src]][0]}) imports {dst} "
            f"({LAYERS[LAYER_OF[dst]][0]}): {how}"
        )
    pairs = {(s, d) for _, _, s, d in found}
    print(f"{len(found)} import edges checked ({len(pairs)} distinct unit pairs)")
    for (s, d), why in ALLOWED.items():
        print(f"kept on purpose: {s} -> {d}: {why}")
    assert not bad, "imports against the layers:\n" + "\n".join(bad)
    # an exception that is no longer needed is removed from ALLOWED
    assert used_allowed == set(ALLOWED), f"stale ALLOWED entries: {set(ALLOWED) - used_allowed}"


def test_package_import_is_cheap_and_the_api_lazy():
    """``import dyncomp`` loads none of numpy, pyarrow, the extension or a subpackage; the
    public names load on first use."""
    import subprocess
    import sys

    code = (
        "import sys, dyncomp\n"
        "heavy = sorted(m for m in ('numpy', 'pyarrow', 'scipy', 'dyncomp._core', "
        "'dyncomp.catalogue', 'dyncomp.logio') if m in sys.modules)\n"
        "print(','.join(heavy))\n"
        "names = [n for n in dyncomp.__all__ if not hasattr(dyncomp, n)]\n"
        "print(','.join(names))\n"
        "print(callable(dyncomp.compare), dyncomp.compare.compare is dyncomp.api.compare)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.splitlines()
    print(f"loaded by `import dyncomp`: {out[0] or 'none of numpy, pyarrow, _core'}")
    assert out[0] == "", f"`import dyncomp` loads {out[0]}"
    assert out[1] == "", f"public names missing: {out[1]}"
    assert out[2] == "True True", out[2]
