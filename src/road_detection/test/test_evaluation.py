"""The evaluation itself: a road built from the true markings scores zero error, swapped labels are
caught; the recording evaluation and the odometry buffer."""
import numpy as np
from carolo_course.road_truth import Accumulator, MarkingTruth, evaluate_frame
from road_detection.record_evaluation import RecordEvaluation
from road_detection.road_output import Line, Road


def true_line(cam, T, offset):
    """Exact polynomial of a straight-road marking at a pose parallel to the road."""
    Tinv = np.linalg.inv(T)
    pts = cam.scenario.track.sample(0.05, offset)
    b = pts @ Tinv[:2, :2].T + Tinv[:2, 2]
    b = b[(b[:, 0] > 0.3) & (b[:, 0] < 2.5) & (np.abs(b[:, 1]) < 2.0)]
    c = np.polynomial.polynomial.polyfit(b[:, 0], b[:, 1], 1)
    return Line(True, b, list(c), 0.3, 2.5, 1.0)


def test_true_road_scores_zero(cam_clean):
    T = cam_clean.pose_on_track(3.0, -0.3)
    truth = MarkingTruth(cam_clean.scenario.track)
    road = Road(True, true_line(cam_clean, T, 0.9), true_line(cam_clean, T, 0.0), true_line(cam_clean, T, -0.9))
    ev = evaluate_frame(road, truth, T)
    assert not ev.swapped
    assert all(e.max() < 0.006 for e in ev.errors.values())  # the 1 cm truth sampling


def test_swapped_lines_are_counted(cam_clean):
    T = cam_clean.pose_on_track(3.0, -0.45)
    truth = MarkingTruth(cam_clean.scenario.track)
    road = Road(True, true_line(cam_clean, T, 0.0), true_line(cam_clean, T, 0.9), true_line(cam_clean, T, -0.9))
    ev = evaluate_frame(road, truth, T)
    assert ev.swapped and ev.labels["left"] == "middle"
    acc = Accumulator()
    acc.add(ev)
    acc.add(evaluate_frame(Road(), truth, T))
    s = acc.summary()
    assert (s.frames, s.found, s.swapped) == (2, 1, 1)
    assert s.per_line["left"]["samples"] == 0  # a swapped line's error is not counted as accuracy


def test_record_evaluation_reports_periodically():
    rec = RecordEvaluation(period=1.0)
    rows = [rec.update(t, t % 0.5 < 0.25) for t in np.arange(0.0, 3.01, 0.125)]
    rows = [r for r in rows if r]
    assert [round(r.time) for r in rows] == [1, 2, 3]
    assert rows[-1].attempts == 25 and rows[-1].found == 13


def test_odometry_pose_is_the_newest_sample_before_the_stamp_extrapolated():
    from road_detection.odometry import OdometryBuffer
    buf = OdometryBuffer(max_age=0.1)
    for k in range(5):  # 1 m/s along x, turning 0.5 rad/s, 50 Hz
        buf.add(0.02 * k, 0.02 * k, 0.0, 0.01 * k)
    T = buf.at(0.05)   # newest sample 0.04, extrapolated by 0.01 s
    assert np.allclose(T[:2, 2], [0.05, 0.0]) and np.isclose(np.arctan2(T[1, 0], T[0, 0]), 0.025)
    before = buf.at(0.03)
    buf.add(0.10, 5.0, 5.0, 1.0)   # a later (even absurd) sample does not change earlier answers
    assert np.allclose(buf.at(0.03), before)
    assert buf.at(-0.01) is None          # nothing before the stamp
    assert buf.at(0.30) is None           # newest sample too old


def test_road_message_round_trip():
    import io

    from road_detection.ros_io import road_from_msg, road_msg
    from std_msgs.msg import Header

    from carolo_msgs.msg import Road as RoadMsg
    line = Line(True, np.array([[0.4, 0.1], [0.5, 0.12]]), [0.1, 0.2, 0.0, 0.01], 0.4, 2.0, 0.8)
    road = Road(True, line, line, line, line, line, 0.9, 0.85)
    buf = io.BytesIO()
    road_msg(Header(frame_id="base_footprint"), road).serialize(buf)
    back = road_from_msg(RoadMsg().deserialize(buf.getvalue()))
    assert back.found and back.left.valid and np.allclose(back.left.points, line.points)
    assert back.middle.coefficients == line.coefficients and np.isclose(back.width_right, 0.85)
    empty = RoadMsg().deserialize(_serialized(road_msg(Header(), Road())))
    assert not empty.found and not empty.lineLeft.valid and not empty.lineLeft.coefficients


def _serialized(msg) -> bytes:  # noqa: ANN001
    import io
    b = io.BytesIO()
    msg.serialize(b)
    return b.getvalue()
