"""Shared helpers of the Python tests: the CLI (WHIRL_EXE) and the shipped cases."""
import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("WHIRL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CASES = SOURCE_DIR / "cases"


def case_path(name):
    return str(CASES / name)


def cli_json(*args):
    """The --json document of `whirl ARGS --json --quiet` (exit codes 0, 1 and 3 keep it)."""
    exe = os.environ.get("WHIRL_EXE", str(SOURCE_DIR / "build/src/cli/whirl"))
    run = subprocess.run([exe, *args, "--json", "--quiet"], capture_output=True, text=True)
    assert run.returncode in (0, 1, 3), run.stderr
    return json.loads(run.stdout)


@pytest.fixture(scope="session")
def whirl():
    import whirl as module
    return module
