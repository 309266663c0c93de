"""Runs every gtest binary the build made (catkin_add_gtest targets named test_*)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from ws_testing import devel_lib, require_devel

BINARIES = sorted(
    p for p in devel_lib().glob("*/test_*") if p.is_file() and os.access(p, os.X_OK)
) if devel_lib().exists() else []


@pytest.mark.parametrize("binary", BINARIES, ids=[f"{p.parent.name}/{p.name}" for p in BINARIES])
def test_gtest(binary: Path) -> None:
    require_devel()
    proc = subprocess.run([str(binary)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, f"{binary.name} failed:\n{proc.stdout[-6000:]}\n{proc.stderr[-2000:]}"
