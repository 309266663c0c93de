#!/usr/bin/env python3
"""Runs the C++ benchmark bench_camera_renderer: one 640x480 frame of the default course (the road
texture's warp, the top plate, a box in view, noise σ 0.007) on one thread.

Goal <= 3.3 ms: one core then keeps the 30 Hz camera at 10x real time.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

from carolo_course.track import load_track
from carolo_sim.camera import RoadTexture
from carolo_sim.camera_scene import store_texture
from carolo_testing.bench_util import run_cpp_bench

GOAL_MS = 3.3


def main() -> None:
    texture = RoadTexture(load_track("default"), 0.003)
    with tempfile.TemporaryDirectory() as tmp:
        path = store_texture(texture.image, Path(tmp))
        # the robot drives the first 3 m of the course's opening straight in the right lane
        r = run_cpp_bench("carolo_sim", "bench_camera_renderer", "camera",
                          "one 640x480 camera frame of the default course, noise 0.007, one thread", GOAL_MS,
                          [str(path), repr(texture.origin[0]), repr(texture.origin[1]), repr(texture.resolution),
                           "600", "0.007", "1"])
    print(f"{'benchmark':<10}{'median ms':>12}{'p95 ms':>10}{'goal ms':>10}")
    print(f"{'camera':<10}{r['median_ms']:>12.3f}{r['p95_ms']:>10.3f}{GOAL_MS:>10.2f}")


if __name__ == "__main__":
    main()
