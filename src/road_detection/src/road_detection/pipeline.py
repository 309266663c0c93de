"""The whole chain without ROS: image -> edges -> ground points -> tracked road -> message model."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from road_detection.edges import EdgeDetector, ImageFormatError, to_gray
from road_detection.ground_lookup import CropParams, GroundLookup
from road_detection.road_model import RoadEstimate, RoadTracker, TrackerParams
from road_detection.road_output import Road, build_road


@dataclass
class FrameResult:
    edges: np.ndarray        # crop-sized edge mask (uint8)
    points: np.ndarray       # ground points (N×2) in base_footprint
    estimate: RoadEstimate
    road: Road


class RoadDetector:
    def __init__(self, K: np.ndarray, width: int, height: int, T_base_cam: np.ndarray,
                 crop: CropParams | None = None, tracker: TrackerParams | None = None,
                 edge_threshold: int = 60) -> None:
        self.lookup = GroundLookup(K, width, height, T_base_cam, crop)
        self.edges = EdgeDetector(self.lookup, edge_threshold)
        c = self.lookup.crop
        self.tracker = RoadTracker(tracker, (c.x_min, c.x_max))

    def process_gray(self, gray: np.ndarray, T_prev_curr: np.ndarray | None = None) -> FrameResult:
        """A full gray frame (camera_info size)."""
        return self._process_crop(self.edges.crop(gray), T_prev_curr)

    def _process_crop(self, gray_crop: np.ndarray, T_prev_curr: np.ndarray | None) -> FrameResult:
        edges = self.edges.detect(gray_crop)
        points = self.lookup.project(edges)
        self.tracker.predict(T_prev_curr)
        est = self.tracker.update(points)
        return FrameResult(edges, points, est, build_road(est))

    def process(self, data: bytes | np.ndarray, encoding: str, width: int, height: int, step: int,
                T_prev_curr: np.ndarray | None = None) -> FrameResult:
        lk = self.lookup
        if (width, height) != (lk.width, lk.height):
            raise ImageFormatError(f"image is {width}x{height}, camera_info says {lk.width}x{lk.height}")
        return self._process_crop(to_gray(data, encoding, width, height, step, lk.rows, lk.cols), T_prev_curr)
