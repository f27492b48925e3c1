"""Learned screw-cell detectors (uibvs_learned, EXP-2): the shipped screwcell weights on fresh
renders (tool tip; screw head and shank read in a window around the screw; the screw axis angle
from the two), the learned rig against the ground truth on one rendered frame pair, and the
windowed detectors' parameter and weight-file errors."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from uibvs_bt.interfaces import Frame, RigContext, detect_all  # noqa: E402
from uibvs_bt.registry import default_registry  # noqa: E402
from uibvs_bt.rig import build_rig, load_rig  # noqa: E402
from uibvs_learned import resolve_weights  # noqa: E402
from uibvs_learned.training.data import KeypointDataset, generate  # noqa: E402
from uibvs_learned.model import WeightsError, load_weights  # noqa: E402
from uibvs_learned.plugin import LearnedAxis, LearnedKeypoint  # noqa: E402
from uibvs_learned.training.evaluation import window_set  # noqa: E402
from uibvs_learned.training.screwcell_scenes import SCREWCELL_INSTANCES  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
WEIGHTS = "screwcell_keypoints"
NEAR2 = {"overhead": [0.52, 0.76], "side": [0.63, 0.63]}          # screw2 at 90 degrees (the rigs' near)
# Bounds on fresh frames at the model's work size, in its pixels: median 1.5 px, 90th percentile 4 px and
# axis-angle median 5 deg for a 320x240 model (held-out ~0.3 px, 0.7-1.7 deg), divided by width / 320: a
# 640x480 model must halve them in its own pixels (its card: median 0.18-0.35 px, axis 0.6-0.8 deg), which a
# 320x240 model reading 640x480 frames (errors doubled, ~0.5 px median) would barely meet.
MEDIAN_PX, P90_PX, AXIS_MEDIAN_DEG = 1.5, 4.0, 5.0


def _bounds(model) -> tuple[float, float, float]:
    s = model.config.work_size[0] / 320
    return MEDIAN_PX / s, P90_PX / s, AXIS_MEDIAN_DEG / s


def _wrap_deg(a):
    return (np.asarray(a) + 180.0) % 360.0 - 180.0


@pytest.fixture(scope="module")
def model():
    return load_weights(WEIGHTS)


@pytest.fixture(scope="module")
def fresh(model) -> dict[str, KeypointDataset]:
    """Freshly rendered frames (seeds not used for training or the model card) at the model's work
    size (the rig's 640x480 for the shipped model): randomised, and as the rig renders (60/90/120
    degrees)."""
    size = model.config.work_size
    return {"randomised": generate(16, seed=90310, scene="screwcell", image_size=size, progress=False),
            "nominal": generate(8, seed=90311, scene="screwcell", recipe="nominal", image_size=size, progress=False)}


def test_shipped_weights_are_small_and_windowed(model):
    path = resolve_weights(WEIGHTS)
    assert path.is_file() and path.stat().st_size < 1_000_000
    assert model.config.work_size == (640, 480) and model.config.coarse_size == (160, 120)   # the rig's frames
    assert path.with_suffix(".md").is_file() and path.with_suffix(".yaml").is_file()
    assert model.keypoints == ("tool_tip", "screw_head", "screw_shank")
    assert model.config.windowed == ("screw_head", "screw_shank")
    assert model.meta["data"]["instances"] == {k: list(v) for k, v in SCREWCELL_INSTANCES.items()}


@pytest.mark.parametrize("which", ["randomised", "nominal"])
def test_shipped_weights_locate_keypoints_in_fresh_renders(model, fresh, which):
    ds = fresh[which]
    errs = {}
    # the tool tip: whole image (coarse, then fine crops)
    r = model.detect(list(ds.images))
    k = ds.names.index("tool_tip")
    vis = ds.visible[:, k]
    found = r.confidence[:, 0] >= 0.5
    errs["tool_tip"] = np.linalg.norm(r.points[vis & found, 0] - ds.keypoints[vis & found, k], axis=-1)
    assert vis.sum() >= 5 and (vis & found).sum() >= 0.8 * vis.sum(), (which, "tool_tip", found[vis])
    # screw head and shank: one window per screw in view, `near` anywhere in the trained reach
    idx, centres, truth, wvis = window_set(model, ds, seed=7)
    w = model.detect_windows(list(ds.images), idx, centres)
    wfound = w.confidence >= 0.5
    for j, name in enumerate(model.config.windowed):
        ok = wvis[:, j] & wfound[:, j]
        assert wvis[:, j].sum() >= 10 and ok.sum() >= 0.8 * wvis[:, j].sum(), (which, name)
        errs[name] = np.linalg.norm(w.points[ok, j] - truth[ok, j], axis=-1)
    # the model card's held-out target is median <= 1 px, p95 <= 3 px; a few frames get a looser bound
    med, p90, axis_med = _bounds(model)
    for name, e in errs.items():
        assert np.median(e) < med and np.percentile(e, 90) < p90, (which, name, np.round(np.sort(e), 2))
    both = wvis.all(axis=1) & wfound.all(axis=1)
    ang = lambda p: np.degrees(np.arctan2(p[:, 0, 1] - p[:, 1, 1], p[:, 0, 0] - p[:, 1, 0]))  # noqa: E731
    err = np.abs(_wrap_deg(ang(w.points[both]) - ang(truth[both])))
    assert both.sum() >= 10 and np.median(err) < axis_med, (which, np.round(np.sort(err), 1))



def test_learned_rig_finds_every_feature_near_the_ground_truth():
    """rigs/screwcell_learned.yaml: the rendered rig's robot, cameras and roles; on one rendered frame
    pair each learned detector finds its feature near the ground-truth projection (640x480 px)."""
    reg = default_registry()
    spec = load_rig(ROOT / "rigs" / "screwcell_learned.yaml", reg)
    ref = load_rig(ROOT / "rigs" / "screwcell_rendered.yaml", reg)
    assert spec.roles() == ref.roles()
    assert spec.data["robot"] == ref.data["robot"] and spec.data["cameras"] == ref.data["cameras"]
    assert spec.detectors["tool_axis"].plugin == "shaft_axis"
    rig, _ = build_rig(spec, reg, seed=0)
    try:
        frames = [cam.grab() for cam in rig.cameras.values()]
        for name, det in rig.detectors.items():
            if name == "tool_axis":
                continue
            for f, d in zip(frames, detect_all(det, frames)):
                truth = f.projections
                assert d.found, (f.camera, name, d.reason)
                assert 0.0 < d.confidence <= 1.0
                if name == "tool_tip":
                    assert np.linalg.norm(d.points[0] - truth["tool_tip"]) < 2.0, (f.camera, name, d.points)
                elif name.endswith("_head"):
                    assert np.linalg.norm(d.points[0] - truth[name]) < 2.0, (f.camera, name, d.points)
                else:
                    screw = name[: -len("_axis")]
                    shank, head = truth[f"{screw}_shank"], truth[f"{screw}_head"]
                    assert d.points.shape == (2, 2)
                    assert np.linalg.norm(d.points[1] - head) < 2.0, (f.camera, name, d.points)
                    assert np.linalg.norm(d.points[0] - shank) < 2.5, (f.camera, name, d.points)
                    want = np.arctan2(head[1] - shank[1], head[0] - shank[0])
                    assert d.angle == pytest.approx(np.arctan2(*(d.points[1] - d.points[0])[::-1]))
                    assert abs(_wrap_deg(np.degrees(d.angle - want))) < 5.0, (f.camera, name)
    finally:
        rig.robot.world.close()


def test_windowed_keypoints_need_near_and_name_their_screw(fresh):
    with pytest.raises(ValueError, match="give `near` per camera"):
        LearnedKeypoint({"weights": WEIGHTS, "keypoint": "screw_head"})
    with pytest.raises(ValueError, match="near: only for windowed keypoints"):
        LearnedKeypoint({"weights": WEIGHTS, "keypoint": "tool_tip", "near": NEAR2})
    with pytest.raises(ValueError, match="expected fractions"):
        LearnedKeypoint({"weights": WEIGHTS, "keypoint": "screw_head", "near": {"side": [1.5, 0.2]}})
    with pytest.raises(ValueError, match="cannot mix windowed"):
        LearnedAxis({"weights": WEIGHTS, "from_keypoint": "tool_tip", "near": NEAR2})
    # the rig role screw2_head names the windowed keypoint screw_head
    det = LearnedKeypoint({"weights": WEIGHTS, "near": NEAR2}, RigContext(role="screw2_head"))
    assert det.keypoint == "screw_head"
    img = fresh["nominal"].images[0]
    d = det.detect(Frame("front", 0, 0.0, img))
    assert not d.found and "no `near` position for camera 'front'" in d.reason
    flat = np.full((240, 320, 3), (214, 190, 150), np.uint8)                     # bare platform
    for det in (LearnedKeypoint({"weights": WEIGHTS, "keypoint": "screw_shank", "near": NEAR2}),
                LearnedAxis({"weights": WEIGHTS, "near": NEAR2})):
        d = det.detect(Frame("side", 0, 0.0, flat))
        assert not d.found and "confidence" in d.reason, d.reason


def test_learned_axis_weight_file_errors(tmp_path):
    with pytest.raises(WeightsError, match="not found.*shipped: .*screwcell_keypoints"):
        LearnedAxis({"weights": str(tmp_path / "nope.pt"), "near": NEAR2})
    bad = tmp_path / "corrupt.pt"
    bad.write_bytes(resolve_weights(WEIGHTS).read_bytes()[:5000])
    with pytest.raises(WeightsError, match="corrupt.pt: not a readable torch weight file"):
        LearnedAxis({"weights": str(bad), "near": NEAR2})
    with pytest.raises(ValueError, match="'screw_tip' is not a keypoint"):
        LearnedAxis({"weights": WEIGHTS, "to_keypoint": "screw_tip", "near": NEAR2})
