"""The example of docs/python.md runs as printed and does what its comments say."""
import contextlib
import io
import os
import re

from conftest import SOURCE_DIR


def docs_example():
    with open(os.path.join(SOURCE_DIR, "docs", "python.md"), encoding="utf-8") as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), flags=re.S)
    assert len(blocks) == 1, "docs/python.md should have one python example"
    return blocks[0]


def test_the_docs_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        exec(compile(docs_example(), "docs/python.md", "exec"), {})
    lines = printed.getvalue().splitlines()
    assert lines[0] == "77 -> 98 vertices"
    assert lines[1] == "Euler characteristic 1"
    assert lines[2].startswith("ERROR_INVALID_ARGUMENT directrix[1]")
    assert len(lines) > 3  # the diagnostics
    assert (tmp_path / "rib.obj").stat().st_size > 0
    assert (tmp_path / "rib.png").read_bytes()[:4] == b"\x89PNG"
