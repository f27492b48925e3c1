"""`image_folder`: replay a folder of PNG/JPEG frames, sorted by file name, one per `grab()`.

The same replay as `video_file` (frame-exact, no thread; times from the folder's `frames.csv` or
the rig's frame rate; the end is `CameraLost('… recording ended after N frames …')` or a loop),
for recordings saved as single images, which keep every pixel (PNG) and can be looked at one by
one. Name the files so that name order is frame order: zero-padded numbers (frame_00001.png).
"""
from __future__ import annotations

from pathlib import Path

import cv2
from pydantic import BaseModel, ConfigDict, Field

from uibvs_bt.interfaces import RigContext, validate_params

from .opencv_capture import BadFrame
from .video_file import ReplayCamera

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg"}


class ImageFolderCamera(ReplayCamera):
    """Replay PNG/JPEG files sorted by name: the next image at each grab, times from frames.csv or the rig rate."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        path: str = Field(..., description="folder of .png/.jpg/.jpeg frames, replayed in file-name order")
        timestamps: str | None = Field(None, description="sidecar CSV 'index,time_s'; None: frames.csv in the "
                                                         "folder when it exists, else the rig's frame rate")
        loop: bool = Field(False, description="start again at the end (else the camera is lost: the run ends)")

    def __init__(self, params=None, context: RigContext | None = None):
        p = validate_params(type(self), params)
        context = RigContext() if context is None else context
        folder = Path(p.path)
        if not folder.is_dir():
            raise FileNotFoundError(f"camera {context.role or 'camera'}: no such folder {folder}")
        self.files = sorted(f for f in folder.iterdir() if f.suffix.lower() in IMAGE_SUFFIXES and f.is_file())
        if not self.files:
            raise FileNotFoundError(f"camera {context.role or 'camera'}: no .png/.jpg/.jpeg files in {folder}")
        default = folder / "frames.csv"
        sidecar = Path(p.timestamps) if p.timestamps else (default if default.is_file() else None)
        self._start(context, str(folder), sidecar, len(self.files), p.loop)

    def _read(self):
        if self._position >= len(self.files):
            return None
        path = self.files[self._position]
        image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)   # unchanged: a 16-bit or grey file is refused, not converted
        if image is None:
            raise BadFrame(f"camera {self.name}: cannot decode image file {path}")
        return image

    def _rewind(self) -> None:
        pass                                   # _read goes by position, which the base resets

    def _label(self, i: int) -> str:
        return f"frame {i} ({self.files[i].name})"
