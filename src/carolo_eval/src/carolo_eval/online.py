"""The live side: subscribes the metric topics, feeds a ScenarioEvaluator and (optionally) writes
every message it receives into a bag, so the bag holds exactly what the evaluation saw (a separate
`rosbag record` starved of CPU at a high real-time factor drops messages). Used by the tester node
and by run_scenario."""
from __future__ import annotations

import threading
from pathlib import Path

import rosbag
import rospy
from actionlib_msgs.msg import GoalID
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped, Twist
from move_base_msgs.msg import MoveBaseActionGoal, MoveBaseActionResult
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as PathMsg
from rosgraph_msgs.msg import Log
from std_msgs.msg import Float64, String, UInt32

from carolo_eval.feed import CONTACTS, EKF_ODOM, GOAL_METHOD, MISS_COUNTER, ROAD, ROSOUT, SLAM_POSE, STATS, TRUTH, feed
from carolo_eval.metrics import ScenarioEvaluator
from carolo_msgs.msg import Contacts, Road

QUEUE = 2000  # large: a dropped truth sample would be missing from both the figures and the bag
METRIC_TYPES = {TRUTH: Odometry, CONTACTS: Contacts, ROAD: Road, STATS: String, ROSOUT: Log, MISS_COUNTER: UInt32,
                SLAM_POSE: PoseWithCovarianceStamped, EKF_ODOM: Odometry, GOAL_METHOD: String}
# recorded only: the navigation's context (the EKF's odometry against the truth, goals, plans, commands)
CONTEXT_TYPES = {"/move_base/goal": MoveBaseActionGoal,
                 "/move_base/result": MoveBaseActionResult, "/move_base/cancel": GoalID,
                 "/posefinder/goal": PoseStamped, "/cmd_vel": Twist,
                 "/move_base/GlobalPlanner/plan": PathMsg, "/move_base/TebLocalPlannerROS/local_plan": PathMsg,
                 "/move_base/TebLocalPlannerROS/speed_limit": Float64}


class OnlineEvaluator:
    def __init__(self, ev: ScenarioEvaluator, bag_path: Path | None = None) -> None:
        self.ev = ev
        self.lock = threading.Lock()
        self.bag = rosbag.Bag(str(bag_path), "w") if bag_path else None
        self.subs = [rospy.Subscriber(topic, cls, self._callback(topic, True), queue_size=QUEUE)
                     for topic, cls in METRIC_TYPES.items()]
        if self.bag is not None:
            self.subs += [rospy.Subscriber(topic, cls, self._callback(topic, False), queue_size=100)
                          for topic, cls in CONTEXT_TYPES.items()]

    def _callback(self, topic: str, evaluate: bool):
        def on_message(msg) -> None:
            received = rospy.Time.now()
            with self.lock:
                if self.bag is not None:
                    header = getattr(msg, "header", None)
                    stamp = header.stamp if header is not None and not header.stamp.is_zero() else received
                    self.bag.write(topic, msg, stamp)
                if evaluate:
                    feed(self.ev, topic, msg, received.to_sec())
        return on_message

    def write(self, topic: str, msg) -> None:
        """Write a message of run_scenario's own (run info, window) into the bag."""
        with self.lock:
            if self.bag is not None:
                self.bag.write(topic, msg, rospy.Time.now())

    def stop(self) -> None:
        with self.lock:
            self.ev.stop()

    def close(self) -> bool:
        """Unsubscribe and close the bag; True if a bag was written and closed."""
        for s in self.subs:
            s.unregister()
        with self.lock:
            if self.bag is None:
                return False
            self.bag.close()
            return True

    def result(self) -> dict:
        with self.lock:
            return self.ev.result()
