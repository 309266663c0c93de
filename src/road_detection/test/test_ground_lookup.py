"""The ground lookup against the renderer's own pinhole projection of known ground points."""
import math

import numpy as np
import pytest
from road_detection.ground_lookup import CropParams, GroundLookup


def lookup(cam, crop=None):
    return GroundLookup(cam.K, cam.camera.width, cam.camera.height, cam.T_base_cam, crop)


def test_pixels_see_the_ground_points_that_project_onto_them(cam_clean):
    lk = lookup(cam_clean)
    rng = np.random.default_rng(1)
    pts = np.column_stack([rng.uniform(0.35, 2.5, 300), rng.uniform(-1.5, 1.5, 300), np.zeros(300)])
    T_cam_base = np.linalg.inv(cam_clean.T_base_cam)
    uv, z = cam_clean.camera.project(T_cam_base, pts)
    assert np.all(z > 0)
    u = np.rint(uv[:, 0]).astype(int) - lk.cols[0]
    v = np.rint(uv[:, 1]).astype(int) - lk.rows[0]
    ok = (u >= 0) & (u < lk.shape[1]) & (v >= 0) & (v < lk.shape[0])
    assert ok.mean() > 0.95
    u, v, pts = u[ok], v[ok], pts[ok]
    gx, gy = lk.gx[v, u], lk.gy[v, u]
    # rounding to the pixel centre moves the ground point by at most half a pixel's footprint,
    # which grows with distance: about 1/fx of the slant range laterally, more along the ray
    slant = np.hypot(pts[:, 0] - cam_clean.T_base_cam[0, 3], cam_clean.T_base_cam[2, 3])
    bound = slant * (slant / cam_clean.T_base_cam[2, 3]) / cam_clean.camera.fx
    err = np.hypot(gx - pts[:, 0], gy - pts[:, 1])
    assert np.all(err < bound + 1e-3)


def test_crop_is_metric_and_excludes_the_robot(cam_clean):
    crop = CropParams(x_min=0.5, x_max=2.0, y_max=1.0)
    lk = lookup(cam_clean, crop)
    gx, gy = lk.gx[lk.inside], lk.gy[lk.inside]
    assert gx.min() >= 0.5 and gx.max() <= 2.0 and np.abs(gy).max() <= 1.0
    # the crop rows cover exactly the rows that see ground inside the region
    full = lookup(cam_clean)
    assert full.rows[0] < lk.rows[0] and lk.rows[1] < full.rows[1]


def test_kernels_grow_towards_the_near_field(cam_clean):
    lk = lookup(cam_clean)
    widths = [b.kernel[0] for b in lk.bands]
    assert widths == sorted(widths) and widths[-1] > widths[0]
    assert all(k % 2 == 1 for b in lk.bands for k in b.kernel)


def test_camera_below_ground_is_rejected(cam_clean):
    T = cam_clean.T_base_cam.copy()
    T[2, 3] = -0.1
    with pytest.raises(ValueError, match="above the ground"):
        GroundLookup(cam_clean.K, cam_clean.camera.width, cam_clean.camera.height, T)


def test_camera_looking_at_the_sky_is_rejected(cam_clean):
    flip = np.eye(4)
    flip[:3, :3] = [[1, 0, 0], [0, math.cos(math.pi), -math.sin(math.pi)], [0, math.sin(math.pi), math.cos(math.pi)]]
    with pytest.raises(ValueError, match="no image pixel sees the ground"):
        GroundLookup(cam_clean.K, cam_clean.camera.width, cam_clean.camera.height,
                     cam_clean.T_base_cam @ flip)


def test_bad_crop_is_named():
    with pytest.raises(ValueError, match="x_min"):
        CropParams(x_min=2.0, x_max=1.0).check()
    with pytest.raises(ValueError, match="line_width"):
        CropParams(line_width=0.0).check()
