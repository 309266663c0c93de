"""What the camera renderer needs to draw a frame, as one ROS parameter (`simulator/camera_scene`).

The simulator builds the road texture and publishes this description; the camera renderer (C++
`camera_renderer` or Python `camera_renderer_py`) draws from it alone, so both show the same world.
The texture is stored once per distinct course as a PNG named by its content hash.
"""
from __future__ import annotations

import hashlib
import math
import os
import tempfile
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from carolo_sim.camera import CameraRenderer, PinholeCamera, RoadTexture
from carolo_course.config import RobotConfig
from carolo_course.faults import Fault
from carolo_course.track import Obstacle, Scenario

FOREVER = 1e12  # s: the end of an open-ended fault window (XML-RPC has no infinity)


def default_cache_dir() -> Path:
    return Path(os.environ.get("ROS_HOME", Path.home() / ".ros")) / "carolo_sim"


def store_texture(image: np.ndarray, cache_dir: Path) -> Path:
    """The texture as `road_<hash>.png` in cache_dir (written only if missing, atomically)."""
    cache_dir.mkdir(parents=True, exist_ok=True)
    digest = hashlib.sha1(image.tobytes() + repr(image.shape).encode()).hexdigest()[:20]
    path = cache_dir / f"road_{digest}.png"
    if not path.exists():
        tmp = cache_dir / f".road_{digest}.{os.getpid()}.png"
        if not cv2.imwrite(str(tmp), image, [cv2.IMWRITE_PNG_COMPRESSION, 1]):
            raise OSError(f"camera scene: cannot write the road texture to {tmp}")
        os.replace(tmp, path)
    return path


def camera_scene(scenario: Scenario, cfg: RobotConfig, seed: int, cache_dir: Path | None = None,
                 max_view_distance: float = 12.0) -> dict[str, Any]:
    c, g = cfg.camera, cfg.geometry
    texture = RoadTexture(scenario.track, c.texture_resolution)
    try:
        path = store_texture(texture.image, cache_dir or default_cache_dir())
    except OSError:
        if cache_dir is not None:
            raise
        # a read-only ROS_HOME: the system's temporary directory serves as well
        path = store_texture(texture.image, Path(tempfile.gettempdir()) / "carolo_sim")
    dark = [[f.start, min(f.start + f.duration, FOREVER)] for f in scenario.faults if f.sensor == "camera"]
    return {
        "texture": str(path), "texture_origin": [float(v) for v in texture.origin],
        "texture_resolution": float(texture.resolution),
        "width": int(c.width), "height": int(c.height), "hfov": float(c.hfov),
        "noise_sigma": float(c.noise_sigma), "seed": int(seed) + 1,
        "body_radius": float(g.base_radius), "body_height": float(g.base_z + g.base_height),
        "max_view_distance": float(max_view_distance),
        "obstacles": [[ob.x, ob.y, ob.yaw, ob.length, ob.width, ob.height] for ob in scenario.obstacles],
        "dark_windows": dark,
    }


def _number(scene: dict[str, Any], key: str, where: str) -> float:
    if key not in scene:
        raise ValueError(f"{where}/{key}: missing")
    v = scene[key]
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise ValueError(f"{where}/{key}: expected a finite number, got {v!r}")
    return float(v)


def _rows(scene: dict[str, Any], key: str, width: int, where: str) -> list[list[float]]:
    rows = scene.get(key, [])
    if not isinstance(rows, list):
        raise ValueError(f"{where}/{key}: expected a list, got {rows!r}")
    for i, row in enumerate(rows):
        if not (isinstance(row, list) and len(row) == width
                and all(isinstance(v, int | float) and not isinstance(v, bool) for v in row)):
            raise ValueError(f"{where}/{key}[{i}]: expected a list of {width} numbers, got {row!r}")
    return [[float(v) for v in row] for row in rows]


def renderer_from_scene(scene: dict[str, Any], where: str = "camera_scene"
                        ) -> tuple[CameraRenderer, list[Obstacle], list[Fault]]:
    """The Python renderer for a scene parameter; ValueError names the bad field."""
    if not isinstance(scene, dict):
        raise ValueError(f"{where}: expected a dictionary, got {type(scene).__name__}")
    path = scene.get("texture")
    image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE) if isinstance(path, str) else None
    if image is None:
        raise ValueError(f"{where}/texture: cannot read an image from {path!r}")
    origin = scene.get("texture_origin")
    if not (isinstance(origin, list) and len(origin) == 2):
        raise ValueError(f"{where}/texture_origin: expected [x, y], got {origin!r}")
    texture = RoadTexture.from_image(image, (float(origin[0]), float(origin[1])),
                                     _number(scene, "texture_resolution", where))
    cam = PinholeCamera(int(_number(scene, "width", where)), int(_number(scene, "height", where)),
                        _number(scene, "hfov", where))
    renderer = CameraRenderer(cam, texture, _number(scene, "noise_sigma", where), int(_number(scene, "seed", where)),
                              _number(scene, "body_radius", where), _number(scene, "body_height", where),
                              max_view_distance=_number(scene, "max_view_distance", where))
    obstacles = [Obstacle(0.0, "", length, width, height, 0.0, x, y, yaw)
                 for x, y, yaw, length, width, height in _rows(scene, "obstacles", 6, where)]
    faults = [Fault("camera", a, b - a) for a, b in _rows(scene, "dark_windows", 2, where)]
    return renderer, obstacles, faults
