"""Rendered mosquito-dissector scene (EXP-1): the micro stage's forceps, a homing cone, a blade
and a tray, seen by two cameras as pybullet TinyRenderer images with shadows.

`RenderedDissectorWorld` has the API of the projective `StageWorld` (robot, cameras, points,
tool points, advance, project, ground_truth) and adds `render(camera)`, the image. The scene's
geometry and appearance come from a YAML file (`scenes/dissector.yaml` by default), so other
layouts need no code. Ground-truth pixels come from the same `PinholeCamera` the renderer uses
(render cameras, cache, projection: `RenderedWorld`).
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from ..models.camera import PinholeCamera, rotation_about_axis
from ..models.stage import CartesianStage
from .projective import StageWorld, shadow_on_plane, tray_z_counts
from .render import Light, Mesh, box_corners, forceps_mesh, rounded_cone_mesh, tray_mesh
from .rendered import RGB, VISIBILITY_MARGIN, LightSpec, RenderedWorld, RenderSpec, Spec, Vec2, Vec3, check_image_size, in_view
from .scene_file import SCENES_DIR, load_scene_file

DEFAULT_SCENE = SCENES_DIR / "dissector.yaml"
_DECAL_GAP_MM = 0.004          # planar shadows float this far above the tray's top (against z-fighting)


def _box_mesh(half_extents) -> Mesh:
    """Closed box centred on its origin (only its shadow is built from it: normals are unused)."""
    c = box_corners(half_extents)              # corner 4·ix + 2·iy + iz, i = 1 where that coordinate is +half
    faces = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    idx = np.array([[a, b, cc, a, cc, d] for a, b, cc, d in faces]).ravel()
    return Mesh(c, np.zeros_like(c), idx)


def planar_shadow_mesh(mesh: Mesh, rotation, light_dir) -> Mesh:
    """The shadow a body casts on a horizontal plane, as a flat mesh in the plane (z = 0).

    Projection along the light is affine, so a body at origin p (rotation R fixed) casts
    ``planar_shadow_mesh(mesh, R, d)`` placed at p's own shadow point: only that placement moves
    with the body. Faces are made double-sided (projection flips the winding of half of them)
    and face up, so the shadow is shaded like the tray it lies on.
    """
    d = np.asarray(light_dir, dtype=float)
    v = mesh.vertices @ np.asarray(rotation, dtype=float).T
    flat = v - np.outer(v[:, 2] / d[2], d)
    flat[:, 2] = 0.0
    tri = mesh.indices.reshape(-1, 3)
    indices = np.concatenate([tri, tri[:, ::-1]]).ravel()
    normals = np.tile([0.0, 0.0, 1.0], (len(flat), 1))
    return Mesh(flat, normals, indices)


# -- the scene file ------------------------------------------------------------------------------------
class TraySpec(Spec):
    centre_xy_mm: Vec2 = Field((0.0, 0.0), description="tray centre (x, y)")
    size_mm: Vec2 = Field(..., description="tray extent along x and y")
    thickness_mm: float = Field(2.0, gt=0, description="box thickness below the top surface")
    top_z_mm: float = Field(..., description="z of the tray's top surface (the plane the tip touches)")
    rgb: RGB = Field(..., description="colour")


class ConeSpec(Spec):
    base_centre_xy_mm: Vec2 = Field(..., description="base centre on the tray (x, y)")
    base_radius_mm: float = Field(..., gt=0, description="base radius")
    height_mm: float = Field(..., gt=0, description="base to geometric vertex")
    tip_rounding_mm: float = Field(0.5, ge=0, description="geometric vertex to rounded apex")
    rgb: RGB = Field(..., description="colour")


class BladeSpec(Spec):
    centre_xy_mm: Vec2 = Field(..., description="plate centre (x, y); it stands on the tray")
    width_mm: float = Field(..., gt=0, description="plate width (horizontal)")
    height_mm: float = Field(..., gt=0, description="plate height (vertical)")
    thickness_mm: float = Field(..., gt=0, description="plate thickness")
    yaw_deg: float = Field(0.0, description="rotation of the plate about z from the x-z plane")
    goal: Literal["centre", "top_edge"] = Field("centre", description="the `blade_centre` point: the plate's "
                                                "centre, or the middle of its top edge")
    rgb: RGB = Field(..., description="colour")


class ForcepsSpec(Spec):
    shaft_radius_mm: float = Field(..., gt=0, description="shaft radius")
    shaft_length_mm: float = Field(..., gt=0, description="shaft length above the taper")
    taper_length_mm: float = Field(..., gt=0, description="length of the conical tip")
    rgb: RGB = Field(..., description="colour")


class StageSpec(Spec):
    counts_per_mm: float = Field(2000.0, gt=0, description="encoder counts per mm")
    limits_counts: tuple[Vec2, Vec2, Vec2] = Field(..., description="travel limits per axis (counts)")
    tip_at_origin_counts: Vec3 = Field(..., description="counts that put the tip at the world origin")
    rotation_deg: Vec3 = Field((0.0, 0.0, 0.0), description="stage axes vs world, Rz @ Ry @ Rx (deg)")
    accel_counts_s2: float = Field(20000.0, gt=0, description="acceleration limit per axis")


class StartSpec(Spec):
    centre_mm: Vec3 = Field(..., description="centre of the start box")
    half_size_mm: Vec3 = Field(..., description="half extents of the start box")
    cone_distance_mm: Vec2 = Field((3.0, 5.0), description="allowed distance of the start from the cone vertex")


class CameraSpec(Spec):
    target_mm: Vec3 = Field(..., description="point on the optical axis at `distance_mm`")
    distance_mm: float = Field(..., gt=0, description="camera centre to target")
    azimuth_deg: float = Field(..., description="compass direction of the view (from +x towards +y)")
    below_horizontal_deg: float = Field(..., gt=0, lt=90, description="angle of the view below horizontal")
    roll_deg: float = Field(0.0, description="roll about the optical axis")
    field_of_view_mm: float = Field(..., gt=0, description="scene extent across the image's short side at the target")


class DissectorRenderSpec(RenderSpec):
    shadows: Literal["planar", "shadow_map", "none"] = Field(
        "planar", description="planar: every body's shadow on the tray drawn as its exact projection along "
                              "the light (geometry as sharp as the bodies'); shadow_map: TinyRenderer's "
                              "shadow map (blocky at this scale, ~1 px off); none")
    shadow_darkness: float = Field(0.5, gt=0, lt=1, description="planar: fraction of the lit tray's "
                                                                "brightness a shadow removes")


class DissectorScene(Spec):
    """The scene file: every length in mm, world z up."""

    units: Literal["mm"] = Field("mm", description="length unit of every value")
    description: str = Field("", description="free text")
    tray: TraySpec
    cone: ConeSpec
    blade: BladeSpec
    forceps: ForcepsSpec
    stage: StageSpec
    start_region: StartSpec
    tray_approach_offset_counts: Vec3 = Field(..., description="blade centre -> point above the tray (counts)")
    cameras: dict[str, CameraSpec] = Field(..., min_length=1, description="cameras by name")
    light: LightSpec
    render: DissectorRenderSpec = Field(default_factory=DissectorRenderSpec)


def load_scene(scene=None) -> tuple[DissectorScene, str]:
    """Scene spec from a path, a scene name in `uibvs_sim/scenes/`, a mapping or None (the
    default file); see `load_scene_file`. Returns (spec, source)."""
    return load_scene_file(DissectorScene, scene, DEFAULT_SCENE, "dissector")


def _rot_xyz(deg) -> np.ndarray:
    rx, ry, rz = np.deg2rad(np.asarray(deg, dtype=float))
    return (rotation_about_axis([0, 0, 1], rz) @ rotation_about_axis([0, 1, 0], ry)
            @ rotation_about_axis([1, 0, 0], rx))


def _blade_goal(spec: DissectorScene) -> np.ndarray:
    b = spec.blade
    up = b.height_mm if b.goal == "top_edge" else 0.5 * b.height_mm
    return np.array([*b.centre_xy_mm, spec.tray.top_z_mm + up])


def _camera(name: str, spec: CameraSpec, image_size, k1: float, k2: float) -> PinholeCamera:
    W, H = image_size
    az, el = np.deg2rad(spec.azimuth_deg), np.deg2rad(spec.below_horizontal_deg)
    d = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), -np.sin(el)])
    target = np.asarray(spec.target_mm, dtype=float)
    fx = spec.distance_mm * min(W, H) / spec.field_of_view_mm
    cam = PinholeCamera.look_at(name, target - spec.distance_mm * d, target, up=(0.0, 0.0, 1.0), fx=fx,
                                width=W, height=H, k1=k1, k2=k2)
    if spec.roll_deg:
        cam.perturb(spec.roll_deg, axis_cam=(0.0, 0.0, 1.0))
    return cam


# -- the world -----------------------------------------------------------------------------------------
class RenderedDissectorWorld(RenderedWorld, StageWorld):
    """The dissector stage world with pybullet images.

    Static points: `cone_vertex` (the cone's GEOMETRIC vertex, above its rounded apex),
    `blade_centre` (centre of the plate), `tray_point` (on the tray plane below the approach
    point). Tool points: `tool_tip` and `tool_shadow` (tip + t·light_dir on the tray plane).
    `cameras` are the ground-truth `PinholeCamera`s (no pixel noise: noise is in the images);
    `render_cameras` render through them, so perturbing a camera moves image and ground truth.
    """

    def __init__(self, spec: DissectorScene, stage: CartesianStage, cameras: dict[str, PinholeCamera],
                 approach_counts, seed=None, noise_std: float = 0.0, blur_sigma: float = 0.0,
                 supersample: int | None = None, source: str = "<spec>"):
        self.spec = spec
        self.source = source
        light = spec.light.light()
        tray_z = spec.tray.top_z_mm
        cone_base = np.array([*spec.cone.base_centre_xy_mm, tray_z])
        self.approach_counts = np.asarray(approach_counts, dtype=float)
        ax, ay = self.approach_counts[:2]
        tray_counts = np.array([ax, ay, tray_z_counts(stage, tray_z, (ax, ay))])
        points = {"cone_vertex": cone_base + [0.0, 0.0, spec.cone.height_mm],
                  "blade_centre": _blade_goal(spec),
                  "tray_point": stage.tip_world(tray_counts)}
        points["tray_point"][2] = tray_z
        super().__init__(stage, cameras, points, tray_z, light.direction_w, seed)

        reach = max(s.distance_mm for s in spec.cameras.values())
        # the shadow map's light stands ~2.5 camera distances away
        supersample = self.open_scene(light, spec.render, spec.render.shadows == "shadow_map", 2.5, reach,
                                      supersample)
        self._planar = spec.render.shadows == "planar"
        t = spec.tray
        tc = np.array([*t.centre_xy_mm, tray_z])
        # Planar shadows lie exactly on z = top_z; the tray's own top sits a hair below them.
        tray_drop = _DECAL_GAP_MM if self._planar else 0.0
        self.scene.add_mesh("tray", tray_mesh(0.5 * t.size_mm[0], 0.5 * t.size_mm[1], t.thickness_mm), t.rgb,
                            tc - [0, 0, tray_drop], caster=False)
        hx, hy = 0.5 * t.size_mm[0], 0.5 * t.size_mm[1]
        self.scene.add_receiver(tc + np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]]))
        cone_mesh, self.cone_info = rounded_cone_mesh(spec.cone.base_radius_mm, spec.cone.height_mm,
                                                      spec.cone.tip_rounding_mm)
        self.scene.add_mesh("cone", cone_mesh, spec.cone.rgb, cone_base)
        b = spec.blade
        blade_half = np.array([0.5 * b.width_mm, 0.5 * b.thickness_mm, 0.5 * b.height_mm])
        blade_pose = (np.array([*b.centre_xy_mm, tray_z + 0.5 * b.height_mm]),
                      rotation_about_axis([0, 0, 1], np.deg2rad(b.yaw_deg)))
        self.scene.add_box("blade", blade_half, b.rgb, *blade_pose)
        f = spec.forceps
        forceps = forceps_mesh(f.shaft_radius_mm, f.shaft_length_mm, f.taper_length_mm)
        self.scene.add_mesh("forceps", forceps, f.rgb, self.robot.tip_world())
        if self._planar:
            shade = np.asarray(t.rgb, float) * (1.0 - spec.render.shadow_darkness)
            for name, mesh, (pos, rot) in (("cone", cone_mesh, (cone_base, np.eye(3))),
                                           ("blade", _box_mesh(blade_half), blade_pose),
                                           ("forceps", forceps, (self.robot.tip_world(), np.eye(3)))):
                self.scene.add_mesh(f"{name}_shadow", planar_shadow_mesh(mesh, rot, self.light_dir), shade,
                                    self._shadow_origin(pos), caster=False)
        self.open_render_cameras(seed, 0xD155, blur_sigma, noise_std, supersample)

    def _shadow_origin(self, body_origin_w) -> np.ndarray:
        """Where a body's planar-shadow mesh goes: its origin projected along the light onto the tray."""
        return shadow_on_plane(np.asarray(body_origin_w, float), self.spec.tray.top_z_mm, self.light_dir)

    # -- ground truth ----------------------------------------------------------------------------
    def approach_world(self) -> np.ndarray:
        """Tip position (mm) at blade counts + tray_approach_offset_counts."""
        return self.stage.tip_world(self.approach_counts)

    def ground_truth(self) -> dict:
        gt = super().ground_truth()
        gt["tray_approach_counts"] = self._entry(self.approach_counts)
        gt["tray_approach_offset_counts"] = list(map(float, self.spec.tray_approach_offset_counts))
        gt["cone"] = {"geometric_vertex_mm": self.points["cone_vertex"].tolist(),
                      "rounded_apex_z_mm": self.spec.tray.top_z_mm + self.cone_info["rounded_apex_z_mm"],
                      "tip_sphere_radius_mm": self.cone_info["tip_sphere_radius_mm"]}
        gt["scene_file"] = self.source
        return gt

    # -- images ----------------------------------------------------------------------------------
    def scene_state(self) -> tuple:
        return (self.robot.tip_world().tobytes(),)

    def pose_scene(self) -> None:
        """The forceps body (and its planar shadow) at the stage's tip."""
        tip = self.robot.tip_world()
        self.scene.set_pose("forceps", tip)
        if self._planar:
            self.scene.set_pose("forceps_shadow", self._shadow_origin(tip))

    def visibility_problems(self, margin_frac: float = VISIBILITY_MARGIN) -> list[str]:
        """What the layout must show but a camera does not (within a margin): [] when all is well."""
        s = self.spec
        tray_z = s.tray.top_z_mm
        cone_base = np.array([*s.cone.base_centre_xy_mm, tray_z])
        ang = np.linspace(0, 2 * np.pi, 8, endpoint=False)
        rim = cone_base + s.cone.base_radius_mm * np.column_stack([np.cos(ang), np.sin(ang), 0 * ang])
        approach = self.approach_world()
        tip = self.robot.tip_world()
        must = {"cone_vertex": self.points["cone_vertex"], "blade_centre": self.points["blade_centre"],
                "tray_point": self.points["tray_point"], "tray_approach": approach,
                "tray_approach_shadow": self.shadow_of(approach), "tool_tip": tip, "tool_shadow": self.shadow_of(tip)}
        must.update({f"cone_rim{i}": p for i, p in enumerate(rim)})
        must.update({f"blade_corner{i}": p for i, p in enumerate(self.scene.corners_w("blade"))})
        names = list(must)
        return [f"{cam}: {names[i]} not in view" for cam, i in in_view(self.cameras, np.array(list(must.values())),
                                                                          margin_frac)]


def dissector_world(scene=None, seed: int = 0, image_size=(320, 240), noise_std: float = 0.0,
                    blur_sigma: float = 0.0, k1: float = 0.0, k2: float = 0.0, speed_counts_s: float = 2000.0,
                    start=None, supersample: int | None = None) -> RenderedDissectorWorld:
    """Rendered dissector world from a scene file (path, name or dict; default scenes/dissector.yaml).

    The tip starts at `start` (stage counts) or, seeded, at a random point of the scene's start
    region `cone_distance_mm` from the cone vertex with the tip and its shadow in both views.
    `noise_std` is in 0–255 intensity levels, `blur_sigma` in pixels; k1, k2 distort both cameras.
    """
    spec, source = load_scene(scene)
    size = check_image_size(image_size)
    st = spec.stage
    axes = _rot_xyz(st.rotation_deg)
    origin = -axes @ (np.asarray(st.tip_at_origin_counts, dtype=float) / st.counts_per_mm)
    stage_kw = dict(counts_per_mm=st.counts_per_mm, limits_counts=st.limits_counts,
                    max_speed_counts_s=speed_counts_s, max_accel_counts_s2=st.accel_counts_s2,
                    origin_mm=origin, axes_world=axes)
    probe = CartesianStage(initial_counts=np.asarray(st.tip_at_origin_counts, float), **stage_kw)
    cams = {n: _camera(n, c, size, k1, k2) for n, c in spec.cameras.items()}
    approach = probe.counts_for_tip_world(_blade_goal(spec)) + np.asarray(spec.tray_approach_offset_counts, float)
    light = Light.from_angles(spec.light.tilt_deg, spec.light.azimuth_deg)
    tray_z = spec.tray.top_z_mm

    def visible(p_w) -> bool:
        return not in_view(cams, np.vstack([p_w, shadow_on_plane(p_w, tray_z, light.direction_w)]))

    if start is None:
        rng = np.random.default_rng([int(seed), 0x57A7])
        sr = spec.start_region
        cone_vertex = np.array([*spec.cone.base_centre_xy_mm, tray_z + spec.cone.height_mm])
        for _ in range(500):
            p = np.asarray(sr.centre_mm) + rng.uniform(-1.0, 1.0, 3) * np.asarray(sr.half_size_mm)
            counts = np.round(probe.counts_for_tip_world(p))
            tip = probe.tip_world(counts)
            dist = np.linalg.norm(tip - cone_vertex)
            if sr.cone_distance_mm[0] <= dist <= sr.cone_distance_mm[1] and visible(tip):
                start_counts = counts
                break
        else:
            raise ValueError(f"{source}: no start in start_region that is {sr.cone_distance_mm} mm from the "
                             "cone vertex and visible (with its shadow) in every camera")
    else:
        start_counts = np.asarray(start, dtype=float)
        if start_counts.shape != (3,) or not np.all(np.isfinite(start_counts)):
            raise ValueError(f"start: expected 3 finite stage counts, got {start!r}")
    stage = CartesianStage(initial_counts=start_counts, **stage_kw)
    world = RenderedDissectorWorld(spec, stage, cams, approach, seed=seed, noise_std=noise_std,
                                   blur_sigma=blur_sigma, supersample=supersample, source=source)
    problems = [p for p in world.visibility_problems() if "tool_" not in p or start is None]
    if problems:
        world.close()
        raise ValueError(f"{source}: layout not fully visible: " + "; ".join(problems))
    return world


__all__ = ["RenderedDissectorWorld", "DissectorScene", "DissectorRenderSpec", "dissector_world", "load_scene",
           "planar_shadow_mesh", "DEFAULT_SCENE"]
