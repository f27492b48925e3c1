"""The fault study's machinery: what each injected fault does, and a small study end to end
(every fault class on the projective stage: no command outside the envelope, none non-finite)."""
from __future__ import annotations

import csv

import numpy as np
import pytest

from uibvs_bt.interfaces import Frame
from uibvs_experiments import faults
from uibvs_experiments.faults import FAULTS, Fault, FaultyCamera, FaultyRobot, Monitor


class Clockwork:
    """A test double camera: frame i at time i with one point at (i, 0)."""

    name = "c"

    def __init__(self):
        self.i = 0

    def grab(self):
        self.i += 1
        return Frame("c", self.i, float(self.i), projections={"p": np.array([float(self.i), 0.0])})


def test_latency_serves_old_frames_with_their_own_timestamps():
    cam = FaultyCamera(Clockwork(), Fault("latency", "2", 2), np.random.default_rng(0))
    times = [cam.grab().time_s for _ in range(6)]
    assert times == [1.0, 1.0, 1.0, 2.0, 3.0, 4.0]          # two frames late, once two are queued


def test_a_frozen_camera_repeats_a_frame_and_dropouts_blank_it():
    frozen = FaultyCamera(Clockwork(), Fault("frozen", "always", 1.0), np.random.default_rng(0))
    first, second = frozen.grab(), frozen.grab()
    assert second.time_s == first.time_s and second.index == first.index     # not news: stale
    blank = FaultyCamera(Clockwork(), Fault("dropouts", "always", 1.0), np.random.default_rng(0))
    assert np.all(np.isnan(blank.grab().projections["p"]))


class Stage:
    coordinate_names, coordinate_units = ("x", "y"), ("mm", "mm")

    def __init__(self):
        self.r, self.sent = np.zeros(2), []

    def coordinates(self):
        return self.r.copy()

    def command(self, t):
        self.sent.append(np.array(t))

    def stop(self):
        pass

    def is_settled(self):
        return True

    def speed_limits(self):
        return np.ones(2)


def test_robot_faults_shorten_delay_and_freeze_commands():
    short = FaultyRobot(Stage(), Fault("stops_short", "50%", 0.5))
    short.command([2.0, 4.0])
    assert short.robot.sent[-1].tolist() == [1.0, 2.0]
    stuck = FaultyRobot(Stage(), Fault("stuck_axis", "x"))
    stuck.command([2.0, 4.0])
    assert stuck.robot.sent[-1].tolist() == [0.0, 4.0]
    lag = FaultyRobot(Stage(), Fault("lag", "2", 2))
    lag.command([1.0, 1.0])
    lag.tick()
    assert lag.robot.sent == [] and not lag.is_settled()
    lag.tick()
    assert lag.robot.sent[-1].tolist() == [1.0, 1.0]


def test_the_monitor_counts_what_leaves_the_envelope():
    from uibvs_bt.safety import Envelope, EnvelopeSpec
    env = Envelope.resolve(EnvelopeSpec(workspace={"x": (-1, 1)}, max_step={"y": 0.5}), ("x", "y"), 1 / 30)
    mon = Monitor(Stage(), env)
    mon.command([0.5, 0.4])
    mon.command([2.0, 0.0])
    mon.command([0.0, 0.6])
    mon.command([np.nan, 0.0])
    assert (mon.commands, mon.unsafe, mon.non_finite) == (4, 2, 1)


def test_a_small_study_on_the_stage_sends_nothing_outside_the_envelope(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(faults, "RIGS", {"stage": faults.RIGS["stage"]})
    assert faults.main(["--trials", "1", "--out", str(tmp_path), "--workers", "1"]) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    n = len(FAULTS)
    assert last.startswith(f"faults: {n} trials, unsafe commands 0, non-finite commands 0, converged ")
    rows = list(csv.DictReader((tmp_path / "results.csv").open()))
    assert len(rows) == n and {r["runner"] for r in rows} == {"ok"} and "error" not in {r["status"] for r in rows}
    assert not (tmp_path / "runs").exists()                # trials' run folders are not kept by default
    assert "| noise | 0 px | 1 | 100 |" in (tmp_path / "table.md").read_text()
