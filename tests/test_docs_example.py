"""docs/example.md runs: its ```python blocks are executed in order in one namespace (as a
notebook would), their output printed; an exception or a failed assert fails the test."""

from __future__ import annotations

import re
from pathlib import Path

PAGE = Path(__file__).resolve().parents[1] / "docs" / "example.md"
BLOCK = re.compile(r"^```python\n(.*?)^```$", re.S | re.M)


def blocks() -> list[str]:
    return BLOCK.findall(PAGE.read_text(encoding="utf-8"))


def test_the_example_page_runs():
    code = blocks()
    assert len(code) >= 8, f"{PAGE.name}: expected the walk-through's blocks, found {len(code)}"
    namespace: dict[str, object] = {"__name__": "docs_example"}
    for i, block in enumerate(code, 1):
        print(f"--- block {i}")
        exec(compile(block, f"{PAGE.name}:block{i}", "exec"), namespace)
    print(f"--- {len(code)} blocks of {PAGE.name} ran")
