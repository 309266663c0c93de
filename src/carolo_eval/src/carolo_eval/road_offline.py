"""An oracle-like lap without the physics simulator: the robot follows the oracle's lane target
(with a lateral and heading wobble), frames come from the simulator's renderer, odometry is exact
(or perturbed), and every road is evaluated against the true markings."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
from carolo_course.road_truth import Accumulator, FrameEval, MarkingTruth, evaluate_frame
from carolo_sim.oracle import OracleDriver
from carolo_sim.synthetic import SyntheticCamera
from road_detection.pipeline import RoadDetector


@dataclass
class LapResult:
    acc: Accumulator
    cpu_ms: list[float] = field(default_factory=list)
    failures: list[tuple[float, FrameEval]] = field(default_factory=list)  # (s, frame) not found or swapped


def run_lap(scenario: str = "default", s_from: float = 0.0, s_to: float | None = None, speed: float = 0.7,
            rate: float = 30.0, offset_wobble: float = 0.08, yaw_wobble: float = 0.05, noise: bool = True,
            odom_scale_error: float = 0.0, seed: int = 0, cam: SyntheticCamera | None = None,
            odometry: bool = True) -> LapResult:
    cam = cam or SyntheticCamera(scenario, noise=noise, seed=seed)
    track = cam.scenario.track
    det = RoadDetector(cam.K, cam.camera.width, cam.camera.height, cam.T_base_cam)
    truth = MarkingTruth(track)
    oracle = OracleDriver(cam.scenario)
    view = (det.lookup.crop.x_min, det.lookup.crop.x_max)
    res = LapResult(Accumulator())
    prev = None
    s_end = track.length if s_to is None else s_to
    for s in np.arange(s_from, s_end, speed / rate):
        def offset(a: float) -> float:
            return oracle.target_offset(a) + offset_wobble * math.sin(0.9 * a)

        # heading along the lateral path (lane changes turn the robot against the road)
        slope = (offset(float(s) + 0.05) - offset(float(s) - 0.05)) / 0.1
        T = cam.pose_on_track(float(s), offset(float(s)), math.atan(slope) + yaw_wobble * math.sin(1.3 * s))
        img = cam.render(T)
        inc = None
        if prev is not None and odometry:
            inc = np.linalg.inv(prev) @ T
            inc[:2, 2] *= 1.0 + odom_scale_error
        t0 = time.process_time()
        out = det.process(img, "rgb8", img.shape[1], img.shape[0], img.shape[1] * 3, inc)
        res.cpu_ms.append(1000 * (time.process_time() - t0))
        prev = T
        ev = evaluate_frame(out.road, truth, T, view)
        res.acc.add(ev)
        if not ev.found or ev.swapped:
            res.failures.append((float(s), ev))
    return res
