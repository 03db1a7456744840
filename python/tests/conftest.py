import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

REPO = Path(__file__).resolve().parents[2]

# What the qhull comparison found, printed at the end of the run.
QHULL_REPORT = []


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def cli() -> str:
    """The command-line binary the Python results are compared with."""
    path = os.environ.get("CERTIFY_GRASP_BIN", str(REPO / "target" / "debug" / "certify-grasp"))
    if not Path(path).is_file():
        pytest.fail(f"no certify-grasp binary at {path}: build it or set CERTIFY_GRASP_BIN")
    return path


def pytest_terminal_summary(terminalreporter):
    if QHULL_REPORT:
        terminalreporter.section("qhull (GraspIt-style float test) against the exact verdict")
        for line in QHULL_REPORT:
            terminalreporter.write_line(line)
