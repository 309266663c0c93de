"""Routes ROS messages (live or from a bag) into a ScenarioEvaluator, by topic. It reads message
fields only, so the online tester and the offline bag analysis share it exactly."""
from __future__ import annotations

import json
from typing import Any

from carolo_eval.metrics import ScenarioEvaluator

TRUTH = "/ground_truth/odom"
CONTACTS = "/ground_truth/contacts"
ROAD = "/roadDetection/road"
STATS = "/simulator/stats"
ROSOUT = "/rosout_agg"
MISS_COUNTER = "/move_base/controller_rate_misses"
SLAM_POSE = "/slam/pose"
EKF_ODOM = "/odometry/filtered"
GOAL_METHOD = "/posefinder/method"
RUN_INFO = "/eval/run_info"
WINDOW = "/eval/window"

# the topics bag_metrics reads (run_scenario also records the navigation context, see online.py)
METRIC_TOPICS = [TRUTH, CONTACTS, ROAD, STATS, ROSOUT, MISS_COUNTER, SLAM_POSE, EKF_ODOM, GOAL_METHOD, RUN_INFO,
                 WINDOW]


def feed(ev: ScenarioEvaluator, topic: str, msg: Any, received: float) -> None:
    """Pass one message of a metric topic to the evaluator (other topics are ignored); `received` is
    the (sim) time it arrived, which stamps messages without a header (the bag's time offline)."""
    if topic == TRUTH:
        p = msg.pose.pose.position
        ev.add_pose(msg.header.stamp.to_sec(), p.x, p.y)
    elif topic == CONTACTS:
        ev.add_contact(msg.header.stamp.to_sec(), [c.body for c in msg.contacts])
    elif topic == ROAD:
        ev.add_road(msg.header.stamp.to_sec(), msg.found)
    elif topic == STATS:
        stats = parse_stats(msg.data)
        if stats is not None:
            ev.add_stats(*stats)
    elif topic == ROSOUT:
        ev.add_log(msg.header.stamp.to_sec(), int(msg.level), str(msg.msg))
    elif topic == SLAM_POSE:
        p = msg.pose.pose.position
        ev.add_estimate("slam", msg.header.stamp.to_sec(), p.x, p.y)
    elif topic == EKF_ODOM:
        p = msg.pose.pose.position
        ev.add_estimate("ekf", msg.header.stamp.to_sec(), p.x, p.y)
    elif topic == GOAL_METHOD:
        ev.add_goal_method(received, msg.data)
    elif topic == MISS_COUNTER:
        # no header: the value counts while the evaluation runs (up to its last truth sample)
        if not ev.stopped and not (ev.started and ev.t_last >= ev.window.stop):
            ev.add_miss_counter(ev.t_last if ev.started else ev.window.start, int(msg.data))


def parse_stats(text: str) -> tuple[float, float] | None:
    """(sim time, achieved real-time factor) of a /simulator/stats JSON report."""
    try:
        data = json.loads(text)
        return float(data["sim_time"]), float(data["real_time_factor"])
    except (ValueError, KeyError, TypeError):
        return None
