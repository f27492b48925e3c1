"""Detector plugins backed by learned models: `learned_keypoint` (this package's coarse-to-fine
keypoint CNN) and `yolo_box_centre` (the centre of a box from user-supplied YOLOv5/ultralytics
weights, as in the paper's §ML).

Neither imports torch (or ultralytics/yolov5) when the registry loads this module; the model is
loaded when a rig builds the detector, so a missing or corrupt weight file is reported then, as
a rig error naming the file.

`learned_keypoint` detectors that use the same weight file share one loaded model and a small
cache of results per image, so a rig whose `forceps_tip` and `blade_centre` roles both use the
shipped model runs it once per frame; `detect_batch` runs both cameras' frames in one batch.

Windowed keypoints (the screw cell model `screwcell_keypoints`: `screw_head`, `screw_shank`; see
`uibvs_learned.model`) name no single point of the image — there are three screws — so a detector
of one says which screw it means as the OpenCV screw detectors do (plugins/detectors/screw.py):
`near`, per camera, the approximate image position of the screw's head as fractions of the image
width and height. The model reads head and shank in a window centred there, for the screw whose
head is nearest; the head must come out within `max_offset_frac` of the image diagonal of `near`
(default: the reach the model was trained for plus 25 %, as a fraction of its work size's diagonal:
~9 % for a 320x240 model, ~6 % for a 640x480 one, whose 96 px window covers half as much of the
scene), else "not found". `screwN_head` and `screwN_axis` detectors with the same `near` share one
window per frame.

`learned_axis` reports two keypoints as an image axis — points [from, to], angle atan2(dv, du)
from `from_keypoint` to `to_keypoint` (default screw_shank → screw_head: the convention of
`screw_axis` in plugins/detectors/screw.py and of `projected_axis` from screwN_shank to screwN_head),
confidence the lower of the two; not found when either is.
"""
from __future__ import annotations

import hashlib
import os
import threading
from collections import OrderedDict
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from . import DEFAULT_WEIGHTS, resolve_weights

SCREWCELL_WEIGHTS = "screwcell_keypoints"     # the shipped EXP-2 model (tool_tip, screw_head, screw_shank)
_MAX_OFFSET_SLACK = 1.25                      # default max_offset_frac = trained reach x this


def _image_key(image: np.ndarray) -> bytes:
    h = hashlib.blake2b(np.ascontiguousarray(image).data, digest_size=16)
    h.update(repr(image.shape).encode())
    return h.digest()


class _SharedModel:
    """One loaded `KeypointModel` and its latest results (image digest → points, confidences)."""

    _cache: dict[tuple, "_SharedModel"] = {}
    _lock = threading.Lock()

    def __init__(self, model):
        self.model = model
        self.results: OrderedDict[bytes, tuple[np.ndarray, np.ndarray]] = OrderedDict()
        self.keep = 16            # latest images' results kept (a few frames of every camera)
        self.windows: OrderedDict[bytes, tuple[np.ndarray, np.ndarray]] = OrderedDict()
        self.keep_windows = 48    # a few frames' windows of every camera and screw
        self.lock = threading.Lock()

    @classmethod
    def get(cls, weights: str, device: str, threads: int | None, runtime: str = "onnxruntime") -> "_SharedModel":
        from .model import load_weights
        import torch

        if threads is not None:
            torch.set_num_threads(int(threads))
        if runtime == "onnxruntime" and device != "cpu":
            raise ValueError(f"runtime: onnxruntime runs the model on the CPU; for device {device!r} set runtime: torch")
        path = resolve_weights(weights)
        try:
            stat = path.stat()
            key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size, device, runtime, threads)
        except OSError:
            key = (str(path), None, None, device, runtime, threads)
        with cls._lock:
            hit = cls._cache.get(key)
            if hit is None:
                try:
                    dev = torch.device(device)
                except (RuntimeError, TypeError) as exc:
                    raise ValueError(f"device: {device!r} is not a torch device ({exc})") from None
                if dev.type == "cuda" and not torch.cuda.is_available():
                    raise ValueError(f"device: {device!r} requested but CUDA is not available to torch "
                                     f"{torch.__version__} on this machine; use cpu")
                model = load_weights(weights, device)
                if runtime == "onnxruntime":
                    from .runtime import onnx_stages
                    model.stages = onnx_stages(model, path, threads)
                hit = cls._cache[key] = cls(model)
            return hit

    def run(self, images: list[np.ndarray], refine_passes: int | None, views: int = 1):
        """(points (B, K, 2), confidences (B, K)) for these images, cached by content."""
        tag = bytes([refine_passes if refine_passes is not None else 255, views])
        keys = [_image_key(img) + tag for img in images]
        with self.lock:
            out = {k: self.results[k] for k in keys if k in self.results}
            todo = [i for i, k in enumerate(keys) if k not in out]
            if todo:
                res = self.model.detect([images[i] for i in todo], refine_passes=refine_passes, views=views)
                for j, i in enumerate(todo):
                    out[keys[i]] = self.results[keys[i]] = (res.points[j], res.confidence[j])
                while len(self.results) > self.keep:
                    self.results.popitem(last=False)
            return [out[k] for k in keys]

    def run_windows(self, images: list[np.ndarray], centres: list[np.ndarray], passes: int | None,
                    views: int = 1):
        """(windowed points (Kw, 2), confidences (Kw,)) per image for a window at each centre
        (original px), cached by image content and centre."""
        tag = bytes([passes if passes is not None else 255, views, 0x57])
        keys = [_image_key(img) + np.round(np.asarray(c, float), 3).tobytes() + tag for img, c in zip(images, centres)]
        with self.lock:
            out = {k: self.windows[k] for k in keys if k in self.windows}
            todo = [i for i, k in enumerate(keys) if k not in out]
            if todo:
                res = self.model.detect_windows([images[i] for i in todo], np.arange(len(todo)),
                                                np.array([centres[i] for i in todo], float), passes=passes,
                                                views=views)
                for j, i in enumerate(todo):
                    out[keys[i]] = self.windows[keys[i]] = (res.points[j], res.confidence[j])
                while len(self.windows) > self.keep_windows:
                    self.windows.popitem(last=False)
            return [out[k] for k in keys]


def _image_problem(name: str, f: Frame) -> str | None:
    img = f.image
    if img is None:
        return f"{name}: frame from {f.camera!r} has no image"
    if not (isinstance(img, np.ndarray) and img.ndim == 3 and img.shape[2] >= 3 and img.dtype == np.uint8):
        shape = getattr(img, "shape", None)
        return f"{name}: expected an RGB uint8 image, got {getattr(img, 'dtype', type(img).__name__)} {shape}"
    return None


def _resolve_keypoint(model, requested: str | None, role: str | None, weights: str, param: str = "keypoint") -> str:
    """The model keypoint a detector reports: `requested`, else the rig role's name, or the windowed
    keypoint whose instances include the role's name (role screw2_head -> screw_head)."""
    names = model.keypoints
    if requested is not None:
        if requested not in names:
            raise ValueError(f"{param}: {requested!r} is not a keypoint of {weights!r} (it has {', '.join(names)})")
        return requested
    if role is None:
        if len(names) != 1:
            raise ValueError(f"{param}: not given and no rig role to default to; the model has {', '.join(names)}")
        return names[0]
    if role in names:
        return role
    instances = ((model.meta or {}).get("data") or {}).get("instances") or {}
    for k, members in instances.items():
        if role in members and k in names:
            return k
    raise ValueError(f"{param} (defaulted to the role name {role!r}): {role!r} is not a keypoint of {weights!r} "
                     f"(it has {', '.join(names)})")


class _Window:
    """Which instance a detector of windowed keypoints means: `near` per camera, checked at build."""

    def __init__(self, model, near: dict, max_offset_frac: float | None, keypoints: list[str], name: str):
        win = model.config.windowed
        inside = [k for k in keypoints if k in win]
        self.name = name
        self.active = bool(inside)
        if inside and len(inside) != len(keypoints):
            raise ValueError(f"{', '.join(keypoints)}: cannot mix windowed ({', '.join(inside)}) and whole-image "
                             "keypoints in one detector")
        if self.active and not near:
            raise ValueError(f"{inside[0]} is found in a window around the object's approximate image position (one "
                             f"of several in view): give `near` per camera, e.g. {{overhead: [0.5, 0.54], side: "
                             f"[0.32, 0.69]}} (fractions of the image width and height of its {win[0]})")
        if near and not self.active:
            raise ValueError(f"near: only for windowed keypoints ({', '.join(win) or 'this model has none'}); "
                             f"{', '.join(keypoints)} is found in the whole image")
        for cam, (fu, fv) in near.items():
            if not (0.0 <= fu <= 1.0 and 0.0 <= fv <= 1.0):
                raise ValueError(f"near.{cam}: expected fractions of the image size in 0..1, got [{fu}, {fv}]")
        self.near = {k: (float(v[0]), float(v[1])) for k, v in near.items()}
        if max_offset_frac is None and self.active:
            max_offset_frac = (_MAX_OFFSET_SLACK * model.config.window_radius_px
                               / float(np.hypot(*model.config.work_size)))
        self.max_offset_frac = max_offset_frac
        self.index = [win.index(k) for k in keypoints] if self.active else []
        self.anchor = win[0] if win else None

    def centre(self, f: Frame) -> np.ndarray | str:
        cam = str(getattr(f, "camera", ""))
        if cam not in self.near:
            return f"{self.name}: no `near` position for camera {cam!r} (have: {', '.join(self.near) or 'none'})"
        h, w = f.image.shape[:2]
        fu, fv = self.near[cam]
        return np.array([fu * (w - 1), fv * (h - 1)])

    def run(self, shared, frames: list[Frame], passes: int | None, thr: float, views: int = 1):
        """Per frame: (points (Kw, 2), conf (Kw,)) of this window, or a not-found reason."""
        out: list = [None] * len(frames)
        imgs, cents, where = [], [], []
        for i, f in enumerate(frames):
            bad = _image_problem(self.name, f)
            c = bad if bad else self.centre(f)
            if isinstance(c, str):
                out[i] = c
            else:
                imgs.append(f.image)
                cents.append(c)
                where.append(i)
        for i, c, (pts, conf) in zip(where, cents, shared.run_windows(imgs, cents, passes, views) if imgs else []):
            f = frames[i]
            h, w = f.image.shape[:2]
            lim = self.max_offset_frac * float(np.hypot(w, h))
            off = float(np.linalg.norm(pts[0] - c))
            if conf[0] >= thr and off > lim:
                cam = str(f.camera)
                fu, fv = self.near[cam]
                out[i] = (f"{self.name}: the {self.anchor} found is {off:.0f} px from near.{cam} = [{fu:g}, {fv:g}] "
                          f"(max_offset_frac {self.max_offset_frac:.3g} = {lim:.0f} px): another one, or `near` is off")
            else:
                out[i] = (pts, conf)
        return out


class _ModelParams(BaseModel):
    """Parameters every learned detector has: where the model runs and, for windowed keypoints
    (screw_head, screw_shank of screwcell_keypoints), which screw is meant."""
    model_config = ConfigDict(extra="forbid")

    runtime: Literal["onnxruntime", "torch"] = Field(
        "onnxruntime", description="what runs the networks: onnxruntime (CPU; ~2x faster on these small nets, the "
                                   "same points within 0.05 px) or torch (any device)")
    device: str = Field("cpu", description="torch device the model runs on (cpu; cuda:0 where available with "
                                           "runtime: torch)")
    threads: int | None = Field(1, ge=1, description="torch CPU threads (process-wide); the model is small, and "
                                                     "two threads on a busy 2-core machine are several times "
                                                     "slower than one; None = torch's default")
    refine_passes: int | None = Field(None, ge=0, le=4, description="whole-image keypoints: fine-crop passes "
                                                                    "after the coarse stage; None = the model's (2)")
    tracked_passes: int = Field(1, ge=1, le=4, description="whole-image keypoints tracked in a window around the "
                                                           "last frame's point: fine-crop passes from there (the "
                                                           "coarse stage is skipped)")
    near: dict[str, tuple[float, float]] = Field(
        default_factory=dict, description="windowed keypoints only: per camera name, the approximate image "
                                          "position of this screw's head as [fraction of the width, fraction of "
                                          "the height]; the screw whose head is nearest to it is reported")
    max_offset_frac: float | None = Field(None, gt=0.0, le=1.5, description="with `near`: the head found must be "
                                          "within this fraction of the image diagonal of it; None = the reach the "
                                          "model was trained for plus 25 % (~0.09 at 320x240, ~0.056 for the 640x480 "
                                          "screw-cell model)")
    window_passes: int | None = Field(None, ge=1, le=6, description="windowed keypoints: crops re-centred on the "
                                                                    "head found; None = the model's (3)")
    views: int = Field(1, ge=1, le=9, description="fine-stage views averaged (median) in the last pass: crops "
                                                  "shifted by 2-3 px and mirrored; more views, less frame-to-frame "
                                                  "jitter for a servo, at this many times the fine-net cost")


class _ModelDetector:
    """What the learned detectors share: one model per weight file, frames detected in batches."""

    @property
    def model(self):
        return self._shared.model

    def detect(self, frame: Frame) -> Detection:
        return self.detect_batch([frame])[0]


class LearnedKeypoint(_ModelDetector):
    """Learned keypoint (coarse-to-fine heatmap CNN on onnxruntime or torch): sub-pixel point with confidence; not found below the threshold."""

    class Params(_ModelParams):
        weights: str = Field(DEFAULT_WEIGHTS, description="weight file: a path, or the name of a file shipped in "
                                                          "uibvs_learned/weights (default: the EXP-1 dissector model "
                                                          "with forceps_tip and blade_centre)")
        keypoint: str | None = Field(None, description="which of the model's keypoints to report; None = the rig "
                                                       "role's name (e.g. forceps_tip)")
        confidence_threshold: float = Field(0.5, ge=0.0, le=1.0, description="confidence (min of the coarse and "
                                            "fine stages' presence probability) below this = not found")

    name = "learned_keypoint"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        role = (context.role if context is not None else None)
        self._shared = _SharedModel.get(p.weights, p.device, p.threads, p.runtime)
        model = self._shared.model
        self.keypoint = _resolve_keypoint(model, p.keypoint, role, p.weights)
        self._k = model.keypoints.index(self.keypoint)
        self._window = _Window(model, p.near, p.max_offset_frac, [self.keypoint], self.name)

    def detect_batch(self, frames: list[Frame]) -> list[Detection]:
        """All frames (e.g. both cameras') through the model in one batch. A whole-image keypoint
        reports as its support the box a fine crop centred on it covers, so a run tracks it: on
        the crop of the next frame around that box (`Frame.crop`) the fine stage alone reads it,
        from the crop's centre, in `tracked_passes` passes."""
        thr = self.params.confidence_threshold
        out: list = [None] * len(frames)
        full = [i for i, f in enumerate(frames) if self._window.active or f.full_size is None]
        crops = [i for i in range(len(frames)) if i not in full]
        if full:
            for i, r in zip(full, _keypoint_results(self, [frames[i] for i in full], [self._k])):
                out[i] = r
        if crops:
            for i, r in zip(crops, self._tracked([frames[i] for i in crops])):
                out[i] = r
        track = not self._window.active          # a screw's keypoints are found from `near`, never tracked
        return [r if isinstance(r, Detection) else
                _point_detection(self.name, self.keypoint, r[0], r[1], f, thr, self._support_px(f) if track else 0.0)
                for r, f in zip(out, frames)]

    def _support_px(self, f: Frame) -> float:
        """Side of the fine crop in this frame's px (96 work px at the frame's scale)."""
        from .model import CROP_SIZE
        full_w = (f.full_size or (f.image.shape[1], f.image.shape[0]))[0]
        return CROP_SIZE * full_w / self._shared.model.config.work_size[0]

    def _tracked(self, frames: list[Frame]) -> list:
        """Per crop frame: (points (1, 2), confidences (1,)) read by the fine stage from its centre."""
        out: list = [None] * len(frames)
        ok = []
        for i, f in enumerate(frames):
            bad = _image_problem(self.name, f)
            if bad:
                out[i] = Detection.not_found(bad)
            else:
                ok.append(i)
        if ok:
            model = self._shared.model
            W, H = model.config.work_size
            scales = np.array([[frames[i].full_size[0] / W, frames[i].full_size[1] / H] for i in ok])
            centres = np.array([[(frames[i].image.shape[1] - 1) / 2, (frames[i].image.shape[0] - 1) / 2] for i in ok])
            with self._shared.lock:
                pts, conf = model.detect_at([frames[i].image for i in ok], centres, scales, self._k,
                                            self.params.tracked_passes, self.params.views)
            for j, i in enumerate(ok):
                out[i] = (pts[j][None], conf[j][None])
        return out


def _keypoint_results(det, frames: list[Frame], k: list[int]) -> list:
    """Per frame: (points (len(k), 2), confidences) of model keypoints `k` or a not-found Detection;
    windowed keypoints through `det._window`, the others through the whole-image model."""
    if det._window.active:
        res = det._window.run(det._shared, frames, det.params.window_passes, det.params.confidence_threshold,
                              det.params.views)
        ix = det._window.index
        return [Detection.not_found(r) if isinstance(r, str) else (r[0][ix], r[1][ix]) for r in res]
    out: list = [None] * len(frames)
    images, where = [], []
    for i, f in enumerate(frames):
        bad = _image_problem(det.name, f)
        if bad:
            out[i] = Detection.not_found(bad)
        else:
            images.append(f.image)
            where.append(i)
    if images:
        for i, (pts, conf) in zip(where, det._shared.run(images, det.params.refine_passes, det.params.views)):
            out[i] = (pts[k], conf[k])
    return out


def _point_detection(name: str, keypoint: str, pts, conf, frame: Frame, thr: float,
                     support_px: float = 0.0) -> Detection:
    """The detection of one keypoint; with `support_px`, its support is the square of that side
    centred on it, clipped to the image."""
    c = float(conf[0])
    u, v = pts[0]
    h, w = frame.image.shape[:2]
    if c < thr:
        return Detection.not_found(f"{name}: {keypoint} confidence {c:.2f} < {thr:g}")
    if not (np.isfinite(u) and np.isfinite(v) and -0.5 <= u <= w - 0.5 and -0.5 <= v <= h - 0.5):
        return Detection.not_found(f"{name}: {keypoint} predicted outside the image ({u:.1f}, {v:.1f})")
    support = None
    if support_px > 0:
        r = support_px / 2
        support = (max(int(np.floor(u - r)), 0), max(int(np.floor(v - r)), 0),
                   min(int(np.ceil(u + r)) + 1, w), min(int(np.ceil(v + r)) + 1, h))
    return Detection(True, np.array([[u, v]], dtype=float), confidence=c, support=support)


class LearnedAxis(_ModelDetector):
    """Learned image axis (keypoint CNN on onnxruntime or torch): [from, to] points of two learned keypoints, angle from -> to (default the screw shank -> head)."""

    class Params(_ModelParams):
        weights: str = Field(SCREWCELL_WEIGHTS, description="weight file: a path, or the name of a file shipped in "
                                                            "uibvs_learned/weights (default: the EXP-2 screw-cell "
                                                            "model)")
        from_keypoint: str = Field("screw_shank", description="keypoint of points[0] (the axis starts here)")
        to_keypoint: str = Field("screw_head", description="keypoint of points[1]; angle = atan2(dv, du) from "
                                                           "points[0] to points[1]")
        confidence_threshold: float = Field(0.5, ge=0.0, le=1.0, description="either keypoint's confidence below "
                                                                              "this = not found")
        min_length_px: float = Field(1.0, ge=0.0, description="points closer than this (px) = not found (no "
                                                              "direction)")

    name = "learned_axis"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        self._shared = _SharedModel.get(p.weights, p.device, p.threads, p.runtime)
        model = self._shared.model
        self.keypoints = [_resolve_keypoint(model, p.from_keypoint, None, p.weights, "from_keypoint"),
                          _resolve_keypoint(model, p.to_keypoint, None, p.weights, "to_keypoint")]
        if self.keypoints[0] == self.keypoints[1]:
            raise ValueError(f"from_keypoint and to_keypoint are both {self.keypoints[0]!r}")
        self._k = [model.keypoints.index(k) for k in self.keypoints]
        self._window = _Window(model, p.near, p.max_offset_frac, self.keypoints, self.name)

    def detect_batch(self, frames: list[Frame]) -> list[Detection]:
        """All frames (e.g. both cameras') through the model in one batch."""
        thr = self.params.confidence_threshold
        out = []
        for r, f in zip(_keypoint_results(self, frames, self._k), frames):
            if isinstance(r, Detection):
                out.append(r)
                continue
            pts, conf = r
            low = int(np.argmin(conf))
            h, w = f.image.shape[:2]
            if conf[low] < thr:
                out.append(Detection.not_found(f"{self.name}: {self.keypoints[low]} confidence {conf[low]:.2f} < {thr:g}"))
            elif not (np.all(np.isfinite(pts)) and np.all(pts >= -0.5) and np.all(pts[:, 0] <= w - 0.5)
                      and np.all(pts[:, 1] <= h - 0.5)):
                out.append(Detection.not_found(f"{self.name}: a point predicted outside the image "
                                               f"({np.round(pts, 1).tolist()})"))
            else:
                d = pts[1] - pts[0]
                if float(np.hypot(*d)) < self.params.min_length_px:
                    out.append(Detection.not_found(f"{self.name}: {self.keypoints[0]} and {self.keypoints[1]} "
                                                   f"{np.hypot(*d):.2f} px apart (< min_length_px)"))
                else:
                    out.append(Detection(True, np.array(pts, float), angle=float(np.arctan2(d[1], d[0])),
                                         confidence=float(conf[low])))
        return out


# -- YOLO boxes ---------------------------------------------------------------------------------------
class _UltralyticsBackend:
    def __init__(self, path: Path, device: str, image_size: int):
        os.environ.setdefault("YOLO_OFFLINE", "1")       # ultralytics: no update checks, no auto-install
        from ultralytics import YOLO
        self.model = YOLO(str(path))
        self.device, self.image_size = device, image_size
        self.names = dict(getattr(self.model, "names", {}) or {})

    def boxes(self, images_rgb: list[np.ndarray], conf: float) -> list[np.ndarray]:
        """(N, 6) arrays x1, y1, x2, y2, confidence, class per image (pixel-edge coordinates)."""
        bgr = [np.ascontiguousarray(img[..., 2::-1]) for img in images_rgb]   # ultralytics reads arrays as BGR
        results = self.model.predict(bgr, conf=conf, device=self.device, imgsz=self.image_size, verbose=False)
        out = []
        for r in results:
            b = r.boxes
            xyxy = np.asarray(b.xyxy.cpu() if hasattr(b.xyxy, "cpu") else b.xyxy, float).reshape(-1, 4)
            cf = np.asarray(b.conf.cpu() if hasattr(b.conf, "cpu") else b.conf, float).reshape(-1, 1)
            cl = np.asarray(b.cls.cpu() if hasattr(b.cls, "cpu") else b.cls, float).reshape(-1, 1)
            out.append(np.hstack([xyxy, cf, cl]))
        return out


class _Yolov5Backend:
    def __init__(self, path: Path, device: str, image_size: int):
        import yolov5                                   # the `yolov5` pip package (not torch.hub: that fetches)
        self.model = yolov5.load(str(path), device=device)
        self.image_size = image_size
        names = getattr(self.model, "names", {}) or {}
        self.names = dict(enumerate(names)) if isinstance(names, (list, tuple)) else dict(names)

    def boxes(self, images_rgb: list[np.ndarray], conf: float) -> list[np.ndarray]:
        self.model.conf = conf
        res = self.model([np.ascontiguousarray(img[..., :3]) for img in images_rgb], size=self.image_size)
        return [np.asarray(x.cpu() if hasattr(x, "cpu") else x, float).reshape(-1, 6) for x in res.xyxy]


_BACKENDS = {"ultralytics": ("ultralytics", _UltralyticsBackend), "yolov5": ("yolov5", _Yolov5Backend)}


class YoloBoxCentre:
    """Centre of the most confident box of one class from user-supplied YOLOv5/ultralytics weights (optional dependency; never downloads)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        weights: str = Field(..., description="YOLO weight file on disk (.pt); nothing is ever downloaded")
        class_name: str | None = Field(None, description="class to report (a name in the model's names)")
        class_id: int | None = Field(None, ge=0, description="class to report by index (if class_name is None); "
                                                             "neither = the best box of any class")
        confidence_threshold: float = Field(0.25, ge=0.0, le=1.0, description="boxes below this confidence are "
                                                                              "ignored; none left = not found")
        backend: Literal["auto", "ultralytics", "yolov5"] = Field(
            "auto", description="ultralytics (`pip install ultralytics`) or yolov5 (`pip install yolov5`); auto = "
                                "whichever is installed, ultralytics first")
        image_size: int = Field(640, ge=32, description="inference size (px, long side)")
        device: str = Field("cpu", description="torch device")

    name = "yolo_box_centre"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        path = Path(p.weights).expanduser()
        if not path.is_file():
            raise FileNotFoundError(f"weights: no file {str(path)!r} (yolo_box_centre uses weights on disk only "
                                    "and never downloads them)")
        import importlib.util
        order = ["ultralytics", "yolov5"] if p.backend == "auto" else [p.backend]
        chosen = next((b for b in order if importlib.util.find_spec(_BACKENDS[b][0]) is not None), None)
        if chosen is None:
            wanted = " or ".join(f"`pip install {_BACKENDS[b][0]}`" for b in order)
            raise ImportError(f"yolo_box_centre needs the optional {' or '.join(order)} package ({wanted}); "
                              "it is not installed")
        self.backend_name = chosen
        self.backend = _BACKENDS[chosen][1](path, p.device, p.image_size)
        self.class_id = p.class_id
        if p.class_name is not None:
            ids = [i for i, n in self.backend.names.items() if n == p.class_name]
            if not ids:
                raise ValueError(f"class_name: {p.class_name!r} is not a class of {path.name} (it has "
                                 f"{', '.join(map(str, self.backend.names.values())) or 'no names'})")
            self.class_id = int(ids[0])

    def detect(self, frame: Frame) -> Detection:
        return self.detect_batch([frame])[0]

    def detect_batch(self, frames: list[Frame]) -> list[Detection]:
        out: list[Detection | None] = [None] * len(frames)
        imgs, where = [], []
        for i, f in enumerate(frames):
            if f.image is None:
                out[i] = Detection.not_found(f"{self.name}: frame from {f.camera!r} has no image")
            else:
                imgs.append(np.asarray(f.image))
                where.append(i)
        if imgs:
            for i, boxes in zip(where, self.backend.boxes(imgs, self.params.confidence_threshold)):
                out[i] = self.best(boxes)
        return out  # type: ignore[return-value]

    def best(self, boxes: np.ndarray) -> Detection:
        """The most confident box of the class (N, 6: x1, y1, x2, y2, conf, cls) as a point detection.

        YOLO boxes are in pixel-edge coordinates (the image spans 0..W); uibvs puts pixel centres
        at integers, so the centre is the box middle minus half a pixel.
        """
        b = np.asarray(boxes, float).reshape(-1, 6)
        b = b[b[:, 4] >= self.params.confidence_threshold]
        if self.class_id is not None:
            b = b[np.rint(b[:, 5]).astype(int) == self.class_id]
        if not len(b):
            what = f"class {self.class_id}" if self.class_id is not None else "any class"
            return Detection.not_found(f"{self.name}: no box of {what} with confidence ≥ "
                                       f"{self.params.confidence_threshold:g}")
        x1, y1, x2, y2, c, _ = b[int(np.argmax(b[:, 4]))]
        return Detection(True, np.array([[0.5 * (x1 + x2) - 0.5, 0.5 * (y1 + y2) - 0.5]]), confidence=float(c))


__all__ = ["LearnedKeypoint", "LearnedAxis", "YoloBoxCentre"]
