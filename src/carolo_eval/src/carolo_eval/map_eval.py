"""The SLAM map against the course (issue 13's marking goals), free of ROS: the occupied cells of a
map_server map (PGM + YAML), moved into the world frame, against the true marking lines.

- marking error: for every occupied cell within `MARKING_BAND` of a marking line (the others are
  roadside objects and obstacles), its distance to the nearest marking's centre line; the rms.
- coverage: the share of points sampled every 5 cm along the markings (the outer lines everywhere, the
  middle one on its dashes) with an occupied cell within `COVER_RADIUS`."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from carolo_course.track import Track
from scipy.spatial import cKDTree

MARKING_BAND = 0.15   # m: occupied cells farther than this from every marking are not marking cells
COVER_RADIUS = 0.05   # m
SAMPLE_STEP = 0.05    # m


class MapError(RuntimeError):
    """The map files could not be read; the message names the file and the problem."""


@dataclass(frozen=True)
class MarkingQuality:
    rms_error_m: float | None
    marking_cells: int
    other_cells: int
    coverage: float


def read_pgm(path: Path) -> np.ndarray:
    """A binary (P5) 8-bit PGM as rows top to bottom."""
    data = path.read_bytes()
    fields: list[bytes] = []
    pos = 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P5" or int(fields[3]) > 255:
        raise MapError(f"{path}: not an 8-bit binary PGM (magic {fields[0]!r}, max {int(fields[3])})")
    width, height = int(fields[1]), int(fields[2])
    pixels = np.frombuffer(data, dtype=np.uint8, count=width * height, offset=pos + 1)
    return pixels.reshape(height, width)


def occupied_cells(yaml_path: Path) -> np.ndarray:
    """Centres (map frame, N×2) of the occupied cells of a map_server map (trinary: occupied = black)."""
    try:
        meta = yaml.safe_load(yaml_path.read_text())
        image = read_pgm(yaml_path.parent / meta["image"])
        resolution = float(meta["resolution"])
        ox, oy = (float(v) for v in meta["origin"][:2])
    except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError) as e:
        raise MapError(f"{yaml_path}: cannot read the map: {e}") from e
    rows, cols = np.nonzero(image == 0)
    height = image.shape[0]
    # PGM rows run top to bottom, map rows from the origin upwards
    return np.column_stack([ox + (cols + 0.5) * resolution, oy + (height - 1 - rows + 0.5) * resolution])


def marking_quality(track: Track, cells_world: np.ndarray) -> MarkingQuality:
    offsets = np.array(list(track.markings().values()))
    if len(cells_world):
        _, off = track.project(cells_world[:, 0], cells_world[:, 1])
        dist = np.min(np.abs(off[:, None] - offsets[None, :]), axis=1)
        near = dist <= MARKING_BAND
    else:
        dist, near = np.zeros(0), np.zeros(0, dtype=bool)
    rms = float(np.sqrt(np.mean(dist[near] ** 2))) if near.any() else None
    return MarkingQuality(rms, int(near.sum()), int((~near).sum()), marking_coverage(track, cells_world))


def marking_points(track: Track) -> np.ndarray:
    n = max(2, int(track.length / SAMPLE_STEP))
    s = np.linspace(0.0, track.length, n, endpoint=not track.closed)
    points = []
    for name, offset in track.markings().items():
        ss = s[track.dash_on(s)] if name == "middle" else s
        x, y, _ = track.pose_at(ss, offset)
        points.append(np.column_stack([x, y]))
    return np.vstack(points)


def marking_coverage(track: Track, cells_world: np.ndarray) -> float:
    points = marking_points(track)
    if len(cells_world) == 0:
        return 0.0
    distance, _ = cKDTree(cells_world).query(points, distance_upper_bound=COVER_RADIUS + 1e-9)
    return float(np.mean(np.isfinite(distance)))
