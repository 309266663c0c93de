"""catkin_lint (Debian package catkin-lint) finds no error and no warning in any package."""
from __future__ import annotations

import shutil
import subprocess

from ws_testing import WS


def test_catkin_lint_clean() -> None:
    tool = shutil.which("catkin_lint")
    assert tool, "catkin_lint not on PATH (Debian package catkin-lint, in tools/apt-packages.txt)"
    proc = subprocess.run([tool, "-W1", "--strict", "src"], cwd=WS, capture_output=True, text=True)
    report = [line for line in proc.stdout.splitlines() if ": error:" in line or ": warning:" in line]
    assert proc.returncode == 0 and not report, "\n".join(report) or proc.stdout + proc.stderr
