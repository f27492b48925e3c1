"""Keypoint training data from the rendered scenes, with domain randomisation (paper §ML:
"translation, scaling, rotation, lighting change, defocus blur, and background replacement").

    python -m uibvs_learned.training.data --n 6000 --out runs/learned/train.npz [--seed 0] [--workers 2]
                                 [--recipe randomised|nominal] [--preview DIR]

One *state* is a randomised scene seen by every camera of the scene; each camera's view is one
image. A `SceneAdapter` makes states of one scene (`DissectorAdapter` for EXP-1, `--scene
dissector`; `ScrewcellAdapter` for the EXP-2 UR10 screw cell, `--scene screwcell`: screwdriver
tip, and per screw its head and shank point, see its docstring); everything after the render
(background and surface replacement, colour, blur, noise) is scene-independent and lives in
`compose`. What follows describes the dissector; the screw cell randomises the same way (its
ranges in `ScrewcellRecipe`), with the platform as the replaced surface.

What is randomised, and why (ranges in `DissectorRecipe` and `AppearanceRecipe`):

- **Tool anywhere in view**: the tip is put on the ray through a uniformly drawn pixel (10 % of
  the image beyond each border included) of one camera, at a random height above the tray, in
  free space (the forceps may not cut the cone, blade or tray). A few states put the tool out
  of every view, and a few images are textures only, so "not there" is learned too.
- **Cameras** (translation, scale, rotation): each view orbits its nominal camera in azimuth and
  elevation, moves its look-at point, zooms (focal length) and rolls about the optical axis, so
  static goals (cone vertex, blade) land anywhere in the image at other sizes and angles.
- **Layout and light direction**: per chunk of states the cone and the blade move by up to a few
  mm, the blade turns, all bodies change colour a little, and the light comes from another
  direction (tilt, azimuth) with another shadow darkness — a new pybullet world per chunk, since
  the scene's planar shadows are meshes built for one light direction.
- **Lighting level**: ambient and diffuse coefficients per state.
- **Background replacement**: the scene is rendered with key colours — the empty background in
  a colour no body can produce, the tray (the support surface) in pure green — so the empty
  background is replaced by a generated texture and the tray by a texture mapped onto its plane
  (a homography) times the rendered shading, which keeps its shading and cast shadows. Textures
  are generated (value noise, gradients, stripes, checkers, blobs, blends; nothing is loaded).
- **Camera effects**: channel gains, brightness, gamma, defocus blur (Gaussian or disk) and
  Gaussian sensor noise.

Labels are the ideal projections (`PinholeCamera.project_ideal`, no lens distortion: the key
colours must stay pure until composition) of the keypoints, with a visibility flag: inside the
image (pixel centres 0..W-1, 0..H-1), in front of the camera, not occluded, and with the parts
that define it in view too (`DissectorAdapter._support`: both ends of the blade's top edge — the
edge's middle is not defined by a cut-off plate —, 1 mm of the forceps' taper, both cone flanks). Occlusion is a
geometric test — points sampled every 0.02 mm along the segment from the keypoint towards the
camera centre, tested against the scene's solids (cone, blade box, tray box, forceps cylinder
and taper) except the keypoint's own body — exact to the sampling step, so no depth buffer is
needed. `tip_shadow` is also invisible when the light path from the tip to the tray is blocked
(the shadow then falls on the cone or blade) or the shadow point is off the tray.

Images are stored full size (320×240 by default; `--size 640x480` trains a 640×480 model) in a
compressed .npz; the crops that training uses are cut on the fly (see `uibvs_learned.model`): the
coarse stage sees the whole image, the fine stage crops centred near each keypoint with a random
offset, so one data set serves both.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Protocol, Sequence

import cv2
import numpy as np

FORMAT_VERSION = 1
KEY_BACKGROUND = (255, 0, 255)     # empty background: no shaded body colour can be exactly this
KEY_SURFACE = (0, 128, 0)          # support surface: pure green, up to 2x brightness representable
_KEY_SURFACE_LEVEL = float(KEY_SURFACE[1])
_MIN_BODY_CHANNEL = 25             # body colours keep every channel >= this (never mistaken for a key)


# -- textures ------------------------------------------------------------------------------------------
def _colour(rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(0.0, 255.0, 3).astype(np.float32)


def _value_noise(rng, h: int, w: int, octaves: int) -> np.ndarray:
    out = np.zeros((h, w), np.float32)
    amp, total = 1.0, 0.0
    cells = int(rng.integers(2, 6))
    for _ in range(octaves):
        grid = rng.random((cells + 1, cells + 1)).astype(np.float32)
        out += amp * cv2.resize(grid, (w, h), interpolation=cv2.INTER_CUBIC)
        total += amp
        amp *= float(rng.uniform(0.35, 0.65))
        cells *= 2
    out /= total
    lo, hi = out.min(), out.max()
    return (out - lo) / max(hi - lo, 1e-6)


def _coords(rng, h: int, w: int) -> np.ndarray:
    """Pixel coordinates projected on a random direction."""
    th = rng.uniform(0, np.pi)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    return xx * np.cos(th) + yy * np.sin(th)


def random_texture(rng: np.random.Generator, h: int, w: int, depth: int = 0) -> np.ndarray:
    """A generated texture, float32 (h, w, 3) in 0..255: flat, value noise, linear or radial
    gradient, stripes, checkers, blobs, or a blend of two of them, with fine grain on top."""
    kind = rng.choice(["flat", "noise", "gradient", "radial", "stripes", "checker", "blobs", "blend"],
                      p=[0.08, 0.22, 0.12, 0.08, 0.16, 0.1, 0.12, 0.12] if depth == 0 else None)
    c1, c2 = _colour(rng), _colour(rng)
    if kind == "blend" and depth == 0:
        a, b = random_texture(rng, h, w, 1), random_texture(rng, h, w, 1)
        t = _value_noise(rng, h, w, 2)[..., None] if rng.random() < 0.5 else np.float32(rng.uniform(0.3, 0.7))
        img = a * t + b * (1 - t)
    elif kind == "flat" or kind == "blend":
        img = np.broadcast_to(c1, (h, w, 3)).copy()
    else:
        if kind == "noise":
            t = _value_noise(rng, h, w, int(rng.integers(1, 6)))
        elif kind == "gradient":
            s = _coords(rng, h, w)
            t = (s - s.min()) / max(s.max() - s.min(), 1e-6)
        elif kind == "radial":
            cy, cx = rng.uniform(0, h), rng.uniform(0, w)
            yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
            r = np.hypot(yy - cy, xx - cx)
            t = np.clip(r / rng.uniform(0.3, 1.2) / max(h, w), 0, 1)
        elif kind == "stripes":
            period = rng.uniform(3.0, 40.0)
            t = 0.5 + 0.5 * np.sin(2 * np.pi * _coords(rng, h, w) / period + rng.uniform(0, 2 * np.pi))
            if rng.random() < 0.5:
                t = (t > rng.uniform(0.3, 0.7)).astype(np.float32)
        elif kind == "checker":
            size = rng.uniform(4.0, 40.0)
            th = rng.uniform(0, np.pi / 2)
            yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
            a = np.floor((xx * np.cos(th) + yy * np.sin(th)) / size)
            b = np.floor((-xx * np.sin(th) + yy * np.cos(th)) / size)
            t = ((a + b) % 2).astype(np.float32)
        else:  # blobs
            t = np.zeros((h, w), np.float32)
            for _ in range(int(rng.integers(3, 25))):
                centre = (int(rng.integers(0, w)), int(rng.integers(0, h)))
                axes = (int(rng.integers(2, max(3, w // 4))), int(rng.integers(2, max(3, h // 4))))
                cv2.ellipse(t, centre, axes, float(rng.uniform(0, 180)), 0, 360, float(rng.random()), -1)
            t = cv2.GaussianBlur(t, (0, 0), float(rng.uniform(0.5, 3.0)))
        t = t.astype(np.float32)[..., None]
        img = c1 * t + c2 * (1 - t)
    if depth == 0 and rng.random() < 0.5:
        img = img + rng.normal(0.0, rng.uniform(1.0, 10.0), (h, w, 1)).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.float32)


# -- what an adapter delivers ------------------------------------------------------------------------
@dataclass
class RawView:
    """One camera's render of a state, before composition.

    `rgb` is the render with key colours; `background` marks pixels where no body is; `surface`
    marks the replaceable support surface and `shading` its brightness factor (1 = the surface's
    colour fully lit as rendered); `surface_homography` maps texture pixels (0..size) on the
    surface plane to image pixels (None: the texture is laid in image space). `keypoints` (K, 2)
    are ideal pixels (NaN behind the camera), `visible` (K,) the label.

    `downsample` > 1: the render is that many times the data set's image size (a high-resolution
    camera, e.g. a 640x480 rig seen at the model's 320x240): `compose` works at the render's size
    and area-averages the result down at the end; `keypoints` are already in the final image's
    pixels, u = (u_render + 0.5) / downsample - 0.5.
    """

    camera: str
    rgb: np.ndarray
    background: np.ndarray
    surface: np.ndarray
    shading: np.ndarray
    surface_rgb: tuple[float, float, float]
    background_rgb: tuple[float, float, float]
    keypoints: np.ndarray
    visible: np.ndarray
    surface_homography: np.ndarray | None = None
    surface_texture_size: int = 256
    downsample: int = 1


class SceneAdapter(Protocol):
    """Makes randomised states of one rendered scene (one instance per chunk of states)."""

    keypoints: tuple[str, ...]
    cameras: tuple[str, ...]
    image_size: tuple[int, int]

    def views(self, rng: np.random.Generator) -> list[RawView]:
        """One random state in every camera."""

    def close(self) -> None: ...


def split_keys(rgb: np.ndarray):
    """(background mask, surface mask, surface shading) of a render made with the key colours."""
    bg = np.all(rgb == np.asarray(KEY_BACKGROUND, np.uint8), axis=-1)
    surf = (rgb[..., 0] == 0) & (rgb[..., 2] == 0) & (rgb[..., 1] > 0)
    shading = np.where(surf, rgb[..., 1].astype(np.float32) / _KEY_SURFACE_LEVEL, 0.0).astype(np.float32)
    return bg, surf, shading


# -- composition (scene independent) -------------------------------------------------------------------
@dataclass(frozen=True)
class AppearanceRecipe:
    """Randomisation after the render. Probabilities in 0..1, blur in px, noise in 0–255 levels."""

    background_texture_prob: float = 0.75      # else the nominal background colour, jittered
    surface_texture_prob: float = 0.6          # else the nominal surface colour, jittered
    colour_jitter: float = 18.0                # ± per channel on the nominal colours
    gain_range: tuple[float, float] = (0.85, 1.15)          # per channel
    brightness_range: tuple[float, float] = (0.75, 1.25)
    gamma_range: tuple[float, float] = (0.8, 1.25)
    gaussian_blur_prob: float = 0.45
    gaussian_blur_sigma: tuple[float, float] = (0.3, 1.3)
    disk_blur_prob: float = 0.15
    disk_blur_radius: tuple[float, float] = (0.7, 1.8)
    noise_std: tuple[float, float] = (0.0, 6.0)
    empty_image_prob: float = 0.02             # images that are textures only (nothing to find)

    @classmethod
    def nominal(cls) -> "AppearanceRecipe":
        """As the rig renders: nominal colours, no colour change, no blur, no noise."""
        return cls(background_texture_prob=0.0, surface_texture_prob=0.0, colour_jitter=0.0, gain_range=(1.0, 1.0),
                   brightness_range=(1.0, 1.0), gamma_range=(1.0, 1.0), gaussian_blur_prob=0.0, disk_blur_prob=0.0,
                   noise_std=(0.0, 0.0), empty_image_prob=0.0)


def _disk_kernel(radius: float) -> np.ndarray:
    n = int(math.ceil(radius)) + 1
    yy, xx = np.mgrid[-n:n + 1, -n:n + 1].astype(np.float32)
    # coverage of each pixel by a disk, 4x4 supersampled
    k = np.zeros_like(xx)
    for dy in np.linspace(-0.375, 0.375, 4):
        for dx in np.linspace(-0.375, 0.375, 4):
            k += (np.hypot(xx + dx, yy + dy) <= radius).astype(np.float32)
    return k / k.sum()


def _jitter(rgb, rng, amount: float) -> np.ndarray:
    return np.clip(np.asarray(rgb, np.float32) + rng.uniform(-amount, amount, 3), 0, 255).astype(np.float32)


def compose(view: RawView, rng: np.random.Generator, recipe: AppearanceRecipe) -> np.ndarray:
    """The final uint8 image of a raw view: background and surface replaced, then `camera_effects`
    (then the area-average by `view.downsample`, as a frame resized to the work size)."""
    h, w = view.rgb.shape[:2]
    img = view.rgb.astype(np.float32)
    if view.background.any():
        if rng.random() < recipe.background_texture_prob:
            bg = random_texture(rng, h, w)
        else:
            bg = np.broadcast_to(_jitter(view.background_rgb, rng, recipe.colour_jitter), (h, w, 3))
        img[view.background] = bg[view.background]
    if view.surface.any():
        if rng.random() < recipe.surface_texture_prob:
            n = view.surface_texture_size
            tex = random_texture(rng, n, n)
            if view.surface_homography is not None:
                tex = cv2.warpPerspective(tex, view.surface_homography, (w, h), flags=cv2.INTER_LINEAR,
                                          borderMode=cv2.BORDER_REFLECT)
            else:
                tex = cv2.resize(tex, (w, h), interpolation=cv2.INTER_LINEAR)
        else:
            tex = np.broadcast_to(_jitter(view.surface_rgb, rng, recipe.colour_jitter), (h, w, 3))
        img[view.surface] = tex[view.surface] * view.shading[view.surface][:, None]
    out = camera_effects(img, rng, recipe)
    f = int(view.downsample)
    if f > 1:
        out = cv2.resize(out, (w // f, h // f), interpolation=cv2.INTER_AREA)
    return out


def camera_effects(img: np.ndarray, rng: np.random.Generator, recipe: AppearanceRecipe) -> np.ndarray:
    """Channel gains, brightness, gamma, defocus blur (Gaussian or disk), sensor noise -> uint8."""
    img = np.asarray(img, np.float32)
    gain = rng.uniform(*recipe.gain_range, 3) * rng.uniform(*recipe.brightness_range)
    gamma = rng.uniform(*recipe.gamma_range)
    if np.any(gain != 1.0) or gamma != 1.0:
        img = 255.0 * np.clip(img * gain.astype(np.float32) / 255.0, 0, 1) ** np.float32(gamma)
    r = rng.random()
    if r < recipe.gaussian_blur_prob:
        s = float(rng.uniform(*recipe.gaussian_blur_sigma))
        img = cv2.GaussianBlur(img, (0, 0), sigmaX=s, sigmaY=s, borderType=cv2.BORDER_REPLICATE)
    elif r < recipe.gaussian_blur_prob + recipe.disk_blur_prob:
        img = cv2.filter2D(img, -1, _disk_kernel(float(rng.uniform(*recipe.disk_blur_radius))),
                           borderType=cv2.BORDER_REPLICATE)
    sigma = float(rng.uniform(*recipe.noise_std))
    if sigma > 0:
        img = img + rng.normal(0.0, sigma, img.shape).astype(np.float32)
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def empty_image(rng: np.random.Generator, size: tuple[int, int], recipe: AppearanceRecipe) -> np.ndarray:
    """A texture-only image (no scene), with the same camera effects."""
    w, h = size
    return camera_effects(random_texture(rng, h, w), rng, recipe)


# -- geometry for occlusion ---------------------------------------------------------------------------
class Solid:
    """A solid body for ray-sampled occlusion tests: `inside(X)` for points (N, 3) in mm."""

    def inside(self, X: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def sphere(self) -> tuple[np.ndarray, float] | None:
        """A bounding sphere (centre, radius) that lets `occluded` skip the solid; None = always test."""
        return None


@dataclass
class BoxSolid(Solid):
    centre: np.ndarray
    rotation: np.ndarray          # body -> world
    half: np.ndarray

    def inside(self, X):
        local = (X - self.centre) @ self.rotation
        return np.all(np.abs(local) <= self.half, axis=-1)


@dataclass
class UprightConeSolid(Solid):
    """Cone standing on its base disc at `base` (z up), cut at `top_z` above the base."""

    base: np.ndarray
    radius: float
    height: float
    top_z: float

    def inside(self, X):
        z = X[:, 2] - self.base[2]
        r = np.hypot(X[:, 0] - self.base[0], X[:, 1] - self.base[1])
        return (z >= 0) & (z <= self.top_z) & (r <= self.radius * (1.0 - z / self.height))


@dataclass
class TaperedRodSolid(Solid):
    """Vertical rod pointing down to `tip`: a cone of length `taper` then a cylinder (forceps)."""

    tip: np.ndarray
    radius: float
    taper: float
    length: float                 # taper + shaft

    def inside(self, X):
        z = X[:, 2] - self.tip[2]
        r = np.hypot(X[:, 0] - self.tip[0], X[:, 1] - self.tip[1])
        return (z >= 0) & (z <= self.length) & (r <= self.radius * np.minimum(z / self.taper, 1.0))


def occluded(point: np.ndarray, camera_centre: np.ndarray, solids: dict[str, Solid], skip: Sequence[str] = (),
             step_mm: float = 0.02, start_mm: float = 0.03, reach_mm: float = 80.0) -> bool:
    """Does any solid (but `skip`) cut the segment from `point` towards the camera centre?

    Samples every `step_mm` from `start_mm` (so a point on its own body's surface is not hidden
    by it) to `reach_mm` or the camera, whichever is nearer; the scenes' bodies all lie within
    `reach_mm` of every keypoint.
    """
    d = camera_centre - point
    dist = float(np.linalg.norm(d))
    stop = min(reach_mm, dist - 1.0)
    if stop <= start_mm:
        return False
    u = d / dist
    t = np.arange(start_mm, stop, step_mm)
    X = point + t[:, None] * u
    for name, s in solids.items():
        if name in skip:
            continue
        sph = s.sphere()
        if sph is not None:
            rel = sph[0] - point
            tc = float(np.clip(rel @ u, start_mm, stop))
            if np.linalg.norm(rel - tc * u) > sph[1]:
                continue
        if np.any(s.inside(X)):
            return True
    return False


def segment_blocked(a: np.ndarray, b: np.ndarray, solids: Sequence[Solid], step_mm: float = 0.02) -> bool:
    """Does any of `solids` cut the open segment a–b (ends excluded by one step)?"""
    dist = float(np.linalg.norm(b - a))
    if dist <= 2 * step_mm:
        return False
    t = np.arange(step_mm, dist - step_mm, step_mm)
    X = a + (t / dist)[:, None] * (b - a)
    return any(bool(np.any(s.inside(X))) for s in solids)


# -- the dissector scene (EXP-1) ------------------------------------------------------------------------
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


def _in_image(cam, point) -> bool:
    px, front = cam.project_ideal(np.asarray(point, float))
    return bool(front) and 0 <= px[0] <= cam.width - 1 and 0 <= px[1] <= cam.height - 1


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
            d[body]["rgb"] = [int(v) for v in np.clip(np.rint(c), _MIN_BODY_CHANNEL, 255)]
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
            if all_views and not all(_in_image(c, tip) for c in cams.values()):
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
                if vis[i] and not all(_in_image(cam, q) for q in self._support(k, cam, tip, L)):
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


# -- the screw cell (EXP-2) -----------------------------------------------------------------------------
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


@dataclass
class FrustumSolid(Solid):
    """Solid of revolution from `a` (radius `ra`) to `b` (radius `rb`): cylinder, cone or frustum."""

    a: np.ndarray
    b: np.ndarray
    ra: float
    rb: float

    def inside(self, X):
        d = self.b - self.a
        L = float(np.linalg.norm(d))
        u = d / L
        rel = X - self.a
        t = rel @ u
        r = np.linalg.norm(rel - t[:, None] * u, axis=1)
        s = t / L
        return (s >= 0) & (s <= 1) & (r <= self.ra + s * (self.rb - self.ra))

    def sphere(self):
        return 0.5 * (self.a + self.b), 0.5 * float(np.linalg.norm(self.b - self.a)) + max(self.ra, self.rb)


@dataclass
class ScrewHeadSolid(Solid):
    """The screw head of `uibvs_sim.worlds.screwcell`: a cylinder of `radius` from `height` below the head
    point up to 0.4 `height` below it, then an elliptic dome up to the head point (on `axis`)."""

    point: np.ndarray
    axis: np.ndarray
    radius: float
    height: float

    def inside(self, X):
        rel = X - self.point
        z = rel @ self.axis
        r = np.linalg.norm(rel - z[:, None] * self.axis, axis=1)
        z1, cap = -0.4 * self.height, 0.4 * self.height
        side = (z >= -self.height) & (z <= z1) & (r <= self.radius)
        dome = (z > z1) & (z <= 0.0) & ((r / self.radius) ** 2 + ((z - z1) / cap) ** 2 <= 1.0)
        return side | dome

    def sphere(self):
        return self.point - 0.5 * self.height * self.axis, float(np.hypot(self.radius, 0.5 * self.height))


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
            d["screw_shape"][key] = [int(v) for v in np.clip(np.rint(c), _MIN_BODY_CHANNEL, 255)]
        variant = int(rng.integers(max(1, r.tool_colour_variants))) if scale > 0 else 0
        if variant and jit > 0:
            vr = np.random.default_rng([variant, 0xC0105])       # a few fixed colour sets: few URDF files
            for part, keys in (("screwdriver", ("holder_rgb", "shaft_rgb", "band_rgb", "tip_rgb")),
                               ("arm", ("tube_rgb", "joint_rgb"))):
                for key in keys:
                    c = np.asarray(d[part][key], float) + vr.uniform(-1, 1, 3) * r.body_colour_jitter
                    d[part][key] = [int(v) for v in np.clip(np.rint(c), _MIN_BODY_CHANNEL, 255)]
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
                elif not all(_in_image(cam, q_) for q_ in self._support(k, tip, a, heads)):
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


ADAPTERS: dict[str, Callable[..., SceneAdapter]] = {"dissector": DissectorAdapter,
                                                   "screwcell": ScrewcellAdapter}
RECIPES = {"dissector": {"randomised": (DissectorRecipe(), AppearanceRecipe()),
                         "nominal": (DissectorRecipe.nominal(), AppearanceRecipe.nominal())},
           "screwcell": {"randomised": (ScrewcellRecipe(), AppearanceRecipe()),
                         "nominal": (ScrewcellRecipe.nominal(), AppearanceRecipe.nominal())}}


# -- data sets --------------------------------------------------------------------------------------
@dataclass
class KeypointDataset:
    """Images (N, H, W, 3) uint8, keypoints (N, K, 2) px (NaN: behind the camera or none), visible
    (N, K), keypoint names (K,), camera name per image (N,) ("" for texture-only), `meta` (recipe,
    seed, scene, timing)."""

    images: np.ndarray
    keypoints: np.ndarray
    visible: np.ndarray
    names: tuple[str, ...]
    cameras: np.ndarray
    meta: dict = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.images)

    def subset(self, index) -> "KeypointDataset":
        return KeypointDataset(self.images[index], self.keypoints[index], self.visible[index], self.names,
                               self.cameras[index], dict(self.meta))

    def select(self, names: Sequence[str]) -> "KeypointDataset":
        """The same images with only these keypoints (in this order)."""
        missing = [n for n in names if n not in self.names]
        if missing:
            raise ValueError(f"keypoints {missing} not in the data set (it has {list(self.names)})")
        idx = [self.names.index(n) for n in names]
        return KeypointDataset(self.images, self.keypoints[:, idx], self.visible[:, idx], tuple(names),
                               self.cameras, dict(self.meta))

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(path, images=self.images, keypoints=self.keypoints.astype(np.float32),
                            visible=self.visible, names=np.array(self.names), cameras=self.cameras.astype(str),
                            meta=np.array(json.dumps(self.meta)))
        return path

    @classmethod
    def load(cls, path: str | Path) -> "KeypointDataset":
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"data set {str(path)!r} not found (make one with "
                                    "`python -m uibvs_learned.training.data --n N --out FILE`)")
        try:
            with np.load(path, allow_pickle=False) as z:
                return cls(z["images"], z["keypoints"].astype(np.float64), z["visible"].astype(bool),
                           tuple(str(n) for n in z["names"]), z["cameras"], json.loads(str(z["meta"])))
        except (KeyError, ValueError, OSError) as exc:
            raise ValueError(f"{path}: not a keypoint data set ({type(exc).__name__}: {exc})") from None


def _chunk(args) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """Images of one chunk: one adapter (layout), `states` states; deterministic per (seed, index)."""
    scene, recipe, appearance, image_size, seed, index, n_images = args
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), int(index), 0x1EA2]))
    adapter = ADAPTERS[scene](recipe, rng, image_size)
    imgs, kps, vis, cams = [], [], [], []
    K = len(adapter.keypoints)
    try:
        while len(imgs) < n_images:
            if rng.random() < appearance.empty_image_prob:
                imgs.append(empty_image(rng, adapter.image_size, appearance))
                kps.append(np.full((K, 2), np.nan))
                vis.append(np.zeros(K, bool))
                cams.append("")
                continue
            for v in adapter.views(rng):
                if len(imgs) >= n_images:
                    break
                imgs.append(compose(v, rng, appearance))
                kps.append(v.keypoints)
                vis.append(v.visible)
                cams.append(v.camera)
    finally:
        adapter.close()
    return np.stack(imgs), np.stack(kps), np.stack(vis), cams


def _progress_line(label: str, done: int, total: int, t0: float) -> str:
    el = time.perf_counter() - t0
    rate = done / el if el > 0 else 0.0
    eta = (total - done) / rate if rate > 0 else float("nan")
    return f"\r{label}: {done}/{total} ({100 * done / max(total, 1):3.0f} %)  {rate:6.1f}/s  ETA {eta:5.0f} s"


def generate(n: int, seed: int = 0, scene: str = "dissector", recipe: str = "randomised",
             image_size=(320, 240), workers: int = 1, progress: bool = True,
             scene_recipe=None, appearance: AppearanceRecipe | None = None) -> KeypointDataset:
    """Render `n` randomised images. Chunks of `states_per_layout` states (one layout each) are
    seeded by (seed, chunk index), so the data does not depend on `workers`."""
    if scene not in ADAPTERS:
        raise ValueError(f"scene {scene!r}: known scenes are {', '.join(ADAPTERS)}")
    if scene_recipe is None or appearance is None:
        if recipe not in RECIPES[scene]:
            raise ValueError(f"recipe {recipe!r}: known recipes are {', '.join(RECIPES[scene])}")
        sr, ar = RECIPES[scene][recipe]
        scene_recipe = sr if scene_recipe is None else scene_recipe
        appearance = ar if appearance is None else appearance
    n = int(n)
    if n < 1:
        raise ValueError(f"n: expected at least 1 image, got {n}")
    per_chunk = scene_recipe.states_per_layout * 2
    jobs = [(scene, scene_recipe, appearance, tuple(image_size), seed, i, min(per_chunk, n - i * per_chunk))
            for i in range(math.ceil(n / per_chunk))]
    t0 = time.perf_counter()
    parts, done = [], 0
    if workers > 1:
        import multiprocessing as mp
        with mp.get_context("spawn").Pool(workers) as pool:
            for part in pool.imap(_chunk, jobs):
                parts.append(part)
                done += len(part[0])
                if progress:
                    print(_progress_line("render", done, n, t0), end="", file=sys.stderr, flush=True)
    else:
        for job in jobs:
            part = _chunk(job)
            parts.append(part)
            done += len(part[0])
            if progress:
                print(_progress_line("render", done, n, t0), end="", file=sys.stderr, flush=True)
    if progress:
        print(file=sys.stderr)
    seconds = time.perf_counter() - t0
    meta = {"format": FORMAT_VERSION, "scene": scene, "scene_file_sha256": _scene_digest(scene),
            "recipe_name": recipe, "seed": int(seed), "n": n,
            "image_size": list(image_size), "scene_recipe": _jsonable(asdict(scene_recipe)),
            "appearance": _jsonable(asdict(appearance)), "render_seconds": round(seconds, 1),
            "workers": int(workers)}
    adapter = ADAPTERS[scene]
    if getattr(adapter, "instances", None):
        meta["instances"] = {k: list(v) for k, v in adapter.instances.items()}
    if getattr(adapter, "axes", None):
        meta["axes"] = {k: list(v) for k, v in adapter.axes.items()}
    return KeypointDataset(np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
                           np.concatenate([p[2] for p in parts]), ADAPTERS[scene].keypoints,
                           np.array([c for p in parts for c in p[3]]), meta)


def _scene_digest(scene: str) -> str | None:
    """First 16 hex digits of the SHA-256 of the scene file the adapter renders (None if unknown)."""
    import hashlib
    if scene == "dissector":
        from uibvs_sim.worlds.dissector import DEFAULT_SCENE
        return hashlib.sha256(Path(DEFAULT_SCENE).read_bytes()).hexdigest()[:16]
    if scene == "screwcell":
        from uibvs_sim.worlds.screws import DEFAULT_SCENE as SCREWCELL_SCENE
        return hashlib.sha256(Path(SCREWCELL_SCENE).read_bytes()).hexdigest()[:16]
    return None


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    return x


def draw_keypoints(image: np.ndarray, keypoints: np.ndarray, visible: np.ndarray, names: Sequence[str],
                   scale: int = 2) -> np.ndarray:
    """An enlarged copy with each keypoint marked (circle: visible, cross: hidden), for previews."""
    out = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST).copy()
    colours = [(255, 0, 0), (0, 200, 255), (0, 255, 0), (255, 255, 0)]
    for i, (p, v) in enumerate(zip(keypoints, visible)):
        if not np.all(np.isfinite(p)):
            continue
        c = (int(round((p[0] + 0.5) * scale - 0.5)), int(round((p[1] + 0.5) * scale - 0.5)))
        col = colours[i % len(colours)]
        if v:
            cv2.circle(out, c, 4, col, 1)
        else:
            cv2.drawMarker(out, c, col, cv2.MARKER_TILTED_CROSS, 8, 1)
        cv2.putText(out, names[i][:6], (c[0] + 5, c[1] - 5), cv2.FONT_HERSHEY_PLAIN, 0.8, col, 1)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Render a domain-randomised keypoint data set (.npz).")
    ap.add_argument("--n", type=int, required=True, help="number of images")
    ap.add_argument("--out", required=True, help="output .npz file")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--scene", default="dissector", choices=sorted(ADAPTERS))
    ap.add_argument("--recipe", default="randomised", help="randomised (training) or nominal (as the rig renders)")
    ap.add_argument("--size", default="320x240", help="image WIDTHxHEIGHT")
    ap.add_argument("--workers", type=int, default=1, help="render processes")
    ap.add_argument("--preview", default=None, help="also write the first 16 images with labels here (PNG)")
    args = ap.parse_args(argv)
    try:
        size = tuple(int(v) for v in args.size.lower().split("x"))
        assert len(size) == 2 and min(size) > 0
    except (ValueError, AssertionError):
        ap.error(f"--size: expected WIDTHxHEIGHT, got {args.size!r}")
    try:
        ds = generate(args.n, args.seed, args.scene, args.recipe, size, args.workers)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    path = ds.save(args.out)
    vis = ds.visible.mean(axis=0)
    print(f"wrote {len(ds)} images {size[0]}x{size[1]} to {path} ({path.stat().st_size / 1e6:.1f} MB, "
          f"{ds.meta['render_seconds']:.0f} s); visible: "
          + ", ".join(f"{n} {100 * v:.0f} %" for n, v in zip(ds.names, vis)))
    if args.preview:
        d = Path(args.preview)
        d.mkdir(parents=True, exist_ok=True)
        for i in range(min(16, len(ds))):
            img = draw_keypoints(ds.images[i], ds.keypoints[i], ds.visible[i], ds.names)
            cv2.imwrite(str(d / f"{i:03d}_{ds.cameras[i] or 'empty'}.png"), img[..., ::-1])
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())


__all__ = ["KeypointDataset", "generate", "RawView", "SceneAdapter", "DissectorAdapter", "DissectorRecipe",
           "ScrewcellAdapter", "ScrewcellRecipe", "SCREWCELL_KEYPOINTS", "SCREWCELL_INSTANCES", "SCREWCELL_AXES",
           "AppearanceRecipe", "compose", "random_texture", "occluded", "DISSECTOR_KEYPOINTS", "ADAPTERS",
           "RECIPES", "draw_keypoints", "split_keys"]
