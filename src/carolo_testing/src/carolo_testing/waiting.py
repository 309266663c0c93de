"""Waiting on a condition in wall time, for tests and benchmarks (instead of bare sleeps)."""
from __future__ import annotations

import time
from collections.abc import Callable


def wait_until(condition: Callable[[], object], what: str, timeout: float = 60.0, poll: float = 0.01) -> None:
    """Polls `condition` until it holds; AssertionError naming `what` after `timeout` s or at ROS shutdown."""
    import rospy

    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(poll)
