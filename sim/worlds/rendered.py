"""What the two rendered worlds (dissector, screwcell) share: the scene-file building blocks (the
light and render spec models), the image-size and in-view checks, and `RenderedWorld`, the mix-in
that gives a projective world pybullet images — render cameras, a per-frame render cache, ideal
ground-truth projection and `close()`.

The rendering stack (pybullet) is imported when a rendered world opens its scene, not when this
module or a scene file is loaded, so listing the plugins does not load it.
"""
from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

VISIBILITY_MARGIN = 0.05      # of the image's short side
SHADOW_MARGIN_USE = 0.045     # render units of TinyRenderer's fixed 0.05-unit shadow margin a bias may use

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]
RGB = tuple[int, int, int]


class Spec(BaseModel):
    """A part of a scene file: unknown keys are errors."""

    model_config = ConfigDict(extra="forbid")


class LightSpec(Spec):
    tilt_deg: float = Field(..., gt=0, lt=80, description="light direction from the vertical")
    azimuth_deg: float = Field(..., description="compass direction from the scene to the light")
    ambient: float = Field(0.35, ge=0, description="ambient coefficient")
    diffuse: float = Field(0.75, ge=0, description="diffuse coefficient")
    specular: float = Field(0.0, ge=0, description="specular coefficient")

    def light(self):
        """The renderer's `Light` of this spec."""
        from .render import Light
        return Light.from_angles(self.tilt_deg, self.azimuth_deg, ambient=self.ambient, diffuse=self.diffuse,
                                 specular=self.specular)


class RenderSpec(Spec):
    background_rgb: RGB = Field((225, 228, 232), description="colour where no body is")
    shadow_bias_texels: float = Field(1.0, gt=0, description="shadow test margin in shadow-map texels")
    supersample: int = Field(1, ge=1, le=4, description="render at N x resolution and box-filter down")


def check_image_size(image_size) -> tuple[int, int]:
    """(width, height) as positive integers, or ValueError."""
    try:
        size = tuple(int(s) for s in image_size)
        ok = len(size) == 2 and all(s > 0 and s == float(v) for s, v in zip(size, image_size))
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"image_size: expected (width, height) positive integers, got {image_size!r}")
    return size


def in_view(cams: dict, pts: np.ndarray, margin_frac: float = VISIBILITY_MARGIN) -> list[tuple[str, int]]:
    """(camera, point index) of every point not inside every image (with a margin)."""
    out = []
    for name, c in cams.items():
        m = margin_frac * min(c.width, c.height)
        px, vis = c.project_ideal(np.atleast_2d(pts))
        ok = vis & (px[:, 0] >= m) & (px[:, 0] <= c.width - 1 - m) & (px[:, 1] >= m) & (px[:, 1] <= c.height - 1 - m)
        out += [(name, int(i)) for i in np.flatnonzero(~ok)]
    return out


class RenderedWorld:
    """Mix-in (before the projective world class) for worlds that also render images.

    `cameras` are the ground-truth `PinholeCamera`s (no pixel noise: noise is in the images);
    `render_cameras` render through them, so perturbing a camera moves image and ground truth.
    A subclass opens its scene with `open_scene`, adds its bodies, calls `open_render_cameras`,
    and says what the rendered scene depends on besides the cameras (`scene_state`) and how to pose
    the bodies for it (`pose_scene`).
    """

    def open_scene(self, light, render: RenderSpec, shadows: bool, light_reach: float, distance_mm: float,
                   supersample: int | None) -> int:
        """Create `self.scene`; returns the supersampling factor used (`render.supersample` when None).

        Render unit: big enough that TinyRenderer's fixed 0.05-unit shadow margin can hold the
        bias a light `light_reach` × `distance_mm` away needs (see render.py)."""
        from .render import RenderScene
        supersample = render.supersample if supersample is None else int(supersample)
        fx_min = min(c.fx for c in self.cameras.values()) * supersample
        nominal_bias = render.shadow_bias_texels * light_reach * distance_mm / fx_min
        self.scene = RenderScene(light, render.background_rgb, shadows=shadows,
                                 unit_mm=max(1.0, nominal_bias / SHADOW_MARGIN_USE),
                                 shadow_bias_texels=render.shadow_bias_texels)
        return supersample

    def open_render_cameras(self, seed, salt: int, blur_sigma: float, noise_std: float, supersample: int) -> None:
        """One `RenderCamera` per camera, each with its own noise stream from (seed, salt)."""
        from .render import RenderCamera
        root = np.random.SeedSequence([0 if seed is None else int(seed), salt])
        self.render_cameras = {name: RenderCamera(cam, blur_sigma, noise_std, seed=child, supersample=supersample)
                               for (name, cam), child in zip(self.cameras.items(), root.spawn(len(self.cameras)))}
        self._cache: dict[str, tuple[tuple, np.ndarray]] = {}
        self._ideal: dict[str, tuple[tuple, object]] = {}    # camera → (scene key, its last pybullet render)
        self.renders = 0          # pybullet renders so far (the caches save the others)

    # -- what a subclass says -----------------------------------------------------------------------
    def scene_state(self) -> tuple:
        """Everything besides the camera pose the rendered scene depends on (the render caches' key)."""
        raise NotImplementedError

    def pose_scene(self) -> None:
        """Put the scene's moving bodies where the world state says."""
        raise NotImplementedError

    # -- ground truth --------------------------------------------------------------------------------
    def project(self, camera_name: str) -> dict[str, np.ndarray]:
        """Ideal ground-truth pixels (lens distortion, no noise) of every point; NaN where not visible."""
        cam = self.camera(camera_name)
        pts = self.all_points()
        px, vis = cam.project_ideal(np.array(list(pts.values())))
        px = np.where(vis[:, None], px, np.nan)
        return {name: px[i].copy() for i, name in enumerate(pts)}

    # -- images --------------------------------------------------------------------------------------
    def render(self, camera_name: str) -> np.ndarray:
        """RGB uint8 (H, W, 3) of one camera at the current state (one exposure per frame).

        A second call in the same frame with the world state and the camera unchanged returns the
        same exposure without rendering again. A new frame of a scene that has not moved since the
        camera's last render (the robot at rest: a detect leaf's frames, a probe's settle) reuses
        that pybullet render and only exposes it again (blur, sensor noise): pybullet renders the
        same state to the same pixels, so the image is the one a new render would give.
        """
        rc = self.render_cameras.get(camera_name)
        if rc is None:
            self.camera(camera_name)  # ValueError listing the cameras
        cam = rc.camera
        scene_key = self.scene_state() + (cam.R_cw.tobytes(), cam.t_cw.tobytes(),
                                          (cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy, cam.k1, cam.k2))
        key = (self.frame_index,) + scene_key
        hit = self._cache.get(camera_name)
        if hit is not None and hit[0] == key:
            return hit[1].copy()
        last = self._ideal.get(camera_name)
        if last is not None and last[0] == scene_key:
            img = rc.expose(last[1])
        else:
            self.pose_scene()
            img = rc.render(self.scene, light_anchor_w=self.robot.tip_world())
            self.renders += 1
            self._ideal[camera_name] = (scene_key, rc.last_render)
        self._cache[camera_name] = (key, img)
        return img.copy()

    def close(self) -> None:
        """Release the pybullet client (also done when the world is garbage-collected)."""
        self.scene.close()


__all__ = ["Spec", "LightSpec", "RenderSpec", "RenderedWorld", "check_image_size", "in_view", "VISIBILITY_MARGIN",
           "Vec2", "Vec3", "RGB"]
