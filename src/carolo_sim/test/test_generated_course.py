"""The simulator as ground truth for the course generator's passability rule."""
from __future__ import annotations

import math
from pathlib import Path

import carolo_course.course_gen as cg
from carolo_course.config import RobotConfig
from carolo_course.track import load_scenario
from carolo_sim.oracle import OracleDriver
from carolo_sim.world import SimWorld


def test_the_oracle_passes_right_lane_obstacles_in_a_2m_curve_without_contact(
        tmp_path: Path, cfg: RobotConfig, urdf: str) -> None:
    """Simulator ground truth for the passability rule: pure pursuit that swerves to the left lane
    beside right-lane obstacles drives a whole lap of a generated course with an obstacle in a curve
    of 2 m centre radius, touching nothing and staying on the road."""
    sc = load_scenario(str(cg.write(tmp_path, 11, 5, "right")))
    tr = sc.track
    tight = [o for o in sc.obstacles if abs(tr.curvature_at(o.s)[0]) >= 1 / 2.0 - 1e-9]
    assert tight and all(o.lane == "right" for o in tight)  # the case this test is about
    world, driver = SimWorld(sc, cfg, urdf), OracleDriver(sc)
    try:
        travelled, last_s, max_off, touched, step = 0.0, sc.robot_s, 0.0, set(), 0
        while travelled < tr.length and world.t < 200.0:
            if step % 10 == 0:  # 20 Hz commands
                x, y, yaw = world.pose2d()
                world.command(*driver.command(x, y, yaw))
                s, off = tr.project(x, y)
                travelled += math.remainder(float(s[0]) - last_s, tr.length)
                last_s, max_off = float(s[0]), max(max_off, abs(float(off[0])))
            world.step()
            touched |= {c[0] for c in world.contacts}
            step += 1
    finally:
        world.close()
    assert travelled >= tr.length, f"lap not completed in {world.t:.0f} s"
    assert not touched
    assert max_off <= tr.lane_width - cfg.geometry.base_radius  # the robot's disc stays on the road
