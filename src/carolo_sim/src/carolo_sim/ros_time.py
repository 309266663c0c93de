"""rospy time for the nodes that make the sim time themselves (the simulator, the camera renderer)."""
from __future__ import annotations

import rospy


def drop_own_clock_subscription() -> None:
    """Nodes driven by the simulator's clock set their rospy time themselves: receiving /clock over
    TCP costs the publisher a socket write and this process a thread wake-up per tick."""
    from rospy.impl import simtime
    sub = getattr(simtime, "_clock_sub", None)
    if sub is not None:
        sub.unregister()
        simtime._clock_sub = None


def set_own_time(now: rospy.Time) -> None:
    rospy.rostime._set_rostime(now)
