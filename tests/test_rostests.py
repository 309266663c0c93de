"""Runs every rostest launch file `src/<pkg>/test/*.test` as its own test case, once.

Each rostest spawns its own master on a free port (rostest's default), so tests never share a
master. `rostest <pkg> <file>.test` runs one of them alone. A failure is a failure: no test is
repeated (a test that fails under load has a defect to find).
"""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest
from ws_testing import WS, require_devel

TEST_FILES = sorted((WS / "src").glob("*/test/*.test"))


def test_every_rostest_is_registered_with_add_rostest() -> None:
    """`catkin_make run_tests` runs the same rostests as this collector."""
    assert TEST_FILES, "no rostest files found"
    missing = []
    for launch in TEST_FILES:
        cmake = (launch.parents[1] / "CMakeLists.txt").read_text()
        name = re.escape(launch.name)
        if not re.search(rf"add_rostest\(\s*test/{name}[\s)]|add_rostest_gtest\(\s*\S+\s+test/{name}[\s)]", cmake):
            missing.append(str(launch.relative_to(WS)))
    assert not missing, "not registered with add_rostest(test/<name>.test) or add_rostest_gtest: " + ", ".join(missing)


@pytest.mark.parametrize("launch", TEST_FILES, ids=[f"{p.parent.parent.name}/{p.name}" for p in TEST_FILES])
def test_rostest(launch: Path) -> None:
    require_devel()
    pkg = launch.parent.parent.name
    proc = subprocess.run(["rostest", pkg, launch.name], cwd=WS, capture_output=True, text=True, timeout=900)
    out = proc.stdout[-6000:] + "\n" + proc.stderr[-3000:]
    assert proc.returncode == 0, f"rostest {pkg} {launch.name} failed:\n{out}"
    assert "* RESULT: SUCCESS" in proc.stdout, out
