"""Ground-plane lookup table: for every image pixel of the crop, the point of the z = 0 plane of
base_footprint that it sees. Computed once from the intrinsics (camera_info) and the camera pose
(tf), so no camera pose is hard-coded anywhere and the per-frame projection is an array index.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MIN_RAY_DESCENT = 1e-3  # rays flatter than this never reach the ground within the crop


@dataclass(frozen=True)
class CropParams:
    """The ground region that is processed, in base_footprint [m]."""

    x_min: float = 0.30      # nearer points are hidden by the robot's own top plate
    x_max: float = 2.60      # beyond, an image row spans more than about 10 cm of ground
    y_max: float = 2.20      # |y| limit
    line_width: float = 0.05  # marking width [m]: sets the edge detector's kernel per image band
    point_spacing: float = 0.03  # projected edge pixels are thinned to about this spacing [m]

    def check(self) -> None:
        if not 0.0 <= self.x_min < self.x_max:
            raise ValueError(f"crop: need 0 <= x_min < x_max, got x_min={self.x_min}, x_max={self.x_max}")
        if self.y_max <= 0.0:
            raise ValueError(f"crop: y_max must be > 0, got {self.y_max}")
        if not 0.005 <= self.line_width <= 0.5:
            raise ValueError(f"crop: line_width must be within [0.005, 0.5] m, got {self.line_width}")
        if not 0.0 <= self.point_spacing <= 0.2:
            raise ValueError(f"crop: point_spacing must be within [0, 0.2] m, got {self.point_spacing}")


@dataclass(frozen=True)
class Band:
    """Image rows [row0, row1) of the crop processed with one top-hat kernel (width, height) in px."""

    row0: int
    row1: int
    kernel: tuple[int, int]


def _odd(v: float, lo: int) -> int:
    k = max(lo, int(np.ceil(v)))
    return k if k % 2 else k + 1


class GroundLookup:
    """Crop rectangle, ground coordinates of each crop pixel, sampling mask and edge kernels."""

    def __init__(self, K: np.ndarray, width: int, height: int, T_base_cam: np.ndarray,
                 crop: CropParams | None = None) -> None:
        self.crop = crop or CropParams()
        self.crop.check()
        K = np.asarray(K, float).reshape(3, 3)
        if K[0, 0] <= 0 or K[1, 1] <= 0:
            raise ValueError(f"camera_info: focal lengths must be > 0, got fx={K[0, 0]}, fy={K[1, 1]}")
        if width <= 0 or height <= 0:
            raise ValueError(f"camera_info: image size must be > 0, got {width}x{height}")
        self.K, self.width, self.height = K, int(width), int(height)
        self.T_base_cam = np.asarray(T_base_cam, float)
        gx, gy, hits = self._ground_of_pixels()
        c = self.crop
        inside = hits & (gx >= c.x_min) & (gx <= c.x_max) & (np.abs(gy) <= c.y_max)
        rows = np.flatnonzero(inside.any(axis=1))
        cols = np.flatnonzero(inside.any(axis=0))
        if rows.size == 0:
            raise ValueError(f"crop: no image pixel sees the ground within x [{c.x_min}, {c.x_max}] m, "
                             f"|y| <= {c.y_max} m (camera pose or crop wrong?)")
        self.rows = (int(rows[0]), int(rows[-1]) + 1)
        self.cols = (int(cols[0]), int(cols[-1]) + 1)
        sl = (slice(*self.rows), slice(*self.cols))
        self.gx = np.ascontiguousarray(gx[sl], np.float32)
        self.gy = np.ascontiguousarray(gy[sl], np.float32)
        self.inside = inside[sl]
        self.bands = self._bands()
        self.sample_mask = self.inside & self._thinning_mask()
        self.sample_index = np.flatnonzero(self.sample_mask)

    @property
    def shape(self) -> tuple[int, int]:
        return self.rows[1] - self.rows[0], self.cols[1] - self.cols[0]

    def _ground_of_pixels(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        uu, vv = np.meshgrid(np.arange(self.width, dtype=float), np.arange(self.height, dtype=float))
        rays = np.stack([uu, vv, np.ones_like(uu)], -1) @ np.linalg.inv(self.K).T
        R, t = self.T_base_cam[:3, :3], self.T_base_cam[:3, 3]
        if t[2] <= 0:
            raise ValueError(f"tf: the camera is {t[2]:.3f} m above the ground plane, must be > 0")
        d = rays @ R.T
        hits = d[..., 2] < -MIN_RAY_DESCENT
        lam = np.where(hits, -t[2] / np.where(hits, d[..., 2], -1.0), 0.0)
        return t[0] + lam * d[..., 0], t[1] + lam * d[..., 1], hits

    def _metres_per_pixel(self) -> tuple[np.ndarray, np.ndarray]:
        """Per crop row: median ground distance between horizontally and vertically adjacent pixels."""
        gx, gy, ok = self.gx.astype(float), self.gy.astype(float), self.inside
        du = np.hypot(np.diff(gx, axis=1), np.diff(gy, axis=1))
        dv = np.hypot(np.diff(gx, axis=0), np.diff(gy, axis=0))
        du = np.where(ok[:, 1:] & ok[:, :-1], du, np.nan)
        dv = np.vstack([dv, dv[-1:]])
        dv = np.where(ok, dv, np.nan)
        with np.errstate(all="ignore"):
            mu = np.nanmedian(du, axis=1)
            mv = np.nanmedian(dv, axis=1)
        mu = np.where(np.isfinite(mu), mu, np.nanmax(mu))
        mv = np.where(np.isfinite(mv), mv, np.nanmax(mv))
        return mu, mv

    def _bands(self) -> list[Band]:
        """Groups rows whose marking (line_width) spans the same number of pixels: the top-hat kernel
        is twice that extent, so any marking orientation fits the removed scale and nothing wider does."""
        mu, mv = self._metres_per_pixel()
        w = self.crop.line_width
        kx = [_odd(2.0 * w / m + 1.0, 3) for m in mu]
        ky = [_odd(2.0 * w / m + 1.0, 3) for m in mv]
        bands: list[Band] = []
        start = 0
        for r in range(1, len(kx) + 1):
            if r == len(kx) or (kx[r], ky[r]) != (kx[start], ky[start]):
                bands.append(Band(start, r, (kx[start], ky[start])))
                start = r
        return bands

    def _thinning_mask(self) -> np.ndarray:
        """Keeps rows and columns so that kept pixels lie about point_spacing apart on the ground."""
        sp = self.crop.point_spacing
        h, w = self.shape
        mask = np.zeros((h, w), bool)
        if sp <= 0:
            mask[:] = True
            return mask
        mu, _ = self._metres_per_pixel()
        last_x = np.inf
        for r in range(h - 1, -1, -1):  # bottom (near) to top (far)
            xs = self.gx[r][self.inside[r]]
            if xs.size == 0:
                continue
            x = float(np.median(xs))
            if abs(x - last_x) < sp:
                continue
            last_x = x
            step = max(1, int(sp / max(mu[r], 1e-6) / 2.0))  # 2 samples per spacing across a marking
            mask[r, ::step] = True
        return mask

    def project(self, edges: np.ndarray) -> np.ndarray:
        """Ground points (N×2, base_footprint) of the thinned edge pixels of a crop-sized mask."""
        if edges.shape != self.shape:
            raise ValueError(f"edge mask has shape {edges.shape}, the crop is {self.shape}")
        idx = self.sample_index[edges.reshape(-1)[self.sample_index] != 0]
        return np.column_stack([self.gx.reshape(-1)[idx], self.gy.reshape(-1)[idx]]).astype(np.float64)
