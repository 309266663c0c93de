"""2D lidar model: ideal ranges from ray casts, then noise, quantisation and mixed pixels.

Mixed pixels: where neighbouring beams see surfaces at different depths, the beams next to the
edge on the far side may return a range between the near and the far surface (the veil that
laser_filters' ScanShadowsFilter removes). Nowhere else are ranges displaced beyond the noise.
"""
from __future__ import annotations

import numpy as np
from carolo_course.config import Lidar

NO_BACKGROUND_DEPTH = 1.5  # m behind the edge a veil reaches when nothing is behind it


class LidarModel:
    def __init__(self, cfg: Lidar, rng: np.random.Generator) -> None:
        self.cfg = cfg
        self.rng = rng
        self.angles = np.linspace(cfg.angle_min, cfg.angle_max, cfg.samples)
        self.increment = (cfg.angle_max - cfg.angle_min) / (cfg.samples - 1)

    def directions(self) -> np.ndarray:
        return np.column_stack([np.cos(self.angles), np.sin(self.angles)])

    def apply(self, ideal: np.ndarray) -> np.ndarray:
        """Measured ranges from ideal ones (inf = no return within range_max)."""
        c = self.cfg
        r = ideal.astype(float).copy()
        hit = np.isfinite(r)
        self._mixed_pixels(r, hit)
        if c.noise_sigma > 0:
            r[hit] += self.rng.normal(0.0, c.noise_sigma, int(hit.sum()))
        if c.resolution > 0:
            r[hit] = np.round(r[hit] / c.resolution) * c.resolution
        r[hit & (r < c.range_min)] = -np.inf
        r[hit & (r > c.range_max)] = np.inf
        return r

    def _mixed_pixels(self, r: np.ndarray, hit: np.ndarray) -> None:
        c = self.cfg
        if c.edge_probability <= 0 or c.edge_max_points <= 0:
            return
        depth = np.where(hit, r, np.inf)
        finite_depth = np.where(hit, r, c.range_max + NO_BACKGROUND_DEPTH)
        jumps = np.nonzero(np.abs(np.diff(finite_depth)) > c.edge_min_jump)[0]
        ideal = depth.copy()
        for i in jumps:
            a, b = ideal[i], ideal[i + 1]
            if not (np.isfinite(a) or np.isfinite(b)):
                continue
            if a < b:
                near, step, start = a, 1, i + 1
            else:
                near, step, start = b, -1, i
            for k in range(c.edge_max_points):
                j = start + k * step
                if j < 0 or j >= len(r) or ideal[j] <= near + c.edge_min_jump:
                    break
                if self.rng.random() > c.edge_probability * (0.5 ** k):
                    break
                far = ideal[j] if np.isfinite(ideal[j]) else near + NO_BACKGROUND_DEPTH
                r[j] = near + self.rng.uniform(0.1, 0.9) * (far - near)
                hit[j] = True
