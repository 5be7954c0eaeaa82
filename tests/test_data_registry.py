"""The data registry (python/dyncomp/data/registry.toml), `dyncomp data`, the once-per-process
hash check, and the rule that the product stands alone: nothing tracked reads a folder beside
the repository, and logs name data files by name and hash, not by machine path."""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
import tomllib
from pathlib import Path

import pytest

from dyncomp import cli
from dyncomp import data as ddata
from dyncomp.catalogue import datapath

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "python" / "dyncomp" / "data"
NOT_DATA = {"__init__.py", "registry.toml"}


def _registry() -> dict:
    return tomllib.loads((DATA / "registry.toml").read_text(encoding="utf-8"))


def test_every_data_file_is_registered_with_its_hash_and_provenance():
    reg = _registry()
    entries = {e["path"]: e for e in reg["file"]}
    on_disk = {
        p.relative_to(DATA).as_posix()
        for p in DATA.rglob("*")
        if p.is_file() and p.name not in NOT_DATA and "__pycache__" not in p.parts
    }
    assert on_disk - set(entries) == set(), "data files without a registry entry"
    assert set(entries) - on_disk == set(), "registry entries without a file"
    for e in [*reg["file"], *reg.get("test_file", [])]:
        raw = (DATA / e["path"]).read_bytes()
        got = hashlib.sha256(raw).hexdigest()  # recomputed here, not by the code under test
        assert got == e["sha256"], e["path"]
        assert len(raw) == e["size"], e["path"]
        for key in ("source", "version", "licence", "used_by"):
            assert e[key].strip(), f"{e['path']}: empty {key}"
    print(f"{len(entries)} package files and {len(reg.get('test_file', []))} test files verified")


def test_jeod_files_say_nosa():
    reg = _registry()
    jeod = [e for e in reg["file"] if e["path"].startswith("jeod/RUN_")]
    assert len(jeod) == 11
    assert all("NASA Open Source Agreement 1.3" in e["licence"] for e in jeod)


def _copy_data(tmp_path: Path, monkeypatch) -> Path:
    """A copy of the data folder that the module is pointed at (the repo stays untouched)."""
    root = tmp_path / "data"
    shutil.copytree(DATA, root, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    monkeypatch.setattr(ddata, "DATA_DIR", root.resolve())
    monkeypatch.setattr(ddata, "REGISTRY", root / "registry.toml")
    monkeypatch.setattr(ddata, "_verified", set())
    ddata.registry.cache_clear()
    return root


def _flip_byte(p: Path, offset: int) -> None:
    b = bytearray(p.read_bytes())
    b[offset] ^= 0x01
    p.write_bytes(bytes(b))


def test_dyncomp_data_verifies_and_names_a_flipped_byte(tmp_path, monkeypatch, capsys):
    root = _copy_data(tmp_path, monkeypatch)
    try:
        assert cli.main(["data"]) == 0
        out = capsys.readouterr().out
        assert re.search(r"(\d+) of \1 files verified", out), out[-300:]
        _flip_byte(root / "jeod" / "RUN_9A_log_state_ASCII.csv", 500)
        assert cli.main(["data"]) == 1
        cap = capsys.readouterr()
        print(cap.out[-400:])
        assert "jeod/RUN_9A_log_state_ASCII.csv  MISMATCH" in cap.out
        assert "do not match the registry" in cap.err
    finally:
        ddata.registry.cache_clear()


def test_loading_a_damaged_field_is_refused_by_name(tmp_path, monkeypatch):
    root = _copy_data(tmp_path, monkeypatch)
    monkeypatch.setattr(datapath, "BUILTIN_FIELDS_DIR", root / "gravity")
    monkeypatch.delenv("DYNCOMP_DATA", raising=False)
    try:
        # the copy verifies, then one flipped digit in a coefficient is refused
        assert datapath.find_gravity_file("GGM05C").name == "GGM05C_8x8_truncated.gfc"
        monkeypatch.setattr(ddata, "_verified", set())
        _flip_byte(root / "gravity" / "GGM05C_8x8_truncated.gfc", 3000)
        with pytest.raises(
            ddata.DataIntegrityError, match=re.escape("GGM05C_8x8_truncated.gfc: sha256")
        ):
            datapath.find_gravity_file("GGM05C")
    finally:
        ddata.registry.cache_clear()


def test_fields_are_found_without_any_variable(monkeypatch):
    monkeypatch.delenv("DYNCOMP_DATA", raising=False)
    for name, fname in (("GGM05C", "GGM05C_8x8_truncated.gfc"), ("GEMT1", "GEMT1.gfc")):
        p = datapath.find_gravity_file(name)
        assert p.resolve() == (DATA / "gravity" / fname).resolve()


def test_dyncomp_data_overrides_the_shipped_field(tmp_path, monkeypatch):
    (tmp_path / "GGM05C.gfc").write_bytes(
        (DATA / "gravity" / "GGM05C_8x8_truncated.gfc").read_bytes()
    )
    monkeypatch.setenv("DYNCOMP_DATA", str(tmp_path))
    assert datapath.find_gravity_file("GGM05C") == tmp_path / "GGM05C.gfc"


def _tracked_files() -> list[str]:
    try:
        out = subprocess.run(
            ["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True
        ).stdout
    except (OSError, subprocess.CalledProcessError) as exc:
        pytest.fail(f"this test needs the git checkout of the repository: {exc}")
    return out.splitlines()


def test_nothing_tracked_outside_docs_reads_a_folder_beside_the_repo():
    """The product stands alone: no tracked file outside docs/, the changelog and Markdown
    notes names the folder of material beside the repository or its variable."""
    beside = re.compile(r"\.\./" + "shared|DYNCOMP_" + "SHARED")
    hits = []
    for rel in _tracked_files():
        if rel.startswith("docs/") or rel.endswith(".md"):
            continue
        p = REPO / rel
        try:
            text = p.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue
        hits += [f"{rel}:{i}" for i, line in enumerate(text.splitlines(), 1) if beside.search(line)]
    print(f"{len(hits)} references")
    assert hits == []


def test_log_metadata_names_data_by_hash_not_by_path(tmp_path, monkeypatch):
    """Two installs of the same field give the same metadata: name and sha256, no path."""
    from dyncomp.federates import run_federate

    metas = []
    for where in (None, tmp_path):
        if where is None:
            monkeypatch.delenv("DYNCOMP_DATA", raising=False)
        else:
            (where / "GGM05C.gfc").write_bytes(
                (DATA / "gravity" / "GGM05C_8x8_truncated.gfc").read_bytes()
            )
            monkeypatch.setenv("DYNCOMP_DATA", str(where))
        meta = dict(run_federate("RUN_7A", "reference").meta)
        meta.pop("run_stats", None)
        metas.append(meta)
    text = json.dumps(metas[0])
    assert not re.search(r"(^|[\s(\"'])/[A-Za-z]", text), "an absolute path in the metadata"
    sha = hashlib.sha256((DATA / "gravity" / "GGM05C_8x8_truncated.gfc").read_bytes()).hexdigest()
    assert f"sha256:{sha}" in metas[0]["models"]["gravity_earth"]
    assert "de405 1997.1" in metas[0]["models"]["ephemeris"]
    g0, g1 = metas[0]["models"]["gravity_earth"], metas[1]["models"]["gravity_earth"]
    print(g0)
    print(g1)
    # the same bytes under another name: the hash agrees, only the file name differs
    assert g0.replace("GGM05C_8x8_truncated.gfc", "GGM05C.gfc") == g1
