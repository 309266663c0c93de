"""Comparison of two runs' road messages (live vs. replayed from a bag), frame by frame."""
from __future__ import annotations

import numpy as np

LINES = ("lineLeft", "lineMiddle", "lineRight", "laneLeft", "laneRight")


def line_difference(a, b) -> float:  # noqa: ANN001 - carolo_msgs/RoadLine
    """Largest lateral difference of two polynomials over their common domain; inf if only one is valid."""
    if a.valid != b.valid:
        return float("inf")
    if not a.valid:
        return 0.0
    x0, x1 = max(a.x_min, b.x_min), min(a.x_max, b.x_max)
    if x1 <= x0:
        return float("inf")
    x = np.linspace(x0, x1, 20)
    P = np.polynomial.polynomial
    return float(np.abs(P.polyval(x, a.coefficients) - P.polyval(x, b.coefficients)).max())


def compare_roads(live: dict, replayed: dict) -> dict:
    """live, replayed: stamp -> carolo_msgs/Road."""
    common = sorted(set(live) & set(replayed))
    found_equal = identical = 0
    diffs = []
    for t in common:
        a, b = live[t], replayed[t]
        if a.found != b.found:
            continue
        found_equal += 1
        if not a.found:
            identical += 1
            continue
        diffs.append(max(line_difference(getattr(a, n), getattr(b, n)) for n in LINES))
        identical += int(all(list(getattr(a, n).coefficients) == list(getattr(b, n).coefficients) for n in LINES))
    return {"recorded": len(live), "replayed": len(replayed), "common": len(common), "found_equal": found_equal,
            "identical": identical, "max_difference_m": float(max(diffs, default=0.0)),
            "median_difference_m": float(np.median(diffs)) if diffs else 0.0}
