"""The thesis's rosbag analysis: the same metrics from a recorded bag."""
from __future__ import annotations

import json
import math
from pathlib import Path

import rosbag
from carolo_course.track import load_scenario

from carolo_eval.feed import METRIC_TOPICS, RUN_INFO, TRUTH, WINDOW, feed
from carolo_eval.metrics import EvalParams, ScenarioEvaluator, Window


class BagError(RuntimeError):
    pass


def run_info(bag: rosbag.Bag) -> tuple[dict | None, Window | None]:
    """The run description and the online evaluation window run_scenario recorded in the bag."""
    info = window = None
    for topic, msg, _ in bag.read_messages(topics=[RUN_INFO, WINDOW]):
        data = json.loads(msg.data)
        if topic == RUN_INFO:
            info = data
        elif data.get("stop") is not None:
            window = Window(float(data["start"]), float(data["stop"]))
    return info, window


def truth_samples(path: Path, window: Window) -> int:
    """Ground-truth messages in the bag stamped inside the window (fewer than were evaluated
    online would make the bag's metrics differ)."""
    with rosbag.Bag(str(path)) as bag:
        return sum(1 for _, msg, _ in bag.read_messages(topics=[TRUTH])
                   if window.contains(msg.header.stamp.to_sec()))


def evaluate_bag(path: Path, scenario: str | None = None, window: Window | None = None,
                 params: EvalParams | None = None) -> dict:
    """Metrics of a bag; the scenario, parameters and window default to what the bag recorded."""
    try:
        bag = rosbag.Bag(str(path))
    except (OSError, rosbag.ROSBagException) as e:
        raise BagError(f"{path}: cannot open the bag: {e}") from e
    with bag:
        info, recorded_window = run_info(bag)
        scenario = scenario or (info or {}).get("scenario")
        if scenario is None:
            raise BagError(f"{path}: no {RUN_INFO} in the bag; give the scenario")
        if params is None:
            params = EvalParams(**info["params"]) if info and "params" in info else EvalParams()
        window = window or recorded_window or Window(-math.inf, math.inf)
        laps = (info or {}).get("laps")
        ev = ScenarioEvaluator(load_scenario(scenario), params, window, int(laps) if laps else None)
        # each topic in its own time order (the bag interleaves by arrival)
        for topic, msg, t in bag.read_messages(topics=METRIC_TOPICS):
            feed(ev, topic, msg, t.to_sec())
    ev.stop()
    return ev.result()
