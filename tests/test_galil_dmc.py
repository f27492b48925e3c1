"""The Galil DMC backend (`plugins/robots/galil_dmc.py`) against the emulated controller of
`tests/galil_emulator.py` (a test double, not the hardware): moves, the stop-before-retarget that
the controller imposes, stop, speed limits, every fault as a RobotFault naming host:port, bad
targets, and one task run end to end through a rig (registered here by hand, as the entry point
would: pyproject.toml is not edited by this change)."""
from __future__ import annotations

import json
import math
import signal
import socket
import time

import numpy as np
import pytest
import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from galil_emulator import GalilEmulator
from uibvs_bt.interfaces import Frame, RobotFault, validate_params
from uibvs_bt.registry import Registry
from uibvs_bt.rig import build_rig, validate_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.source import InvalidFile
from uibvs_bt.tree.spec import load_task
from uibvs_plugins.robots.galil_dmc import GalilDMC
from uibvs_sim.worlds.projective import stage_world

FAST = dict(speed_counts_s=20000, accel_counts_s2=204800, reply_timeout_s=0.5, stop_timeout_s=1.0)


@pytest.fixture(autouse=True)
def _bounded(request):
    """No test here runs longer than a few seconds, whatever a socket does (SIGALRM)."""
    bound = 40 if "end_to_end" in request.node.name or "mid_run" in request.node.name else 10

    def expired(signum, frame):
        raise TimeoutError(f"{request.node.name} ran longer than {bound} s")
    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(bound)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.fixture
def emulator():
    emu = GalilEmulator(start=(0, 0, 0))
    try:
        yield emu
    finally:
        emu.close()


@pytest.fixture
def connect(emulator):
    made = []

    def make(**params) -> GalilDMC:
        robot = GalilDMC({"host": emulator.host, "port": emulator.port, **FAST, **params})
        made.append(robot)
        return robot
    yield make
    for robot in made:
        robot.close()


def until(condition, timeout_s: float = 3.0, what: str = "condition"):
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(f"{what} not reached within {timeout_s} s")
        time.sleep(0.005)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def registry_with_galil() -> Registry:
    reg = Registry.discover()
    reg.add("robots", "galil_dmc", GalilDMC, "tests (as the entry point would)")
    return reg


# -- moving ------------------------------------------------------------------------------------
def test_moves_to_a_target_and_reads_it_back(connect, emulator):
    robot = connect()
    robot.command([4000, -3000, 1500.4])            # whole counts: 1500.4 -> 1500
    assert emulator.moving("A")                     # command() returned with the move under way
    assert not robot.is_settled()
    mid = robot.coordinates()
    assert 0 <= mid[0] < 4000 and -3000 < mid[1] <= 0
    until(robot.is_settled, what="settled at the target")
    np.testing.assert_array_equal(robot.coordinates(), [4000, -3000, 1500])
    assert emulator.positions() == pytest.approx({"A": 4000, "B": -3000, "C": 1500})
    assert "PA 4000,-3000,1500" in emulator.log and "BG ABC" in emulator.log
    assert emulator.commands("ST") == []            # nothing was moving: nothing to stop
    n = len(emulator.log)
    robot.command([4000, -3000, 1500])              # the same target again sends no motion command
    assert not [c for c in emulator.log[n:] if c[:2] in ("PA", "BG", "ST")]


def test_a_new_target_while_moving_stops_that_axis_first_then_goes(connect, emulator):
    robot = connect()
    robot.command([8000, 8000, 0])
    until(lambda: emulator.positions()["B"] > 1000, what="y under way")
    n = len(emulator.log)
    robot.command([8000, 3000, 0])                  # only y's target changes
    new = emulator.log[n:]
    st, pa, bg = new.index("ST B"), new.index("PA ,3000"), new.index("BG B")
    assert st < pa < bg, new                        # stop, (wait,) then the new target and begin
    assert any(c == "MG _BGB" for c in new[st:pa]), "waited for y to stop before PA"
    assert [c for c in new if c[:2] == "ST"] == ["ST B"]      # x was not stopped: it keeps going
    assert emulator.moving("A")
    until(robot.is_settled, what="settled at the new target")
    np.testing.assert_array_equal(robot.coordinates(), [8000, 3000, 0])


def test_retarget_tolerance_lets_a_moving_axis_keep_its_target(connect, emulator):
    robot = connect(retarget_tolerance_counts=100)
    robot.command([8000, 0, 0])
    until(lambda: emulator.positions()["A"] > 1000, what="x under way")
    robot.command([8050, 0, 0])                     # within 100 counts of the running target
    assert emulator.commands("ST") == []
    until(robot.is_settled, what="settled")
    assert robot.coordinates()[0] == 8000           # the move ended at the target it kept
    robot.command([8050, 0, 0])                     # at rest, the next command is exact
    until(robot.is_settled, what="settled again")
    assert robot.coordinates()[0] == 8050


def test_stop_ends_at_rest_and_holds_there(connect, emulator):
    robot = connect()
    robot.command([30000, 30000, 30000])
    until(lambda: emulator.positions()["A"] > 2000, what="under way")
    robot.stop()
    assert not any(emulator.moving(k) for k in "ABC")
    assert robot.is_settled()                       # at rest where the stop brought it
    here = robot.coordinates()
    assert np.all((here > 2000) & (here < 30000))
    time.sleep(0.05)
    np.testing.assert_array_equal(robot.coordinates(), here)
    assert "ST ABC" in emulator.log


def test_speed_limits_are_what_the_controller_was_given(connect, emulator):
    robot = connect(speed_counts_s={"x": 8000, "y": 4000, "z": 2000}, axes={"x": "C", "y": "A", "z": "B"})
    np.testing.assert_array_equal(robot.speed_limits(), [8000, 4000, 2000])
    assert "SP 4000,2000,8000" in emulator.log      # positional fields A, B, C
    assert [emulator.axes[k].sp for k in "CAB"] == [8000, 4000, 2000]
    assert robot.unit_conversions() == {a: ("mm", 1 / 2000) for a in "xyz"}
    robot.command([100, 200, 300])
    until(robot.is_settled, what="settled")
    assert emulator.positions() == pytest.approx({"C": 100, "A": 200, "B": 300})
    np.testing.assert_array_equal(robot.coordinates(), [100, 200, 300])


@pytest.mark.parametrize("params, says", [
    ({"axes": {"x": "A", "y": "A", "z": "C"}}, "its own controller axis"),
    ({"speed_counts_s": {"x": 8000, "y": 8000}}, "missing z"),
    ({"accel_counts_s2": 500}, "1024"),
    ({"speed_counts_s": 8000, "accel_counts_s2": 1024, "stop_timeout_s": 2.0}, "stop from full speed"),
    ({"port": 0}, "port"),
    ({"speed_counts_s": math.inf}, "speed_counts_s"),
])
def test_parameters_are_checked_before_anything_connects(params, says):
    with pytest.raises(ValidationError, match=says):
        GalilDMC.Params.model_validate({"host": "127.0.0.1", **params})


# -- faults ------------------------------------------------------------------------------------
def test_a_controller_refusal_is_a_robot_fault_with_its_words(connect, emulator):
    robot = connect()
    emulator.fail_next("BG", 22, "Begin not possible due to Limit Switch")
    with pytest.raises(RobotFault) as caught:
        robot.command([1000, 0, 0])
    message = str(caught.value)
    assert f"127.0.0.1:{emulator.port}" in message
    assert "'BG A' refused: 22 Begin not possible due to Limit Switch" in message
    np.testing.assert_array_equal(robot.coordinates(), [0, 0, 0])    # the connection is still fine


def test_the_emulator_refuses_what_the_controller_refuses():
    """The emulator itself: ':' / '?' replies, TC1's code and text, no PA or BG on a moving axis."""
    with GalilEmulator() as emu, socket.create_connection((emu.host, emu.port), timeout=1.0) as s:
        s.settimeout(1.0)

        def ask(cmd: str) -> str:
            s.sendall(cmd.encode() + b"\r")
            reply = b""
            while not reply.endswith((b":", b"?")):
                reply += s.recv(4096)
            return reply.decode()
        assert ask("PA 20000") == ":"
        assert ask("BG A") == ":"
        assert ask("MG _BGA") == " 1.0000\r\n:"
        assert ask("PA 100") == "?"
        assert ask("TC1") == "7 Command not valid while running\r\n:"
        assert ask("BG A") == "?"
        assert ask("TC1") == "21 Begin not valid while running\r\n:"
        assert ask("bg") == "?"
        assert ask("TC1") == "1 Unrecognized command\r\n:"
        assert ask("ST A") == ":"
        until(lambda: not emu.moving("A"), what="stopped")
        assert ask("SC A") == "4\r\n:"
        assert ask("TP AB").endswith(", 0\r\n:")


def test_a_lost_connection_mid_move_is_a_robot_fault_naming_the_controller(connect, emulator):
    robot = connect()
    robot.command([30000, 0, 0])
    emulator.drop_connections()
    with pytest.raises(RobotFault, match=f"Galil DMC at 127.0.0.1:{emulator.port}: connection lost"):
        robot.coordinates()
    started = time.monotonic()
    with pytest.raises(RobotFault, match="does not reconnect"):
        robot.stop()                                # no retry, no reconnect: at once
    assert time.monotonic() - started < 0.1


def test_no_reply_is_a_robot_fault_after_the_reply_timeout(connect, emulator):
    robot = connect(reply_timeout_s=0.2)
    emulator.mute_next("TP")
    started = time.monotonic()
    with pytest.raises(RobotFault, match=rf"127.0.0.1:{emulator.port}: no reply to 'TP ABC' within 0.2 s"):
        robot.coordinates()
    assert time.monotonic() - started < 1.0
    with pytest.raises(RobotFault, match="no connection"):     # the reply stream may be out of step
        robot.coordinates()


def test_an_axis_the_controller_stops_on_its_own_is_a_fault(connect, emulator):
    robot = connect()
    robot.command([30000, 0, 0])
    until(lambda: emulator.positions()["A"] > 1000, what="under way")
    emulator.halt("A", stop_code=2)                 # as a forward limit switch would
    until(lambda: not emulator.moving("A"), what="halted")
    with pytest.raises(RobotFault, match="axis x \\(A\\) stopped short of its target 30000 counts: stop code 2 "
                                         "\\(stopped by the forward limit switch"):
        robot.is_settled()


def test_a_refused_connection_is_a_clear_error_naming_host_and_port():
    port = free_port()
    with pytest.raises(RobotFault, match=f"Galil DMC at 127.0.0.1:{port}: cannot connect") as caught:
        GalilDMC({"host": "127.0.0.1", "port": port, "connect_timeout_s": 1.0})
    assert "TCP port" in str(caught.value)
    reg = registry_with_galil()
    spec = validate_rig(rig_doc("127.0.0.1", port, cameras="projective"), reg, None)
    with pytest.raises(InvalidFile, match=f"robot: plugin 'galil_dmc' failed to start: RobotFault: "
                                          f"Galil DMC at 127.0.0.1:{port}: cannot connect"):
        build_rig(spec, reg)


@pytest.mark.parametrize("target", [[math.nan, 0, 0], [0, math.inf, 0], [0, 0], [[0, 0, 0]], "far", [3e9, 0, 0]])
def test_a_target_that_is_not_three_finite_counts_is_a_value_error(connect, emulator, target):
    robot = connect()
    n = len(emulator.log)
    with pytest.raises(ValueError, match="target"):
        robot.command(target)
    assert emulator.log[n:] == []                   # nothing reached the controller


def test_a_rig_with_the_stage_must_declare_an_envelope():
    reg = registry_with_galil()
    doc = rig_doc("127.0.0.1", 23, cameras="projective")
    del doc["envelope"]
    with pytest.raises(InvalidFile, match="moves real hardware"):
        validate_rig(doc, reg, None)


# -- a task, end to end ------------------------------------------------------------------------
def rig_doc(host: str, port: int, cameras: str, **robot) -> dict:
    axes = "xyz"
    return {"rig": "galil_emulated_stage", "frame_rate_hz": 100,
            "robot": {"plugin": "galil_dmc", "params": {"host": host, "port": port, **robot}},
            "cameras": {"overhead": {"plugin": cameras}, "side": {"plugin": cameras}},
            "detectors": {"forceps_tip": {"plugin": "projected_point", "params": {"points": ["tool_tip"]}},
                          "cone_vertex": {"plugin": "projected_point", "params": {"points": ["cone_vertex"]}}},
            "envelope": {"workspace": {a: [0, 100000] for a in axes}, "max_step": {a: 2000 for a in axes}}}


HOME_TASK = """
task: galil_home
params: {speed: 20000}
tree:
  sequence:
    name: calibrate home
    children:
      - detect: {detector: cone_vertex, output: "{goal}", frames: 5}
      - init_jacobian: {tool: forceps_tip, output: "{J}", speed: "${speed}"}
      - point_servo: {tool: forceps_tip, goal: "{goal}", jacobian: "{J}", tolerance_px: 0.5, speed: "${speed}"}
      - store_joints: {label: home}
"""


def emulated_stage_view(world, emulator, letters="ABC"):
    """A camera plugin for the test: the projective scene of `world` seen with its stage where
    the emulated controller's axes really are (the emulator plays the hardware, the projective
    world the optics). Frames carry wall-clock timestamps, as a live camera's do."""

    class EmulatedStageView:
        """Projective view of a simulated scene whose stage follows the emulated Galil controller."""

        class Params(BaseModel):
            model_config = ConfigDict(extra="forbid")

        def __init__(self, params=None, context=None):
            validate_params(type(self), params)
            self.name = self.view = context.role
            context.shared["world"] = world         # detectors check point names; ground truth
            self.index = 0

        def grab(self) -> Frame:
            at = emulator.positions()
            world.stage.teleport([at[k] for k in letters])
            self.index += 1
            return Frame(self.name, self.index, time.monotonic(), projections=world.project(self.view))
    return EmulatedStageView


def run_home(tmp_path, world, emu, **run):
    """HOME_TASK through `run_task` on a galil_dmc rig against the emulator, seeing `world`."""
    reg = registry_with_galil()
    reg.add("cameras", "emulated_stage_view", emulated_stage_view(world, emu), "tests")
    spec = validate_rig(rig_doc(emu.host, emu.port, "emulated_stage_view", speed_counts_s=20000,
                                accel_counts_s2=2048000, reply_timeout_s=0.5, stop_timeout_s=1.0), reg, None)
    task_file = tmp_path / "galil_home.yaml"
    task_file.write_text(HOME_TASK)
    task = load_task(task_file, reg, spec.roles())
    return run_task(task, spec, reg, out=tmp_path, seed=0, progress=None, plots=False, **run)


def test_a_task_runs_end_to_end_on_the_emulated_controller(tmp_path):
    """Detect the cone vertex, probe the Jacobian, point-servo onto it and store the counts, through
    the runner, the safety envelope and the TCP protocol; accuracy against the scene's ground truth."""
    world = stage_world(seed=0)
    with GalilEmulator(start=world.stage.coordinates()) as emu:
        result = run_home(tmp_path, world, emu, max_ticks=1500)
        assert result.status == "succeeded", result.reason
        restarts = len(emu.commands("ST"))
    stored = yaml.safe_load((result.run_dir / "result.yaml").read_text())["stored"]["home"]
    truth = yaml.safe_load((result.run_dir / "ground_truth.yaml").read_text())["points"]["home"]
    got = np.array([stored["values"][a] for a in "xyz"])
    want = np.array([truth["values"][a] for a in "xyz"])
    err_mm = np.linalg.norm(world.stage.tip_world(got) - world.stage.tip_world(want))
    span_mm = max(0.5 * c.depth(np.array(truth["world_mm"])) / c.fx for c in world.cameras.values())
    assert err_mm < 2 * span_mm, (err_mm, span_mm)      # within what 0.5 px per camera spans there
    assert stored["units"] == {"x": "counts", "y": "counts", "z": "counts"}
    assert restarts > 0, "the servo retargeted a moving axis at least once (stop, then PA/BG)"


@pytest.mark.parametrize("fault", ["lost connection", "controller error"])
def test_a_fault_mid_run_fails_the_running_leaf_with_the_controllers_reason(tmp_path, fault):
    """The connection dropped, or the controller refusing the next command, while the task probes
    or servoes: the run fails that leaf with what the controller said, tries to stop the robot
    (and records whether it could), and leaves a complete run folder."""
    world = stage_world(seed=0)
    with GalilEmulator(start=world.stage.coordinates()) as emu:

        def on_tick(tick, ctx):
            if tick == 12:
                if fault == "lost connection":
                    emu.drop_connections()
                else:
                    emu.fail_next("PA", 22, "Begin not possible due to Limit Switch")
        result = run_home(tmp_path, world, emu, max_ticks=600, on_tick=on_tick)
    assert result.status == "failed", result.reason
    assert "robot fault" in result.reason and "Galil DMC at 127.0.0.1" in result.reason, result.reason
    assert result.reason.split(":")[0] in {"init_jacobian", "point_servo"}, result.reason
    if fault == "controller error":
        assert "Limit Switch" in result.reason
    run = yaml.safe_load((result.run_dir / "result.yaml").read_text())
    assert run["status"] == "failed" and run["summary"]["ticks"] == result.ticks
    events = [json.loads(line) for line in (result.run_dir / "events.jsonl").read_text().splitlines()]
    assert any(e["status"] == "STOP" for e in events)
