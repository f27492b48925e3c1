"""The real camera plugins on recordings written here (no camera on this machine): `opencv_capture`
delivers a video file in order on its grabber thread, counts frames, reports applied and refused
settings and is lost at the end after its bounded reopens; `video_file` and `image_folder` replay
every frame exactly once, in order, with the recording's times or the rig's rate, and the end
of a recording ends a run with that reason; a frame of another size is an error naming it. Frames carry their index in the red channel."""
from __future__ import annotations

import logging
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
from test_capture import ThreadedTestCamera       # the threaded device double of tests/test_capture.py

from uibvs_bt.capture import CameraLost
from uibvs_bt.interfaces import RigContext
from uibvs_bt.record import load_run
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task
from uibvs_plugins.cameras import opencv_capture
from uibvs_plugins.cameras.image_folder import ImageFolderCamera
from uibvs_plugins.cameras.opencv_capture import BadFrame, OpenCVCapture
from uibvs_plugins.cameras.video_file import VideoFileCamera

ROOT = Path(__file__).resolve().parents[1]
W, H = 64, 48


def rgb_frame(i: int, size=(W, H)) -> np.ndarray:
    """Frame i: red = 5·i everywhere (its index), a green ramp, blue 200, and a white square that moves."""
    w, h = size
    img = np.zeros((h, w, 3), np.uint8)
    img[..., 0] = 5 * i
    img[..., 1] = np.arange(w)[None, :] * 3
    img[..., 2] = 200
    img[4:12, 2 * i % (w - 8):2 * i % (w - 8) + 8] = 255
    return img


def index_of(image: np.ndarray) -> int:
    return int(image[H - 1, W - 1, 0]) // 5


def write_video(path, n: int, fps: float) -> list[np.ndarray]:
    """An FFV1 .avi (lossless in this OpenCV build's FFmpeg) of n frames; returns them as RGB."""
    writer = cv2.VideoWriter(str(path), cv2.CAP_FFMPEG, cv2.VideoWriter_fourcc(*"FFV1"), fps, (W, H))
    assert writer.isOpened()
    frames = [rgb_frame(i) for i in range(n)]
    for f in frames:
        writer.write(cv2.cvtColor(f, cv2.COLOR_RGB2BGR))
    writer.release()
    return frames


def write_times(path, times) -> None:
    path.write_text("index,time_s\n" + "".join(f"{i},{t}\n" for i, t in enumerate(times)))


def context(role="overhead", rate=25.0) -> RigContext:
    return RigContext(role=role, shared={"frame_rate_hz": rate})


# -- opencv_capture ---------------------------------------------------------------------------------
def test_opencv_capture_delivers_a_file_in_order_counts_frames_and_is_lost_at_its_end(tmp_path):
    write_video(tmp_path / "rec.avi", 40, fps=200)            # paced at 200 Hz: 0.2 s
    cam = OpenCVCapture({"source": str(tmp_path / "rec.avi"), "max_reopen": 2, "reopen_delay_s": 0.01},
                        context())
    seen, deadline = [], time.monotonic() + 10
    try:
        with pytest.raises(CameraLost) as lost:
            while time.monotonic() < deadline:
                f = cam.grab()
                if not seen or f.index != seen[-1][0]:
                    assert f.image.shape == (H, W, 3) and f.image.dtype == np.uint8
                    assert f.image[H - 1, 0, 2] == 200 and f.image[H - 1, 0, 0] == 5 * index_of(f.image)   # RGB order
                    seen.append((f.index, f.time_s, index_of(f.image)))
                time.sleep(1 / 60)
    finally:
        cam.close()
    assert str(lost.value) == (f"camera overhead: EOFError: end of video file {tmp_path / 'rec.avi'} after 40 "
                               f"frames; gave up after 2 reopen attempts")
    indices, times, content = zip(*seen)
    assert list(content) == list(indices)                     # the grabber's index is the file's frame
    assert all(b > a for a, b in zip(indices, indices[1:])) and all(b > a for a, b in zip(times, times[1:]))
    c = cam.frame_counts()
    assert c.captured == 40 and c.used == len(seen) and c.reconnects == 2
    assert c.captured - 1 <= c.used + c.dropped <= c.captured   # every frame used, dropped or the last one
    assert c.dropped > 0                                        # 200 Hz file, 60 Hz loop


def test_opencv_capture_reports_which_settings_were_applied_and_which_refused(tmp_path, caplog):
    write_video(tmp_path / "rec.avi", 3, fps=20)
    with caplog.at_level(logging.INFO, logger=opencv_capture.__name__):
        cam = OpenCVCapture({"source": str(tmp_path / "rec.avi"), "width": 320, "height": 48, "fps": 20,
                             "autofocus": False}, context("side"))
    cam.close()
    assert {k: s.applied for k, s in cam.settings.items()} == {"width": False, "height": True, "fps": True,
                                                              "autofocus": False}
    assert cam.settings["width"].read_back == W
    (record,) = caplog.records
    assert record.levelno == logging.WARNING
    assert record.getMessage() == (f"camera side (video file {tmp_path / 'rec.avi'}, FFMPEG): applied height=48, "
                                   f"fps=20; refused width=320 (reads back 64), autofocus=0 (reads back -1)")


def test_a_device_that_cannot_be_opened_is_an_error_naming_it(tmp_path):
    with pytest.raises(OSError, match="camera side: cannot open video device 97 .*not present, busy"):
        OpenCVCapture({"source": 97, "backend": "v4l2"}, context("side"))
    with pytest.raises(OSError, match=f"cannot open video file {tmp_path / 'nope.avi'} .*no such file"):
        OpenCVCapture({"source": str(tmp_path / "nope.avi")}, context("side"))
    if not cv2.videoio_registry.hasBackend(cv2.CAP_GSTREAMER):
        with pytest.raises(OSError, match="this OpenCV build has no gstreamer backend"):
            OpenCVCapture({"source": "videotestsrc ! appsink"}, context("side"))


class FakeDevice:
    """cv2.VideoCapture stand-in for a camera device, over the threaded test camera of
    tests/test_capture.py (4×4 frames at 100 Hz on the grabber's thread): the stream breaks once
    at frame 5, then from frame 10 on the device delivers 8×8 frames."""

    camera = None

    def __init__(self, source, api=None):
        self.next_frame = self.camera.open()

    def isOpened(self):
        return True

    def set(self, prop, value):
        return False

    def get(self, prop):
        return {cv2.CAP_PROP_FRAME_WIDTH: 4, cv2.CAP_PROP_FRAME_HEIGHT: 4, cv2.CAP_PROP_FPS: 100}.get(prop, -1)

    def getBackendName(self):
        return "FAKE"

    def read(self):
        image, _ = self.next_frame()
        n = int(image[0, 0, 0])
        if n == 5:
            return False, None
        return True, (image if n < 10 else np.zeros((8, 8, 3), np.uint8))

    def release(self):
        pass


def test_a_device_that_breaks_is_reopened_and_a_frame_of_another_size_loses_it(monkeypatch):
    FakeDevice.camera = ThreadedTestCamera(rate_hz=100)
    monkeypatch.setattr(opencv_capture.cv2, "VideoCapture", FakeDevice)
    cam = OpenCVCapture({"source": 0, "max_reopen": 2, "reopen_delay_s": 0.01}, context("side"))
    seen, deadline = set(), time.monotonic() + 10
    try:
        with pytest.raises(CameraLost) as lost:
            while time.monotonic() < deadline:
                seen.add(int(cam.grab().image[0, 0, 0]))
                time.sleep(0.005)
    finally:
        cam.close()
    assert 5 not in seen and 6 <= max(seen) <= 9            # frames after the reconnect arrived
    assert str(lost.value).startswith("camera side: BadFrame: frame 9 of video device 0 is 8×8 px, 3 channels, "
                                      "uint8, expected 4×4 px, 3 channels, uint8; gave up after 2 reopen")
    assert cam.frame_counts().reconnects == 3                 # 1 for the break, 2 for the bad size


# -- replay --------------------------------------------------------------------------------------------
def grab_all(cam, limit=100):
    """Every frame until the recording ends, and the end's message."""
    frames = []
    with pytest.raises(CameraLost) as lost:
        for _ in range(limit):
            frames.append(cam.grab())
    return frames, str(lost.value)


def test_video_file_replays_every_frame_once_in_order_with_the_recorded_times(tmp_path):
    written = write_video(tmp_path / "rec.avi", 12, fps=30)
    times = np.round(np.cumsum(np.r_[0.5, np.linspace(0.02, 0.05, 11)]), 6)      # irregular, as recorded
    write_times(tmp_path / "rec.frames.csv", times)
    cam = VideoFileCamera({"path": str(tmp_path / "rec.avi")}, context())
    frames, end = grab_all(cam)
    cam.close()
    assert len(frames) == 12 and all(np.array_equal(f.image, w) for f, w in zip(frames, written))
    assert [f.index for f in frames] == list(range(12))
    assert [f.time_s for f in frames] == times.tolist()
    assert end == f"camera overhead: recording ended after 12 frames ({tmp_path / 'rec.avi'})"
    with pytest.raises(CameraLost, match="recording ended after 12 frames"):
        cam.grab()                                           # and stays ended
    assert vars(cam.frame_counts()) == {"captured": 12, "used": 12, "dropped": 0, "reconnects": 0}


def test_video_file_without_timestamps_uses_the_rig_rate_and_loops(tmp_path):
    written = write_video(tmp_path / "rec.avi", 5, fps=30)
    cam = VideoFileCamera({"path": str(tmp_path / "rec.avi"), "loop": True}, context(rate=20.0))
    frames = [cam.grab() for _ in range(12)]
    cam.close()
    assert [index_of(f.image) for f in frames] == [0, 1, 2, 3, 4] * 2 + [0, 1]
    assert all(np.array_equal(f.image, written[i % 5]) for i, f in enumerate(frames))
    assert [f.time_s for f in frames] == pytest.approx([i / 20 for i in range(12)])


def write_pngs(folder, frames, names=None):
    folder.mkdir()
    names = names or [f"frame_{i:04d}.png" for i in range(len(frames))]
    for i in np.random.default_rng(0).permutation(len(frames)):     # written out of order: read by name
        cv2.imwrite(str(folder / names[i]), cv2.cvtColor(frames[i], cv2.COLOR_RGB2BGR))


def test_image_folder_replays_pngs_by_name_with_exact_pixels_and_times(tmp_path):
    written = [rgb_frame(i) for i in range(8)]
    write_pngs(tmp_path / "rec", written)
    write_times(tmp_path / "rec" / "frames.csv", [10 + 0.1 * i for i in range(8)])
    cam = ImageFolderCamera({"path": str(tmp_path / "rec")}, context("side"))
    frames, end = grab_all(cam)
    assert len(frames) == 8 and all(np.array_equal(f.image, w) for f, w in zip(frames, written))
    assert [f.time_s for f in frames] == [10 + 0.1 * i for i in range(8)]
    assert end == f"camera side: recording ended after 8 frames ({tmp_path / 'rec'})"
    again = ImageFolderCamera({"path": str(tmp_path / "rec")}, context("side"))    # reproducible
    assert all(np.array_equal(a.image, b.image) and a.time_s == b.time_s for a, b in zip(frames, grab_all(again)[0]))


def test_image_folder_without_timestamps_uses_the_rig_rate(tmp_path):
    write_pngs(tmp_path / "rec", [rgb_frame(i) for i in range(3)])
    frames, _ = grab_all(ImageFolderCamera({"path": str(tmp_path / "rec")}, context(rate=10.0)))
    assert [f.time_s for f in frames] == pytest.approx([0.0, 0.1, 0.2])


def test_a_frame_of_another_size_mid_recording_is_an_error_naming_it(tmp_path):
    frames = [rgb_frame(i) for i in range(5)]
    frames[3] = rgb_frame(3, size=(32, 24))
    write_pngs(tmp_path / "rec", frames)
    cam = ImageFolderCamera({"path": str(tmp_path / "rec")}, context("side"))
    assert [index_of(cam.grab().image) for _ in range(3)] == [0, 1, 2]
    with pytest.raises(BadFrame, match=r"camera side: frame 3 \(frame_0003.png\) is 32×24 px, 3 channels, uint8, "
                                       r"expected 64×48 px, 3 channels, uint8"):
        cam.grab()


def test_bad_timestamps_and_missing_recordings_are_errors_naming_the_file(tmp_path):
    write_pngs(tmp_path / "rec", [rgb_frame(i) for i in range(3)])
    write_times(tmp_path / "rec" / "frames.csv", [0.0, 0.2, 0.1])
    with pytest.raises(ValueError, match=r"frames.csv:4: time_s 0.1 must be finite and later than the previous"):
        ImageFolderCamera({"path": str(tmp_path / "rec")}, context())
    write_times(tmp_path / "rec" / "frames.csv", [0.0, 0.1])
    with pytest.raises(ValueError, match=r"frames.csv: 2 timestamps for 3 frames"):
        ImageFolderCamera({"path": str(tmp_path / "rec")}, context())
    with pytest.raises(FileNotFoundError, match="camera overhead: no such video file"):
        VideoFileCamera({"path": str(tmp_path / "none.avi")}, context())
    with pytest.raises(FileNotFoundError, match="camera overhead: no .png/.jpg/.jpeg files in"):
        ImageFolderCamera({"path": str(tmp_path)}, context())


def test_a_run_on_a_replay_camera_ends_with_the_recording(tmp_path):
    """The end of a recording is the run's end, with that reason, as a lost live camera is (the
    projective rig with its overhead camera replaced by a 5-frame video)."""
    write_video(tmp_path / "rec.avi", 5, fps=30)
    reg = default_registry()
    rig = load_rig(ROOT / "rigs/projective_stage.yaml", reg)
    task = load_task(ROOT / "tasks/calibrate_points.yaml", reg, rig.roles())

    def on_rig(r):
        r.cameras["overhead"] = VideoFileCamera({"path": str(tmp_path / "rec.avi")},
                                                RigContext(role="overhead", clock=r.clock))
    result = run_task(task, rig, reg, run_dir=tmp_path / "run", seed=1, progress=None, max_ticks=50,
                      on_rig=on_rig, plots=False)
    assert (result.status, result.reason) == (
        "error", f"CameraLost: camera overhead: recording ended after 5 frames ({tmp_path / 'rec.avi'})")
    summary = load_run(result.run_dir).result["summary"]
    assert summary["frames"]["overhead"] == {"captured": 5, "used": 5, "dropped": 0, "reconnects": 0}
