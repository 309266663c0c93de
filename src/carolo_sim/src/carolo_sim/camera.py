"""Camera rendering of the flat road by a planar homography, obstacles and roadside objects drawn on top.

The road surface is exact for a planar ground: a top-down texture of the course is warped into
the pinhole image with the ground-plane homography, so marking pixels land where the analytic
projection puts them (texture resolution well below one image pixel's ground footprint).
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np
from carolo_course.roadside import Block
from carolo_course.track import Obstacle, Track

ROAD_GRAY = 20
MARKING_GRAY = 235
OFFROAD_GRAY = 70
SKY_GRAY = 150
FILL_SHIFT = 4  # cv2 fixed-point bits: polygons are drawn with 1/16-texel precision
OBSTACLE_RGB = (190, 120, 60)
ROADSIDE_RGB = (110, 140, 170)  # blue-grey: not an obstacle's brown, darker than a marking

BoxLike = Obstacle | Block  # x, y, yaw, length, width, height and corners()


@dataclass(frozen=True)
class PinholeCamera:
    """Pinhole intrinsics; pixel centres at integer coordinates (OpenCV/ROS convention)."""

    width: int
    height: int
    hfov: float

    @property
    def fx(self) -> float:
        return (self.width / 2.0) / math.tan(self.hfov / 2.0)

    @property
    def K(self) -> np.ndarray:
        return np.array([[self.fx, 0.0, (self.width - 1) / 2.0],
                         [0.0, self.fx, (self.height - 1) / 2.0],
                         [0.0, 0.0, 1.0]])

    def project(self, T_cam_world: np.ndarray, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (N×2) of world points (N×3) and their depth along the optical axis."""
        pc = pts @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
        z = pc[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = (pc[:, :2] / z[:, None]) * self.fx + self.K[:2, 2]
        return uv, z


class RoadTexture:
    """Top-down grayscale image of the course: black road, white solid borders, dashed middle."""

    def __init__(self, track: Track, resolution: float = 0.003, margin: float = 3.0) -> None:
        self.track = track
        self.resolution = resolution
        x0, y0, x1, y1 = track.bounds(margin)
        self.origin = (x0, y0)
        w = int(math.ceil((x1 - x0) / resolution)) + 1
        h = int(math.ceil((y1 - y0) / resolution)) + 1
        self.image = np.full((h, w), OFFROAD_GRAY, np.uint8)
        lw = track.lane_width
        road_half = lw + track.marking_width / 2 + 0.05
        self._band(0.0, track.length, -road_half, road_half, ROAD_GRAY)
        half_mark = track.marking_width / 2
        for off in (-lw, lw):
            self._band(0.0, track.length, off - half_mark, off + half_mark, MARKING_GRAY)
        dash, gap = track.middle_dash
        s = 0.0
        while s < track.length - 1e-9:
            self._band(s, min(s + dash, track.length), -half_mark, half_mark, MARKING_GRAY)
            s += dash + gap

    @classmethod
    def from_image(cls, image: np.ndarray, origin: tuple[float, float], resolution: float) -> RoadTexture:
        """A texture made elsewhere (see carolo_sim.camera_scene)."""
        if image.ndim != 2 or image.dtype != np.uint8 or image.size == 0:
            raise ValueError("road texture: expected a non-empty 8-bit grayscale image")
        if not resolution > 0:
            raise ValueError(f"road texture: resolution must be > 0, got {resolution}")
        tex = cls.__new__(cls)
        tex.track, tex.resolution, tex.origin, tex.image = None, resolution, origin, image
        return tex

    def world_to_texel(self) -> np.ndarray:
        """3×3 map from world (x, y, 1) to texel coordinates."""
        r = self.resolution
        return np.array([[1 / r, 0, -self.origin[0] / r], [0, 1 / r, -self.origin[1] / r], [0, 0, 1]])

    def _band(self, s0: float, s1: float, off0: float, off1: float, value: int) -> None:
        step = 0.01
        n = max(2, int(math.ceil((s1 - s0) / step)) + 1)
        s = np.linspace(s0, s1, n)
        if self.track.closed:
            s = np.minimum(s, self.track.length * (1 - 1e-12))
        xa, ya, _ = self.track.pose_at(s, off0)
        xb, yb, _ = self.track.pose_at(s, off1)
        # split long bands so each polygon stays simple (no self-overlap across a full lap)
        chunk = 200
        for i in range(0, n - 1, chunk):
            j = min(i + chunk, n - 1) + 1
            poly = np.concatenate([np.column_stack([xa[i:j], ya[i:j]]),
                                   np.column_stack([xb[i:j], yb[i:j]])[::-1]])
            tex = (poly - np.array(self.origin)) / self.resolution
            pts = np.round(tex * (1 << FILL_SHIFT)).astype(np.int32)
            cv2.fillPoly(self.image, [pts], int(value), lineType=cv2.LINE_8, shift=FILL_SHIFT)


def _clip_near(poly: np.ndarray, z_near: float) -> np.ndarray:
    """Sutherland–Hodgman clip of a polygon in camera coordinates against z >= z_near."""
    out = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        ina, inb = a[2] >= z_near, b[2] >= z_near
        if ina:
            out.append(a)
        if ina != inb:
            t = (z_near - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
    return np.array(out)


def _clip_half_plane(poly: np.ndarray, a: float, b: float, c: float) -> np.ndarray:
    """Sutherland–Hodgman clip of a 2-D polygon against a·x + b·y + c >= 0."""
    out = []
    f = poly @ np.array([a, b]) + c
    n = len(poly)
    for i in range(n):
        j = (i + 1) % n
        if f[i] >= 0:
            out.append(poly[i])
        if (f[i] >= 0) != (f[j] >= 0):
            out.append(poly[i] + f[i] / (f[i] - f[j]) * (poly[j] - poly[i]))
    return np.array(out)


class CameraRenderer:
    """Renders 8-bit RGB frames of the road, obstacles, roadside objects and the robot's own top plate.

    The roadside objects are static scenery given once; the obstacles are given with each frame."""

    def __init__(self, camera: PinholeCamera, texture: RoadTexture, noise_sigma: float = 0.0,
                 seed: int = 0, body_radius: float = 0.0, body_height: float = 0.0,
                 obstacle_color: tuple[int, int, int] = OBSTACLE_RGB, max_view_distance: float = 12.0,
                 roadside: Sequence[Block] = (), roadside_color: tuple[int, int, int] = ROADSIDE_RGB) -> None:
        self.max_view_distance = max_view_distance
        self.roadside = list(roadside)
        self.roadside_color = np.array(roadside_color, float)
        self.camera = camera
        self.texture = texture
        self.noise_sigma = noise_sigma
        self.rng = np.random.default_rng(seed)
        self.body_radius = body_radius
        self.body_height = body_height
        self.obstacle_color = np.array(obstacle_color, float)
        self._noise_bank: list[tuple[np.ndarray, np.ndarray]] = []
        if noise_sigma > 0:
            for _ in range(6):
                n = np.round(self.rng.normal(0.0, noise_sigma * 255.0,
                                             (camera.height * 2, camera.width, 3)))
                n = np.clip(n, -255, 255)
                self._noise_bank.append((np.maximum(n, 0).astype(np.uint8),
                                         np.maximum(-n, 0).astype(np.uint8)))

    def ground_homography(self, T_cam_world: np.ndarray) -> np.ndarray:
        """Homography from texel coordinates to image pixels for the z = 0 plane."""
        Rt = T_cam_world[:3, [0, 1, 3]]
        H_world = self.camera.K @ Rt
        return H_world @ np.linalg.inv(self.texture.world_to_texel())

    def render(self, T_world_cam: np.ndarray, T_world_base: np.ndarray | None = None,
               obstacles: list[Obstacle] | None = None) -> np.ndarray:
        cam = self.camera
        T_cam_world = np.linalg.inv(T_world_cam)
        H = self.ground_homography(T_cam_world)
        # nearest texel: the texture is finer than a third of a pixel's ground footprint, so this stays
        # within the 1 px geometric bound at half the cost of bilinear sampling
        gray = cv2.warpPerspective(self.texture.image, H, (cam.width, cam.height), flags=cv2.INTER_NEAREST,
                                   borderMode=cv2.BORDER_CONSTANT, borderValue=OFFROAD_GRAY)
        self._mask_sky(gray, T_world_cam)
        img = cv2.cvtColor(gray, cv2.COLOR_GRAY2RGB)
        if T_world_base is not None and self.body_radius > 0:
            self._draw_body(img, T_cam_world, T_world_base)
        for ob, colour in self._visible_boxes(T_cam_world, obstacles or []):
            self._draw_box(img, T_cam_world, ob, colour)
        if self._noise_bank:
            pos, neg = self._noise_bank[int(self.rng.integers(len(self._noise_bank)))]
            r = int(self.rng.integers(cam.height))
            cv2.add(img, pos[r:r + cam.height], dst=img)
            cv2.subtract(img, neg[r:r + cam.height], dst=img)
        return img

    def _mask_sky(self, gray: np.ndarray, T_world_cam: np.ndarray) -> None:
        """Pixels whose ray does not descend to the ground show a uniform sky.

        The ray of pixel (u, v) descends where a·u + b·v + c < 0 (linear in u, v), so the sky is the
        image rectangle clipped to a half-plane: one polygon fill instead of a test per pixel."""
        a, b, c = np.linalg.inv(self.camera.K).T @ T_world_cam[2, :3]
        h, w = gray.shape
        rect = np.array([[-0.5, -0.5], [w - 0.5, -0.5], [w - 0.5, h - 0.5], [-0.5, h - 0.5]])
        poly = _clip_half_plane(rect, a, b, c + 1e-6)
        if len(poly) >= 3:
            pts = np.round(poly * (1 << FILL_SHIFT)).astype(np.int32)
            cv2.fillPoly(gray, [pts], SKY_GRAY, lineType=cv2.LINE_8, shift=FILL_SHIFT)

    def _fill_world_polygon(self, img: np.ndarray, T_cam_world: np.ndarray, poly_world: np.ndarray,
                            color: np.ndarray) -> None:
        pc = poly_world @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
        pc = _clip_near(pc, 0.02)
        if len(pc) < 3:
            return
        uv = pc[:, :2] / pc[:, 2:3] * self.camera.fx + self.camera.K[:2, 2]
        lim = 1e5
        if np.any(np.abs(uv) > lim):
            uv = np.clip(uv, -lim, lim)
        pts = np.round(uv * (1 << FILL_SHIFT)).astype(np.int32)
        cv2.fillPoly(img, [pts], tuple(int(c) for c in color), lineType=cv2.LINE_8, shift=FILL_SHIFT)

    def _visible_boxes(self, T_cam_world: np.ndarray, obstacles: Sequence[Obstacle]
                       ) -> list[tuple[BoxLike, np.ndarray]]:
        """The boxes that may be in view with their colour, the farthest first: without a depth
        buffer, nearer boxes (the blocks of a wall along a curve) must paint over farther ones."""
        cam_pos = -T_cam_world[:3, :3].T @ T_cam_world[:3, 3]
        boxes = [(ob, self.obstacle_color) for ob in obstacles] + [(b, self.roadside_color) for b in self.roadside]
        visible = [(float(np.linalg.norm(np.array([ob.x, ob.y, ob.height / 2]) - cam_pos)), k)
                   for k, (ob, _) in enumerate(boxes) if self._may_be_visible(T_cam_world, ob)]
        return [boxes[k] for _, k in sorted(visible, key=lambda v: -v[0])]

    def _may_be_visible(self, T_cam_world: np.ndarray, ob: BoxLike) -> bool:
        """Cheap cull: the box's bounding sphere lies at least partly in front of the camera and
        within the distance where the ground is still in view."""
        centre = T_cam_world[:3, :3] @ np.array([ob.x, ob.y, ob.height / 2]) + T_cam_world[:3, 3]
        radius = 0.5 * math.sqrt(ob.length ** 2 + ob.width ** 2 + ob.height ** 2)
        return centre[2] > -radius and float(np.linalg.norm(centre)) < self.max_view_distance + radius

    def _draw_box(self, img: np.ndarray, T_cam_world: np.ndarray, ob: BoxLike, colour: np.ndarray) -> None:
        base = ob.corners()
        bottom = np.column_stack([base, np.zeros(4)])
        top = np.column_stack([base, np.full(4, ob.height)])
        faces = [top] + [np.array([bottom[i], bottom[(i + 1) % 4], top[(i + 1) % 4], top[i]])
                         for i in range(4)]
        cam_pos = -T_cam_world[:3, :3].T @ T_cam_world[:3, 3]
        centre = np.array([ob.x, ob.y, ob.height / 2])
        visible = []
        for k, f in enumerate(faces):
            fc = f.mean(axis=0)
            normal = fc - centre
            if np.dot(normal, cam_pos - fc) > 0:
                shade = 1.0 if k == 0 else 0.6 + 0.1 * k
                visible.append((np.linalg.norm(cam_pos - fc), f, shade))
        for _, f, shade in sorted(visible, key=lambda v: -v[0]):
            self._fill_world_polygon(img, T_cam_world, f, np.clip(colour * shade, 0, 255))

    def _draw_body(self, img: np.ndarray, T_cam_world: np.ndarray, T_world_base: np.ndarray) -> None:
        ang = np.linspace(0, 2 * math.pi, 48, endpoint=False)
        circle = np.column_stack([self.body_radius * np.cos(ang), self.body_radius * np.sin(ang),
                                  np.full_like(ang, self.body_height), np.ones_like(ang)])
        world = (circle @ T_world_base.T)[:, :3]
        self._fill_world_polygon(img, T_cam_world, world, np.array([45.0, 45.0, 50.0]))
