"""run_scenario refuses to start with a reason (exit 2) before touching ROS when it cannot run."""
from __future__ import annotations

from pathlib import Path

import pytest

runner = pytest.importorskip("carolo_eval.runner")


def test_unknown_scenario(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert runner.main(["no_such_scenario", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "could not start" in err and "no_such_scenario" in err


def test_malformed_scenario_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("track: default\nobstacles: [{lane: right}]\n")
    assert runner.main([str(bad), "--out", str(tmp_path / "out")]) == 2
    assert "obstacles[0].s" in capsys.readouterr().err


def test_bad_launch_spec(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert runner.main(["default", "--out", str(tmp_path), "--launch", "nolaunch"]) == 2
    assert "PKG/FILE" in capsys.readouterr().err


def test_bad_extra_argument(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(runner.StartError, match="NAME:=VALUE"):
        runner.launch_args(runner.parse(["default", "--out", str(tmp_path), "--arg", "camera=false"]), "x")


def test_missing_launch_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert runner.main(["default", "--out", str(tmp_path), "--launch", "carolo_bringup/no_such.launch"]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert runner.main(["default", "--out", str(tmp_path), "--launch", "no_such_pkg/x.launch"]) == 2
    assert "not found" in capsys.readouterr().err
