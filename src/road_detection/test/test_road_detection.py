"""The whole chain on rendered frames with known geometry, checked against the true markings."""
import math

import numpy as np
import pytest
from carolo_course.road_truth import MarkingTruth, evaluate_frame
from road_detection.edges import ImageFormatError
from road_detection.pipeline import RoadDetector

VIEW = (0.3, 2.6)


def detector(cam):
    return RoadDetector(cam.K, cam.camera.width, cam.camera.height, cam.T_base_cam)


def process_rgb(det, cam, img, inc=None):
    """An rgb8 frame of the robot config's camera size through the detector."""
    c = cam.camera
    return det.process(img, "rgb8", c.width, c.height, 3 * c.width, inc)


def detect(cam, T, det=None, inc=None, obstacles=None):
    det = det or detector(cam)
    img = cam.render(T, obstacles)
    return process_rgb(det, cam, img, inc)


def check(cam, T, res, names=("left", "middle", "right"), median=0.015, worst=0.05):
    ev = evaluate_frame(res.road, MarkingTruth(cam.scenario.track), T, VIEW)
    assert ev.found
    assert not ev.swapped, ev.labels
    for n in names:
        assert n in ev.errors, f"{n} not published (published: {sorted(ev.errors)})"
        e = ev.errors[n]
        assert np.median(e) < median and e.max() < worst, (n, float(np.median(e)), float(e.max()))
    return ev


@pytest.mark.parametrize("s,label", [(2.0, "straight"), (13.0, "wide left"), (25.2, "hairpin left"),
                                     (39.8, "right curve"), (45.5, "left of the S-bend")])
def test_single_frame_geometry(cam_default, s, label):
    T = cam_default.pose_on_track(s, -0.45)
    check(cam_default, T, detect(cam_default, T), worst=0.06)


@pytest.mark.parametrize("yaw_deg", [-30.0, 30.0])
def test_turned_against_the_road(cam_default, yaw_deg):
    T = cam_default.pose_on_track(3.0, -0.45, math.radians(yaw_deg))
    res = detect(cam_default, T)
    # turned 30°, one border may leave the view: whatever is published must be right
    ev = check(cam_default, T, res, names=("middle",))
    assert len(ev.errors) >= 2


@pytest.mark.parametrize("offset", [-0.7, -0.2, 0.45])  # near the right border, near the middle, left lane
def test_off_centre_and_on_the_left_lane(cam_default, offset):
    T = cam_default.pose_on_track(4.0, offset)
    check(cam_default, T, detect(cam_default, T))


def test_gap_of_the_dashed_middle_beside_the_robot(cam_clean):
    dash, gap = cam_clean.scenario.track.middle_dash
    # a gap of the middle line spans x = 0.25 .. 0.65 m, so the crop (from 0.3 m) starts in it
    s = 4 * (dash + gap) + dash - 0.25
    T = cam_clean.pose_on_track(s, -0.45)
    res = detect(cam_clean, T)
    check(cam_clean, T, res)
    assert 0.25 + gap - 0.03 < res.road.middle.x_min < 0.25 + gap + 0.05  # starts where the next dash does


def test_marking_hidden_by_an_obstacle(cam_obstacles_left):
    cam = cam_obstacles_left
    ob = cam.scenario.obstacles[0]     # on the left lane of the straight, s = 7
    T = cam.pose_on_track(ob.s - 1.2, -0.45)
    res = detect(cam, T)
    check(cam, T, res)
    assert res.road.left.confidence < res.road.right.confidence - 0.1  # the left border is partly hidden
    # no border or middle point inside the obstacle's footprint
    Tinv = np.linalg.inv(T)
    centre = Tinv[:2, :2] @ np.array([ob.x, ob.y]) + Tinv[:2, 2]
    for m in res.estimate.markings:
        if m.seen:
            d = np.abs(m.points - centre)
            assert not np.any((d[:, 0] < ob.length / 2 - 0.05) & (d[:, 1] < ob.width / 2 - 0.05))


def test_noise_changes_little(cam_default, cam_clean):
    T = cam_default.pose_on_track(6.0, -0.4)
    a = detect(cam_clean, T).road
    b = detect(cam_default, T).road
    x = np.linspace(0.4, 2.0, 9)
    for la, lb in zip(a.markings().values(), b.markings().values(), strict=True):
        assert np.max(np.abs(la.evaluate(x) - lb.evaluate(x))) < 0.02


def test_tracking_through_the_hairpin_with_odometry(cam_default):
    det = detector(cam_default)
    truth = MarkingTruth(cam_default.scenario.track)
    prev = None
    worst = 0.0
    for s in np.arange(22.0, 29.0, 0.7 / 30 * 3):
        T = cam_default.pose_on_track(float(s), -0.45 + 0.1 * math.sin(s))
        res = detect(cam_default, T, det, None if prev is None else np.linalg.inv(prev) @ T)
        prev = T
        ev = evaluate_frame(res.road, truth, T, VIEW)
        assert ev.found and not ev.swapped, (s, ev.labels)
        worst = max(worst, max(float(np.percentile(e, 95)) for e in ev.errors.values()))
    assert worst < 0.05


def test_labels_survive_an_overtaking_manoeuvre(cam_default):
    """Right lane -> left lane -> right lane on the straight, tracked with odometry."""
    det = detector(cam_default)
    truth = MarkingTruth(cam_default.scenario.track)
    prev = None
    for s in np.arange(0.5, 7.5, 0.7 / 30 * 2):
        lane = -0.45 + 0.9 * float(np.clip(min(s - 1.0, 6.5 - s) / 1.5, 0.0, 1.0))
        T = cam_default.pose_on_track(float(s), lane)
        res = detect(cam_default, T, det, None if prev is None else np.linalg.inv(prev) @ T)
        prev = T
        ev = evaluate_frame(res.road, truth, T, VIEW)
        assert ev.found and not ev.swapped, (s, ev.labels)


def test_no_road_no_lines(cam_default):
    det = detector(cam_default)
    for value in (0, 255):
        img = np.full((cam_default.camera.height, cam_default.camera.width, 3), value, np.uint8)
        res = process_rgb(det, cam_default, img)
        assert not res.road.found
        assert not any(line.valid for line in res.road.markings().values())


def test_road_disappears_then_found_false(cam_default):
    det = detector(cam_default)
    T = cam_default.pose_on_track(2.0, -0.45)
    assert detect(cam_default, T, det).road.found
    black = np.zeros((cam_default.camera.height, cam_default.camera.width, 3), np.uint8)
    assert not process_rgb(det, cam_default, black, np.eye(3)).road.found


def test_wrong_encoding_is_a_clear_error(cam_default):
    det = detector(cam_default)
    with pytest.raises(ImageFormatError, match="encoding '16UC1'"):
        c = cam_default.camera
        det.process(np.zeros(c.width * c.height * 2, np.uint8), "16UC1", c.width, c.height, 2 * c.width)


def test_same_frames_same_roads(cam_default):
    """Determinism (a bag replay must reproduce the detections)."""
    outs = []
    for _ in range(2):
        det = detector(cam_default)
        prev, coeffs = None, []
        for s in (1.0, 1.05, 1.1):
            T = cam_default.pose_on_track(s, -0.45)
            res = detect(cam_default, T, det, None if prev is None else np.linalg.inv(prev) @ T)
            prev = T
            coeffs.append(res.road.right.coefficients + res.road.middle.coefficients)
        outs.append(coeffs)
    assert outs[0] == outs[1]
