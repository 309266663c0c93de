"""The report from a bag: a bag written here with a known drive (ground truth, commands, run info)
through `bag_metrics BAG --report DIR`, and a bag without ground truth refused naming the topic."""
from __future__ import annotations

import json
import math
import subprocess
import sys
from dataclasses import asdict
from pathlib import Path

import carolo_eval.runner as runner
import pytest
import rosbag
import rospy
from carolo_course.track import load_scenario
from carolo_eval.metrics import EvalParams
from carolo_eval.offline import evaluate_bag
from carolo_eval.report import ReportError
from carolo_eval.report_bag import record_from_bag
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

BAG_METRICS = Path(__file__).resolve().parents[1] / "scripts" / "bag_metrics"
RATE = 20.0     # Hz of the written truth
SPEED = 0.5     # m/s along the centre line
DURATION = 8.0  # s


def truth(t: float, x: float, y: float, yaw: float) -> Odometry:
    msg = Odometry()
    msg.header.stamp = rospy.Time.from_sec(t)
    msg.header.frame_id = "world"
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.pose.pose.orientation.z, msg.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return msg


def write_drive(path: Path, with_truth: bool = True) -> None:
    """DURATION s on the right-lane centre of the default course, a command per truth sample."""
    sc = load_scenario("default")
    info = {"scenario": "default", "laps": 1, "params": asdict(EvalParams(robot_width=0.449))}
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/eval/run_info", String(json.dumps(info)), rospy.Time.from_sec(0.001))
        for k in range(int(DURATION * RATE)):
            t = 0.01 + k / RATE
            x, y, yaw = sc.track.pose_at(SPEED * k / RATE, sc.track.lane_offset("right"))
            if with_truth:
                bag.write("/ground_truth/odom", truth(t, float(x[0]), float(y[0]), float(yaw[0])),
                          rospy.Time.from_sec(t))
            cmd = Twist()
            cmd.linear.x = SPEED
            bag.write("/cmd_vel", cmd, rospy.Time.from_sec(t))


def test_the_record_of_a_bag(tmp_path: Path) -> None:
    write_drive(tmp_path / "run.bag")
    rec = record_from_bag(tmp_path / "run.bag")
    assert rec.truth_t.size == int(DURATION * RATE) and rec.cmd_t.size == rec.truth_t.size
    assert rec.truth_xy[0] == pytest.approx([0.0, -0.45], abs=1e-9)     # the default course's right lane at s = 0
    assert rec.truth_yaw[0] == pytest.approx(0.0, abs=1e-9)
    assert set(rec.not_recorded) == {"/roadDetection/road", "/odometry/filtered", "/move_base/TebLocalPlannerROS/"
                                     "speed_limit", "/posefinder/goal"}


def test_a_bag_without_truth_is_refused_by_name(tmp_path: Path) -> None:
    write_drive(tmp_path / "run.bag", with_truth=False)
    with pytest.raises(ReportError, match="no /ground_truth/odom.*topics in the bag: /cmd_vel, /eval/run_info"):
        record_from_bag(tmp_path / "run.bag")
    out = subprocess.run([sys.executable, str(BAG_METRICS), str(tmp_path / "run.bag"), "--report",
                          str(tmp_path / "rep")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "no /ground_truth/odom" in out.stderr


def test_bag_metrics_writes_the_report(tmp_path: Path) -> None:
    write_drive(tmp_path / "run.bag")
    out = subprocess.run([sys.executable, str(BAG_METRICS), str(tmp_path / "run.bag"), "--report",
                          str(tmp_path / "rep")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    page = (tmp_path / "rep" / "report.html").read_text()
    metrics = json.loads((tmp_path / "rep" / "metrics.json").read_text())
    assert metrics == json.loads(out.stdout)
    assert metrics["distance_m"] == pytest.approx(SPEED * (DURATION - 2 / RATE), abs=0.01)  # straight: no curve
    assert "not recorded: /roadDetection/road" in page
    assert sorted(p.name for p in (tmp_path / "rep").glob("*.png")) == ["course.png", "lane_offset.png", "speed.png",
                                                                     "timing.png"]


def test_bag_metrics_keeps_run_scenarios_metrics(tmp_path: Path) -> None:
    write_drive(tmp_path / "run.bag")
    (tmp_path / "metrics.json").write_text(json.dumps({"status": "completed"}))
    out = subprocess.run([sys.executable, str(BAG_METRICS), str(tmp_path / "run.bag"), "--report", str(tmp_path)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "run_scenario's metrics.json" in out.stderr
    assert json.loads((tmp_path / "metrics.json").read_text()) == {"status": "completed"}


def test_run_scenarios_report_beside_its_metrics(tmp_path: Path) -> None:
    write_drive(tmp_path / "run.bag")
    metrics = {**evaluate_bag(tmp_path / "run.bag"), "status": "completed"}
    runner.write_report(tmp_path / "run.bag", tmp_path, metrics)
    assert (tmp_path / "report.html").exists() and (tmp_path / "course.png").exists()
    page = (tmp_path / "report.html").read_text()
    assert '<tr data-key="status"><th>status</th><td>&quot;completed&quot;</td>' in page
    assert not runner.parse(["default", "--out", str(tmp_path)]).no_report
    assert runner.parse(["default", "--out", str(tmp_path), "--no-report"]).no_report


def test_run_scenario_survives_a_failed_report(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    write_drive(tmp_path / "run.bag", with_truth=False)
    runner.write_report(tmp_path / "run.bag", tmp_path, {"scenario_source": "default"})   # prints, does not raise
    assert "run_scenario: no report" in capsys.readouterr().err and not (tmp_path / "report.html").exists()
