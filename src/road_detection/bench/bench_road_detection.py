#!/usr/bin/env python3
"""Latency camera message -> roadDetection/road of the road_detection node at the robot camera's size and 30 Hz,
and the node's CPU share. Rendered frames along the default course are published with their tf
(static camera pose, odom -> base_footprint) on a private master; the in-process chain alone is
timed too (CPU time per frame)."""
from __future__ import annotations

import json
import os
import re
import threading
import time

import numpy as np
import rosgraph
import rospy
import tf2_ros
from carolo_sim.synthetic import SyntheticCamera
from carolo_testing.bench_util import cpu_model, node_pid, process_cpu_seconds, workspace_root
from carolo_testing.session import LaunchSession
from geometry_msgs.msg import TransformStamped
from road_detection.pipeline import RoadDetector
from sensor_msgs.msg import CameraInfo, Image

from carolo_msgs.msg import Road

FRAMES = 450            # 15 s of camera at 30 Hz (the robot config's camera rate)
WARMUP = 30


def transform(parent: str, child: str, T: np.ndarray, stamp: rospy.Time) -> TransformStamped:
    from carolo_course.geometry import matrix_to_quat
    m = TransformStamped()
    m.header.stamp, m.header.frame_id, m.child_frame_id = stamp, parent, child
    m.transform.translation.x, m.transform.translation.y, m.transform.translation.z = T[:3, 3]
    r = m.transform.rotation
    r.x, r.y, r.z, r.w = matrix_to_quat(T[:3, :3])
    return m


def render_frames(cam: SyntheticCamera) -> list[tuple[np.ndarray, np.ndarray]]:
    out = []
    for s in np.arange(FRAMES) * 0.7 / cam.cfg.camera.rate + 20.0:  # the straight into the hairpin and through it
        T = cam.pose_on_track(float(s), -0.45)
        out.append((T, cam.render(T)))
    return out


def in_process(cam: SyntheticCamera, frames: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    c = cam.camera
    det = RoadDetector(cam.K, c.width, c.height, cam.T_base_cam)
    prev, ms = None, []
    for T, img in frames:
        t0 = time.process_time()
        det.process(img, "rgb8", c.width, c.height, 3 * c.width, None if prev is None else np.linalg.inv(prev) @ T)
        ms.append(1000 * (time.process_time() - t0))
        prev = T
    return np.array(ms[WARMUP:])


def through_ros(cam: SyntheticCamera, frames: list[tuple[np.ndarray, np.ndarray]]) -> dict:
    log = workspace_root() / "logs" / "bench_road_detection.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    args = {"config": str(workspace_root() / "src" / "carolo_bringup" / "config" / "road_detection.yaml")}
    if os.environ.get("ROAD_BENCH_PREFIX"):
        args["launch_prefix"] = os.environ["ROAD_BENCH_PREFIX"]
    with LaunchSession("road_detection", "road_detection.launch", args, log) as sess:
        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online(sess.uri):
            time.sleep(0.1)
            if time.monotonic() > deadline:
                raise RuntimeError("no master")
        rospy.init_node("bench_road_detection", disable_signals=True)
        static = tf2_ros.StaticTransformBroadcaster()
        static.sendTransform(transform("base_footprint", "camera_optical_frame", cam.T_base_cam, rospy.Time(0)))
        tfb = tf2_ros.TransformBroadcaster()
        pub_img = rospy.Publisher("camera/image_raw", Image, queue_size=2, tcp_nodelay=True)
        pub_info = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=2, latch=True)
        sent: dict[float, float] = {}
        recv: dict[float, float] = {}
        lock = threading.Lock()

        def on_road(msg: Road) -> None:
            with lock:
                recv[msg.header.stamp.to_sec()] = time.perf_counter()

        rospy.Subscriber("roadDetection/road", Road, on_road, queue_size=50, tcp_nodelay=True)
        c = cam.camera
        info = CameraInfo(width=c.width, height=c.height, K=cam.K.flatten().tolist(), distortion_model="plumb_bob")
        info.header.frame_id = "camera_optical_frame"
        pub_info.publish(info)
        deadline = time.monotonic() + 30
        while pub_img.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.05)
        pid = node_pid("/road_detection")
        msgs = []
        for T, img in frames:
            m = Image(height=c.height, width=c.width, encoding="rgb8", step=3 * c.width, data=img.tobytes())
            m.header.frame_id = "camera_optical_frame"
            msgs.append((T, m))
        period = 1.0 / cam.cfg.camera.rate
        t_next = time.perf_counter()
        cpu0 = wall0 = None
        for k, (T, m) in enumerate(msgs):
            if k == WARMUP:
                cpu0, wall0 = process_cpu_seconds(pid), time.perf_counter()
            stamp = rospy.Time.now()
            T3 = np.eye(4)
            T3[:2, :2], T3[:2, 3] = T[:2, :2], T[:2, 2]
            tfb.sendTransform(transform("odom", "base_footprint", T3, stamp))
            m.header.stamp = stamp
            info.header.stamp = stamp
            with lock:
                sent[stamp.to_sec()] = time.perf_counter()
            pub_info.publish(info)
            pub_img.publish(m)
            t_next += period
            time.sleep(max(0.0, t_next - time.perf_counter()))
        time.sleep(0.5)
        cpu1, wall1 = process_cpu_seconds(pid), time.perf_counter()
        rospy.signal_shutdown("done")
    callback = {}
    for line in log.read_text().splitlines():  # the node's own account, logged at shutdown
        m = re.search(r"callback of the last \d+: median ([0-9.]+) ms \(CPU ([0-9.]+) ms\), p95 ([0-9.]+) ms", line)
        if m:
            callback = {"wall_median_ms": float(m[1]), "cpu_median_ms": float(m[2]), "wall_p95_ms": float(m[3])}
    stamps = sorted(sent)[WARMUP:]
    lat = np.array([1000 * (recv[s] - sent[s]) for s in stamps if s in recv])
    return {"latency_ms": lat, "received": len(lat), "sent": len(stamps), "callback": callback,
            "cpu_share": (cpu1 - cpu0) / (wall1 - wall0)}


def main() -> None:
    cam = SyntheticCamera("default", noise=True)
    frames = render_frames(cam)
    chain = in_process(cam, frames)
    ros = through_ros(cam, frames)
    lat = ros["latency_ms"]
    result = {
        "benchmark": "road_detection",
        "what": f"{cam.camera.width}x{cam.camera.height} rgb8 at {cam.cfg.camera.rate:g} Hz, default course "
                "(straight + hairpin), node on its own master",
        "latency_median_ms": round(float(np.median(lat)), 3),
        "latency_p95_ms": round(float(np.percentile(lat, 95)), 3),
        "frames_sent": ros["sent"], "roads_received": ros["received"],
        "node_cpu_share_of_one_core": round(float(ros["cpu_share"]), 4),
        "node_callback": ros["callback"],
        "chain_cpu_median_ms": round(float(np.median(chain)), 3),
        "chain_cpu_p95_ms": round(float(np.percentile(chain, 95)), 3),
        "goal": {"latency_median_ms": 5.0, "latency_p95_ms": 10.0},
        "machine": {"nproc": os.cpu_count(), "cpu": cpu_model(), "loadavg": os.getloadavg()},
    }
    print(f"{'benchmark':<28}{'median':>10}{'p95':>10}")
    print(f"{'latency camera->road [ms]':<28}{result['latency_median_ms']:>10.2f}{result['latency_p95_ms']:>10.2f}")
    print(f"{'chain CPU per frame [ms]':<28}{result['chain_cpu_median_ms']:>10.2f}{result['chain_cpu_p95_ms']:>10.2f}")
    cb = ros["callback"]
    if cb:
        print(f"{'node callback wall [ms]':<28}{cb['wall_median_ms']:>10.2f}{cb['wall_p95_ms']:>10.2f}")
        print(f"{'node callback CPU [ms]':<28}{cb['cpu_median_ms']:>10.2f}")
    print(f"node CPU share at 30 Hz: {100 * result['node_cpu_share_of_one_core']:.1f} % of one core; "
          f"roads {ros['received']}/{ros['sent']}; load average {os.getloadavg()[0]:.1f}")
    out = workspace_root() / "bench-results" / "road_detection.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
