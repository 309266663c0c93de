"""Camera: rendered marking edges against the analytic pinhole projection (noise off)."""
from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest
from carolo_course.config import RobotConfig
from carolo_course.geometry import planar, rpy_to_matrix
from carolo_course.track import Obstacle, Scenario, Track, load_track
from carolo_sim.camera import MARKING_GRAY, ROAD_GRAY, ROADSIDE_RGB, CameraRenderer, PinholeCamera, RoadTexture
from carolo_sim.camera_scene import camera_scene, renderer_from_scene
from carolo_sim.world import SimWorld

OPTICAL = rpy_to_matrix(-math.pi / 2, 0, -math.pi / 2)


def camera_pose(cfg: RobotConfig, x: float, y: float, yaw: float) -> np.ndarray:
    """World pose of the optical frame from the robot config alone (independent of the URDF)."""
    g = cfg.geometry
    mount = np.eye(4)
    mount[:3, :3] = rpy_to_matrix(0, g.camera_pitch, 0) @ OPTICAL
    mount[:3, 3] = (g.camera_x, 0, g.camera_height)
    return planar(x, y, yaw) @ mount


@pytest.fixture(scope="module")
def track() -> Track:
    return load_track("default")


@pytest.fixture(scope="module")
def texture(track: Track) -> RoadTexture:
    return RoadTexture(track, 0.003)


def renderer(cfg: RobotConfig, texture: RoadTexture) -> CameraRenderer:
    c = cfg.camera
    return CameraRenderer(PinholeCamera(c.width, c.height, c.hfov), texture, noise_sigma=0.0)


def border_misclassification(img: np.ndarray, cam: PinholeCamera, T_wc: np.ndarray,
                             track: Track) -> tuple[int, float]:
    """Pixels classified differently from the analytic solid borders, and their largest distance
    (in pixels) from the analytic marking edge. Each pixel centre is intersected with the ground
    analytically and classified by its lateral offset from the centre line."""
    h = 250  # rows ahead of the robot's own top plate
    uu, vv = np.meshgrid(np.arange(cam.width, dtype=float), np.arange(h, dtype=float))
    rays = np.stack([uu, vv, np.ones_like(uu)], -1).reshape(-1, 3) @ np.linalg.inv(cam.K).T
    dirs = rays @ T_wc[:3, :3].T
    origin = T_wc[:3, 3]
    t = -origin[2] / dirs[:, 2]
    ground = origin + dirs * t[:, None]
    s, off = track.project(ground[:, 0], ground[:, 1])
    half = track.marking_width / 2
    lw = track.lane_width
    near_border = (np.abs(off) > lw / 2) & (np.abs(off) < lw + 0.3) & (t > 0)
    analytic = np.abs(np.abs(off) - lw) <= half
    rendered = img[:h, :, 0].reshape(-1) > (MARKING_GRAY + ROAD_GRAY) / 2
    bad = np.nonzero(near_border & (analytic != rendered))[0]
    if len(bad) == 0:
        return 0, 0.0
    edges = np.sign(off[bad]) * (lw + np.where(np.abs(np.abs(off[bad]) - lw - half) <
                                               np.abs(np.abs(off[bad]) - lw + half), half, -half))
    ex, ey, _ = track.pose_at(s[bad], edges)
    uv, _ = cam.project(np.linalg.inv(T_wc), np.column_stack([ex, ey, np.zeros_like(ex)]))
    # the analytic edge point nearest to the pixel lies along the edge's normal in the image;
    # the lateral move gives an upper bound of that distance
    dist = np.hypot(uv[:, 0] - uu.reshape(-1)[bad], uv[:, 1] - vv.reshape(-1)[bad])
    return len(bad), float(dist.max())


@pytest.mark.parametrize("s_robot", [3.0, 12.0, 25.5, 39.0])  # straight, wide left, tight left, right
def test_marking_edges_within_one_pixel(cfg: RobotConfig, track: Track, texture: RoadTexture,
                                        s_robot: float) -> None:
    ren = renderer(cfg, texture)
    x, y, yaw = (float(v[0]) for v in track.pose_at(s_robot, track.lane_offset("right")))
    T_wc = camera_pose(cfg, x, y, yaw)
    img = ren.render(T_wc)
    rendered_white = (img[:250, :, 0] > 128).sum()
    assert rendered_white > 500  # the borders are in view
    n_bad, worst = border_misclassification(img, ren.camera, T_wc, track)
    assert worst <= 1.0, f"{n_bad} pixels off the analytic borders, the worst by {worst:.2f} px"


def test_urdf_camera_pose_matches_the_config(cfg: RobotConfig, urdf: str) -> None:
    from carolo_course.track import load_scenario
    w = SimWorld(load_scenario("default"), cfg, urdf)
    try:
        for _ in range(50):
            w.step()
        x, y, yaw = w.pose2d()
        T_urdf = w.link_pose("camera_optical_frame")
        T_cfg = camera_pose(cfg, x, y, yaw)
        assert np.allclose(T_urdf[:3, 3], T_cfg[:3, 3], atol=0.005)
        assert np.allclose(T_urdf[:3, :3], T_cfg[:3, :3], atol=0.01)
    finally:
        w.close()


def _ray_hits_box(origin: np.ndarray, target: np.ndarray, ob: Obstacle) -> bool:
    """Slab test of the segment origin→target against the box, in the box frame."""
    c, s = math.cos(ob.yaw), math.sin(ob.yaw)
    R = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    o = R @ (origin - np.array([ob.x, ob.y, 0]))
    d = R @ (target - origin)
    lo = np.array([-ob.length / 2, -ob.width / 2, 0.0])
    hi = np.array([ob.length / 2, ob.width / 2, ob.height])
    t0, t1 = 0.0, 0.98
    for k in range(3):
        if abs(d[k]) < 1e-12:
            if not lo[k] <= o[k] <= hi[k]:
                return False
            continue
        a, b = (lo[k] - o[k]) / d[k], (hi[k] - o[k]) / d[k]
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
    return t0 <= t1


def test_obstacle_hides_the_markings_behind_it(cfg: RobotConfig, track: Track, texture: RoadTexture) -> None:
    ren = renderer(cfg, texture)
    s_robot = 2.0
    x, y, yaw = (float(v[0]) for v in track.pose_at(s_robot, track.lane_offset("right")))
    T_wc = camera_pose(cfg, x, y, yaw)
    ox, oy, oyaw = (float(v[0]) for v in track.pose_at(3.2, -track.lane_width + 0.1))
    ob = Obstacle(3.2, "right", 0.4, 0.3, 0.3, 0.0, ox, oy, oyaw)
    img = ren.render(T_wc, obstacles=[ob])
    cam_pos = T_wc[:3, 3]
    s = np.linspace(3.0, 5.0, 400)
    mx, my, _ = track.pose_at(s, -track.lane_width)
    pts = np.column_stack([mx, my, np.zeros_like(mx)])
    hidden = np.array([_ray_hits_box(cam_pos, p, ob) for p in pts])
    assert hidden.sum() > 10 and (~hidden).sum() > 10
    uv, z = ren.camera.project(np.linalg.inv(T_wc), pts)
    px = np.round(uv).astype(int)
    inside = (px[:, 0] >= 0) & (px[:, 0] < 640) & (px[:, 1] >= 0) & (px[:, 1] < 480) & (z > 0)
    colour = img[px[inside, 1], px[inside, 0]].astype(int)
    white = np.all(colour > 200, axis=1)
    # a hidden marking point shows the box, a visible one shows the white marking
    assert not white[hidden[inside]].any()
    assert white[~hidden[inside]].mean() > 0.85


@pytest.mark.parametrize("pitch", [1.22173, 0.9, 0.4])
def test_sky_is_exactly_the_pixels_whose_ray_does_not_descend(cfg: RobotConfig, texture: RoadTexture,
                                                                pitch: float) -> None:
    """Brute force: every pixel centre's ray against the ground plane; only pixels on the horizon
    line itself may differ."""
    from carolo_sim.camera import SKY_GRAY
    c = cfg.camera
    cam = PinholeCamera(c.width, c.height, c.hfov)
    mount = np.eye(4)
    mount[:3, :3] = rpy_to_matrix(0, pitch, 0) @ OPTICAL
    mount[:3, 3] = (0.18, 0, 0.6)
    T_wc = planar(2.0, -0.45, 0.3) @ mount
    img = CameraRenderer(cam, texture, noise_sigma=0.0).render(T_wc)
    uu, vv = np.meshgrid(np.arange(cam.width, dtype=float), np.arange(cam.height, dtype=float))
    rays = np.stack([uu, vv, np.ones_like(uu)], -1) @ np.linalg.inv(cam.K).T
    down = (rays @ T_wc[:3, :3].T)[..., 2]
    sky_analytic = down >= 0
    sky_rendered = img[..., 0] == SKY_GRAY
    horizon_px = np.abs(down) / np.linalg.norm(np.gradient(down), axis=0) < 1.0
    wrong = (sky_analytic != sky_rendered) & ~horizon_px
    assert sky_analytic.any() or pitch > 1.0
    assert not wrong.any(), f"{wrong.sum()} pixels off the horizon line are misclassified"


def test_camera_scene_round_trip_draws_the_same_frame(cfg: RobotConfig, tmp_path) -> None:
    """The scene parameter (texture file + model) rebuilds the renderer the simulator's course implies."""
    from carolo_course.track import load_scenario
    from carolo_sim.camera_scene import camera_scene, renderer_from_scene
    sc = load_scenario("obstacles_right")
    cfg.camera.noise_sigma = 0.0
    scene = camera_scene(sc, cfg, seed=0, cache_dir=tmp_path)
    again = camera_scene(sc, cfg, seed=0, cache_dir=tmp_path)
    assert again["texture"] == scene["texture"] and len(list(tmp_path.iterdir())) == 1  # stored once
    ren, obstacles, faults = renderer_from_scene(scene)
    direct = CameraRenderer(PinholeCamera(cfg.camera.width, cfg.camera.height, cfg.camera.hfov),
                            RoadTexture(sc.track, cfg.camera.texture_resolution), 0.0)
    ob = sc.obstacles[0]
    x, y, yaw = (float(v[0]) for v in sc.track.pose_at(ob.s - 1.0, sc.track.lane_offset("right")))
    T_wc = camera_pose(cfg, x, y, yaw)
    np.testing.assert_array_equal(ren.render(T_wc, obstacles=obstacles), direct.render(T_wc, obstacles=sc.obstacles))
    assert faults == []


@pytest.mark.parametrize(("field", "value", "message"), [
    ("texture", "/nonexistent.png", "camera_scene: field 'texture': cannot read"),
    ("hfov", "wide", "camera_scene: field 'hfov': expected a finite number, got 'wide'"),
    ("obstacles", [[1.0, 2.0]], "camera_scene: field 'obstacles[0]': expected at least 6 items"),
    ("dark_windows", [[1.0, "x"]], "camera_scene: field 'dark_windows[0][1]': expected a finite number"),
    ("colour", "red", "camera_scene: field 'colour': unknown field"),
    ("seed", None, "camera_scene: field 'seed': expected an integer, got None"),
])
def test_bad_camera_scene_names_the_field(cfg: RobotConfig, tmp_path, field: str, value: object,
                                          message: str) -> None:
    from carolo_course.track import load_scenario
    from carolo_sim.camera_scene import camera_scene, renderer_from_scene
    scene = camera_scene(load_scenario("default"), cfg, seed=0, cache_dir=tmp_path)
    scene[field] = value
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        renderer_from_scene(scene)


def test_camera_scene_falls_back_to_the_temp_dir_when_ros_home_is_not_writable(
        cfg: RobotConfig, tmp_path, monkeypatch) -> None:
    import tempfile

    from carolo_course.track import load_scenario
    from carolo_sim.camera_scene import camera_scene
    blocker = tmp_path / "not_a_dir"
    blocker.write_text("")
    monkeypatch.setenv("ROS_HOME", str(blocker))  # mkdir of ROS_HOME/carolo_sim fails
    monkeypatch.setattr(tempfile, "gettempdir", lambda: str(tmp_path / "tmp"))
    scene = camera_scene(load_scenario("default"), cfg, seed=0)
    assert scene["texture"].startswith(str(tmp_path / "tmp" / "carolo_sim"))


def project(K: np.ndarray, T_cam_world: np.ndarray, pts: np.ndarray) -> np.ndarray:
    pc = pts @ T_cam_world[:3, :3].T + T_cam_world[:3, 3]
    assert (pc[:, 2] > 0.1).all()
    return (pc[:, :2] / pc[:, 2:3]) * K[0, 0] + K[:2, 2]


def test_the_camera_draws_a_roadside_box_where_the_pinhole_projection_puts_it(
        cfg: RobotConfig, tmp_path: Path, roadside_scenario: Scenario) -> None:
    """From the scene parameter, as the camera nodes draw it: the pixels in roadside colours are the
    projected silhouette of the box (the convex hull of its 8 projected corners), up to 1.5 px at the
    outline. The intrinsics come from the config, not from the renderer."""
    sc = roadside_scenario
    cfg.camera.noise_sigma = 0.0
    scene = camera_scene(sc, cfg, seed=0, cache_dir=tmp_path)
    assert len(scene["roadside"]) == sum(len(ob.blocks) for ob in sc.roadside)
    ren, obstacles, _ = renderer_from_scene(scene)
    T_wb = planar(3.0, -0.45, 0.5)  # in the right lane at s = 3, turned left
    T_wc = camera_pose(cfg, 3.0, -0.45, 0.5)
    img = ren.render(T_wc, T_wb, obstacles)
    c = cfg.camera
    f = (c.width / 2) / math.tan(c.hfov / 2)
    K = np.array([[f, 0, (c.width - 1) / 2], [0, f, (c.height - 1) / 2], [0, 0, 1]])
    (b,) = sc.roadside[0].blocks
    corners = np.vstack([np.column_stack([b.corners(), np.full(4, z)]) for z in (0.0, b.height)])
    hull = cv2.convexHull(project(K, np.linalg.inv(T_wc), corners).astype(np.float32))
    shades = [np.floor(np.array(ROADSIDE_RGB) * (0.6 + 0.1 * k)) for k in range(1, 5)]  # the renderer's shades
    drawn = np.any([np.all(img == s, axis=2) for s in shades], axis=0)
    u0, v0, du, dv = cv2.boundingRect(hull)
    near = np.zeros_like(drawn)
    near[max(v0 - 3, 0):v0 + dv + 3, max(u0 - 3, 0):u0 + du + 3] = True
    assert not drawn[~near].any()  # nothing else in roadside colours: the wall and the post are out of view
    vv, uu = np.nonzero(near)
    inside = np.array([cv2.pointPolygonTest(hull, (float(u), float(v)), True) for u, v in zip(uu, vv, strict=True)])
    assert (inside > 1.5).sum() > 500  # the box is well in view
    assert drawn[vv, uu][inside > 1.5].all()
    assert not drawn[vv, uu][inside < -1.5].any()
