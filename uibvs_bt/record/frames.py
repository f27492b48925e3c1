"""Camera frames with a tick's detections drawn on them: the key frames every run keeps, and
every leaf's end with `uibvs run --save-frames`."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

_COLOURS = [(255, 64, 64), (64, 200, 64), (64, 128, 255), (255, 160, 0), (200, 64, 255), (0, 200, 200)]


def annotate(image: np.ndarray, detections: dict[str, object]) -> np.ndarray:
    """RGB copy of `image` with each found detection marked (circle + label), misses listed."""
    import cv2                      # here: a run without camera images never loads OpenCV
    out = np.ascontiguousarray(image.copy())
    scale = max(1, out.shape[1] // 320)
    y_text = 12 * scale
    for i, (role, det) in enumerate(sorted(detections.items())):
        colour = _COLOURS[i % len(_COLOURS)]
        if getattr(det, "found", False) and det.points is not None:
            for u, v in np.atleast_2d(det.points):
                if np.isfinite(u) and np.isfinite(v):
                    c = (int(round(u * 4)), int(round(v * 4)))      # 2 fractional bits: sub-pixel
                    cv2.circle(out, c, 3 * scale * 4, colour, 1, cv2.LINE_AA, shift=2)
            cv2.putText(out, role, (int(det.points[0][0]) + 5 * scale, int(det.points[0][1]) - 4 * scale),
                        cv2.FONT_HERSHEY_SIMPLEX, 0.3 * scale, colour, 1, cv2.LINE_AA)
        else:
            why = getattr(det, "reason", "") or ""
            why = f" ({why[:60]}{'...' if len(why) > 60 else ''})" if why else ""
            cv2.putText(out, f"{role}: not found{why}", (4, y_text), cv2.FONT_HERSHEY_SIMPLEX, 0.3 * scale,
                        colour, 1, cv2.LINE_AA)
            y_text += 12 * scale
    return out


def save_frames(folder: Path, stem: str, frames: dict, detections: dict[str, dict]) -> list[Path]:
    """Write one annotated PNG per camera frame that has an image; returns the files."""
    import cv2
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for cam, frame in frames.items():
        if getattr(frame, "image", None) is None:
            continue
        img = annotate(frame.image, detections.get(cam, {}))
        path = folder / f"{stem}_{cam}.png"
        cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        paths.append(path)
    return paths


_UNSAFE = re.compile(r"[^A-Za-z0-9.-]+")
JPEG_QUALITY = 85            # ~40 KB a 640×480 frame: cheap enough to keep by default


class KeyFrames:
    """The first and the last frame of each run of a servo leaf, per camera, annotated with the
    detections of that tick, as JPEG in `folder` with an index.jsonl (tick, time, leaf, which,
    camera, file) that the HTML report reads. Frames without pixels (projective rigs) are skipped."""

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self._index = None

    def save(self, tick: int, time_s: float, leaf: str, which: str, frames: dict,
             detections: dict[str, dict]) -> None:
        for cam, frame in sorted(frames.items()):
            if getattr(frame, "image", None) is None:
                continue
            if self._index is None:
                self.folder.mkdir(parents=True, exist_ok=True)
                self._index = open(self.folder / "index.jsonl", "a", encoding="utf-8")
            import cv2
            name = f"{tick:05d}_{which}_{_UNSAFE.sub('_', leaf)}_{_UNSAFE.sub('_', cam)}.jpg"
            img = annotate(frame.image, detections.get(cam, {}))
            cv2.imwrite(str(self.folder / name), cv2.cvtColor(img, cv2.COLOR_RGB2BGR),
                        [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
            self._index.write(json.dumps({"tick": int(tick), "time_s": float(time_s), "leaf": leaf,
                                          "which": which, "camera": cam, "file": name}) + "\n")
            self._index.flush()

    def close(self) -> None:
        if self._index is not None:
            self._index.close()
            self._index = None
