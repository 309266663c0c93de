"""The map evaluation against maps drawn from the course geometry (known offsets, known gaps)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from carolo_course.track import load_scenario
from carolo_eval.map_eval import MapError, marking_points, marking_quality, occupied_cells, read_pgm
from carolo_eval.trajectory import Alignment


@pytest.fixture(scope="module")
def track():
    return load_scenario("default").track


def test_cells_on_the_markings_have_no_error_and_full_coverage(track) -> None:
    cells = marking_points(track)
    q = marking_quality(track, cells)
    assert q.rms_error_m == pytest.approx(0.0, abs=1e-6)
    assert q.coverage == pytest.approx(1.0)
    assert q.other_cells == 0


def test_a_sideways_shift_is_the_rms_and_objects_are_left_out(track) -> None:
    s = np.arange(0.0, track.length, 0.05)
    x, y, _ = track.pose_at(s, track.lane_width + 0.02)      # the left marking, 2 cm further out
    shifted = np.column_stack([x, y])
    ox, oy, _ = track.pose_at(np.arange(0.0, track.length, 1.5), track.lane_width + 0.6)   # roadside posts
    q = marking_quality(track, np.vstack([shifted, np.column_stack([ox, oy])]))
    assert q.rms_error_m == pytest.approx(0.02, abs=1e-3)
    assert q.other_cells == len(ox)
    # only the left line is mapped: its share of the sampled marking points (left, right, middle dashes)
    left_share = 1.0 / (2.0 + track.middle_dash[0] / sum(track.middle_dash))
    assert q.coverage == pytest.approx(left_share, abs=0.02)


def test_pgm_round_trip_and_the_row_order(tmp_path: Path) -> None:
    image = np.full((4, 6), 205, dtype=np.uint8)
    image[0, 5] = 0          # top right pixel = the highest row of the map
    (tmp_path / "m.pgm").write_bytes(b"P5\n# made by the test\n6 4\n255\n" + image.tobytes())
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    np.testing.assert_array_equal(read_pgm(tmp_path / "m.pgm"), image)
    cells = occupied_cells(tmp_path / "m.yaml")
    assert cells.tolist() == [[1.0 + 5.5 * 0.5, 2.0 + 3.5 * 0.5]]
    (tmp_path / "bad.yaml").write_text("image: missing.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n")
    with pytest.raises(MapError, match="bad.yaml"):
        occupied_cells(tmp_path / "bad.yaml")


def test_the_alignment_moves_map_cells_into_the_world(track) -> None:
    cells = marking_points(track)
    a = Alignment(0.3, (1.0, -2.0))
    moved = a.apply(cells)
    c, s = math.cos(-0.3), math.sin(-0.3)
    back = Alignment(-0.3, tuple(-(np.array([[c, -s], [s, c]]) @ np.array([1.0, -2.0]))))
    np.testing.assert_allclose(back.apply(moved), cells, atol=1e-9)
