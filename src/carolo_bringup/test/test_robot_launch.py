"""robot.launch resolves without a vehicle: its nodes, its parameters (wall time) and its remappings;
its stack is sim_nav.launch's (one definition, navigation_stack.launch)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
import yaml

LAUNCH = Path(__file__).resolve().parents[1] / "launch"
STACK = {"/ekf_se", "/scan_shadow_filter", "/road_detection", "/road_record_evaluation", "/markfreespace",
         "/move_base", "/posefinder"}
SIMULATOR = {"/simulator", "/camera_renderer"}


@pytest.fixture(autouse=True)
def ros_environment() -> None:
    if "ROS_PACKAGE_PATH" not in os.environ:
        pytest.skip("ROS environment not sourced: run through `make test` or tools/run.sh")


def roslaunch(*args: str) -> str:
    proc = subprocess.run(["roslaunch", *args], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def config(launch: str, *args: str) -> object:
    import roslaunch.config

    return roslaunch.config.load_config_default([(str(LAUNCH / launch), list(args))], None)


def test_robot_launch_nodes_are_the_stack_and_the_description() -> None:
    nodes = set(roslaunch("--nodes", "carolo_bringup", "robot.launch").split())
    assert nodes == STACK | {"/robot_state_publisher"}
    assert set(roslaunch("--nodes", "carolo_bringup", "robot.launch", "slam:=true", "description:=false").split()) \
        == STACK | {"/carolo_slam"}


def test_robot_launch_runs_in_wall_time() -> None:
    params = yaml.safe_load(roslaunch("--dump-params", "carolo_bringup", "robot.launch"))
    assert params["/use_sim_time"] is False
    assert "/robot_description" in params and params["/robot/drive/max_linear_velocity"] > 0
    no_description = yaml.safe_load(roslaunch("--dump-params", "carolo_bringup", "robot.launch", "description:=false"))
    assert "/robot_description" not in no_description and "/robot/drive/max_linear_velocity" in no_description


def test_the_stack_sets_no_clock() -> None:
    assert "/use_sim_time" not in config("navigation_stack.launch").params


def test_robot_and_sim_nav_share_the_stack_parameters() -> None:
    robot, sim = config("robot.launch", "max_vel_x:=0.5"), config("sim_nav.launch", "max_vel_x:=0.5")
    assert {n.namespace + n.name for n in sim.nodes} == STACK | SIMULATOR | {"/robot_state_publisher"}
    assert sim.params["/use_sim_time"].value is True and robot.params["/use_sim_time"].value is False

    def of_stack(params: dict) -> dict:
        return {k: v.value for k, v in params.items() if any(k.startswith(n + "/") for n in STACK)}

    assert of_stack(robot.params) == of_stack(sim.params)
    assert robot.params["/move_base/TebLocalPlannerROS/max_vel_x"].value == 0.5


def test_driver_topics_are_remapped_for_every_node() -> None:
    cfg = config("robot.launch", "scan_topic:=/lidar/scan", "cmd_vel_topic:=/base/cmd_vel")
    for node in cfg.nodes:
        remaps = dict(node.remap_args)
        # the PoseFinder reads the shadow filter's output, which is made from the driver's scan
        scan = "scan_filtered" if node.name == "posefinder" else "/lidar/scan"
        assert remaps["scan"] == scan and remaps["cmd_vel"] == "/base/cmd_vel", node.name
        assert remaps["imu/data"] == "imu/data"


def test_a_calibration_file_starts_camera_info_publisher() -> None:
    cfg = config("robot.launch", "camera_calibration:=/tmp/ost.yaml", "camera_info_topic:=/cam/info")
    node = next(n for n in cfg.nodes if n.name == "camera_info_publisher")
    assert cfg.params["/camera_info_publisher/file"].value == "/tmp/ost.yaml"
    assert dict(node.remap_args)["camera/camera_info"] == "/cam/info"
    assert "camera_info_publisher" not in {n.name for n in config("robot.launch").nodes}
