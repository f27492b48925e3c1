"""Rendered (pybullet TinyRenderer) simulation: pixels agree with the ground-truth projection,
colours and shadows are where the geometry says, the dissector world's ground truth is exact."""
import cv2
import numpy as np
import pytest
from pydantic import ValidationError

from uibvs_bt.interfaces import Camera, Frame, RigContext, Robot
from uibvs_sim.models.camera import PinholeCamera
from uibvs_sim.worlds.dissector import dissector_world, load_scene
from uibvs_sim.worlds.render import Light, RenderCamera, RenderScene, rounded_cone_mesh, sphere_mesh
from uibvs_sim.plugins import RenderedCameraPlugin, RenderedDissectorRobot
from uibvs_sim.worlds.projective import SimClock

SIZE = (160, 120)


# -- helpers --------------------------------------------------------------------------------------------
def flat_sphere_scene(radius_mm):
    """A flat-shaded red sphere on black: coverage = red / 255, no shading bias in the centroid."""
    scene = RenderScene(Light.from_angles(30.0, 0.0, ambient=1.0, diffuse=0.0), background_rgb=(0, 0, 0))
    scene.add_mesh("ball", sphere_mesh(radius_mm), (255, 0, 0))
    return scene


def centroid(weight):
    v, u = np.mgrid[0:weight.shape[0], 0:weight.shape[1]]
    return np.array([(weight * u).sum(), (weight * v).sum()]) / weight.sum()


def ellipse_centre_px(cam, centre_w, radius):
    """Exact image centre of a sphere's silhouette (an ellipse; perspective moves it off the projected
    centre by ~x·(r/Z)²), then the camera's lens distortion."""
    X, Y, Z = cam.to_camera(centre_w)
    x, y = X * Z / (Z * Z - radius ** 2), Y * Z / (Z * Z - radius ** 2)
    r2 = x * x + y * y
    f = 1 + cam.k1 * r2 + cam.k2 * r2 * r2
    return np.array([cam.fx * x * f + cam.cx, cam.fy * y * f + cam.cy])


def point_on_pixel(cam, uv, depth):
    """World point at `depth` on the (undistorted) ray through pixel uv."""
    xc = np.array([(uv[0] - cam.cx) / cam.fx, (uv[1] - cam.cy) / cam.fy, 1.0]) * depth
    return cam.R_cw.T @ (xc - cam.t_cw)


def place_tip(world, p_w):
    """Put the stage (at rest) where the tip is at p_w, and start a new frame."""
    c = world.stage.counts_for_tip_world(np.asarray(p_w, float))
    world.stage._x, world.stage._target = c.copy(), c.copy()
    world.advance(0.0)


def settle(world, dt=1 / 30, max_s=60.0):
    for _ in range(int(max_s / dt)):
        if world.robot.is_settled():
            return
        world.advance(dt)
    raise AssertionError("stage did not settle")


def hsv(img):
    return cv2.cvtColor(img, cv2.COLOR_RGB2HSV).astype(int)


def yellow(img):
    h = hsv(img)
    return (h[..., 0] >= 18) & (h[..., 0] <= 35) & (h[..., 1] > 150) & (h[..., 2] > 50)


def magenta(img):
    h = hsv(img)
    return (h[..., 0] >= 140) & (h[..., 0] <= 170) & (h[..., 1] > 100) & (h[..., 2] > 30)


def steel(img):
    f = img.astype(int)
    return (f[..., 2] > f[..., 0] + 10) & (f.max(axis=2) < 130)


def near(mask, uv, radius):
    v, u = np.nonzero(mask)
    return int(np.sum(np.hypot(u - uv[0], v - uv[1]) <= radius))


def nearest(mask, uv):
    v, u = np.nonzero(mask)
    return float(np.min(np.hypot(u - uv[0], v - uv[1]))) if u.size else np.inf


@pytest.fixture(scope="module")
def world():
    w = dissector_world(image_size=SIZE)
    yield w
    w.close()


# -- rendering matches the pinhole model ----------------------------------------------------------------
PIXELS = [(80, 60), (25, 20), (135, 100), (20, 98), (140, 22), (101, 47), (60.3, 71.6)]


@pytest.mark.parametrize("supersample, tol", [(1, 0.15), (3, 0.05)])
def test_sphere_centroid_lands_on_the_projected_centre(supersample, tol):
    """Narrow field of view like the dissector's (fx ≈ 820 px for 160 px): r/Z = 1/150, so the
    silhouette's perspective offset is < 0.005 px and the centroid must sit on the projection.
    One-sample-per-pixel rasterisation quantises the silhouette (≤ 0.15 px); 3×3 supersampling
    measures the renderer itself (≤ 0.05 px)."""
    scene = flat_sphere_scene(1.0)
    cam = PinholeCamera.look_at("test", eye=[3.0, -140.0, 55.0], target=[0.5, 0.2, -1.0], fx=820.0,
                                width=SIZE[0], height=SIZE[1], cx=77.3, cy=63.9)
    rc = RenderCamera(cam, supersample=supersample)
    errors = []
    for uv in PIXELS:
        p = point_on_pixel(cam, uv, 150.0)
        scene.set_pose("ball", p)
        img = rc.render(scene)
        errors.append(centroid(img[..., 0] / 255.0) - cam.project_ideal(p)[0])
    scene.close()
    errors = np.abs(errors)
    assert errors.max() < tol, errors
    assert errors.mean() < 0.5 * tol


@pytest.mark.parametrize("k1, k2", [(-0.15, 0.03), (0.2, 0.0)])
def test_lens_distortion_moves_pixels_where_the_model_projects(k1, k2):
    """Wide lens (fx = 120 px for 160 px, ~8 px of distortion in the corners): the remapped
    image's blob centroid equals the distorted projection (exact ellipse centre)."""
    scene = flat_sphere_scene(3.75)
    cam = PinholeCamera.look_at("wide", eye=[0.0, -150.0, 50.0], target=[0.0, 0.0, 0.0], fx=120.0,
                                width=SIZE[0], height=SIZE[1], k1=k1, k2=k2)
    ideal = PinholeCamera.look_at("wide", eye=[0.0, -150.0, 50.0], target=[0.0, 0.0, 0.0], fx=120.0,
                                  width=SIZE[0], height=SIZE[1])
    rc = RenderCamera(cam, supersample=4)
    moved = []
    for uv in PIXELS:
        p = point_on_pixel(cam, uv, 150.0)
        scene.set_pose("ball", p)
        c = centroid(rc.render(scene)[..., 0] / 255.0)
        np.testing.assert_allclose(c, ellipse_centre_px(cam, p, 3.75), atol=0.06)
        np.testing.assert_allclose(c, cam.project_ideal(p)[0], atol=0.1)
        moved.append(np.linalg.norm(c - ideal.project_ideal(p)[0]))
    scene.close()
    assert max(moved) > 2.5                      # the distortion is real, not a no-op


def test_post_processing_is_seeded_noise_and_blur():
    scene = RenderScene(Light.from_angles(30.0, 0.0, ambient=1.0, diffuse=0.0), background_rgb=(60, 60, 60))
    scene.add_mesh("ball", sphere_mesh(2.0), (200, 200, 200))
    cam = PinholeCamera.look_at("c", eye=[0, -150, 50], target=[0, 0, 0], fx=820.0, width=SIZE[0], height=SIZE[1])
    clean = RenderCamera(cam).render(scene).astype(float)
    a = RenderCamera(cam, noise_std=4.0, seed=7).render(scene).astype(float)
    b = RenderCamera(cam, noise_std=4.0, seed=7).render(scene).astype(float)
    c = RenderCamera(cam, noise_std=4.0, seed=8).render(scene).astype(float)
    blurred = RenderCamera(cam, blur_sigma=1.5).render(scene).astype(float)
    scene.close()
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    assert (a - clean).std() == pytest.approx(4.0, rel=0.05)
    assert abs((a - clean).mean()) < 0.1
    assert np.abs(blurred - clean).max() > 40                    # edges softened ...
    np.testing.assert_allclose(centroid(blurred[..., 0] - 60), centroid(clean[..., 0] - 60), atol=0.05)  # ... not moved


def test_rounded_cone_vertex_is_above_the_apex():
    _, info = rounded_cone_mesh(2.0, 4.0, 0.5)
    a = np.deg2rad(info["half_angle_deg"])
    assert info["half_angle_deg"] == pytest.approx(np.degrees(np.arctan(0.5)))
    assert 4.0 - info["rounded_apex_z_mm"] == pytest.approx(0.5)
    # the sphere touches the flanks: distance from its centre to a flank line equals its radius
    d = (4.0 - info["tip_sphere_centre_z_mm"]) * np.sin(a)
    assert d == pytest.approx(info["tip_sphere_radius_mm"])
    assert info["tip_sphere_radius_mm"] == pytest.approx(0.5 * np.sin(a) / (1 - np.sin(a)))


# -- the dissector world --------------------------------------------------------------------------------
def test_world_is_deterministic_per_seed():
    a = dissector_world(seed=3, image_size=SIZE, noise_std=3.0, blur_sigma=0.5)
    b = dissector_world(seed=3, image_size=SIZE, noise_std=3.0, blur_sigma=0.5)
    c = dissector_world(seed=4, image_size=SIZE, noise_std=3.0, blur_sigma=0.5)
    for _ in range(2):
        for cam in a.camera_names:
            np.testing.assert_array_equal(a.render(cam), b.render(cam))
        a.advance(1 / 30)
        b.advance(1 / 30)
    assert a.ground_truth() == b.ground_truth()
    assert not np.array_equal(a.robot.coordinates(), c.robot.coordinates())
    assert not np.array_equal(a.render("side"), c.render("side"))
    for w in (a, b, c):
        w.close()


@pytest.mark.parametrize("seed", range(4))
def test_start_is_seeded_visible_and_near_the_cone(seed):
    w = dissector_world(seed=seed, image_size=SIZE)
    tip = w.tool_points()["tool_tip"]
    assert 3.0 <= np.linalg.norm(tip - w.points["cone_vertex"]) <= 5.0
    assert w.visibility_problems() == []
    np.testing.assert_array_equal(w.robot.coordinates(), np.round(w.robot.coordinates()))
    w.close()


def test_layout_and_ground_truth(world):
    w = world
    P = {n: w.points[n] for n in ("cone_vertex", "blade_centre", "tray_point")}
    approach = w.approach_world()
    for a, b in [("cone_vertex", "blade_centre"), ("cone_vertex", "tray_point"), ("blade_centre", "tray_point")]:
        assert np.linalg.norm(P[a] - P[b]) >= 4.0
    for p in (P["cone_vertex"], P["blade_centre"]):
        assert np.linalg.norm(p - approach) >= 4.0
    assert P["tray_point"][2] == w.tray_z_mm
    assert approach[2] - w.tray_z_mm == pytest.approx(2.0)
    assert np.linalg.norm(P["tray_point"][:2] - approach[:2]) < 1e-9
    light_tilt = np.degrees(np.arccos(-w.light_dir[2]))
    assert 25.0 <= light_tilt <= 40.0
    side_down = np.degrees(np.arcsin(-w.camera("side").optical_axis_w[2]))
    over_tilt = np.degrees(np.arccos(-w.camera("overhead").optical_axis_w[2]))
    assert 20.0 <= side_down <= 30.0 and 40.0 <= over_tilt <= 50.0   # the shadow a clear patch; cone flanks straight edges
    for cam in w.cameras.values():
        assert 140.0 <= np.linalg.norm(cam.center_w - P["blade_centre"]) <= 160.0
        assert 13.0 <= cam.height * 150.0 / cam.fy <= 15.0       # mm across the short side at 150 mm
    gt = w.ground_truth()
    assert set(gt) >= {"points", "tray_z_counts", "tray_above_counts", "tray_z_mm", "light_dir", "scene_mm",
                       "tray_approach_counts"}
    blade = np.array(list(gt["points"]["blade"]["values"].values()))
    np.testing.assert_allclose(np.array(list(gt["tray_approach_counts"]["values"].values())),
                               blade + gt["tray_approach_offset_counts"])
    assert gt["points"]["tray"]["values"]["z"] == pytest.approx(gt["tray_z_counts"])
    assert gt["cone"]["geometric_vertex_mm"][2] - gt["cone"]["rounded_apex_z_mm"] == pytest.approx(0.5)


@pytest.mark.parametrize("rotation", [(0.0, 0.0, 0.0), (0.8, -0.6, 2.0)])
def test_ground_truth_counts_put_the_tip_on_each_point(rotation):
    spec = load_scene()[0].model_dump()
    spec["stage"]["rotation_deg"] = list(rotation)
    w = dissector_world(scene=spec, image_size=SIZE, speed_counts_s=8000.0)
    gt = w.ground_truth()
    for label, name in (("home", "cone_vertex"), ("blade", "blade_centre"), ("tray", "tray_point")):
        w.robot.command([gt["points"][label]["values"][k] for k in "xyz"])
        settle(w)
        tip = w.tool_points()["tool_tip"]
        np.testing.assert_allclose(tip, w.points[name], atol=1e-9)
        for cam in w.camera_names:
            np.testing.assert_allclose(w.project(cam)["tool_tip"], w.project(cam)[name], atol=1e-6)
    # the tray label: same x, y counts as the approach, z where the tip touches the tray plane
    assert w.tool_points()["tool_tip"][2] == pytest.approx(w.tray_z_mm, abs=1e-9)
    np.testing.assert_allclose(w.tool_points()["tool_shadow"], w.tool_points()["tool_tip"], atol=1e-9)
    approach = np.array(list(gt["tray_approach_counts"]["values"].values()))
    np.testing.assert_allclose(w.robot.coordinates()[:2], approach[:2], atol=1e-6)
    w.close()


def test_colours_are_where_the_ground_truth_says(world):
    w = world
    place_tip(w, w.approach_world() + [0.0, 0.0, 1.0])
    for cam in w.camera_names:
        img, pr = w.render(cam), w.project(cam)
        assert img.shape == (SIZE[1], SIZE[0], 3) and img.dtype == np.uint8
        px_per_mm = w.camera(cam).fx / 150.0
        cone, blade, forceps = yellow(img), magenta(img), steel(img)
        # cone: yellow within 1.5 mm of the projected geometric vertex (it sits 0.5 mm above the
        # rounded apex), and the yellow blob lies below it in the image.
        assert near(cone, pr["cone_vertex"], 1.5 * px_per_mm) >= 10, cam
        assert nearest(cone, pr["cone_vertex"]) <= 0.8 * px_per_mm, cam
        assert np.nonzero(cone)[0].mean() > pr["cone_vertex"][1], cam
        assert cone.sum() > 100 and near(cone, pr["blade_centre"], 1.0 * px_per_mm) == 0
        # blade: magenta at and around its projected centre
        assert near(blade, pr["blade_centre"], 0.5 * px_per_mm) >= 3, cam
        # forceps: dark steel ends at the projected tip, nothing of it below the tip in the image.
        # The sharp taper (radius 0.12 mm per mm) is thinner than a pixel over its last ~0.3 mm at
        # 0.18 mm/px: point sampling drops it, as a threshold detector on a real camera would.
        assert nearest(forceps, pr["tool_tip"]) <= 0.6 * px_per_mm, cam
        v, u = np.nonzero(forceps)
        close = np.abs(u - pr["tool_tip"][0]) < 0.6 * px_per_mm
        assert v[close].max() <= pr["tool_tip"][1] + 1.5, cam
        assert near(forceps, pr["tool_tip"] - [0, 1.0 * px_per_mm], 0.5 * px_per_mm) >= 3, cam


def shadow_mask(w, cam, reference):
    """Tray pixels darker than in `reference` (tip far away) by more than 8 levels, not forceps."""
    img = w.render(cam).astype(float)
    darker = (reference - img).mean(axis=2) > 8
    return darker & ~steel(img.astype(np.uint8))


def test_side_view_shows_the_tip_shadow_apart_from_the_tip(world):
    w = world
    tray = w.points["tray_point"]
    place_tip(w, tray + [0.0, 0.0, 12.0])
    ref = {cam: w.render(cam).astype(float) for cam in w.camera_names}
    place_tip(w, tray + [0.0, 0.0, 3.0])
    for cam in w.camera_names:
        pr = w.project(cam)
        gap = np.linalg.norm(pr["tool_tip"] - pr["tool_shadow"])
        shadow = shadow_mask(w, cam, ref[cam])
        # a shadow where it should be (its last ~0.4 mm is thinner than a pixel at 160×120)
        assert nearest(shadow, pr["tool_shadow"]) <= 0.5 * w.camera(cam).fx / 150.0, cam
        assert near(shadow, pr["tool_shadow"], 0.8 * w.camera(cam).fx / 150.0) >= 3, cam
        assert nearest(shadow, pr["tool_tip"]) >= 0.5 * gap, cam         # ... apart from the tip
        if cam == "side":
            assert gap >= 12.0                                          # 3 mm ≈ 15 px at 160×120
            ratio = w.render(cam)[shadow].astype(float).mean() / ref[cam][shadow].mean()
            assert ratio == pytest.approx(1.0 - w.spec.render.shadow_darkness, abs=0.05)  # planar shadow


def test_shadow_converges_onto_the_tip_as_it_descends(world):
    w = world
    tray = w.points["tray_point"]
    place_tip(w, tray + [0.0, 0.0, 12.0])
    ref = w.render("side").astype(float)
    gaps, gaps_gt = [], []
    for h in (3.0, 2.0, 1.0, 0.5, 0.0):
        place_tip(w, tray + [0.0, 0.0, h])
        pr = w.project("side")
        shadow = shadow_mask(w, "side", ref)
        assert nearest(shadow, pr["tool_shadow"]) <= 3.0, h
        gaps.append(nearest(shadow, pr["tool_tip"]))
        gaps_gt.append(np.linalg.norm(pr["tool_tip"] - pr["tool_shadow"]))
    assert all(a > b for a, b in zip(gaps[:4], gaps[1:4]))     # strictly closer while above the tray
    assert gaps[-1] <= 3.0 and gaps_gt[-1] == pytest.approx(0.0, abs=1e-9)
    np.testing.assert_allclose(gaps[:3], gaps_gt[:3], rtol=0.35, atol=2.0)


def test_camera_perturb_moves_image_and_projection_together():
    w = dissector_world(image_size=SIZE)
    before_img, before = w.render("side"), w.project("side")
    w.cameras["side"].perturb(1.0, axis_cam=(0.0, 1.0, 0.0), translation_w=(0.25, 0.0, 0.0))
    after_img, after = w.render("side"), w.project("side")           # same frame: the pose is in the cache key
    shift_gt = after["cone_vertex"] - before["cone_vertex"]
    shift_img = centroid(yellow(after_img).astype(float)) - centroid(yellow(before_img).astype(float))
    assert np.linalg.norm(shift_gt) > 15.0
    np.testing.assert_allclose(shift_img, shift_gt, atol=0.5)
    np.testing.assert_allclose(after["blade_centre"] - before["blade_centre"], shift_gt, atol=1.0)
    w.close()


def test_render_is_cached_per_frame(world):
    w = world
    w.advance(1 / 30)
    n = w.renders
    a = w.render("overhead")
    b = w.render("overhead")
    assert w.renders == n + 1
    np.testing.assert_array_equal(a, b)
    a[:] = 0                                                           # callers get their own copy
    assert w.render("overhead").any()
    w.advance(1 / 30)                      # a new frame of a scene at rest: exposed again, not rendered
    w.render("overhead")
    assert w.renders == n + 1
    w.robot.command(w.robot.coordinates() + np.array([400.0, 0.0, 0.0]))
    w.advance(1 / 30)                      # the tool moved: rendered
    w.render("overhead")
    assert w.renders == n + 2


def test_a_scene_at_rest_is_exposed_again_with_new_noise_as_a_new_render_would_be():
    """Reusing the pybullet render of a scene that has not moved gives, frame for frame, the image
    a new render would give (fresh sensor noise each frame), at a fraction of the cost."""
    images = {}
    for reuse in (True, False):
        w = dissector_world(image_size=SIZE, noise_std=2.0, blur_sigma=0.5, seed=11)
        try:
            out = []
            for _ in range(3):
                if not reuse:
                    w._ideal.clear()               # forget the last render: render every frame anew
                out.append(w.render("side"))
                w.advance(1 / 30)
            images[reuse] = (out, w.renders)
        finally:
            w.close()
    (kept, n_kept), (fresh, n_fresh) = images[True], images[False]
    assert n_kept == 1 and n_fresh == 3
    for a, b in zip(kept, fresh):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(kept[0], kept[1])          # a new noise draw every frame


# -- scene files and plugins ----------------------------------------------------------------------------
def test_scene_file_errors_name_the_field(tmp_path):
    spec = load_scene()[0].model_dump()
    spec["cone"]["colour"] = [1, 2, 3]
    with pytest.raises(ValueError, match=r"cone\.colour"):
        dissector_world(scene=spec, image_size=SIZE)
    with pytest.raises(ValueError, match="shipped scenes: dissector"):
        dissector_world(scene=str(tmp_path / "nope.yaml"), image_size=SIZE)
    bad = load_scene()[0].model_dump()
    bad["cameras"]["side"]["target_mm"] = [0.0, 0.0, 40.0]            # looks over the workspace
    with pytest.raises(ValueError, match="no start in start_region"):
        dissector_world(scene=bad, image_size=SIZE)
    with pytest.raises(ValueError, match="side: cone_vertex not in view"):
        dissector_world(scene=bad, image_size=SIZE, start=[50000, 50000, 50000])


def test_plugins_build_a_rendered_rig():
    ctx = RigContext(seed=2, shared={"frame_rate_hz": 20.0})
    robot = RenderedDissectorRobot({"image_size": [160, 120], "noise_std": 2.0, "speed_counts_s": 6000}, ctx)
    assert isinstance(robot, Robot)
    assert isinstance(ctx.clock, SimClock) and ctx.clock.period_s == pytest.approx(0.05)
    world = ctx.shared["world"]
    assert world.seed == 2 and robot.speed_limits().tolist() == [6000.0] * 3
    cams = {}
    for role in ("overhead", "side"):
        ctx.role = role
        cams[role] = RenderedCameraPlugin({}, ctx)
    ctx.role = "top"
    cams["top"] = RenderedCameraPlugin({"view": "overhead"}, ctx)
    frame = cams["side"].grab()
    assert isinstance(cams["side"], Camera) and isinstance(frame, Frame)
    assert frame.image.shape == (120, 160, 3) and frame.image.dtype == np.uint8
    assert set(frame.projections) == {"cone_vertex", "blade_centre", "tray_point", "tool_tip", "tool_shadow"}
    assert cams["top"].grab().camera == "top"
    np.testing.assert_array_equal(cams["top"].grab().image, cams["overhead"].grab().image)
    ctx.clock.wait_next()
    assert cams["side"].grab().index == frame.index + 1
    with pytest.raises(ValidationError):
        RenderedDissectorRobot({"noise": 1.0}, RigContext())
    ctx.role = "nope"
    with pytest.raises(ValueError, match="available: overhead, side"):
        RenderedCameraPlugin({}, ctx)
    with pytest.raises(ValueError, match="no rendered world"):
        RenderedCameraPlugin({}, RigContext(role="side"))
    world.close()
