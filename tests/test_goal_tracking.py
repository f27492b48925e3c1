"""A static goal followed while servoing (`goal_detector`): the side camera is panned 1° mid-servo,
the goal is re-detected one camera at a time every `redetect_every` ticks, and the servo still
puts the tool on the goal — which a fixed goal key would miss."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]

TASK = """
task: follow_goal
tree:
  sequence:
    children:
      - detect: {detector: cone_vertex, output: "{goal}", frames: 3}
      - init_jacobian: {tool: forceps_tip, output: "{J}"}
      - point_servo: {name: servo, tool: forceps_tip, goal: "{goal}", jacobian: "{J}", tolerance_px: 0.3%s}
      - store_joints: {label: home}
"""


def run(tmp_path, follow: bool):
    reg = default_registry()
    f = tmp_path / f"follow_{follow}.yaml"
    f.write_text(TASK % (", goal_detector: cone_vertex" if follow else ""))
    rig = load_rig(ROOT / "rigs" / "projective_stage.yaml", reg)
    task = load_task(f, reg, rig.roles())
    state = {"ticks": 0}

    def bump(tick, ctx):
        if ctx.telemetry.leaf != "servo" or state.get("done"):
            return
        state["ticks"] += 1
        if state["ticks"] == 15:
            ctx.rig.robot.world.cameras["side"].perturb(1.0, axis_cam=(0.0, 1.0, 0.0))
            state["done"] = True
    res = run_task(task, rig, reg, out=tmp_path, seed=2, progress=None, on_tick=bump, plots=False)
    assert state.get("done"), "the bump never happened"
    truth = yaml.safe_load((res.run_dir / "ground_truth.yaml").read_text())["points"]["home"]["values"]
    got = res.stored.get("home", {}).get("values")
    err = None if got is None else float(np.linalg.norm([got[a] - truth[a] for a in "xyz"]))
    return res, err


def test_a_goal_detector_follows_a_camera_turned_mid_servo(tmp_path):
    res, err = run(tmp_path, follow=True)
    assert res.status == "succeeded", res.reason
    fixed_res, fixed_err = run(tmp_path, follow=False)
    # the fixed goal still converges — onto where the cone's image was before the turn
    assert fixed_err is None or err < 0.5 * fixed_err, (err, fixed_err)
    assert err < 40.0, err          # counts (2000 = 1 mm): on the cone within 0.02 mm
