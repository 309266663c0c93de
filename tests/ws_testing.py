"""Shared helpers for the workspace-level test collectors."""
from __future__ import annotations

import os
from pathlib import Path

WS = Path(__file__).resolve().parent.parent


def devel_lib() -> Path:
    return WS / "devel" / "lib"


def require_devel() -> None:
    if not (WS / "devel" / "setup.bash").exists():
        raise RuntimeError("devel/setup.bash missing: run `make build` first")
    if "ROS_PACKAGE_PATH" not in os.environ:
        raise RuntimeError("ROS environment not sourced: run the suite through `make test`")
