"""Keypoint data sets rendered from the simulated scenes with domain randomisation: the scenes'
adapters and recipes by name, `generate` (chunks of states, optionally in worker processes), the
`KeypointDataset` file, and the command line that writes one.

    python -m uibvs_learned.training.data --n 6000 --out runs/learned/train.npz [--seed 0] [--workers 2]
                                 [--scene dissector|screwcell] [--size 320x240]
                                 [--recipe randomised|nominal] [--preview DIR]

What is randomised and why, and how the labels and their visibility are made: docs/learned.md.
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

from .appearance import AppearanceRecipe, RawView, compose, empty_image
from .dissector_scenes import DissectorAdapter, DissectorRecipe
from .screwcell_scenes import ScrewcellAdapter, ScrewcellRecipe


FORMAT_VERSION = 1


class SceneAdapter(Protocol):
    """Makes randomised states of one rendered scene (one instance per chunk of states)."""

    keypoints: tuple[str, ...]
    cameras: tuple[str, ...]
    image_size: tuple[int, int]

    def views(self, rng: np.random.Generator) -> list[RawView]:
        """One random state in every camera."""

    def close(self) -> None: ...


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


__all__ = ["KeypointDataset", "generate", "SceneAdapter", "ADAPTERS", "RECIPES", "draw_keypoints"]
