"""Lidar, IMU and encoder odometry of the pybullet world against analytic geometry and ground truth."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from carolo_course.config import RobotConfig
from carolo_course.track import Scenario, load_scenario
from carolo_sim.lidar import LidarModel
from carolo_sim.world import Box, SimWorld


def world_with(cfg: RobotConfig, urdf: str, boxes: list[Box], **lidar: float) -> SimWorld:
    cfg = dataclasses.replace(cfg, lidar=dataclasses.replace(cfg.lidar, **lidar))
    sc = load_scenario("default")
    return SimWorld(sc, cfg, urdf, seed=7, extra_boxes=boxes, start_pose=(0.0, 0.0, 0.0))


def settle(w: SimWorld, steps: int = 60) -> None:
    for _ in range(steps):
        w.step()


def ideal_ranges_to_boxes(origin: np.ndarray, yaw: float, angles: np.ndarray, boxes: list[Box],
                          rmax: float) -> np.ndarray:
    """2D ray/rectangle intersections (slab method), independent of Bullet."""
    out = np.full(len(angles), np.inf)
    for b in boxes:
        c, s = math.cos(b.yaw), math.sin(b.yaw)
        R = np.array([[c, s], [-s, c]])
        o = R @ (origin - np.array([b.x, b.y]))
        for i, a in enumerate(angles):
            d = R @ np.array([math.cos(yaw + a), math.sin(yaw + a)])
            t0, t1 = 0.0, rmax
            for k, half in ((0, b.length / 2), (1, b.width / 2)):
                if abs(d[k]) < 1e-12:
                    if abs(o[k]) > half:
                        t0, t1 = 1.0, 0.0
                    continue
                ta, tb = (-half - o[k]) / d[k], (half - o[k]) / d[k]
                t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
            if t0 <= t1:
                out[i] = min(out[i], t0)
    return out


def lidar_origin(w: SimWorld) -> tuple[np.ndarray, float]:
    T = w.link_pose("hokuyo_link")
    return T[:2, 3], math.atan2(T[1, 0], T[0, 0])


def test_lidar_ranges_to_a_wall_and_a_box(cfg: RobotConfig, urdf: str) -> None:
    boxes = [Box(3.0, 0.0, 0.0, 0.2, 6.0, 0.5, "wall"), Box(1.2, 1.0, 0.4, 0.4, 0.3, 0.3, "box")]
    w = world_with(cfg, urdf, boxes, edge_probability=0.0)
    try:
        settle(w)
        r = w.scan()
        origin, yaw = lidar_origin(w)
        ideal = ideal_ranges_to_boxes(origin, yaw, w.lidar.angles, boxes, cfg.lidar.range_max)
        hit = np.isfinite(ideal)
        assert hit.sum() > 100
        assert np.array_equal(np.isfinite(r), hit)
        err = r[hit] - ideal[hit]
        sigma = cfg.lidar.noise_sigma
        assert np.abs(err).max() < 5 * sigma + cfg.lidar.resolution
        assert abs(err.mean()) < 3 * sigma / math.sqrt(hit.sum()) + 0.002
        assert err.std() == pytest.approx(sigma, rel=0.25)
    finally:
        w.close()


def test_edge_effect_only_at_depth_discontinuities(cfg: RobotConfig, urdf: str) -> None:
    boxes = [Box(3.0, 0.0, 0.0, 0.2, 6.0, 0.5, "wall"), Box(1.2, 0.0, 0.0, 0.4, 0.3, 0.3, "box")]
    w = world_with(cfg, urdf, boxes, edge_probability=1.0, noise_sigma=0.0)
    try:
        settle(w)
        origin, yaw = lidar_origin(w)
        ideal = ideal_ranges_to_boxes(origin, yaw, w.lidar.angles, boxes, cfg.lidar.range_max)
        finite = np.where(np.isfinite(ideal), ideal, cfg.lidar.range_max + 1.5)
        edges = np.nonzero(np.abs(np.diff(finite)) > cfg.lidar.edge_min_jump)[0]
        near_edge = np.zeros(len(ideal), bool)
        for i in edges:
            near_edge[max(0, i - cfg.lidar.edge_max_points + 1): i + cfg.lidar.edge_max_points + 1] = True
        veils = 0
        for _ in range(5):
            r = w.scan()
            displaced = ~np.isclose(np.where(np.isfinite(r), r, -1), np.where(np.isfinite(ideal), ideal, -1),
                                    atol=0.002)
            assert not (displaced & ~near_edge).any(), "a mixed pixel away from any depth edge"
            veils += int(displaced.sum())
            between = displaced & np.isfinite(r)
            assert np.all(r[between] > 1.0)  # veil points lie behind the box's front face
        assert veils >= 5 * 2  # the box has two silhouette edges against the wall
    finally:
        w.close()


def test_lidar_model_marks_out_of_range_per_rep117(cfg: RobotConfig) -> None:
    model = LidarModel(dataclasses.replace(cfg.lidar, noise_sigma=0.0, edge_probability=0.0),
                       np.random.default_rng(0))
    ideal = np.full(cfg.lidar.samples, np.inf)
    ideal[10] = 0.05
    ideal[20] = 2.0
    r = model.apply(ideal)
    assert r[10] == -np.inf and r[20] == pytest.approx(2.0) and np.isinf(r[30]) and r[30] > 0


def drive(w: SimWorld, v: float, om: float, seconds: float) -> list[tuple[float, float]]:
    rates = []
    n = int(round(seconds / w.dt))
    for i in range(n):
        w.command(v, om)
        w.step()
        if i % 2 == 0:
            _, gyro, _ = w.imu()
            rates.append((gyro[2], w.body_twist()[1][2]))
    return rates


def test_encoder_odometry_exact_on_straights_drifts_in_turns(cfg: RobotConfig, urdf: str) -> None:
    w = world_with(cfg, urdf, [])
    try:
        settle(w)
        w.update_encoder_odometry()
        x0, y0, yaw0 = w.pose2d()
        e0 = (w.encoder.x, w.encoder.y, w.encoder.yaw)
        drive(w, 0.6, 0.0, 4.0)
        x1, y1, yaw1 = w.pose2d()
        e = w.update_encoder_odometry()
        true_dist = math.hypot(x1 - x0, y1 - y0)
        enc_dist = math.hypot(e.x - e0[0], e.y - e0[1])
        assert true_dist > 1.5
        assert abs(enc_dist - true_dist) / true_dist < 0.01
        assert abs(math.remainder(e.yaw - e0[2] - (yaw1 - yaw0), 2 * math.pi)) < math.radians(1.0)
        enc_yaw1 = e.yaw
        drive(w, 0.5, 0.8, 3.0)  # less than half a turn, so angle differences do not wrap
        _, _, yaw2 = w.pose2d()
        e = w.update_encoder_odometry()
        turned = math.remainder(yaw2 - yaw1, 2 * math.pi)
        enc_turned = math.remainder(e.yaw - enc_yaw1, 2 * math.pi)
        assert turned > 1.5
        # the nominal odometry model misjudges turns (wheel-base error and slip)
        assert abs(enc_turned - turned) > 0.02 * turned
    finally:
        w.close()


def test_imu_yaw_rate_follows_the_truth(cfg: RobotConfig, urdf: str) -> None:
    w = world_with(cfg, urdf, [])
    try:
        settle(w)
        rates = np.array(drive(w, 0.4, 0.6, 4.0))
        err = rates[50:, 0] - rates[50:, 1]
        assert abs(err.mean()) < 0.01  # bias of a few mrad/s at most
        assert err.std() < 3 * cfg.imu.angular_velocity_noise
        assert abs(rates[-1, 1] - 0.6) < 0.06
    finally:
        w.close()


def test_imu_reads_gravity_at_rest(cfg: RobotConfig, urdf: str) -> None:
    w = world_with(cfg, urdf, [])
    try:
        settle(w, 200)
        w.imu()
        w.step()
        _, gyro, accel = w.imu()
        assert accel[2] == pytest.approx(9.81, abs=0.1)
        assert np.abs(accel[:2]).max() < 0.1 and np.abs(gyro).max() < 0.05
    finally:
        w.close()


def quiet_lidar(cfg: RobotConfig) -> RobotConfig:
    return dataclasses.replace(cfg, lidar=dataclasses.replace(cfg.lidar, noise_sigma=0.0, edge_probability=0.0))


def test_the_scenarios_static_bodies_are_named_obstacles_and_roadside_objects(cfg: RobotConfig, urdf: str,
        roadside_scenario: Scenario) -> None:
    sc = roadside_scenario
    w = SimWorld(sc, cfg, urdf, start_pose=(0.0, 0.0, 0.0))
    try:
        names = [b.name for b in w.boxes]
        assert names.count("roadside_0") == 1 and names.count("roadside_2") == 1
        assert names.count("roadside_1") == len(sc.roadside[1].blocks) == 10  # the wall's 0.2 m pieces
        assert sorted(set(w.box_ids.values())) == ["roadside_0", "roadside_1", "roadside_2"]
    finally:
        w.close()


def test_the_lidar_facing_a_roadside_box_returns_the_analytic_range(cfg: RobotConfig, urdf: str,
        roadside_scenario: Scenario) -> None:
    """The robot on the centre line at s = 5 facing left (+y): the ray straight ahead meets the box's
    near face at y = edge + 0.5; the whole scan matches a 2-D slab-method reference of every block."""
    sc = roadside_scenario
    edge = sc.track.lane_width + sc.track.marking_width / 2  # the outer marking's outer edge
    w = SimWorld(sc, quiet_lidar(cfg), urdf, start_pose=(5.0, 0.0, math.pi / 2))
    try:
        settle(w)
        r = w.scan()
        (ox, oy), yaw = lidar_origin(w)
        ahead = int(np.argmin(np.abs(w.lidar.angles)))
        expected = (edge + 0.5 - oy) / math.cos(yaw + w.lidar.angles[ahead] - math.pi / 2)
        assert abs(ox - 5.0) < 0.01 and abs(yaw - math.pi / 2) < 0.01  # the robot stands where it was put
        assert r[ahead] == pytest.approx(expected, abs=cfg.lidar.resolution + 1e-3)
        blocks = [Box.from_block(b, "") for ob in sc.roadside for b in ob.blocks]
        ideal = ideal_ranges_to_boxes(np.array([ox, oy]), yaw, w.lidar.angles, blocks, cfg.lidar.range_max)
        hit = np.isfinite(ideal)
        assert hit.sum() > 50 and np.array_equal(np.isfinite(r), hit)
        assert np.abs(r[hit] - ideal[hit]).max() < cfg.lidar.resolution + 1e-3
    finally:
        w.close()


def test_driving_into_a_roadside_wall_is_a_contact_naming_it(cfg: RobotConfig, urdf: str,
        roadside_scenario: Scenario) -> None:
    # facing the wall (near face edge + 0.15 right of the centre line) from the right lane, 0.2 m of
    # gap to the bumper
    sc = roadside_scenario
    edge = sc.track.lane_width + sc.track.marking_width / 2
    x, y, yaw = (float(v[0]) for v in sc.track.pose_at(21.0, -(edge + 0.15) + cfg.geometry.base_radius + 0.2))
    w = SimWorld(sc, cfg, urdf, start_pose=(x, y, yaw - math.pi / 2))
    try:
        settle(w)
        assert not w.contacts
        touched: set[str] = set()
        for _ in range(int(2.0 / w.dt)):
            w.command(0.3, 0.0)
            w.step()
            touched |= {c[0] for c in w.contacts}
        assert touched == {"roadside_1"}
    finally:
        w.close()
