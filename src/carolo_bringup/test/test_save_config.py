"""save_config: a tuned parameter set into the deployed navigation.yaml, values changed in place and
every other line (comments, order, unset keys) byte for byte as it was."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from carolo_bringup.save_config import ConfigError, format_value, update_section

PKG = Path(__file__).resolve().parents[1]
NAVIGATION = PKG / "config" / "navigation.yaml"
SCRIPT = PKG / "scripts" / "save_config"


def deployed() -> tuple[str, dict]:
    text = NAVIGATION.read_text()
    return text, yaml.safe_load(text)


def differing_lines(a: str, b: str) -> list[int]:
    la, lb = a.splitlines(), b.splitlines()
    assert len(la) == len(lb)
    return [i for i, (x, y) in enumerate(zip(la, lb, strict=True)) if x != y]


def test_changed_values_are_edited_in_place_and_nothing_else() -> None:
    text, data = deployed()
    # the server's view after a reconfigure: every parameter, doubles where the file has ints
    values = dict(data["TebLocalPlannerROS"])
    teb = data["TebLocalPlannerROS"]
    values.update({"acc_lim_x": 0.8, "weight_obstacle": 150.0, "control_delay": 0.05, "max_samples": 60})
    values["min_obstacle_dist"] = float(values["min_obstacle_dist"])
    result = update_section(text, "TebLocalPlannerROS", values)
    changed = {k: (old, new) for k, old, new in result.changed}
    assert changed == {"acc_lim_x": (teb["acc_lim_x"], 0.8), "weight_obstacle": (teb["weight_obstacle"], 150.0),
                       "control_delay": (teb["control_delay"], 0.05)}
    lines = differing_lines(text, result.text)
    assert len(lines) == 3
    new_lines = result.text.splitlines()
    assert "  acc_lim_x: 0.8" in [new_lines[i] for i in lines]
    new = yaml.safe_load(result.text)
    assert new["TebLocalPlannerROS"]["acc_lim_x"] == 0.8
    assert new["TebLocalPlannerROS"]["weight_obstacle"] == 150.0
    # the other sections and the rest of this one read back as before
    assert new["GlobalPlanner"] == data["GlobalPlanner"]
    assert list(new["TebLocalPlannerROS"]) == list(data["TebLocalPlannerROS"])
    # a parameter the file leaves unset is reported, not added
    assert result.not_in_file == ["max_samples"]
    assert "max_samples" not in new["TebLocalPlannerROS"]


def test_a_comment_after_a_value_stays() -> None:
    text = "ns:\n  a: 1.0   # why one\n  b: [1, 2]  # a list\n  c: 'x # y'\n"
    result = update_section(text, "ns", {"a": 2.5, "b": [1, 3], "c": "x # z"})
    assert result.text == "ns:\n  a: 2.5   # why one\n  b: [1, 3]  # a list\n  c: 'x # z'\n"
    # the comment keeps its column; a longer value pushes it right, two blanks kept
    text = "rate: 10.0    # Hz\nGoalDist: 4.0  # m\n"
    result = update_section(text, None, {"rate": 2.0, "GoalDist": 12.125})
    assert result.text == "rate: 2.0     # Hz\nGoalDist: 12.125  # m\n"


def test_unchanged_values_keep_their_text() -> None:
    text, data = deployed()
    values = {
        k: float(v) if isinstance(v, int) and not isinstance(v, bool) else v for k, v in data["GlobalPlanner"].items()
    }
    result = update_section(text, "GlobalPlanner", values)
    assert result.changed == []
    assert result.text == text
    # true is not 1
    result = update_section(text, "GlobalPlanner", {"use_quadratic": 1})
    assert [k for k, _, _ in result.changed] == ["use_quadratic"]
    assert yaml.safe_load(result.text)["GlobalPlanner"]["use_quadratic"] == 1


def test_add_new_appends_to_the_end_of_the_section() -> None:
    text, _ = deployed()
    result = update_section(text, "GlobalPlanner", {"neutral_cost": 60.0, "publish_potential": False}, add_new=True)
    assert result.added == ["publish_potential"]
    new = yaml.safe_load(result.text)
    assert new["GlobalPlanner"]["publish_potential"] is False
    assert list(new["GlobalPlanner"])[-1] == "publish_potential"
    assert "publish_potential" not in new["TebLocalPlannerROS"]
    assert new["GlobalPlanner"]["neutral_cost"] == 60.0


@pytest.mark.parametrize("value", [1e-05, 2.5e20, -3e-7, 0.1, 1.0, 7, True, float("inf"), "a: b", [0.5, 1]])
def test_values_read_back_with_their_type(value) -> None:
    back = yaml.safe_load(f"k: {format_value(value)}")["k"]
    assert back == value and type(back) is type(value)


def test_top_level_files_and_errors() -> None:
    text = "# posefinder\nGoalDist: 4.0  # m\nrate: 2.0\n"
    assert update_section(text, None, {"GoalDist": 3.5}).text == "# posefinder\nGoalDist: 3.5  # m\nrate: 2.0\n"
    with pytest.raises(ConfigError):
        update_section(text, "nowhere", {"a": 1})


def test_the_command_line_writes_a_copy_and_reports(tmp_path: Path) -> None:
    target = tmp_path / "navigation.yaml"
    target.write_text(NAVIGATION.read_text())
    dump = tmp_path / "dump.yaml"
    # what `dynparam dump` writes: the values plus the group tree
    dump.write_text(yaml.safe_dump({"neutral_cost": 70.0, "cost_factor": 1.0, "groups": {"id": 0}}))
    run = subprocess.run(
        [sys.executable, str(SCRIPT), "/move_base/GlobalPlanner", str(target), "--values", str(dump)],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "changed neutral_cost: 50 -> 70.0" in run.stdout
    assert yaml.safe_load(target.read_text())["GlobalPlanner"]["neutral_cost"] == 70.0
    assert len(differing_lines(NAVIGATION.read_text(), target.read_text())) == 1
    dry = subprocess.run(
        [sys.executable, str(SCRIPT), "/move_base/GlobalPlanner", str(target), "--values", str(dump), "--dry-run"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "nothing changed" in dry.stdout
