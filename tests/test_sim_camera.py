"""Projective pinhole camera: projection, distortion, noise, visibility, look_at, perturb."""
import copy

import numpy as np
import pytest

from uibvs_sim.models.camera import PinholeCamera, angle_between_optical_axes_deg, rotation_about_axis


def simple_camera(**kw):
    args = dict(name="cam", fx=100.0, fy=200.0, cx=320.0, cy=240.0, width=640, height=480,
                R_cw=np.eye(3), t_cw=np.zeros(3))
    args.update(kw)
    return PinholeCamera(**args)


def test_projection_matches_hand_computed_values():
    cam = simple_camera()
    px, vis = cam.project(np.array([[1.0, 2.0, 10.0], [-3.0, 0.5, 5.0]]))
    # u = fx*X/Z + cx, v = fy*Y/Z + cy
    np.testing.assert_allclose(px, [[330.0, 280.0], [260.0, 260.0]])
    assert vis.tolist() == [True, True]


def test_single_point_returns_2_vector_and_bool():
    px, vis = simple_camera().project([1.0, 2.0, 10.0])
    assert px.shape == (2,) and vis is True
    np.testing.assert_allclose(px, [330.0, 280.0])


def test_extrinsics_translation_and_rotation():
    # Camera 100 mm behind the world origin along world -z, rotated 90 deg about z_c.
    R = rotation_about_axis([0, 0, 1], np.pi / 2)  # world x -> camera y
    cam = simple_camera(R_cw=R, t_cw=[0.0, 0.0, 100.0], fy=100.0)
    px, _ = cam.project([10.0, 0.0, 0.0])
    np.testing.assert_allclose(px, [320.0, 240.0 + 100.0 * 10.0 / 100.0], atol=1e-9)
    np.testing.assert_allclose(cam.center_w, [0.0, 0.0, -100.0], atol=1e-12)
    np.testing.assert_allclose(cam.optical_axis_w, [0.0, 0.0, 1.0], atol=1e-12)
    assert cam.depth([5.0, 5.0, 20.0]) == pytest.approx(120.0)
    np.testing.assert_allclose(cam.depth(np.array([[0, 0, 0], [0, 0, 1.0]])), [100.0, 101.0])


def test_radial_distortion():
    cam = simple_camera(fy=100.0, k1=0.1, k2=0.05)
    X = np.array([2.0, -1.0, 4.0])
    x, y = 0.5, -0.25
    r2 = x * x + y * y
    f = 1.0 + 0.1 * r2 + 0.05 * r2 * r2
    px, _ = cam.project(X)
    np.testing.assert_allclose(px, [320.0 + 100.0 * x * f, 240.0 + 100.0 * y * f])
    # The principal point is a fixed point of radial distortion.
    np.testing.assert_allclose(cam.project([0.0, 0.0, 7.0])[0], [320.0, 240.0])


def test_noise_is_deterministic_per_seed_and_has_requested_std():
    pts = np.column_stack([np.zeros(4000), np.zeros(4000), np.full(4000, 10.0)])
    a = simple_camera(noise_px=0.7, seed=3).project(pts)[0]
    b = simple_camera(noise_px=0.7, seed=3).project(pts)[0]
    c = simple_camera(noise_px=0.7, seed=4).project(pts)[0]
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    err = a - [320.0, 240.0]
    assert np.std(err) == pytest.approx(0.7, rel=0.05)
    assert abs(np.mean(err)) < 0.05
    # project_ideal is unaffected by noise and does not consume the random stream.
    cam = simple_camera(noise_px=0.7, seed=3)
    np.testing.assert_allclose(cam.project_ideal(pts)[0], np.tile([320.0, 240.0], (4000, 1)))
    np.testing.assert_array_equal(cam.project(pts)[0], a)


def test_visibility_front_and_image_bounds():
    cam = simple_camera()
    pts = np.array([
        [0.0, 0.0, 10.0],      # centre
        [0.0, 0.0, -10.0],     # behind
        [0.0, 0.0, 0.0],       # on the camera plane
        [32.0, 0.0, 10.0],     # u = 640 exactly: outside [0, width)
        [-32.0, 0.0, 10.0],    # u = 0: inside
        [0.0, 12.0, 10.0],     # v = 480: outside
        [0.0, -11.99, 10.0],   # v just above 0: inside
    ])
    px, vis = cam.project(pts)
    assert vis.tolist() == [True, False, False, False, True, False, True]
    assert np.all(np.isnan(px[1])) and np.all(np.isnan(px[2]))
    assert np.all(np.isfinite(px[[0, 3, 4, 5, 6]]))


def test_look_at_geometry():
    cam = PinholeCamera.look_at("top", eye=[0, 0, 10], target=[0, 0, 0], up=[0, 1, 0], fx=100.0)
    assert (cam.cx, cam.cy, cam.fy) == (320.0, 240.0, 100.0)
    np.testing.assert_allclose(cam.project([0, 0, 0])[0], [320.0, 240.0])
    # World +x is image right, world +y (the 'up' hint) is image up (smaller v).
    np.testing.assert_allclose(cam.project([1, 0, 0])[0], [330.0, 240.0])
    np.testing.assert_allclose(cam.project([0, 1, 0])[0], [320.0, 230.0])
    np.testing.assert_allclose(cam.center_w, [0, 0, 10], atol=1e-12)
    np.testing.assert_allclose(cam.optical_axis_w, [0, 0, -1], atol=1e-12)
    assert cam.depth([0, 0, 0]) == pytest.approx(10.0)
    side = PinholeCamera.look_at("side", eye=[5, -20, 3], target=[5, 0, 3], fx=400.0, width=320, height=240)
    np.testing.assert_allclose(side.project([5, 0, 3])[0], [160.0, 120.0])
    assert side.project([5, 0, 4])[0][1] < 120.0  # world up is image up


def test_image_angle():
    cam = simple_camera(fy=100.0)
    assert cam.image_angle([0, 0, 10], [1, 0, 10]) == pytest.approx(0.0)
    assert cam.image_angle([0, 0, 10], [0, 1, 10]) == pytest.approx(np.pi / 2)
    assert cam.image_angle([0, 0, 10], [-1, -1, 10]) == pytest.approx(-3 * np.pi / 4)
    noisy = simple_camera(fy=100.0, noise_px=5.0, seed=1)
    assert noisy.image_angle([0, 0, 10], [1, 1, 10]) == pytest.approx(np.pi / 4)  # no noise
    assert np.isnan(cam.image_angle([0, 0, -10], [1, 0, 10]))


def test_perturb_rotates_about_centre_and_translates():
    cam = PinholeCamera.look_at("c", eye=[0, -100, 0], target=[0, 0, 0], fx=500.0)
    before = copy.deepcopy(cam)
    cam.perturb(5.0)  # about the camera's own y (image down) axis: the view turns right
    np.testing.assert_allclose(cam.center_w, before.center_w, atol=1e-9)
    assert angle_between_optical_axes_deg(cam, before) == pytest.approx(5.0)
    u, v = cam.project([0, 0, 0])[0]
    assert u == pytest.approx(320.0 - 500.0 * np.tan(np.radians(5.0)))
    assert v == pytest.approx(240.0)
    R = cam.R_cw
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    cam.perturb(0.0, translation_w=[1.0, 2.0, 3.0])
    np.testing.assert_allclose(cam.center_w, before.center_w + [1.0, 2.0, 3.0], atol=1e-9)
    # Roll about the optical axis leaves the axis unchanged.
    cam2 = copy.deepcopy(before)
    cam2.perturb(30.0, axis_cam=(0, 0, 1))
    assert angle_between_optical_axes_deg(cam2, before) == pytest.approx(0.0, abs=1e-6)


def test_angle_between_optical_axes():
    a = PinholeCamera.look_at("a", eye=[0, 0, 100], target=[0, 0, 0], up=[0, 1, 0])
    b = PinholeCamera.look_at("b", eye=[100, 0, 0], target=[0, 0, 0])
    c = PinholeCamera.look_at("c", eye=[0, 0, -100], target=[0, 0, 0], up=[0, 1, 0])
    assert angle_between_optical_axes_deg(a, b) == pytest.approx(90.0)
    assert angle_between_optical_axes_deg(a, c) == pytest.approx(180.0)
    assert angle_between_optical_axes_deg(a, a) == pytest.approx(0.0)


@pytest.mark.parametrize("kw, name", [
    (dict(fx=0.0), "fx"),
    (dict(fy=-1.0), "fy"),
    (dict(fx=np.nan), "fx"),
    (dict(cx=np.inf), "cx"),
    (dict(width=0), "width"),
    (dict(height=2.5), "height"),
    (dict(R_cw=np.eye(3) * 2), "R_cw"),
    (dict(R_cw=np.diag([1.0, 1.0, -1.0])), "R_cw"),
    (dict(R_cw=np.eye(2)), "R_cw"),
    (dict(t_cw=[0.0, 0.0]), "t_cw"),
    (dict(t_cw=[0.0, np.nan, 0.0]), "t_cw"),
    (dict(noise_px=-0.1), "noise_px"),
    (dict(k1=np.nan), "k1"),
    (dict(name=""), "name"),
])
def test_bad_constructor_arguments_raise_naming_them(kw, name):
    with pytest.raises(ValueError, match=name):
        simple_camera(**kw)


def test_bad_call_arguments_raise_naming_them():
    cam = simple_camera()
    with pytest.raises(ValueError, match="points_w"):
        cam.project(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="up"):
        PinholeCamera.look_at("x", eye=[0, 0, 10], target=[0, 0, 0], up=[0, 0, 1])
    with pytest.raises(ValueError, match="target"):
        PinholeCamera.look_at("x", eye=[0, 0, 10], target=[0, 0, 10])
    with pytest.raises(ValueError, match="axis_cam"):
        cam.perturb(1.0, axis_cam=(0, 0, 0))
    with pytest.raises(ValueError, match="rotation_deg"):
        cam.perturb(np.nan)
