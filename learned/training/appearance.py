"""What a render becomes a training image by, whatever the scene: the key colours a scene renders its
empty background and support surface in (`split_keys` finds them again), generated textures that
replace them, and the camera effects (colour, blur, noise). Every scene adapter delivers `RawView`s;
`compose` turns each into the final image. Why each effect is there: docs/learned.md.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np


KEY_BACKGROUND = (255, 0, 255)     # empty background: no shaded body colour can be exactly this
KEY_SURFACE = (0, 128, 0)          # support surface: pure green, up to 2x brightness representable
_KEY_SURFACE_LEVEL = float(KEY_SURFACE[1])
MIN_BODY_CHANNEL = 25              # body colours keep every channel >= this (never mistaken for a key)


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


__all__ = ["KEY_BACKGROUND", "KEY_SURFACE", "MIN_BODY_CHANNEL", "random_texture", "RawView", "split_keys",
           "AppearanceRecipe", "compose", "camera_effects", "empty_image"]
