"""Edge detection on rendered frames: projected edge pixels lie on the true markings."""
import numpy as np
import pytest
from carolo_course.road_truth import MarkingTruth
from road_detection.edges import EdgeDetector, ImageFormatError, to_gray
from road_detection.ground_lookup import GroundLookup


@pytest.fixture(scope="module")
def parts(cam_default):
    c = cam_default.camera  # the robot config's camera (width x height)
    lk = GroundLookup(cam_default.K, c.width, c.height, cam_default.T_base_cam)
    return lk, EdgeDetector(lk), MarkingTruth(cam_default.scenario.track)


def edge_points(cam, parts, img):
    lk, ed, _ = parts
    gray = to_gray(img.tobytes(), "rgb8", img.shape[1], img.shape[0], img.shape[1] * 3)
    return lk.project(ed.detect(ed.crop(gray)))


@pytest.mark.parametrize("s", [2.0, 25.0, 39.5])  # straight, left hairpin, right curve
def test_edge_points_lie_on_markings(cam_default, parts, s):
    T = cam_default.pose_on_track(s, -0.45)
    pts = edge_points(cam_default, parts, cam_default.render(T))
    assert pts.shape[0] > 300
    d = parts[2].distances(T, pts)
    nearest = np.min(np.stack(list(d.values())), axis=0)
    # half the marking width plus a pixel's footprint at the far end of the crop
    assert np.mean(nearest < 0.045) > 0.99


def test_dashed_middle_shows_its_gaps(cam_clean, parts):
    T = cam_clean.pose_on_track(2.0, -0.45)
    pts = edge_points(cam_clean, parts, cam_clean.render(T))
    s, off = cam_clean.scenario.track.project(*(pts @ T[:2, :2].T + T[:2, 2]).T)
    mid = np.abs(off) < 0.05
    assert mid.sum() > 50
    dash, gap = cam_clean.scenario.track.middle_dash
    phase = np.mod(s[mid], dash + gap)
    assert np.mean(phase < dash + 0.03) > 0.98   # no middle points inside the gaps


def test_uniform_images_have_no_edges(parts, cam_default):
    lk, ed, _ = parts
    for value in (0, 255, 128):
        gray = np.full((cam_default.camera.height, cam_default.camera.width), value, np.uint8)
        assert ed.detect(ed.crop(gray)).max() == 0


def test_encodings_agree():
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 255, (4, 5, 3), dtype=np.uint8)
    g_rgb = to_gray(rgb.tobytes(), "rgb8", 5, 4, 15)
    g_bgr = to_gray(rgb[:, :, ::-1].copy().tobytes(), "bgr8", 5, 4, 15)
    assert np.array_equal(g_rgb, g_bgr)
    mono = to_gray(g_rgb.tobytes(), "mono8", 5, 4, 5)
    assert np.array_equal(mono, g_rgb)
    padded = np.zeros((4, 8), np.uint8)
    padded[:, :5] = g_rgb
    assert np.array_equal(to_gray(padded.tobytes(), "mono8", 5, 4, 8), g_rgb)


@pytest.mark.parametrize("kw,match", [
    ({"encoding": "32FC1"}, "encoding '32FC1'"),
    ({"step": 10}, "step 10"),
    ({"data": b"\x00" * 20}, "20 bytes"),
    ({"width": 0}, "empty"),
])
def test_bad_images_are_named(kw, match):
    args = {"data": b"\x00" * 60, "encoding": "rgb8", "width": 5, "height": 4, "step": 15} | kw
    with pytest.raises(ImageFormatError, match=match):
        to_gray(**args)


def test_image_size_must_match_camera_info(parts, cam_default):
    c = cam_default.camera
    with pytest.raises(ImageFormatError, match=f"camera_info says {c.width}x{c.height}"):
        parts[1].crop(np.zeros((c.height // 2, c.width // 2), np.uint8))
