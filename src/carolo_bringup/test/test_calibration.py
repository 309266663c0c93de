"""The calibration file reader (camera_calibration_parsers' format) and the raw image header."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from carolo_bringup.calibration import CalibrationError, image_header, load_calibration, parse_calibration

# as camera_calibration writes it (ost.yaml)
OST = """
image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [410.1, 0, 319.5, 0, 411.2, 239.5, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.3, 0.09, 0.001, -0.002, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [380.0, 0, 318.0, 0, 0, 390.0, 240.0, 0, 0, 0, 1, 0]
"""


def test_a_camera_calibration_file_is_read(tmp_path: Path) -> None:
    (tmp_path / "ost.yaml").write_text(OST)
    cal = load_calibration(tmp_path / "ost.yaml")
    assert (cal.width, cal.height, cal.camera_name, cal.distortion_model) == (640, 480, "narrow_stereo", "plumb_bob")
    assert cal.K[0] == 410.1 and cal.K[4] == 411.2 and len(cal.K) == 9
    assert cal.D == (-0.3, 0.09, 0.001, -0.002, 0.0) and len(cal.P) == 12 and cal.P[5] == 390.0


@pytest.mark.parametrize(("change", "named"), [
    ({"camera_matrix": None}, "'camera_matrix' missing"),
    ({"projection_matrix": {"rows": 3, "cols": 3, "data": [1] * 9}}, "'projection_matrix' is 3x3"),
    ({"camera_matrix": {"rows": 3, "cols": 3, "data": [1] * 8}}, "with 8 values"),
    ({"image_width": 0}, "image size 0x480"),
    ({"distortion_model": None}, "'distortion_model' missing")])
def test_a_broken_file_names_its_field(change: dict, named: str) -> None:
    data = yaml.safe_load(OST)
    for key, value in change.items():
        if value is None:
            del data[key]
        else:
            data[key] = value
    with pytest.raises(CalibrationError, match=named):
        parse_calibration(data, "ost.yaml")


def test_image_header_of_a_serialized_image() -> None:
    from io import BytesIO

    import rospy
    from sensor_msgs.msg import Image

    img = Image(height=48, width=64, encoding="mono8", step=64, data=bytes(64 * 48))
    img.header.stamp, img.header.frame_id = rospy.Time(12, 345), "camera_optical_frame"
    buf = BytesIO()
    img.serialize(buf)
    header = image_header(buf.getvalue())
    assert (header.secs, header.nsecs, header.frame_id, header.height, header.width) == \
        (12, 345, "camera_optical_frame", 48, 64)
