"""Detector plugins backed by learned models: `learned_keypoint` (this package's coarse-to-fine
keypoint CNN) and `yolo_box_centre` (the centre of a box from user-supplied YOLOv5/ultralytics
weights, as in the paper's §ML).

Neither imports torch (or ultralytics/yolov5) when the registry loads this module; the model is
loaded when a rig builds the detector, so a missing or corrupt weight file is reported then, as
a rig error naming the file.

`learned_keypoint` detectors that use the same weight file share one loaded model and a small
cache of results per image, so a rig whose `forceps_tip` and `blade_centre` roles both use the
shipped model runs it once per frame; `detect_batch` runs both cameras' frames in one batch.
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

from uibvs_bt.interfaces import Detection, Frame, RigContext

from . import DEFAULT_WEIGHTS, resolve_weights


def _params(cls, params):
    if isinstance(params, cls.Params):
        return params
    return cls.Params.model_validate({} if params is None else params)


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
        self.lock = threading.Lock()

    @classmethod
    def get(cls, weights: str, device: str, threads: int | None) -> "_SharedModel":
        from .model import load_weights
        import torch

        if threads is not None:
            torch.set_num_threads(int(threads))
        path = resolve_weights(weights)
        try:
            stat = path.stat()
            key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size, device)
        except OSError:
            key = (str(path), None, None, device)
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
                hit = cls._cache[key] = cls(load_weights(weights, device))
            return hit

    def run(self, images: list[np.ndarray], refine_passes: int | None):
        """(points (B, K, 2), confidences (B, K)) for these images, cached by content."""
        keys = [_image_key(img) + bytes([refine_passes if refine_passes is not None else 255]) for img in images]
        with self.lock:
            out = {k: self.results[k] for k in keys if k in self.results}
            todo = [i for i, k in enumerate(keys) if k not in out]
            if todo:
                res = self.model.detect([images[i] for i in todo], refine_passes=refine_passes)
                for j, i in enumerate(todo):
                    out[keys[i]] = self.results[keys[i]] = (res.points[j], res.confidence[j])
                while len(self.results) > self.keep:
                    self.results.popitem(last=False)
            return [out[k] for k in keys]


class LearnedKeypoint:
    """Learned keypoint (coarse-to-fine heatmap CNN, torch): sub-pixel point with confidence; not found below the threshold."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        weights: str = Field(DEFAULT_WEIGHTS, description="weight file: a path, or the name of a file shipped in "
                                                          "uibvs_learned/weights (default: the EXP-1 dissector model "
                                                          "with forceps_tip and blade_centre)")
        keypoint: str | None = Field(None, description="which of the model's keypoints to report; None = the rig "
                                                       "role's name (e.g. forceps_tip)")
        confidence_threshold: float = Field(0.5, ge=0.0, le=1.0, description="confidence (min of the coarse and "
                                            "fine stages' presence probability) below this = not found")
        device: str = Field("cpu", description="torch device the model runs on (cpu; cuda:0 where available)")
        refine_passes: int | None = Field(None, ge=0, le=4, description="fine-crop passes after the coarse stage; "
                                                                        "None = the model's default (2)")
        threads: int | None = Field(1, ge=1, description="torch CPU threads (process-wide); the model is small, and "
                                                         "two threads on a busy 2-core machine are several times "
                                                         "slower than one; None = torch's default")

    name = "learned_keypoint"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = _params(type(self), params)
        role = (context.shared.get("role") if context is not None else None)
        self._shared = _SharedModel.get(p.weights, p.device, p.threads)
        names = self._shared.model.keypoints
        kp = p.keypoint or role
        if kp is None:
            if len(names) != 1:
                raise ValueError(f"keypoint: not given and no rig role to default to; the model has "
                                 f"{', '.join(names)}")
            kp = names[0]
        if kp not in names:
            src = "keypoint" if p.keypoint else f"keypoint (defaulted to the role name {kp!r})"
            raise ValueError(f"{src}: {kp!r} is not a keypoint of {p.weights!r} (it has {', '.join(names)})")
        self.keypoint = kp
        self._k = names.index(kp)

    @property
    def model(self):
        return self._shared.model

    def detect(self, frame: Frame) -> Detection:
        return self.detect_batch([frame])[0]

    def detect_batch(self, frames: list[Frame]) -> list[Detection]:
        """All frames (e.g. both cameras') through the model in one batch."""
        out: list[Detection | None] = [None] * len(frames)
        images, where = [], []
        for i, f in enumerate(frames):
            img = f.image
            if img is None:
                out[i] = Detection.not_found(f"{self.name}: frame from {f.camera!r} has no image")
            elif not (isinstance(img, np.ndarray) and img.ndim == 3 and img.shape[2] >= 3 and img.dtype == np.uint8):
                shape = getattr(img, "shape", None)
                out[i] = Detection.not_found(f"{self.name}: expected an RGB uint8 image, got "
                                             f"{getattr(img, 'dtype', type(img).__name__)} {shape}")
            else:
                images.append(img)
                where.append(i)
        if images:
            thr = self.params.confidence_threshold
            for i, img, (pts, conf) in zip(where, images, self._shared.run(images, self.params.refine_passes)):
                c = float(conf[self._k])
                u, v = pts[self._k]
                h, w = img.shape[:2]
                if c < thr:
                    out[i] = Detection.not_found(f"{self.name}: {self.keypoint} confidence {c:.2f} < {thr:g}")
                elif not (np.isfinite(u) and np.isfinite(v) and -0.5 <= u <= w - 0.5 and -0.5 <= v <= h - 0.5):
                    out[i] = Detection.not_found(f"{self.name}: {self.keypoint} predicted outside the image "
                                                 f"({u:.1f}, {v:.1f})")
                else:
                    out[i] = Detection(True, np.array([[u, v]], dtype=float), confidence=c)
        return out  # type: ignore[return-value]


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
        p = self.params = _params(type(self), params)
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


__all__ = ["LearnedKeypoint", "YoloBoxCentre"]
