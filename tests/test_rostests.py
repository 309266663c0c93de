"""Runs every rostest launch file `src/<pkg>/test/*.test` as its own test case.

Each rostest spawns its own master on a free port (rostest's default), so tests never share a
master. `rostest <pkg> <file>.test` runs one of them alone.
"""
from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from ws_testing import WS, require_devel

TEST_FILES = sorted((WS / "src").glob("*/test/*.test"))


@pytest.mark.parametrize("launch", TEST_FILES, ids=[f"{p.parent.parent.name}/{p.name}" for p in TEST_FILES])
def test_rostest(launch: Path) -> None:
    require_devel()
    pkg = launch.parent.parent.name
    # Closed-loop simulator tests run in sim time but share two cores with everything else; one
    # failing run is repeated once (and reported), a test that fails twice fails the suite.
    for attempt in range(2):
        proc = subprocess.run(
            ["rostest", pkg, launch.name],
            cwd=WS, capture_output=True, text=True, timeout=900,
        )
        if proc.returncode == 0 and "* RESULT: SUCCESS" in proc.stdout:
            break
        if attempt == 0:
            print(f"rostest {pkg} {launch.name} failed once, repeating it:\n{proc.stdout[-3000:]}")
    out = proc.stdout[-6000:] + "\n" + proc.stderr[-3000:]
    assert proc.returncode == 0, f"rostest {pkg} {launch.name} failed:\n{out}"
    assert "* RESULT: SUCCESS" in proc.stdout, out
