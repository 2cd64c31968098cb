"""README "From Python": its example runs as printed (issue 21, every example is a test)."""
import contextlib
import io
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[3] / "README.md"


def test_readme_python_example_runs():
    if not README.is_file():
        pytest.skip("README.md not found beside the sources")
    text = README.read_text()
    section = text[text.index("## From Python"):]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, "README.md", "exec"), {})
    lines = out.getvalue().splitlines()
    assert lines[0].startswith("[[Fraction(") and len(lines) == 2
    assert lines[1] == "8"  # h2 of the worked triangle's corner over e_1 (ORACLE.md's track example)
