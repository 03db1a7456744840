"""The README's Python example runs as written, from the repository root."""

import os
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_the_readme_example_runs(capsys):
    blocks = re.findall(r"```python\n(.*?)```", (REPO / "README.md").read_text(), re.S)
    assert len(blocks) == 1
    assert len(blocks[0].strip().splitlines()) <= 12
    cwd = os.getcwd()
    try:
        os.chdir(REPO)
        exec(compile(blocks[0], "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("force-closure force-closure ")
    assert out[2] == "True"
    # The exact epsilon^2 is a fraction, printed beside its float root (about 0.258).
    squared, root = out[3].split()
    assert "/" in squared and abs(float(root) - 0.258) < 1e-3
