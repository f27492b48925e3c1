"""Record and replay: `uibvs run --record` keeps every frame grabbed (lossless) and the robot's state
per tick without changing the run, and `uibvs replay` of it with the same detectors finds exactly
what the run found, tick for tick, with the same robot coordinates and leaves; a changed detector
finds other points on the same frames; a run cut short replays up to where it ends; a folder
without a recording is refused (exit 2).

The rendered EXP-1 run is 80 ticks (seed 0): `detect home` (ticks 1–5), `probe home`, the start
of `servo home` — long enough for the Jacobian probe, whose moves and settles within one tick are
what the start/end robot states of the recording are for."""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import yaml

from uibvs_bt.cli import main
from uibvs_bt.record import load_run
from uibvs_bt.record.reader import load_detections
from uibvs_bt.record.recording import load_recording
from uibvs_bt.registry import default_registry
from uibvs_bt.replay import replay_run
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]
EXP1_TASK, RENDERED_RIG = ROOT / "tasks/dissector_calibration.yaml", ROOT / "rigs/dissector_rendered.yaml"
TICKS = 80


def the_run(out: Path) -> Path:
    (run,) = [p for p in out.iterdir() if p.is_dir()]
    return run


def coordinates(run: Path) -> list[list[str]]:
    """ticks.csv's tick and robot coordinate columns, as written (text: compared exactly)."""
    with open(run / "ticks.csv", newline="") as f:
        rows = list(csv.reader(f))
    cols = [i for i, c in enumerate(rows[0]) if c == "tick" or c.endswith("_counts") and not c.startswith("target_")]
    assert len(cols) == 4, rows[0]
    return [[r[i] for i in cols] for r in rows[1:]]


def leaves(run: Path) -> tuple[list[str], list[tuple[str, str]]]:
    """The active leaf per tick and the tree's status changes (node, status) in order."""
    data = load_run(run)
    return data.ticks["leaf"], [(e["node"], e["status"]) for e in data.events]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("recorded")
    assert main(["run", str(EXP1_TASK), "--out", str(out), "--seed", "0", "--max-ticks", str(TICKS),
                 "--quiet", "--record"]) == 1                # the tick budget ends it: "failed"
    return the_run(out)


@pytest.fixture(scope="module")
def replayed(recorded, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("replayed")
    assert main(["replay", str(recorded), "--out", str(out), "--quiet"]) == 1
    return the_run(out)


def test_the_recording_holds_every_frame_grabbed_and_the_robot_per_tick(recorded):
    rec = load_recording(recorded)
    assert len(rec.ticks) == TICKS and [t.tick for t in rec.ticks] == list(range(1, TICKS + 1))
    assert rec.robot["coordinate_names"] == ["x", "y", "z"] and rec.robot["settle_frames"] == 0
    assert rec.robot["envelope"]["workspace"]["x"] == [0.0, 100000.0]
    grabbed = {d["tick"] for d in load_detections(recorded)}          # ticks that looked at a camera
    summary = yaml.safe_load((recorded / "result.yaml").read_text())["summary"]["recording"]
    for name, cam in rec.cameras.items():
        assert cam.ticks == sorted(grabbed) and summary["frames"][name] == len(cam)
        assert cam.image(len(cam) - 1).shape == (240, 320, 3)         # the last frame decodes
    # the sidecar is video_file's `index,time_s` plus the tick
    head = (recorded / "recording/side.frames.csv").read_text().splitlines()[:2]
    assert head[0] == "index,time_s,tick" and head[1].split(",")[0] == "0"
    probing = [t for t in rec.ticks if t.start.settled and not t.end.settled]
    assert probing, "no tick where the tree commanded a settled robot (the probe's moves)"


def test_a_replay_with_the_same_detectors_finds_exactly_what_the_run_found(recorded, replayed):
    assert (replayed / "detections.jsonl").read_text() == (recorded / "detections.jsonl").read_text()
    assert coordinates(replayed) == coordinates(recorded)
    run_leaves, run_events = leaves(recorded)
    replay_leaves, replay_events = leaves(replayed)
    assert replay_leaves == run_leaves and replay_events == run_events
    assert {"detect home", "probe home"} <= set(run_leaves)
    result = yaml.safe_load((replayed / "result.yaml").read_text())
    meta = yaml.safe_load((replayed / "meta.yaml").read_text())
    assert result["replay_of"] == meta["replay_of"] == str(recorded) and result["seed"] == 0
    assert result["reason"] == f"the recording ends after {TICKS} ticks"
    assert result["summary"]["replay"]["robot_commands"]["commands"] > 0     # sent nowhere
    for name in ("ticks.csv", "events.jsonl", "ground_truth.yaml", "report.html", "plots"):
        assert (replayed / name).exists(), name


def test_a_replay_with_a_changed_detector_finds_other_points_on_the_same_frames(recorded, tmp_path):
    reg = default_registry()
    rig = yaml.safe_load((recorded / "rig.yaml").read_text())
    rig["detectors"]["cone_vertex"]["params"] = {"exclude_base_frac": 0.4}   # shorter flank fits
    (tmp_path / "rig.yaml").write_text(yaml.safe_dump(rig))
    result = replay_run(recorded, reg, load_rig(tmp_path / "rig.yaml", reg), out=tmp_path / "out",
                        max_ticks=30, progress=None, plots=False)
    assert result.ticks == 30
    original = {d["tick"]: d["cameras"] for d in load_detections(recorded)}
    changed = {d["tick"]: d["cameras"] for d in load_detections(result.run_dir)}
    vertex = [t for t in changed if "cone_vertex" in changed[t]["side"]]
    assert vertex == [1, 2, 3, 4, 5]                          # detect home, on the same ticks
    for t in vertex:
        for cam in ("overhead", "side"):
            a, b = original[t][cam]["cone_vertex"], changed[t][cam]["cone_vertex"]
            assert "points" in a and "points" in b and a["points"] != b["points"]
            assert np.allclose(a["points"], b["points"], atol=3.0)   # the same vertex, fitted otherwise
    tip = [t for t in changed if "forceps_tip" in changed[t]["side"]]
    assert tip and all(changed[t] == original[t] for t in tip)    # the unchanged detector: identical


class Unplugged(RuntimeError):
    pass


def test_a_run_cut_short_by_an_error_replays_up_to_where_it_ends(tmp_path):
    reg = default_registry()
    rig_spec = load_rig(RENDERED_RIG, reg)
    task = load_task(EXP1_TASK, reg, rig_spec.roles())
    cut_at = 12                                        # the side camera fails on its 12th grab

    def unplug_side(rig):
        cam, grabs = rig.cameras["side"], []

        class Failing:
            name = cam.name

            def grab(self):
                grabs.append(1)
                if len(grabs) == cut_at:
                    raise Unplugged("side camera unplugged")
                return cam.grab()
        rig.cameras["side"] = Failing()

    run = run_task(task, rig_spec, reg, out=tmp_path / "run", seed=0, progress=None, on_rig=unplug_side,
                   record=True, plots=False)
    assert run.status == "error" and "side camera unplugged" in run.reason
    rec = load_recording(run.run_dir)
    assert len(rec.ticks) == run.ticks and len(rec.cameras["side"]) == cut_at - 1
    replay = replay_run(run.run_dir, reg, out=tmp_path / "replay", progress=None, plots=False)
    assert replay.ticks == run.ticks and replay.reason == f"the recording ends after {run.ticks} ticks"
    original, again = load_detections(run.run_dir), load_detections(replay.run_dir)
    assert again[:len(original)] == original           # every tick the run finished, exactly
    last = again[-1]["cameras"]["side"]                # the failed tick: the side frame is stale
    assert all("stale frame from camera side" in d.get("missed", "") for d in last.values())


def test_recording_does_not_change_a_run_and_a_projective_run_replays_from_its_projections(tmp_path):
    task = str(ROOT / "tasks/calibrate_points.yaml")
    args = ["--seed", "2", "--max-ticks", "120", "--quiet"]
    assert main(["run", task, "--out", str(tmp_path / "plain"), *args]) == 1
    assert main(["run", task, "--out", str(tmp_path / "recorded"), *args, "--record"]) == 1
    plain, recorded = the_run(tmp_path / "plain"), the_run(tmp_path / "recorded")
    for name in ("ticks.csv", "detections.jsonl", "events.jsonl"):
        assert (recorded / name).read_text() == (plain / name).read_text(), name
    assert not (recorded / "recording/overhead.avi").exists()        # no pixels: projections only
    assert main(["replay", str(recorded), "--out", str(tmp_path / "replay"), "--quiet"]) == 1
    replay = the_run(tmp_path / "replay")
    assert (replay / "detections.jsonl").read_text() == (plain / "detections.jsonl").read_text()
    assert (replay / "ticks.csv").read_text() == (plain / "ticks.csv").read_text()


def test_replay_of_a_folder_without_a_recording_is_refused(tmp_path, capsys):
    assert main(["run", str(ROOT / "tasks/calibrate_points.yaml"), "--out", str(tmp_path), "--seed", "1",
                 "--max-ticks", "5", "--quiet"]) == 1
    run = the_run(tmp_path)
    capsys.readouterr()
    assert main(["replay", str(run), "--out", str(tmp_path / "replays")]) == 2
    err = capsys.readouterr().err
    assert "no recording here" in err and "uibvs run TASK --record" in err
    assert main(["replay", str(tmp_path / "nothing")]) == 2
    assert "not a run folder" in capsys.readouterr().err
    assert not (tmp_path / "replays").exists()


def video_file_frames(recorded: Path, timestamps: str | None):
    from uibvs_bt.interfaces import RigContext
    from uibvs_plugins.cameras.video_file import VideoFileCamera
    n = len(load_recording(recorded).cameras["side"])
    params = {"path": str(recorded / "recording/side.avi"), "timestamps": timestamps}
    cam = VideoFileCamera(params, RigContext(role="side"))
    return [cam.grab() for _ in range(n)]


def test_video_file_replays_a_recorded_camera_with_the_recordings_times(recorded):
    """A recorded camera is a `video_file` camera: it finds the sidecar beside the video (and
    ignores its `tick` column); the frames come out bit for bit, with the run's capture times."""
    frames = load_recording(recorded).cameras["side"]
    got = video_file_frames(recorded, None)
    assert [f.time_s for f in got] == frames.times
    assert all(np.array_equal(f.image, frames.image(i)) for i, f in enumerate(got))


def test_the_record_and_replay_options_are_in_docs_cli_md():
    import argparse
    from uibvs_bt.cli import build_parser
    docs = (ROOT / "docs/cli.md").read_text()
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    synopsis = {line.split("`")[1] for line in docs.splitlines() if line.startswith("| `uibvs ")}
    for command in ("run", "replay"):
        (line,) = [s for s in synopsis if s.startswith(f"uibvs {command} ")]
        options = {o for a in sub.choices[command]._actions for o in a.option_strings
                   if o.startswith("--") and o != "--help"}
        assert {o for o in options if o not in line} <= {"--include-path"}, (command, line)   # -I DIR
    assert "## Record and replay" in docs and "recording/" in docs
