"""Learned keypoint detectors (uibvs_learned): shipped weights on fresh renders, training lowers the
loss, weight-file errors, "not found" without the object, batching, the YOLO box adapter, and that
nothing imports torch before a learned detector is built."""
from __future__ import annotations

import importlib.util
import subprocess
import sys
import types
from importlib.machinery import ModuleSpec

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from uibvs_bt.interfaces import Frame, RigContext  # noqa: E402
from uibvs_learned import DEFAULT_WEIGHTS, resolve_weights  # noqa: E402
from uibvs_learned.training.data import KeypointDataset, generate  # noqa: E402
from uibvs_learned.model import WeightsError, load_weights  # noqa: E402
from uibvs_learned.plugin import LearnedKeypoint, YoloBoxCentre  # noqa: E402


@pytest.fixture(scope="module")
def fresh() -> dict[str, KeypointDataset]:
    """Freshly rendered frames (seeds not used for training): randomised and as the rig renders."""
    return {"randomised": generate(24, seed=90210, progress=False),
            "nominal": generate(12, seed=90211, recipe="nominal", progress=False)}


def _errors(ds: KeypointDataset, key: str, dets) -> tuple[np.ndarray, int]:
    k = ds.names.index(key)
    vis = ds.visible[:, k]
    err = np.array([np.linalg.norm(d.points[0] - ds.keypoints[i, k]) for i, d in enumerate(dets) if vis[i] and d.found])
    return err, int(vis.sum())


@pytest.mark.parametrize("key", ["forceps_tip", "blade_centre"])
def test_shipped_weights_locate_keypoints_in_fresh_renders(fresh, key):
    assert resolve_weights(DEFAULT_WEIGHTS).is_file()
    det = LearnedKeypoint({"keypoint": key})
    for name, ds in fresh.items():
        frames = [Frame(str(c), i, 0.0, img) for i, (img, c) in enumerate(zip(ds.images, ds.cameras))]
        dets = det.detect_batch(frames)
        err, visible = _errors(ds, key, dets)
        assert visible >= 8, (name, visible)
        assert len(err) >= 0.8 * visible, f"{name}: found {len(err)} of {visible} visible {key}"
        # the model card's held-out target is median <= 1 px, p95 <= 3 px; a few frames get a looser bound
        assert np.median(err) < 1.5 and np.percentile(err, 90) < 4.0, (name, np.round(np.sort(err), 2))


def test_detect_batch_equals_single_frames_and_role_names_the_keypoint(fresh):
    ds = fresh["nominal"]
    det = LearnedKeypoint({}, RigContext(role="blade_centre"))
    assert det.keypoint == "blade_centre"
    frames = [Frame("overhead", 0, 0.0, ds.images[0]), Frame("side", 0, 0.0, ds.images[1])]
    both = det.detect_batch(frames)
    det._shared.results.clear()
    single = [det.detect(f) for f in frames]
    for a, b in zip(both, single):
        assert a.found == b.found
        if a.found:
            assert np.allclose(a.points, b.points, atol=1e-3) and abs(a.confidence - b.confidence) < 1e-4
    assert not det.detect(Frame("side", 0, 0.0, None)).found


def test_more_fine_views_are_a_median_of_shifted_and_mirrored_crops(fresh):
    """`views` reads the last fine pass in several shifted/mirrored crops: the points change (it
    is used), stay as accurate, and the result cache keeps the settings apart."""
    ds = fresh["nominal"]
    frames = [Frame(str(c), i, 0.0, img) for i, (img, c) in enumerate(zip(ds.images, ds.cameras))]
    one = LearnedKeypoint({"keypoint": "forceps_tip"}).detect_batch(frames)
    many = LearnedKeypoint({"keypoint": "forceps_tip", "views": 9}).detect_batch(frames)
    e1, vis = _errors(ds, "forceps_tip", one)
    e9, _ = _errors(ds, "forceps_tip", many)
    assert len(e9) >= 0.8 * vis and np.median(e9) < 1.5, np.round(e9, 2)
    moved = [np.linalg.norm(a.points[0] - b.points[0]) for a, b in zip(one, many) if a.found and b.found]
    assert 0 < np.max(moved) < 3.0, np.round(moved, 3)
    with pytest.raises(ValueError):
        LearnedKeypoint({"keypoint": "forceps_tip", "views": 10})


def test_not_found_on_images_without_the_object(fresh):
    tip = LearnedKeypoint({"keypoint": "forceps_tip"})
    blade = LearnedKeypoint({"keypoint": "blade_centre"})
    rng = np.random.default_rng(4)
    flat = np.full((240, 320, 3), (215, 205, 185), np.uint8)                     # the bare tray
    noise = np.clip(rng.normal(128, 40, (240, 320, 3)), 0, 255).astype(np.uint8)  # texture only
    for img in (flat, noise):
        for det in (tip, blade):
            d = det.detect(Frame("side", 0, 0.0, img))
            assert not d.found and "confidence" in d.reason
    # rendered frames with the forceps out of view: the blade is there, the tip is not
    ds = generate(12, seed=31337, progress=False)
    k = ds.names.index("forceps_tip")
    hidden = [i for i in range(len(ds)) if not ds.visible[i, k] and ds.cameras[i]]
    dets = tip.detect_batch([Frame(str(ds.cameras[i]), i, 0.0, ds.images[i]) for i in hidden])
    assert sum(d.found for d in dets) <= max(1, len(dets) // 5)


def test_missing_or_corrupt_weight_files_are_clear_errors(tmp_path):
    with pytest.raises(WeightsError, match="not found.*shipped: .*dissector_keypoints"):
        LearnedKeypoint({"weights": str(tmp_path / "nope.pt")})
    bad = tmp_path / "corrupt.pt"
    good = resolve_weights(DEFAULT_WEIGHTS).read_bytes()
    bad.write_bytes(good[: len(good) // 3])                                      # truncated
    with pytest.raises(WeightsError, match="corrupt.pt: not a readable torch weight file"):
        LearnedKeypoint({"weights": str(bad)})
    bad.write_bytes(b"this is not a model")
    with pytest.raises(WeightsError, match="not a readable torch weight file"):
        load_weights(bad)
    other = tmp_path / "other.pt"
    torch.save({"format": "something/else", "x": torch.zeros(2)}, other)
    with pytest.raises(WeightsError, match="not a uibvs_learned keypoint model"):
        load_weights(other)
    with pytest.raises(ValueError, match="'cone_tip' is not a keypoint.*forceps_tip"):
        LearnedKeypoint({"keypoint": "cone_tip"})


def test_short_training_run_lowers_the_loss(fresh):
    from uibvs_learned.training.config import TrainConfig

    cfg = TrainConfig(coarse_steps=40, fine_steps=40, coarse_batch=8, fine_batch=16, lr=3e-3, warmup_steps=5)
    threads = torch.get_num_threads()
    torch.set_num_threads(1)          # tiny batches: one thread is fastest, and robust on a busy machine
    try:
        _short_training(fresh, cfg)
    finally:
        torch.set_num_threads(threads)


def _short_training(fresh, cfg):
    from uibvs_learned.model import KeypointModel, ModelConfig, NetConfig
    from uibvs_learned.training.batches import Batches
    from uibvs_learned.training.loop import train_stage
    from uibvs_learned.training.losses import stage_loss

    torch.manual_seed(0)
    model = KeypointModel(ModelConfig(cfg.keypoints, NetConfig((8, 8, 16, 16), 4), NetConfig((8, 8, 16, 16), 2)))
    batches = Batches(fresh["randomised"], cfg, np.random.default_rng(0))
    fixed = {"coarse": batches.coarse(16), "fine": batches.fine(32)}

    def loss(stage):
        x, tgt, vis, score = fixed[stage]
        model.eval()
        with torch.no_grad():
            out = model.coarse_forward(x) if stage == "coarse" else model.fine_forward(x)
            stride = model.coarse_stride_px if stage == "coarse" else 2
            return float(stage_loss(*out, tgt, vis, score, stride, cfg)[0])

    for stage, steps in (("coarse", cfg.coarse_steps), ("fine", cfg.fine_steps)):
        before = loss(stage)
        rep = train_stage(model, stage, batches, steps, cfg, progress=False)
        after = loss(stage)
        assert after < 0.85 * before, (stage, before, after)
        assert rep["loss_last_50"] < rep["loss_first_20"]


def test_model_config_round_trips_work_size_and_old_configs_load_as_320x240(tmp_path):
    """The work size is a property of each model: saved and loaded with its weights; config dicts
    written before it existed (the shipped dissector model's) load as 320x240 / 2."""
    from uibvs_learned.model import KeypointModel, ModelConfig, NetConfig, save_weights

    cfg = ModelConfig(("tool_tip", "screw_head"), NetConfig((8, 8, 16, 16), 4), NetConfig((8, 8, 16, 16), 2),
                      windowed=("screw_head",), window_radius_px=36.0, work_size=(640, 480), coarse_downsample=4)
    d = cfg.to_dict()
    assert d["work_size"] == [640, 480] and d["coarse_downsample"] == 4
    back = ModelConfig.from_dict(d)
    assert back == cfg and back.work_size == (640, 480) and back.coarse_size == (160, 120)
    old = {k: v for k, v in d.items() if k not in ("work_size", "coarse_downsample")}
    legacy = ModelConfig.from_dict(old)
    assert legacy.work_size == (320, 240) and legacy.coarse_downsample == 2 and legacy.coarse_size == (160, 120)
    shipped = load_weights(DEFAULT_WEIGHTS)
    assert shipped.config.work_size == (320, 240) and shipped.coarse_stride_px == 8
    with pytest.raises(ValueError, match="does not divide"):
        ModelConfig(("a",), work_size=(640, 480), coarse_downsample=7)

    torch.manual_seed(0)
    path = save_weights(KeypointModel(cfg), tmp_path / "m640.pt")
    m = load_weights(path)
    assert m.config.work_size == (640, 480) and m.coarse_stride_px == 16
    # any frame size in, points out in that frame's pixels (resized to 640x480 and mapped back)
    for h, w in ((480, 640), (240, 320)):
        r = m.detect([np.full((h, w, 3), 128, np.uint8)])
        assert r.points.shape == (1, 2, 2) and np.all(np.isfinite(r.points[0, 0]))
        assert -0.5 <= r.points[0, 0, 0] <= w - 0.5 and -0.5 <= r.points[0, 0, 1] <= h - 0.5


def test_pixel_training_settings_follow_the_work_size():
    """TrainConfig's pixel settings are derived from the data's size: at 320x240 they are the values
    the shipped models were trained with; at 640x480 the crop jitters double and the windowed reach
    is capped so the head stays well inside the (unchanged) 96 px crop."""
    from uibvs_learned.model import coarse_downsample_for
    from uibvs_learned.training.config import TrainConfig

    a = TrainConfig().for_work_size((320, 240))
    assert (a.crop_jitter_px, a.recentred_jitter_px, a.window_radius_px, a.window_absent_px, a.crop_border_px) \
        == (14.0, 4.0, 28.0, 12.0, 4.0)
    b = TrainConfig().for_work_size((640, 480))
    assert (b.crop_jitter_px, b.recentred_jitter_px, b.window_radius_px, b.crop_border_px) == (28.0, 8.0, 36.0, 4.0)
    assert b.window_absent_px == pytest.approx(36.0 * 12 / 28)
    assert b.for_work_size((640, 480)) == b                               # idempotent; given values are kept
    assert TrainConfig(window_radius_px=20.0).for_work_size((640, 480)).window_radius_px == 20.0
    assert coarse_downsample_for((320, 240)) == 2 and coarse_downsample_for((640, 480)) == 4
    with pytest.raises(ValueError, match="multiple of 160"):
        coarse_downsample_for((500, 375))


def test_yolo_box_centre_adapter(tmp_path, monkeypatch):
    with pytest.raises(FileNotFoundError, match="never downloads"):
        YoloBoxCentre({"weights": str(tmp_path / "best.pt")})
    weights = tmp_path / "best.pt"
    weights.write_bytes(b"user weights")
    real_find_spec = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name in ("ultralytics", "yolov5") else real_find_spec(name, *a))
    with pytest.raises(ImportError, match="pip install ultralytics"):
        YoloBoxCentre({"weights": str(weights)})
    monkeypatch.setattr(importlib.util, "find_spec", real_find_spec)

    seen = {}

    class FakeBoxes:
        def __init__(self, rows):
            a = torch.tensor(rows, dtype=torch.float32).reshape(-1, 6)
            self.xyxy, self.conf, self.cls = a[:, :4], a[:, 4], a[:, 5]

    class FakeYOLO:                       # the slice of the ultralytics API the adapter uses
        names = {0: "tip", 1: "screw_head"}

        def __init__(self, path):
            seen["path"] = path

        def predict(self, images, conf, device, imgsz, verbose):
            seen["bgr_first_pixel"] = images[0][0, 0].tolist()
            return [types.SimpleNamespace(boxes=FakeBoxes([[10, 20, 30, 40, 0.9, 1], [0, 0, 4, 4, 0.95, 0],
                                                           [50, 60, 52, 62, 0.3, 1]])),
                    types.SimpleNamespace(boxes=FakeBoxes([[0, 0, 4, 4, 0.8, 0]]))]

    fake = types.ModuleType("ultralytics")
    fake.YOLO = FakeYOLO
    fake.__spec__ = ModuleSpec("ultralytics", None)
    monkeypatch.setitem(sys.modules, "ultralytics", fake)
    det = YoloBoxCentre({"weights": str(weights), "class_name": "screw_head", "confidence_threshold": 0.5})
    img = np.zeros((64, 64, 3), np.uint8)
    img[0, 0] = (1, 2, 3)
    a, b = det.detect_batch([Frame("overhead", 0, 0.0, img), Frame("side", 0, 0.0, img)])
    assert seen["path"] == str(weights) and seen["bgr_first_pixel"] == [3, 2, 1]
    assert a.found and np.allclose(a.points, [[19.5, 29.5]]) and a.confidence == pytest.approx(0.9)
    assert not b.found and "no box of class 1" in b.reason
    with pytest.raises(ValueError, match="'nut' is not a class"):
        YoloBoxCentre({"weights": str(weights), "class_name": "nut"})


def test_registry_and_core_packages_do_not_import_torch():
    code = ("import sys\n"
            "import uibvs_bt.cli, uibvs_sim.plugins, uibvs_plugins.detectors.taper_tip, "
            "uibvs_plugins.detectors.screw, uibvs_learned.plugin, "
            "uibvs_learned.training.data\n"
            "from uibvs_bt.registry import default_registry\n"
            "reg = default_registry()\n"
            "assert 'learned_keypoint' in reg.names('detectors') and 'yolo_box_centre' in reg.names('detectors')\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'torch'))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
