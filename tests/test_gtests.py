"""Runs every gtest binary the build made (catkin_add_gtest targets named test_*)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from ws_testing import WS, devel_lib, require_devel


def gtest_binaries() -> list[Path]:
    if not devel_lib().exists():
        return []
    return sorted(p for p in devel_lib().glob("*/test_*") if p.is_file() and os.access(p, os.X_OK))


def gtest_sources() -> list[Path]:
    """gtest sources that run without a master (test/test_*.cpp; rostest gtests are test/rt_*.cpp):
    each package with one must have built a binary."""
    return sorted(p for p in (WS / "src").glob("*/test/test_*.cpp") if "TEST" in p.read_text())


BINARIES = gtest_binaries()


def test_gtest_binaries_were_built() -> None:
    """An empty list would make this collector pass by running nothing."""
    require_devel()
    with_tests = {p.parents[1].name for p in gtest_sources()}
    built = {p.parent.name for p in BINARIES}
    assert with_tests, "no gtest sources found under src/*/test/"
    missing = sorted(with_tests - built)
    assert not missing, f"packages with gtest sources but no test_* binary in devel/lib: {missing}"


@pytest.mark.parametrize("binary", BINARIES, ids=[f"{p.parent.name}/{p.name}" for p in BINARIES])
def test_gtest(binary: Path) -> None:
    require_devel()
    proc = subprocess.run([str(binary)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"{binary.name} failed:\n{proc.stdout[-6000:]}\n{proc.stderr[-2000:]}"
