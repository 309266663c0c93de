"""camera_info_publisher on its own master: one image in, its camera_info out, with the image's stamp and
frame and the calibration file's matrices. Publisher and listener are rostopic subprocesses (this
process stays free of rospy.init_node, which other tests of the suite may need for another master)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
import yaml

CALIBRATION = {"image_width": 3, "image_height": 2, "camera_name": "test", "distortion_model": "plumb_bob",
               "camera_matrix": {"rows": 3, "cols": 3, "data": [2.0, 0, 1.5, 0, 2.5, 1.0, 0, 0, 1]},
               "distortion_coefficients": {"rows": 1, "cols": 5, "data": [-0.3, 0.1, 0, 0, 0]},
               "rectification_matrix": {"rows": 3, "cols": 3, "data": [1, 0, 0, 0, 1, 0, 0, 0, 1]},
               "projection_matrix": {"rows": 3, "cols": 4, "data": [2.0, 0, 1.5, 0, 0, 2.5, 1.0, 0, 0, 0, 1, 0]}}
IMAGE = ("{header: {stamp: {secs: 5, nsecs: 7}, frame_id: camera_optical_frame}, height: 2, width: 3, "
         "encoding: mono8, step: 3, data: [0, 0, 0, 0, 0, 0]}")


def test_each_image_gets_its_camera_info(tmp_path: Path) -> None:
    if "ROS_PACKAGE_PATH" not in os.environ:
        pytest.skip("ROS environment not sourced: run through `make test` or tools/run.sh")
    from carolo_testing.session import LaunchSession

    (tmp_path / "ost.yaml").write_text(yaml.safe_dump(CALIBRATION))
    with LaunchSession("carolo_bringup", "camera_info_publisher.launch", {"file": str(tmp_path / "ost.yaml")},
                       tmp_path / "launch.log") as session:
        session.wait_for_master(timeout=60.0)
        env = dict(os.environ, ROS_MASTER_URI=session.uri)
        # rostopic echo waits for the first message (the timeout bounds it); the publisher repeats
        # the image at 10 Hz until then, so no start-up order matters
        image = subprocess.Popen(["rostopic", "pub", "-r", "10", "/camera/image_raw", "sensor_msgs/Image", IMAGE],
                                 env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            echo = subprocess.run(["rostopic", "echo", "-n", "1", "/camera/camera_info"], env=env,
                                  capture_output=True, text=True, timeout=60)
        finally:
            image.terminate()
            image.wait(timeout=10)
    info = yaml.safe_load(echo.stdout.split("---")[0])
    assert info["header"]["stamp"] == {"secs": 5, "nsecs": 7}
    assert info["header"]["frame_id"] == "camera_optical_frame"
    assert (info["width"], info["height"], info["distortion_model"]) == (3, 2, "plumb_bob")
    assert info["K"] == CALIBRATION["camera_matrix"]["data"] and info["D"] == [-0.3, 0.1, 0, 0, 0]
    assert info["P"] == CALIBRATION["projection_matrix"]["data"]
