"""The Python code is ruff clean (configuration in ruff.toml)."""
from __future__ import annotations

import shutil
import subprocess

from ws_testing import WS


def test_ruff_clean() -> None:
    ruff = shutil.which("ruff")
    assert ruff, "ruff not on PATH: run through `make test` (it comes with the .venv)"
    proc = subprocess.run([ruff, "check", "src", "tests", "tools"], cwd=WS, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
