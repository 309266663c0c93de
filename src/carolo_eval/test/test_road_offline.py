"""Road detection through a whole overtaking manoeuvre, offline (the simulator's renderer along the
oracle's path), against the true markings."""
import pytest
from carolo_eval.road_offline import run_lap


@pytest.mark.parametrize("odometry", [True, False])
def test_lane_change_past_an_obstacle(odometry):
    """Overtaking a right-lane obstacle (the robot turns up to ~50° against the road), with and
    without odometry: never swapped, always found."""
    r = run_lap("obstacles_right", 18.0, 24.0, odometry=odometry)
    s = r.acc.summary()
    assert s.frames > 200 and s.detection_rate == 1.0 and s.swapped == 0
    assert s.median_error < 0.01 and s.p95_error < 0.03
