"""A robot fault (protective stop, controller error, lost connection) raised by a backend fails
the active leaf with the controller's reason, stops the robot, and leaves a complete run folder —
also when the stop itself cannot reach the robot."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from uibvs_bt.interfaces import RobotFault, RobotWrapper
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]


class FaultingRobot(RobotWrapper):
    """Test double: after `after` commands the controller reports a protective stop; with
    `lost`, every later call (the stop too) fails as a dropped connection would."""

    def __init__(self, robot, after: int, lost: bool):
        super().__init__(robot)
        self.after, self.lost, self.commands, self.faulted, self.stops = after, lost, 0, False, 0

    def command(self, target):
        self.commands += 1
        if self.commands > self.after:
            self.faulted = True
            raise RobotFault("protective stop (controller: C153A1 'joint 2 torque limit')")
        self.robot.command(target)

    def stop(self):
        self.stops += 1
        if self.faulted and self.lost:
            raise RobotFault("connection to 10.0.0.2:30004 lost")
        self.robot.stop()


@pytest.mark.parametrize("lost", [False, True])
def test_a_robot_fault_fails_the_leaf_with_the_controllers_reason(tmp_path, lost):
    reg = default_registry()
    task = load_task(ROOT / "tasks" / "calibrate_points.yaml", reg)
    rig = load_rig(ROOT / "rigs" / "projective_stage.yaml", reg)
    holder = {}

    def on_rig(r):
        r.robot = holder["robot"] = FaultingRobot(r.robot, after=25, lost=lost)

    res = run_task(task, rig, reg, out=tmp_path, seed=3, progress=None, on_rig=on_rig, plots=False)
    assert res.status == "failed"
    assert "robot fault: protective stop (controller: C153A1 'joint 2 torque limit')" in res.reason
    assert res.reason.startswith("point_servo: robot fault")      # the leaf that was moving the robot
    result = yaml.safe_load((res.run_dir / "result.yaml").read_text())
    assert result["status"] == "failed" and "protective stop" in result["reason"]
    assert result["summary"]["ticks"] == res.ticks
    events = [json.loads(line) for line in (res.run_dir / "events.jsonl").read_text().splitlines()]
    stops = [e for e in events if e.get("status") == "STOP"]
    assert stops, events
    if lost:
        assert any("stop could not be sent (connection to 10.0.0.2:30004 lost)" in e["message"] for e in stops)
    else:
        assert holder["robot"].stops >= 1
