"""`uibvs detect RIG` (bring-up): every detector of the rig on a live frame of each camera or on
image files, an annotated image per camera frame, a table and detections.json; bad input exits 2."""
from __future__ import annotations

import json
import pathlib

import cv2
import numpy as np
import pytest

from uibvs_bt.cli import main
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import build_rig, load_rig

ROOT = pathlib.Path(__file__).resolve().parents[1]
RENDERED = str(ROOT / "rigs/dissector_rendered.yaml")
DETECTORS = ("forceps_tip", "tip_shadow", "cone_vertex", "blade_centre")


@pytest.fixture(scope="module")
def rendered_frame():
    """The side camera's first frame of the rendered dissector (seed 0, as `uibvs detect` builds it)."""
    reg = default_registry()
    rig, _ = build_rig(load_rig(RENDERED, reg), reg, seed=0)
    return rig.cameras["side"].grab()


def table_rows(out: str) -> list[list[str]]:
    lines = out.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("camera "))
    rows = []
    for line in lines[start + 2:]:
        if not line.strip():
            break
        rows.append(line.split())
    return rows


def test_live_on_the_rendered_rig_draws_every_camera_and_tables_every_detector(tmp_path, capsys, rendered_frame):
    out_dir = tmp_path / "bringup"
    assert main(["detect", RENDERED, "--live", "--out", str(out_dir)]) == 0
    out = capsys.readouterr().out
    for cam in ("overhead", "side"):
        image = cv2.imread(str(out_dir / f"000_{cam}.png"))
        assert image is not None and image.shape == (240, 320, 3), cam
    header = next(line for line in out.splitlines() if line.startswith("camera "))
    assert header.split() == ["camera", "frame", "detector", "found", "points", "(px)", "angle", "(deg)",
                              "confidence", "ms", "reason"]
    rows = table_rows(out)
    assert {(r[0], r[2]) for r in rows} == {(c, d) for c in ("overhead", "side") for d in DETECTORS}
    report = json.loads((out_dir / "detections.json").read_text())
    assert report["rig"] == "dissector_rendered" and report["source"] == "live"
    assert len(report["detections"]) == 8
    assert all(e["ms"] > 0 for e in report["detections"])          # every detection timed
    by = {(e["camera"], e["detector"]): e for e in report["detections"]}
    for cam in ("overhead", "side"):
        for role in ("cone_vertex", "blade_centre"):
            assert by[cam, role]["found"], (cam, role, by[cam, role]["reason"])
    (u, v), = by["side", "cone_vertex"]["points"]
    tu, tv = rendered_frame.projections["cone_vertex"]
    assert np.hypot(u - tu, v - tv) < 1.5                           # px from the true vertex
    missed = [e for e in report["detections"] if not e["found"]]
    assert all(e["reason"] for e in missed)                          # a miss says why
    assert "annotated images: 2 in" in out and "detections.json" in out


def test_an_image_file_is_a_frame_of_the_named_camera(tmp_path, capsys, rendered_frame):
    png = tmp_path / "side.png"
    cv2.imwrite(str(png), cv2.cvtColor(rendered_frame.image, cv2.COLOR_RGB2BGR))
    out_dir = tmp_path / "out"
    code = main(["detect", RENDERED, "--image", str(png), "--camera", "side", "--detector", "cone_vertex",
                 "blade_centre", "--out", str(out_dir)])
    assert code == 0
    rows = table_rows(capsys.readouterr().out)
    assert [(r[0], r[2], r[3]) for r in rows] == [("side", "cone_vertex", "found"), ("side", "blade_centre", "found")]
    report = json.loads((out_dir / "detections.json").read_text())
    assert report["source"] == "images" and report["frames"][0]["image"] == str(png)
    for e in report["detections"]:
        (u, v), = e["points"]
        truth = rendered_frame.projections[e["detector"]]
        assert np.hypot(u - truth[0], v - truth[1]) < 1.5, e
    assert (out_dir / "000_side.png").is_file()


def test_several_live_frames_give_each_points_spread(tmp_path, capsys):
    rig = str(ROOT / "rigs/projective_stage.yaml")
    assert main(["detect", rig, "--camera", "overhead", "--detector", "forceps_tip", "--frames", "3",
                 "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert [r[1] for r in table_rows(out)] == ["0", "1", "2"]
    assert "over 3 frames:" in out and "no camera gave pixels" in out
    spread = json.loads((tmp_path / "detections.json").read_text())["over_frames"]
    assert spread[0]["found"] == 3 and spread[0]["point_std_px"] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("args, says", [
    (["--image", "missing.png"], "missing.png: no such file"),
    (["--image", "{junk}"], "not an image OpenCV can read"),
    (["--camera", "overhed"], "has no camera 'overhed'; did you mean 'overhead'?"),
    (["--detector", "cone"], "has no detector 'cone'"),
    (["--image", "{png}", "{png}", "{png}", "--camera", "overhead", "side"], "3 files for 2 cameras"),
    (["--image", "{png}", "--frames", "2"], "--frames is for --live"),
    (["--out", "{junk}"], "exists and is not a folder"),
])
def test_bad_input_exits_2_and_says_what_is_wrong(tmp_path, capsys, args, says):
    junk = tmp_path / "junk.png"
    junk.write_text("not an image")
    png = tmp_path / "ok.png"
    cv2.imwrite(str(png), np.zeros((24, 32, 3), np.uint8))
    args = [a.format(junk=junk, png=png) for a in args]
    assert main(["detect", RENDERED, *args]) == 2
    assert says in capsys.readouterr().err


def test_a_missing_rig_exits_2(capsys):
    assert main(["detect", "no_such_rig.yaml"]) == 2
    assert "no_such_rig.yaml" in capsys.readouterr().err
