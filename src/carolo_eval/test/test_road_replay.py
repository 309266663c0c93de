"""The replay comparison of two recorded road streams sees every difference."""
import numpy as np
from carolo_eval.road_replay import compare_roads

from carolo_msgs.msg import Road as RoadMsg


def test_replay_comparison_sees_differences():
    def road(offset: float, found: bool = True) -> RoadMsg:
        m = RoadMsg(found=found)
        for name in ("lineLeft", "lineMiddle", "lineRight", "laneLeft", "laneRight"):
            line = getattr(m, name)
            line.valid, line.coefficients, line.x_min, line.x_max = found, [offset, 0.1], 0.3, 2.5
        return m

    live = {0.0: road(0.0), 0.1: road(0.0), 0.2: road(0.0, False)}
    same = compare_roads(live, {0.0: road(0.0), 0.1: road(0.0), 0.2: road(0.0, False)})
    assert same["identical"] == 3 and same["max_difference_m"] == 0.0
    diff = compare_roads(live, {0.0: road(0.002), 0.1: road(0.0, False)})
    assert diff["common"] == 2 and diff["found_equal"] == 1 and np.isclose(diff["max_difference_m"], 0.002)
