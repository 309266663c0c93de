"""ROS side of the ground-truth evaluation: roadDetection/road + ground_truth/odom + the scenario."""
from __future__ import annotations

import json
import threading
from collections import deque
from pathlib import Path

import rospy
from carolo_course.road_truth import Accumulator, MarkingTruth, Summary, evaluate_frame, format_summary
from carolo_course.track import load_scenario
from nav_msgs.msg import Odometry
from road_detection.odometry import OdometryBuffer
from road_detection.ros_io import road_from_msg

from carolo_msgs.msg import Road as RoadMsg


class GroundTruthEvaluator:
    """Evaluates every road message at the true pose of its stamp (waits for the truth to catch up)."""

    def __init__(self, scenario: str, view: tuple[float, float] = (0.3, 2.6)) -> None:
        self.scenario = load_scenario(scenario)
        self.truth = MarkingTruth(self.scenario.track)
        self.view = view
        self.acc = Accumulator()
        self.gt = OdometryBuffer(max_age=0.05, length=500)
        self.pending: deque[RoadMsg] = deque(maxlen=200)
        self.lock = threading.Lock()
        self.failures: list[tuple[float, float, bool, dict[str, str]]] = []  # (t, arc s, found, labels)
        self.gt_sub = rospy.Subscriber("ground_truth/odom", Odometry, self._on_truth, queue_size=100)
        self.road_sub = rospy.Subscriber("roadDetection/road", RoadMsg, self._on_road, queue_size=100)

    def _on_truth(self, msg: Odometry) -> None:
        self.gt.add_odometry(msg)
        self._drain(msg.header.stamp.to_sec())

    def _on_road(self, msg: RoadMsg) -> None:
        with self.lock:
            self.pending.append(msg)

    def _drain(self, t_truth: float) -> None:
        with self.lock:
            while self.pending and self.pending[0].header.stamp.to_sec() <= t_truth:
                msg = self.pending.popleft()
                pose = self.gt.at(msg.header.stamp.to_sec())
                if pose is None:
                    continue
                fe = evaluate_frame(road_from_msg(msg), self.truth, pose, self.view)
                self.acc.add(fe)
                if (not fe.found or fe.swapped) and len(self.failures) < 10000:
                    s, _ = self.scenario.track.project(pose[0, 2], pose[1, 2])
                    self.failures.append((msg.header.stamp.to_sec(), float(s[0]), fe.found, fe.labels))

    def failure_text(self, limit: int = 15) -> str:
        """Where the failures were: runs of consecutive failed frames as time and arc ranges."""
        with self.lock:
            f = list(self.failures)
        runs: list[list[tuple[float, float, bool, dict[str, str]]]] = []
        for item in f:
            if runs and item[0] - runs[-1][-1][0] < 0.2:
                runs[-1].append(item)
            else:
                runs.append([item])
        out = [f"  {len(f)} failed frames in {len(runs)} runs"]
        for r in runs[:limit]:
            out.append(f"    t {r[0][0]:.2f}-{r[-1][0]:.2f} s, s {r[0][1]:.2f}-{r[-1][1]:.2f} m, {len(r)} frames, "
                       f"found={r[0][2]}, labels={r[0][3]}")
        return "\n".join(out)

    def summary(self) -> Summary:
        with self.lock:
            return self.acc.summary()


def main() -> None:
    rospy.init_node("road_evaluation")
    scenario = rospy.get_param("~scenario", "") or rospy.get_param("/simulator/scenario", "default")
    output = rospy.get_param("~output", "")
    view = (float(rospy.get_param("~view_x_min", 0.3)), float(rospy.get_param("~view_x_max", 2.6)))
    ev = GroundTruthEvaluator(scenario, view)

    def report() -> None:
        s = ev.summary()
        rospy.loginfo(format_summary(s, f"road evaluation ({ev.scenario.name})"))
        if output:
            Path(output).parent.mkdir(parents=True, exist_ok=True)
            Path(output).write_text(json.dumps(s.as_dict(), indent=2))

    rospy.Timer(rospy.Duration(float(rospy.get_param("~report_period", 30.0))), lambda _e: report())
    rospy.on_shutdown(report)
    rospy.spin()
