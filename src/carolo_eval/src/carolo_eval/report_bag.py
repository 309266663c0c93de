"""A run's report from its bag (run_scenario's run.bag): reads the series carolo_eval.report plots
(rosbag's Python API, no master needed)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from carolo_course.track import load_scenario

from carolo_eval.feed import CONTACTS, EKF_ODOM, ROAD, ROSOUT, TRUTH
from carolo_eval.metrics import RATE_MISS_TEXT
from carolo_eval.report import ReportError, RunRecord, write_report

CMD_VEL = "/cmd_vel"
SPEED_LIMIT = "/move_base/TebLocalPlannerROS/speed_limit"
GOAL = "/posefinder/goal"
REPORT_TOPICS = [TRUTH, CONTACTS, ROAD, ROSOUT, EKF_ODOM, CMD_VEL, SPEED_LIMIT, GOAL]


def _yaw(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def _pose_rows(rows: list[tuple[float, float, float, float]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Time-sorted (t, xy, yaw) arrays from (t, x, y, yaw) rows (the bag interleaves by arrival)."""
    a = np.asarray(sorted(rows), float).reshape(-1, 4)
    return a[:, 0], a[:, 1:3], a[:, 3]


def _pairs(rows: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(sorted(rows), float).reshape(-1, 2)
    return a[:, 0], a[:, 1]


def record_from_bag(path: Path) -> RunRecord:
    """The report's series of a bag; ReportError naming /ground_truth/odom if the bag has no truth
    (the other topics may be missing: the report then says they were not recorded)."""
    import rosbag

    rows: dict[str, list] = {topic: [] for topic in REPORT_TOPICS}
    try:
        bag = rosbag.Bag(str(path))
    except (OSError, rosbag.ROSBagException) as e:
        raise ReportError(f"{path}: cannot open the bag: {e}") from e
    with bag:
        present = set(bag.get_type_and_topic_info().topics)
        for topic, msg, t in bag.read_messages(topics=REPORT_TOPICS):
            rows[topic].append(_row(topic, msg, t.to_sec()))
    if not rows[TRUTH]:
        raise ReportError(f"{path}: no {TRUTH} messages: the report needs the ground truth "
                          f"(topics in the bag: {', '.join(sorted(present)) or 'none'})")
    truth_t, truth_xy, truth_yaw = _pose_rows(rows[TRUTH])
    ekf_t, ekf_xy, ekf_yaw = _pose_rows(rows[EKF_ODOM])
    goals = [r[:3] for r in rows[GOAL] if r[3] == "odom"]   # goals in another frame cannot be placed
    goal_a = np.asarray(sorted(goals), float).reshape(-1, 3)
    cmd_t, cmd_v = _pairs(rows[CMD_VEL])
    limit_t, limit_v = _pairs(rows[SPEED_LIMIT])
    road_t, road_found = _pairs(rows[ROAD])
    contacts = [(t, body) for t, bodies in rows[CONTACTS] for body in bodies]
    misses = np.sort([t for t, level, text in rows[ROSOUT] if level >= 4 and RATE_MISS_TEXT in text])
    # the contacts topic publishes only while touching: its absence is no collision, not a gap
    not_recorded = [t for t in REPORT_TOPICS if t not in present and t not in (CONTACTS, ROSOUT)]
    return RunRecord(truth_t, truth_xy, truth_yaw, cmd_t, cmd_v, limit_t, limit_v, road_t, road_found.astype(bool),
                     goal_a[:, 0], goal_a[:, 1:3], ekf_t, ekf_xy, ekf_yaw, contacts, misses, not_recorded)


def _row(topic: str, msg, received: float) -> tuple:
    """One message as the row its series keeps (headers' stamps where the message has one)."""
    if topic in (TRUTH, EKF_ODOM):
        p = msg.pose.pose.position
        return msg.header.stamp.to_sec(), p.x, p.y, _yaw(msg.pose.pose.orientation)
    if topic == GOAL:
        p = msg.pose.position
        return msg.header.stamp.to_sec(), p.x, p.y, msg.header.frame_id.lstrip("/")
    if topic == CONTACTS:
        return msg.header.stamp.to_sec(), [c.body for c in msg.contacts]
    if topic == ROAD:
        return msg.header.stamp.to_sec(), float(msg.found)
    if topic == ROSOUT:
        return msg.header.stamp.to_sec(), int(msg.level), str(msg.msg)
    if topic == CMD_VEL:
        return received, msg.linear.x
    return received, msg.data   # the speed limit (Float64, no header)


def report_from_bag(bag: Path, out_dir: Path, metrics: dict | None = None, scenario: str | None = None) -> Path:
    """The report of a bag into out_dir (metrics: as given, e.g. run_scenario's, or computed from the
    bag like bag_metrics does); returns report.html's path."""
    if metrics is None:
        from carolo_eval.offline import evaluate_bag

        metrics = evaluate_bag(bag, scenario)
    record = record_from_bag(bag)
    return write_report(out_dir, load_scenario(scenario or metrics["scenario_source"]), metrics, record)
