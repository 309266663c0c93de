"""What the camera renderer needs to draw a frame, as one ROS parameter (`simulator/camera_scene`).

The simulator builds the road texture and publishes this description; the camera renderer (C++
`camera_renderer` or Python `camera_renderer_py`) draws from it alone, so both show the same world.
The texture is stored once per distinct course as a PNG named by its content hash.
"""
from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from carolo_course.config import RobotConfig
from carolo_course.faults import Fault
from carolo_course.roadside import Block
from carolo_course.schema import Schema, validate
from carolo_course.track import Obstacle, Scenario
from carolo_sim.camera import CameraRenderer, PinholeCamera, RoadTexture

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
        "roadside": [[b.x, b.y, b.yaw, b.length, b.width, b.height] for ob in scenario.roadside for b in ob.blocks],
        "dark_windows": dark,
    }


def _rows(width: int, what: str) -> Schema:
    row = {"type": "array", "items": {"type": "number"}, "minItems": width, "maxItems": width, "description": what}
    return {"type": "array", "items": row}


POSITIVE: Schema = {"type": "number", "exclusiveMinimum": 0}
NON_NEGATIVE: Schema = {"type": "number", "minimum": 0}
CAMERA_SCENE_SCHEMA: Schema = {
    "type": "object", "additionalProperties": False,
    "required": ["texture", "texture_origin", "texture_resolution", "width", "height", "hfov", "noise_sigma", "seed",
                 "body_radius", "body_height", "max_view_distance", "obstacles", "roadside",
                 "dark_windows"],
    "properties": {
        "texture": {"type": "string", "description": "PNG of the road texture"},
        "texture_origin": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2,
                           "description": "[x, y] of the texture's corner in the world, m"},
        "texture_resolution": POSITIVE, "width": {"type": "integer", "minimum": 1},
        "height": {"type": "integer", "minimum": 1}, "hfov": POSITIVE, "noise_sigma": NON_NEGATIVE,
        "seed": {"type": "integer"}, "body_radius": NON_NEGATIVE, "body_height": NON_NEGATIVE,
        "max_view_distance": POSITIVE,
        "obstacles": _rows(6, "[x, y, yaw, length, width, height]"),
        "roadside": _rows(6, "[x, y, yaw, length, width, height] of each block of the roadside objects"),
        "dark_windows": _rows(2, "[start, end] in s of sim time"),
    },
}


def renderer_from_scene(scene: Any, where: str = "camera_scene"
                        ) -> tuple[CameraRenderer, list[Obstacle], list[Fault]]:
    """The Python renderer for a scene parameter (the roadside objects are its static scenery), the
    obstacles and the camera faults; ValueError names the parameter and the bad field."""
    validate(scene, CAMERA_SCENE_SCHEMA, where)
    image = cv2.imread(scene["texture"], cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise ValueError(f"{where}: field 'texture': cannot read an image from {scene['texture']!r}")
    x0, y0 = (float(v) for v in scene["texture_origin"])
    texture = RoadTexture.from_image(image, (x0, y0), float(scene["texture_resolution"]))
    cam = PinholeCamera(int(scene["width"]), int(scene["height"]), float(scene["hfov"]))
    roadside = [Block(*row) for row in scene["roadside"]]
    renderer = CameraRenderer(cam, texture, float(scene["noise_sigma"]), int(scene["seed"]),
                              float(scene["body_radius"]), float(scene["body_height"]),
                              max_view_distance=float(scene["max_view_distance"]), roadside=roadside)
    obstacles = [Obstacle(0.0, "", length, width, height, 0.0, x, y, yaw)
                 for x, y, yaw, length, width, height in scene["obstacles"]]
    faults = [Fault("camera", a, b - a) for a, b in scene["dark_windows"]]
    return renderer, obstacles, faults
