"""Every C++ file under src/ is formatted with the workspace's .clang-format (apply: tools/format.sh)."""
from __future__ import annotations

import shutil
import subprocess

from ws_testing import WS


def cpp_files() -> list[str]:
    out = subprocess.run(["git", "ls-files", "src/*.cpp", "src/*.h", "src/*.hpp"], cwd=WS,
                         capture_output=True, text=True, check=True).stdout.split()
    return [f for f in out if (WS / f).exists()]


def test_cpp_files_exist() -> None:
    assert len(cpp_files()) > 20, "the C++ file list came back (nearly) empty: git ls-files failed?"


def test_clang_format_clean() -> None:
    tool = shutil.which("clang-format")
    assert tool, "clang-format not on PATH (Debian package clang-format, in tools/apt-packages.txt)"
    proc = subprocess.run([tool, "--dry-run", "-Werror", "--style=file", *cpp_files()], cwd=WS,
                          capture_output=True, text=True)
    assert proc.returncode == 0, "not formatted (run tools/format.sh):\n" + proc.stderr[-4000:]
