"""The learned detectors' runtimes and tracking: onnxruntime (the default) gives torch's points
within 0.05 px; the shipped ONNX graphs belong to the shipped weights; a tracked keypoint is read
by the fine stage alone in a window around the last frame's point, as accurately."""
from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("onnxruntime")

from uibvs_bt.interfaces import Frame  # noqa: E402
from uibvs_bt.tracking import TrackingWindows  # noqa: E402
from uibvs_learned import WEIGHTS_DIR, shipped_weights  # noqa: E402
from uibvs_learned.model import load_weights, soft_argmax  # noqa: E402
from uibvs_learned.plugin import LearnedKeypoint  # noqa: E402
from uibvs_learned.runtime import graph_paths, soft_argmax_np  # noqa: E402
from uibvs_learned.training.data import generate  # noqa: E402


@pytest.fixture(scope="module")
def nominal():
    return generate(12, seed=90311, recipe="nominal", progress=False)


def test_every_shipped_weight_file_ships_the_graphs_exported_from_it():
    """Named by the weight file's digest: a retrained file without new graphs fails here (run
    `python -m uibvs_learned.export NAME`), and no graph of an older version lingers."""
    for name in shipped_weights():
        paths = graph_paths(WEIGHTS_DIR / f"{name}.pt")
        assert all(p.is_file() for p in paths.values()), (name, paths)
        assert sorted(WEIGHTS_DIR.glob(f"{name}.*.onnx")) == sorted(paths.values())


def test_numpy_soft_argmax_is_torchs():
    logits = torch.randn(3, 2, 12, 16, generator=torch.Generator().manual_seed(4)) * 3
    pts, _ = soft_argmax(logits, 2)
    np.testing.assert_allclose(soft_argmax_np(logits.numpy(), 2), pts.numpy(), atol=1e-4)


@pytest.mark.parametrize("key", ["forceps_tip", "blade_centre"])
def test_onnxruntime_gives_torchs_points(nominal, key):
    frames = [Frame(str(c), i, 0.0, img) for i, (img, c) in enumerate(zip(nominal.images, nominal.cameras))]
    ort = LearnedKeypoint({"keypoint": key, "runtime": "onnxruntime"}).detect_batch(frames)
    pt = LearnedKeypoint({"keypoint": key, "runtime": "torch"}).detect_batch(frames)
    found = 0
    for a, b in zip(ort, pt):
        assert a.found == b.found
        if a.found:
            found += 1
            assert np.max(np.abs(a.points - b.points)) < 0.05
            assert abs(a.confidence - b.confidence) < 1e-3
    assert found >= 8


def test_onnxruntime_runs_on_the_cpu_only():
    with pytest.raises(ValueError, match="runtime: torch"):
        LearnedKeypoint({"runtime": "onnxruntime", "device": "cuda:0"})


def test_a_tracked_keypoint_is_read_in_a_window_as_accurately(tmp_path):
    """The forceps tip moved past the cone in 20 small steps, as a servo moves it: after the first
    frame every detection is made in a window (fine stage only, from the window's centre), and its
    error against the ground truth is that of the full-frame detector."""
    from uibvs_sim.worlds.dissector import dissector_world

    world = dissector_world(seed=3, image_size=(320, 240))
    det = LearnedKeypoint({"keypoint": "forceps_tip"})
    windows = TrackingWindows()
    start = world.points["cone_vertex"] + np.array([0.8, 0.5, 1.5])
    err = {"full": [], "window": []}
    try:
        for k in range(20):
            target = start + k * np.array([0.02, -0.015, -0.03])
            world.robot.command(np.round(world.stage.counts_for_tip_world(target)))
            for _ in range(200):
                world.advance(0.25)
                if world.robot.is_settled():
                    break
            frames = [Frame(n, k, k / 30.0, world.render(n), world.project(n)) for n in world.camera_names]
            det._shared.results.clear()
            full = det.detect_batch(frames)
            tracked = windows.detect("forceps_tip", det, frames)
            for f, a, b in zip(frames, full, tracked):
                assert a.found and b.found
                truth = f.projections["tool_tip"]
                err["full"].append(float(np.linalg.norm(a.points[0] - truth)))
                err["window"].append(float(np.linalg.norm(b.points[0] - truth)))
                assert b.support is not None
    finally:
        world.close()
    counts = windows.summary()["forceps_tip"]
    assert counts["full"] == 2 and counts["windowed"] >= 36, counts
    assert np.median(err["window"]) <= np.median(err["full"]) + 0.2, err
    assert np.max(err["window"]) < 2.0, err
