"""Training data from the EXP-1 dissector scene (`--scene dissector`): its keypoints, the recipe of
what is randomised per layout and per state, and the adapter that renders each state in every
camera with its labels. The scene-independent rest is in `appearance` and `data`; docs/learned.md.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .appearance import KEY_BACKGROUND, KEY_SURFACE, MIN_BODY_CHANNEL, RawView, split_keys
from .solids import BoxSolid, TaperedRodSolid, UprightConeSolid, in_image, occluded, segment_blocked


DISSECTOR_KEYPOINTS = ("forceps_tip", "blade_centre", "cone_vertex", "tip_shadow")


@dataclass(frozen=True)
class DissectorRecipe:
    """Scene randomisation of the dissector (mm, degrees). `nominal()`: the rig's scene as shipped."""

    camera_azimuth_deg: float = 12.0      # ± orbit about the look-at point
    camera_elevation_deg: float = 7.0     # ± change of the angle below horizontal
    camera_roll_deg: float = 12.0         # ± roll about the optical axis
    camera_zoom: tuple[float, float] = (0.8, 1.2)    # focal-length factor
    camera_distance: tuple[float, float] = (0.92, 1.08)
    camera_target_mm: float = 3.0         # ± shift of the look-at point per axis
    light_tilt_deg: tuple[float, float] = (10.0, 55.0)        # per layout
    light_azimuth_deg: tuple[float, float] = (0.0, 360.0)     # per layout
    shadow_darkness: tuple[float, float] = (0.3, 0.65)        # per layout (planar shadows)
    light_ambient: tuple[float, float] = (0.2, 0.55)          # per state
    light_diffuse: tuple[float, float] = (0.45, 0.9)          # per state
    cone_shift_mm: float = 1.5            # ± per axis (x, y), per layout
    blade_shift_mm: float = 1.5
    blade_yaw_deg: float = 18.0           # ± about the scene's yaw
    body_colour_jitter: float = 20.0      # ± per channel, per layout
    tip_height_mm: tuple[float, float] = (0.15, 11.0)   # above the tray
    tip_region_mm: float = 14.0           # |x|, |y| of the tip at most this
    tip_pixel_margin: float = 0.1         # tip pixel drawn up to this fraction beyond the image
    tool_absent_prob: float = 0.06        # the tool above every view
    tip_in_all_views_prob: float = 0.5    # else the tip need only be near one camera's image
    tip_at_goal_prob: float = 0.3         # tip near the cone vertex or on the blade centre, where the
                                          # task servoes it (tip and blade touch, which nowhere else happens)
    tip_at_goal_mm: tuple[float, float, float] = (0.6, 0.6, 0.8)   # ± x, y and up to z above the goal
    states_per_layout: int = 8

    @classmethod
    def nominal(cls) -> "DissectorRecipe":
        """The rig's cameras, light and layout; only the tip moves (as in a servo run)."""
        return cls(camera_azimuth_deg=0.0, camera_elevation_deg=0.0, camera_roll_deg=0.0, camera_zoom=(1.0, 1.0),
                   camera_distance=(1.0, 1.0), camera_target_mm=0.0, light_tilt_deg=(0.0, 0.0),
                   shadow_darkness=(0.0, 0.0), cone_shift_mm=0.0,
                   blade_shift_mm=0.0, blade_yaw_deg=0.0, body_colour_jitter=0.0, tip_height_mm=(0.3, 6.0),
                   tip_region_mm=9.0, tip_pixel_margin=0.0, tool_absent_prob=0.0, tip_in_all_views_prob=1.0)


class DissectorAdapter:
    """Randomised states of the rendered dissector scene (`uibvs_sim.worlds.dissector`).

    One instance is one layout (one pybullet world); `nominal` light/cameras when the recipe's
    ranges are zero. Light and tray colours from the scene file are the nominal appearance.
    """

    keypoints = DISSECTOR_KEYPOINTS

    def __init__(self, recipe: DissectorRecipe, rng: np.random.Generator, image_size=(320, 240), scene=None):
        from uibvs_sim.worlds.dissector import dissector_world, load_scene
        from uibvs_sim.worlds.render import Light, RenderCamera

        self._Light, self._RenderCamera = Light, RenderCamera
        self.recipe = recipe
        self.image_size = (int(image_size[0]), int(image_size[1]))
        base, _ = load_scene(scene)
        self.nominal_tray_rgb = tuple(float(c) for c in base.tray.rgb)
        self.nominal_background_rgb = tuple(float(c) for c in base.render.background_rgb)
        world = None
        for attempt in range(20):
            spec = self._layout(base, rng, scale=1.0 if attempt < 10 else 0.0)
            try:
                world = dissector_world(scene=spec, image_size=self.image_size,
                                        start=base.stage.tip_at_origin_counts)
                break
            except ValueError:
                continue
        if world is None:  # pragma: no cover - the nominal layout is always visible
            raise RuntimeError("dissector: no visible layout")
        self.world = world
        self.spec = world.spec
        self.cameras = tuple(self.spec.cameras)
        s = self.spec
        self.tray_z = s.tray.top_z_mm
        b = s.blade
        yaw = np.deg2rad(b.yaw_deg)
        from uibvs_sim.models.camera import rotation_about_axis
        self.blade_rot = rotation_about_axis([0, 0, 1], yaw)
        self.blade_box = BoxSolid(np.array([*b.centre_xy_mm, self.tray_z + 0.5 * b.height_mm]), self.blade_rot,
                                  np.array([0.5 * b.width_mm, 0.5 * b.thickness_mm, 0.5 * b.height_mm]))
        info = world.cone_info
        self.cone = UprightConeSolid(np.array([*s.cone.base_centre_xy_mm, self.tray_z]), s.cone.base_radius_mm,
                                     s.cone.height_mm, info["rounded_apex_z_mm"])
        t = s.tray
        self.tray_box = BoxSolid(np.array([*t.centre_xy_mm, self.tray_z - 0.5 * t.thickness_mm]), np.eye(3),
                                 np.array([0.5 * t.size_mm[0], 0.5 * t.size_mm[1], 0.5 * t.thickness_mm]))
        hx, hy = 0.5 * t.size_mm[0], 0.5 * t.size_mm[1]
        cx, cy = t.centre_xy_mm
        self.tray_corners = np.array([[cx - hx, cy - hy, self.tray_z], [cx + hx, cy - hy, self.tray_z],
                                      [cx + hx, cy + hy, self.tray_z], [cx - hx, cy + hy, self.tray_z]])
        self.static_points = {"blade_centre": world.points["blade_centre"].copy(),
                              "cone_vertex": world.points["cone_vertex"].copy()}
        # "no tool": far to the side and up, so neither the forceps nor its shadow is in any view
        self._far = np.array([300.0, 300.0, self.tray_z + 75.0])

    # -- randomisation ----------------------------------------------------------------------------
    def _layout(self, base, rng, scale: float):
        r = self.recipe
        d = base.model_dump()
        d["tray"]["rgb"] = list(KEY_SURFACE)
        d["render"]["background_rgb"] = list(KEY_BACKGROUND)
        d["render"]["supersample"] = 1
        d["cone"]["base_centre_xy_mm"] = list(np.asarray(d["cone"]["base_centre_xy_mm"])
                                              + scale * rng.uniform(-1, 1, 2) * r.cone_shift_mm)
        d["blade"]["centre_xy_mm"] = list(np.asarray(d["blade"]["centre_xy_mm"])
                                          + scale * rng.uniform(-1, 1, 2) * r.blade_shift_mm)
        d["blade"]["yaw_deg"] = float(d["blade"]["yaw_deg"] + scale * rng.uniform(-1, 1) * r.blade_yaw_deg)
        for body in ("cone", "blade", "forceps"):
            c = np.asarray(d[body]["rgb"], float) + scale * rng.uniform(-1, 1, 3) * r.body_colour_jitter
            d[body]["rgb"] = [int(v) for v in np.clip(np.rint(c), MIN_BODY_CHANNEL, 255)]
        if r.light_tilt_deg[1] > 0:
            d["light"]["tilt_deg"] = float(rng.uniform(*r.light_tilt_deg))
            d["light"]["azimuth_deg"] = float(rng.uniform(*r.light_azimuth_deg))
        if r.shadow_darkness[1] > 0 and "shadow_darkness" in d["render"]:
            d["render"]["shadow_darkness"] = float(rng.uniform(*r.shadow_darkness))
        d["light"]["specular"] = 0.0
        return d

    def _light(self, rng):
        """The layout's light direction with this state's ambient and diffuse levels."""
        r, L = self.recipe, self.spec.light
        amb = rng.uniform(*r.light_ambient) if r.light_ambient[1] > 0 else L.ambient
        dif = rng.uniform(*r.light_diffuse) if r.light_diffuse[1] > 0 else L.diffuse
        return self._Light(self.world.light_dir.copy(), ambient=amb, diffuse=dif, specular=0.0)

    def _camera(self, name: str, rng):
        from uibvs_sim.models.camera import PinholeCamera
        r, c = self.recipe, self.spec.cameras[name]
        W, H = self.image_size
        az = np.deg2rad(c.azimuth_deg + rng.uniform(-1, 1) * r.camera_azimuth_deg)
        el = np.deg2rad(np.clip(c.below_horizontal_deg + rng.uniform(-1, 1) * r.camera_elevation_deg, 3.0, 85.0))
        look = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), -np.sin(el)])
        target = np.asarray(c.target_mm, float) + rng.uniform(-1, 1, 3) * r.camera_target_mm
        dist = c.distance_mm * rng.uniform(*r.camera_distance)
        fx = c.distance_mm * min(W, H) / c.field_of_view_mm * rng.uniform(*r.camera_zoom)
        cam = PinholeCamera.look_at(name, target - dist * look, target, up=(0.0, 0.0, 1.0), fx=fx, width=W, height=H)
        roll = c.roll_deg + rng.uniform(-1, 1) * r.camera_roll_deg
        if roll:
            cam.perturb(roll, axis_cam=(0.0, 0.0, 1.0))
        return cam

    def _forceps(self, tip) -> TaperedRodSolid:
        f = self.spec.forceps
        return TaperedRodSolid(np.asarray(tip, float), f.shaft_radius_mm, f.taper_length_mm,
                               f.taper_length_mm + f.shaft_length_mm)

    def _collides(self, tip) -> bool:
        """Would the forceps at `tip` cut the cone, blade or tray (with 0.05 mm to spare)?"""
        f = self.spec.forceps
        z = np.concatenate([np.linspace(0.0, f.taper_length_mm, 12),
                            np.linspace(f.taper_length_mm, f.taper_length_mm + f.shaft_length_mm, 40)])
        r = f.shaft_radius_mm * np.minimum(z / f.taper_length_mm, 1.0) + 0.05
        ang = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        X = np.concatenate([np.column_stack([tip[0] + rr * np.cos(ang), tip[1] + rr * np.sin(ang),
                                             np.full(12, tip[2] + zz)]) for zz, rr in zip(z, r)])
        X = np.vstack([X, tip])
        return any(bool(np.any(s.inside(X))) for s in (self.cone, self.blade_box, self.tray_box))

    def _tip(self, rng, cams):
        r = self.recipe
        if rng.random() < r.tool_absent_prob:
            return self._far.copy(), True
        if rng.random() < r.tip_at_goal_prob:
            return self._tip_at_goal(rng), False
        names = list(cams)
        all_views = rng.random() < r.tip_in_all_views_prob
        for _ in range(300):
            cam = cams[names[int(rng.integers(len(names)))]]
            m = r.tip_pixel_margin
            u = rng.uniform(-m * cam.width, (1 + m) * cam.width - 1)
            v = rng.uniform(-m * cam.height, (1 + m) * cam.height - 1)
            ray = cam.R_cw.T @ np.array([(u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0])
            C = cam.center_w
            if ray[2] > -1e-6:
                continue
            z_lo, z_hi = self.tray_z + r.tip_height_mm[0], self.tray_z + r.tip_height_mm[1]
            t_near, t_far = (z_hi - C[2]) / ray[2], (z_lo - C[2]) / ray[2]
            if t_far <= max(t_near, 0.0):
                continue
            tip = C + rng.uniform(max(t_near, 0.0), t_far) * ray
            if np.any(np.abs(tip[:2]) > r.tip_region_mm) or self._collides(tip):
                continue
            if all_views and not all(in_image(c, tip) for c in cams.values()):
                continue
            return tip, False
        return self._far.copy(), True

    def _tip_at_goal(self, rng) -> np.ndarray:
        """A tip where a calibration servo ends: on the blade's top-face centre or the cone's
        vertex, give or take `tip_at_goal_mm` (from 0.1 mm below the goal up); the forceps may
        touch the body there, so no collision test."""
        goal = self.static_points["blade_centre" if rng.random() < 0.5 else "cone_vertex"]
        dx, dy, dz = self.recipe.tip_at_goal_mm
        return goal + np.array([rng.uniform(-dx, dx), rng.uniform(-dy, dy), rng.uniform(-0.1, dz)])

    def _support(self, key: str, cam, tip, light_dir) -> list[np.ndarray]:
        """Points that define a keypoint in the image and must be in view for it to count as
        visible: both ends of the blade's top-face centre line (its middle is defined by them),
        1 mm of the forceps' taper, the middle of both cone flanks as this camera sees them, the
        shadow of 1 mm of the taper."""
        if key == "blade_centre":
            b = self.spec.blade
            top = self.static_points["blade_centre"]
            axis = self.blade_rot[:, 0] * 0.5 * b.width_mm
            return [top - axis, top + axis]
        if key == "forceps_tip":
            return [tip + [0.0, 0.0, 1.0]]
        if key == "cone_vertex":
            c = self.cone
            d = c.base - cam.center_w
            side = np.array([-d[1], d[0], 0.0]) / max(np.hypot(d[0], d[1]), 1e-9)
            mid = c.base + [0.0, 0.0, 0.5 * c.height]
            return [mid + 0.5 * c.radius * side, mid - 0.5 * c.radius * side]
        if key == "tip_shadow":
            q = tip + [0.0, 0.0, 1.0]
            return [q + (self.tray_z - q[2]) / light_dir[2] * light_dir]
        return []

    # -- one state ----------------------------------------------------------------------------------
    def views(self, rng: np.random.Generator) -> list[RawView]:
        light = self._light(rng)
        scene = self.world.scene
        scene.light = light
        cams = {name: self._camera(name, rng) for name in self.cameras}
        tip, absent = self._tip(rng, cams)
        L = light.direction_w
        shadow = tip + (self.tray_z - tip[2]) / L[2] * L
        scene.set_pose("forceps", tip)
        if "forceps_shadow" in scene.body_names:          # planar shadows: the shadow mesh follows the tip
            scene.set_pose("forceps_shadow", np.array([shadow[0], shadow[1], self.tray_z]))
        world_pts = {"forceps_tip": tip, "blade_centre": self.static_points["blade_centre"],
                     "cone_vertex": self.static_points["cone_vertex"], "tip_shadow": shadow}
        solids = {"cone": self.cone, "blade": self.blade_box, "tray": self.tray_box, "forceps": self._forceps(tip)}
        own = {"forceps_tip": ("forceps",), "blade_centre": ("blade",), "cone_vertex": ("cone",),
               "tip_shadow": ("tray",)}
        t = self.spec.tray
        on_tray = (abs(shadow[0] - t.centre_xy_mm[0]) <= 0.5 * t.size_mm[0]
                   and abs(shadow[1] - t.centre_xy_mm[1]) <= 0.5 * t.size_mm[1])
        shadow_cast = (not absent and on_tray and not segment_blocked(tip, shadow, (self.cone, self.blade_box)))
        out = []
        W, H = self.image_size
        for name, cam in cams.items():
            rgb = self._RenderCamera(cam).render(scene, light_anchor_w=tip)
            bg, surf, shading = split_keys(rgb)
            P = np.array([world_pts[k] for k in self.keypoints])
            px, front = cam.project_ideal(P)
            vis = front & (px[:, 0] >= 0) & (px[:, 0] <= W - 1) & (px[:, 1] >= 0) & (px[:, 1] <= H - 1)
            C = cam.center_w
            for i, k in enumerate(self.keypoints):
                if vis[i] and occluded(P[i], C, solids, skip=own[k]):
                    vis[i] = False
            vis[self.keypoints.index("forceps_tip")] &= not absent
            vis[self.keypoints.index("tip_shadow")] &= shadow_cast
            for i, k in enumerate(self.keypoints):
                if vis[i] and not all(in_image(cam, q) for q in self._support(k, cam, tip, L)):
                    vis[i] = False
            hom = None
            tc, tfront = cam.project_ideal(self.tray_corners)
            if np.all(tfront):
                n = 256
                src = np.array([[0, 0], [n, 0], [n, n], [0, n]], np.float32)
                hom = cv2.getPerspectiveTransform(src, tc.astype(np.float32))
            out.append(RawView(name, rgb, bg, surf, shading, self.nominal_tray_rgb, self.nominal_background_rgb,
                               np.where(front[:, None], px, np.nan), vis, hom, 256))
        return out

    def close(self) -> None:
        self.world.close()


__all__ = ["DISSECTOR_KEYPOINTS", "DissectorRecipe", "DissectorAdapter"]
