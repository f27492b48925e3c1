"""Training data from the EXP-2 UR10 screw cell (`--scene screwcell`): its keypoints (per-screw
instances a window picks from, image axes), the recipe of what is randomised, and the adapter that
poses the arm and renders both views with their labels. The scene-independent rest is in
`appearance` and `data`; docs/learned.md.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .appearance import KEY_BACKGROUND, KEY_SURFACE, MIN_BODY_CHANNEL, RawView, split_keys
from .solids import BoxSolid, FrustumSolid, ScrewHeadSolid, Solid, in_image, occluded


SCREWCELL_SCREWS = ("screw1", "screw2", "screw3")
SCREWCELL_KEYPOINTS = ("tool_tip",) + tuple(f"{s}_{part}" for s in SCREWCELL_SCREWS for part in ("head", "shank"))
#: windowed keypoint -> its instances in the data set (one per screw; the first entry is the anchor that
#: says which screw a window means, see `ScrewcellAdapter`)
SCREWCELL_INSTANCES = {"screw_head": tuple(f"{s}_head" for s in SCREWCELL_SCREWS),
                       "screw_shank": tuple(f"{s}_shank" for s in SCREWCELL_SCREWS)}
#: image axes made of two keypoints: name -> (from, to); angle atan2(dv, du) from -> to
SCREWCELL_AXES = {"screw_axis": ("screw_shank", "screw_head")}
_UP = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class ScrewcellRecipe:
    """Scene randomisation of the screw cell (mm, degrees). `nominal()`: the rig's cell as shipped at
    60, 90 or 120 degrees between the cameras, seen at 640x480 (and area-resized to the image size if
    that is smaller, see `hires_max_width`); only the arm (and the screws' driving depth) change, as
    in a servo run."""

    camera_angle_deg: tuple[float, float] = (30.0, 150.0)     # per layout: angle between the optical axes
    camera_angle_choices: tuple[float, ...] = ()              # if given: one of these instead
    bisector_azimuth_deg: float = 5.0        # ± per state, both cameras together
    bisector_elevation_deg: float = 5.0
    camera_pan_deg: float = 1.5              # ± per camera, about its own x and y axes
    camera_roll_deg: float = 4.0             # ± per camera, about the optical axis
    camera_zoom: tuple[float, float] = (0.9, 1.12)            # focal-length factor
    camera_distance: tuple[float, float] = (0.94, 1.06)
    camera_target_mm: float = 15.0           # ± shift of the look-at point per axis
    light_tilt_deg: tuple[float, float] = (10.0, 60.0)        # per state ((0, 0): the scene's light)
    light_azimuth_deg: tuple[float, float] = (0.0, 360.0)
    light_ambient: tuple[float, float] = (0.25, 0.6)
    light_diffuse: tuple[float, float] = (0.4, 0.85)
    randomise_screws: bool = True            # per layout: positions, tilts, exposed lengths below
    screw_shift_mm: float = 30.0             # ± per axis (x, y)
    screw_tilt_deg: tuple[float, float] = (0.0, 25.0)         # towards any compass direction
    screw_exposed_mm: tuple[float, float] = (13.0, 18.0)
    screw_depth_prob: float = 0.5            # per state and screw: driven part way (0..drive_depth_mm)
    body_colour_jitter: float = 18.0         # ± per channel: screws per layout, arm and tool per variant
    tool_colour_variants: int = 6            # arm/screwdriver colour sets (each is one URDF file in the cache)
    pose_probs: tuple[float, float, float, float] = (0.45, 0.3, 0.15, 0.1)   # approach, aligned, start, away
    approach_height_mm: tuple[float, float] = (4.0, 140.0)    # tip above the chosen screw's head
    approach_offset_mm: float = 70.0         # tip within this of the head's vertical (disc)
    approach_tilt_deg: float = 15.0          # tool axis within this of straight down
    aligned_distance_mm: tuple[float, float] = (0.0, 10.0)    # tip on the screw axis, this far above the head
    aligned_error_deg: float = 4.0           # tool axis within this of the screw axis
    away_height_mm: tuple[float, float] = (250.0, 450.0)      # "away": tip this high above the platform
    hires_prob: float = 0.3                  # per state: both views rendered at 2x and area-averaged down ...
    hires_max_width: int = 640               # ... if 2x is at most this wide: 2x stands for the rig's 640x480
                                             # cameras seen at a smaller work size; a 640x480 data set is
                                             # rendered at 1x, as the rig renders (supersample 1)
    states_per_layout: int = 8

    @classmethod
    def nominal(cls) -> "ScrewcellRecipe":
        return cls(camera_angle_choices=(60.0, 90.0, 120.0), bisector_azimuth_deg=0.0, bisector_elevation_deg=0.0,
                   camera_pan_deg=0.0, camera_roll_deg=0.0, camera_zoom=(1.0, 1.0), camera_distance=(1.0, 1.0),
                   camera_target_mm=0.0, light_tilt_deg=(0.0, 0.0), light_ambient=(0.0, 0.0),
                   light_diffuse=(0.0, 0.0), randomise_screws=False, body_colour_jitter=0.0,
                   tool_colour_variants=1, pose_probs=(0.5, 0.4, 0.1, 0.0), approach_height_mm=(4.0, 110.0),
                   approach_offset_mm=50.0, approach_tilt_deg=12.0, hires_prob=1.0)


def _perpendiculars(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = axis / np.linalg.norm(axis)
    e1 = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(a, e1)


def _tilted(axis: np.ndarray, angle_deg: float, rng) -> np.ndarray:
    """`axis` turned by angle_deg towards a random direction."""
    from uibvs_sim.models.camera import rotation_about_axis
    e1, e2 = _perpendiculars(axis)
    phi = rng.uniform(0, 2 * np.pi)
    return rotation_about_axis(np.cos(phi) * e1 + np.sin(phi) * e2, np.deg2rad(angle_deg)) @ axis


class ScrewcellAdapter:
    """Randomised states of the rendered UR10 screw cell (`uibvs_sim.worlds.screwcell`, EXP-2).

    One instance is one layout — one pybullet world (`screwcell_world` from a modified scene: key
    colours on the platform and background, screws moved, tilted and recoloured, one of a few arm
    and tool colour sets, one camera angle in 30..150°). Each state then draws the light, how far
    each screw is driven, an arm pose and both cameras (the layout's angle with small jitter), and
    renders both views itself (the world's own cameras stay the nominal ones).

    Arm poses, as in the experiment (IK from the world's seeded start joints, wrist 3 spun at
    random about the tool axis, which moves only the flange): *approaching* — tip above a screw,
    within `approach_offset_mm` of its vertical, 4–140 mm above the head, axis within 15° of straight
    down; *aligned* — tip on a screw's axis 0–10 mm above the head (seated at 0), tool axis within
    4° of the screw's; *start* — in the scene's start region (see `_start_joints`); *away* — tip
    250–450 mm up, mostly out of view. Poses whose screwdriver would cut a screw or the platform
    are redrawn.

    Keypoints: `tool_tip` and, per screw, `screwN_head` (centre of the head's top) and
    `screwN_shank` (the shank's axis at the platform surface). The trained model does not learn
    screw1..3 apart — which screw is meant comes from a window around its approximate image
    position (`SCREWCELL_INSTANCES`, see `uibvs_learned.model`). Visible = in the image, in front,
    not occluded and its defining parts in view: occlusion is the ray test of `occluded` against
    the screwdriver (taper, shaft, band, holder), every screw's head (dome included) and shank and
    the platform, except the keypoint's own body — the shank point's own head does hide it — plus
    the renderer's segmentation for the arm links (the arm is above everything, so an arm pixel
    at a keypoint is in front of it). Defining parts: the taper's base for the tip, the head's
    top rim (four points) for the head, the shank's rim at the surface and the head point for the
    shank point.
    """

    keypoints = SCREWCELL_KEYPOINTS
    instances = SCREWCELL_INSTANCES
    axes = SCREWCELL_AXES

    def __init__(self, recipe: ScrewcellRecipe, rng: np.random.Generator, image_size=(320, 240), scene=None):
        from uibvs_sim.worlds.render import Light, RenderCamera
        from uibvs_sim.worlds.screwcell import screwcell_world
        from uibvs_sim.worlds.screws import load_scene

        self._Light, self._RenderCamera = Light, RenderCamera
        self.recipe = recipe
        self.image_size = (int(image_size[0]), int(image_size[1]))
        base, _ = load_scene(scene)
        missing = [s for s in SCREWCELL_SCREWS if s not in base.screws]
        if missing or len(base.screws) != len(SCREWCELL_SCREWS):
            raise ValueError(f"screwcell adapter: the scene must have exactly the screws "
                             f"{', '.join(SCREWCELL_SCREWS)} (has {', '.join(base.screws)})")
        self.nominal_surface_rgb = tuple(float(c) for c in base.platform.rgb)
        self.nominal_background_rgb = tuple(float(c) for c in base.render.background_rgb)
        world, last = None, None
        for attempt in range(24):
            spec = self._layout(base, rng, scale=1.0 if attempt < 12 else 0.0)
            angle = self._angle(rng) if attempt < 18 else base.cameras.angle_deg
            try:
                world = screwcell_world(scene=spec, image_size=self.image_size, camera_angle_deg=angle)
                break
            except ValueError as exc:
                last = exc
        if world is None:  # pragma: no cover - the nominal layout is always valid
            raise RuntimeError(f"screwcell: no valid layout ({last})")
        self.world = world
        self.spec = world.spec
        self.angle = float(world.camera_angle_deg)
        self.cameras = tuple(self.spec.cameras.names)
        self.q_seed = world.arm.joint_positions()
        p = self.spec.platform
        self.platform_z = p.top_z_mm
        hx, hy = 0.5 * p.size_mm[0], 0.5 * p.size_mm[1]
        cx, cy = p.centre_xy_mm
        self.platform_box = BoxSolid(np.array([cx, cy, p.top_z_mm - 0.5 * p.thickness_mm]), np.eye(3),
                                     np.array([hx, hy, 0.5 * p.thickness_mm]))
        self.platform_corners = np.array([[cx - hx, cy - hy, p.top_z_mm], [cx + hx, cy - hy, p.top_z_mm],
                                          [cx + hx, cy + hy, p.top_z_mm], [cx - hx, cy + hy, p.top_z_mm]])
        from uibvs_sim.models.ur10_urdf import BIT_JOINT, UR10_JOINT_NAMES, UR10_LINK_NAMES
        self._joint_names, self._bit_joint = UR10_JOINT_NAMES, BIT_JOINT
        self._arm_links = ("base",) + tuple(UR10_LINK_NAMES)

    # -- randomisation --------------------------------------------------------------------------
    def _angle(self, rng) -> float:
        r = self.recipe
        if r.camera_angle_choices:
            return float(r.camera_angle_choices[int(rng.integers(len(r.camera_angle_choices)))])
        return float(rng.uniform(*r.camera_angle_deg))

    def _layout(self, base, rng, scale: float) -> dict:
        r = self.recipe
        d = base.model_dump()
        d["platform"]["rgb"] = list(KEY_SURFACE)
        d["render"]["background_rgb"] = list(KEY_BACKGROUND)
        d["render"]["supersample"] = 1
        d["light"]["specular"] = 0.0
        p = base.platform
        R = base.screw_shape.head_radius_mm
        if r.randomise_screws and scale > 0:
            lim = np.array([0.5 * p.size_mm[0], 0.5 * p.size_mm[1]]) - R - 5.0
            for name, s in d["screws"].items():
                xy = np.asarray(s["position_xy_mm"], float) + rng.uniform(-1, 1, 2) * r.screw_shift_mm
                xy = np.clip(xy, np.asarray(p.centre_xy_mm) - lim, np.asarray(p.centre_xy_mm) + lim)
                s["position_xy_mm"] = [float(v) for v in xy]
                s["tilt_deg"] = float(rng.uniform(*r.screw_tilt_deg))
                s["tilt_azimuth_deg"] = float(rng.uniform(0.0, 360.0))
                s["exposed_mm"] = float(rng.uniform(*r.screw_exposed_mm))
        jit = scale * r.body_colour_jitter
        for key in ("head_rgb", "shank_rgb"):
            c = np.asarray(d["screw_shape"][key], float) + rng.uniform(-1, 1, 3) * jit
            d["screw_shape"][key] = [int(v) for v in np.clip(np.rint(c), MIN_BODY_CHANNEL, 255)]
        variant = int(rng.integers(max(1, r.tool_colour_variants))) if scale > 0 else 0
        if variant and jit > 0:
            vr = np.random.default_rng([variant, 0xC0105])       # a few fixed colour sets: few URDF files
            for part, keys in (("screwdriver", ("holder_rgb", "shaft_rgb", "band_rgb", "tip_rgb")),
                               ("arm", ("tube_rgb", "joint_rgb"))):
                for key in keys:
                    c = np.asarray(d[part][key], float) + vr.uniform(-1, 1, 3) * r.body_colour_jitter
                    d[part][key] = [int(v) for v in np.clip(np.rint(c), MIN_BODY_CHANNEL, 255)]
        return d

    def _light(self, rng):
        r, L = self.recipe, self.spec.light
        tilt = rng.uniform(*r.light_tilt_deg) if r.light_tilt_deg[1] > 0 else L.tilt_deg
        az = rng.uniform(*r.light_azimuth_deg) if r.light_tilt_deg[1] > 0 else L.azimuth_deg
        amb = rng.uniform(*r.light_ambient) if r.light_ambient[1] > 0 else L.ambient
        dif = rng.uniform(*r.light_diffuse) if r.light_diffuse[1] > 0 else L.diffuse
        return self._Light.from_angles(tilt, az, ambient=amb, diffuse=dif, specular=0.0)

    def _cameras(self, rng, size) -> dict:
        """Both cameras as `screwcell.camera_pair` builds them at the layout's angle, jittered."""
        from uibvs_sim.models.camera import PinholeCamera, rotation_about_axis
        r, c = self.recipe, self.spec.cameras
        W, H = size
        az = np.deg2rad(c.bisector_azimuth_deg + rng.uniform(-1, 1) * r.bisector_azimuth_deg)
        el = np.deg2rad(np.clip(c.bisector_elevation_deg + rng.uniform(-1, 1) * r.bisector_elevation_deg, 5, 85))
        b = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        n = _UP - (_UP @ b) * b
        n /= np.linalg.norm(n)
        target = np.asarray(c.target_mm, float) + rng.uniform(-1, 1, 3) * r.camera_target_mm
        cams = {}
        for name, sign, roll0 in zip(c.names, (1.0, -1.0), c.roll_deg):
            d = rotation_about_axis(n, sign * np.deg2rad(0.5 * self.angle)) @ b
            dist = c.distance_mm * rng.uniform(*r.camera_distance)
            fx = c.distance_mm * min(W, H) / c.field_of_view_mm * rng.uniform(*r.camera_zoom)
            cam = PinholeCamera.look_at(name, target + dist * d, target, up=(0.0, 0.0, 1.0), fx=fx, width=W, height=H)
            for axis in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
                pan = rng.uniform(-1, 1) * r.camera_pan_deg
                if pan:
                    cam.perturb(pan, axis_cam=axis)
            roll = roll0 + rng.uniform(-1, 1) * r.camera_roll_deg
            if roll:
                cam.perturb(roll, axis_cam=(0.0, 0.0, 1.0))
            cams[name] = cam
        return cams

    def _screw_solids(self, heads: dict) -> dict[str, Solid]:
        sh = self.spec.screw_shape
        out = {}
        for name, s in self.world.screw_states.items():
            head = heads[name]
            out[f"{name}_head"] = ScrewHeadSolid(head, s.axis, sh.head_radius_mm, sh.head_height_mm)
            out[f"{name}_shank"] = FrustumSolid(s.shank_mm - 5.0 * s.axis, head - sh.head_height_mm * s.axis,
                                                sh.shank_radius_mm, sh.shank_radius_mm)
        return out

    def _tool_solids(self, tip, a) -> dict[str, Solid]:
        sd = self.spec.screwdriver
        lo, hi = sd.band_from_tip_mm
        tl, L, hl = sd.tip_length_mm, sd.length_mm, sd.holder_length_mm
        up = -a
        return {"tool_taper": FrustumSolid(tip, tip + tl * up, sd.tip_point_radius_mm, sd.shaft_radius_mm),
                "tool_shaft": FrustumSolid(tip + tl * up, tip + (L - hl) * up, sd.shaft_radius_mm, sd.shaft_radius_mm),
                "tool_band": FrustumSolid(tip + lo * up, tip + hi * up, sd.band_radius_mm, sd.band_radius_mm),
                "tool_holder": FrustumSolid(tip + (L - hl) * up, tip + L * up, sd.holder_radius_mm,
                                            sd.holder_radius_mm)}

    def _collides(self, tip, a, screw_solids, skip_mm: float = 0.3) -> bool:
        """Would the screwdriver's lower 80 mm (0.2 mm margin) cut a screw or the platform?"""
        sd = self.spec.screwdriver
        z = np.concatenate([np.linspace(skip_mm, sd.tip_length_mm, 10), np.linspace(sd.tip_length_mm, 80.0, 30)])
        r = np.where(z < sd.tip_length_mm, sd.tip_point_radius_mm + (sd.shaft_radius_mm - sd.tip_point_radius_mm)
                     * z / sd.tip_length_mm, sd.shaft_radius_mm) + 0.2
        e1, e2 = _perpendiculars(a)
        ang = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        ring = np.cos(ang)[:, None] * e1 + np.sin(ang)[:, None] * e2
        X = (tip[None, None, :] - z[:, None, None] * a + r[:, None, None] * ring[None]).reshape(-1, 3)
        X = np.vstack([X, tip - skip_mm * a])
        return any(bool(np.any(s.inside(X))) for s in [*screw_solids.values(), self.platform_box])

    def _pose(self, rng, heads: dict, screw_solids: dict):
        """(joints, tip, axis) of a random arm pose (see the class docstring)."""
        r = self.recipe
        arm = self.world.arm
        names = list(self.world.screw_states)
        sr = self.spec.start_region
        lim = arm.joint_limits_rad
        from uibvs_sim.models.ur10 import angles_from_axis
        p = np.asarray(r.pose_probs, float)
        p = p / p.sum()
        for _ in range(80):
            mode = int(rng.choice(4, p=p))
            name = names[int(rng.integers(len(names)))]
            s, head = self.world.screw_states[name], heads[name]
            seated = False
            if mode == 0:
                rho = r.approach_offset_mm * np.sqrt(rng.random())
                phi = rng.uniform(0, 2 * np.pi)
                tip = head + np.array([rho * np.cos(phi), rho * np.sin(phi), rng.uniform(*r.approach_height_mm)])
                axis = _tilted(-_UP, rng.uniform(0, r.approach_tilt_deg), rng)
            elif mode == 1:
                dist = rng.uniform(0.0, 0.5) if rng.random() < 0.2 else rng.uniform(*r.aligned_distance_mm)
                seated = dist < 0.5
                tip = head + dist * s.axis
                axis = _tilted(-s.axis, rng.uniform(0, r.aligned_error_deg), rng)
            elif mode == 2:
                tip = np.asarray(sr.centre_mm) + rng.uniform(-1, 1, 3) * np.asarray(sr.half_size_mm)
                axis = _tilted(-_UP, rng.uniform(0, sr.max_tilt_deg), rng)
            else:
                c = self.spec.platform.centre_xy_mm
                tip = np.array([c[0] + rng.uniform(-200, 200), c[1] + rng.uniform(-200, 200),
                                self.platform_z + rng.uniform(*r.away_height_mm)])
                axis = _tilted(-_UP, rng.uniform(0, 25.0), rng)
            if self._collides(tip, axis, screw_solids, skip_mm=1.0 if seated else 0.3):
                continue
            try:
                q = arm.inverse_kinematics(np.concatenate([tip, angles_from_axis(axis)]), self.q_seed)
            except ValueError:
                continue
            if np.any(q < lim[:, 0]) or np.any(q > lim[:, 1]):
                continue
            q = q.copy()
            q[5] += rng.uniform(-np.pi, np.pi)       # spin about the tool axis: only the flange turns
            T = arm.tool_pose(q)
            return q, T[:3, 3].copy(), T[:3, 2].copy()
        q = self.q_seed.copy()
        T = arm.tool_pose(q)
        return q, T[:3, 3].copy(), T[:3, 2].copy()

    def _support(self, key: str, tip, a, heads) -> list[np.ndarray]:
        if key == "tool_tip":
            return [tip - self.spec.screwdriver.tip_length_mm * a]
        name, part = key.rsplit("_", 1)
        s = self.world.screw_states[name]
        e1, e2 = _perpendiculars(s.axis)
        if part == "head":
            R = self.spec.screw_shape.head_radius_mm
            return [heads[name] + R * e for e in (e1, -e1, e2, -e2)]
        r = self.spec.screw_shape.shank_radius_mm
        return [s.shank_mm + r * e for e in (e1, -e1, e2, -e2)] + [heads[name]]

    # -- one state ----------------------------------------------------------------------------------
    def views(self, rng: np.random.Generator) -> list[RawView]:
        from uibvs_sim.worlds.screwcell import rotation_z_to
        r = self.recipe
        scene = self.world.scene
        scene.light = self._light(rng)
        drive = self.spec.screw_model.drive_depth_mm
        heads = {}
        for name, s in self.world.screw_states.items():
            depth = rng.uniform(0.0, drive) if rng.random() < r.screw_depth_prob else 0.0
            heads[name] = s.shank_mm + (s.exposed_mm - depth) * s.axis
            rot = rotation_z_to(s.axis)
            scene.set_pose(f"{name}_head", heads[name], rot)
            scene.set_pose(f"{name}_shank", heads[name], rot)
        screw_solids = self._screw_solids(heads)
        q, tip, a = self._pose(rng, heads, screw_solids)
        joints = dict(zip(self._joint_names, q))
        if self.world.urdf.spinning_bit:
            joints[self._bit_joint] = 0.0
        scene.set_joints("ur10", joints)
        solids = {**screw_solids, **self._tool_solids(tip, a), "platform": self.platform_box}
        world_pts = {"tool_tip": tip}
        own = {"tool_tip": ("tool_taper",)}
        for name, s in self.world.screw_states.items():
            world_pts[f"{name}_head"] = heads[name]
            world_pts[f"{name}_shank"] = s.shank_mm
            own[f"{name}_head"] = (f"{name}_head",)
            own[f"{name}_shank"] = (f"{name}_shank", "platform")
        hires = rng.random() < r.hires_prob
        W, H = self.image_size
        f = 2 if hires and 2 * W <= r.hires_max_width else 1
        cams = self._cameras(rng, (W * f, H * f))
        P = np.array([world_pts[k] for k in self.keypoints])
        out = []
        for name, cam in cams.items():
            rc = self._RenderCamera(cam)
            rgb = rc.render(scene, light_anchor_w=tip)
            seg = rc.last_render.segmentation
            arm_px = scene.mask(seg, "ur10", self._arm_links) if seg is not None else None
            bg, surf, shading = split_keys(rgb)
            px, front = cam.project_ideal(P)
            work = (px + 0.5) / f - 0.5
            vis = front & (work[:, 0] >= 0) & (work[:, 0] <= W - 1) & (work[:, 1] >= 0) & (work[:, 1] <= H - 1)
            C = cam.center_w
            for i, k in enumerate(self.keypoints):
                if not vis[i]:
                    continue
                if arm_px is not None:
                    iu, iv = int(np.clip(np.rint(px[i, 0]), 0, W * f - 1)), int(np.clip(np.rint(px[i, 1]), 0, H * f - 1))
                    if arm_px[iv, iu]:
                        vis[i] = False
                        continue
                if occluded(P[i], C, solids, skip=own[k], step_mm=0.1, start_mm=0.05, reach_mm=500.0):
                    vis[i] = False
                elif not all(in_image(cam, q_) for q_ in self._support(k, tip, a, heads)):
                    vis[i] = False
            hom = None
            tc, tfront = cam.project_ideal(self.platform_corners)
            if np.all(tfront):
                n = 256
                src = np.array([[0, 0], [n, 0], [n, n], [0, n]], np.float32)
                hom = cv2.getPerspectiveTransform(src, tc.astype(np.float32))
            out.append(RawView(name, rgb, bg, surf, shading, self.nominal_surface_rgb, self.nominal_background_rgb,
                               np.where(front[:, None], work, np.nan), vis, hom, 256, downsample=f))
        return out

    def close(self) -> None:
        self.world.close()


__all__ = ["SCREWCELL_SCREWS", "SCREWCELL_KEYPOINTS", "SCREWCELL_INSTANCES", "SCREWCELL_AXES", "ScrewcellRecipe",
           "ScrewcellAdapter"]
