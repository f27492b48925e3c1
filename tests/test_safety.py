"""The safety envelope below every leaf: clips, refusals, blind motion, stale frames, rig files.

The property tests drive the guard (and a real servo loop behind it) with arbitrary sequences of
commands and detections and check what reached the robot, not what the guard says it did."""
from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from uibvs_bt.interfaces import Detection, Frame, Spinner
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import build_rig, load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.safety import Envelope, EnvelopeRefusal, EnvelopeSpec, guard_robot
from uibvs_bt.servo import BroydenEstimator, ControllerConfig, ServoController, ServoLoop, point_features
from uibvs_bt.tree.context import Rig, RunContext
from uibvs_bt.tree.source import InvalidFile
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]
RIGS = ROOT / "rigs"
NAMES = ("x", "y", "z")
PERIOD = 1.0 / 30


class FakeRobot:
    """A test double: arrives at each target at once, and keeps every command it was sent."""

    coordinate_names = NAMES
    coordinate_units = ("mm",) * 3

    def __init__(self, r0=(0.0, 0.0, 0.0)):
        self.r = np.array(r0, dtype=float)
        self.sent: list[np.ndarray] = []
        self.stops = 0

    def coordinates(self):
        return self.r.copy()

    def command(self, target):
        self.sent.append(np.array(target, dtype=float))

    def arrive(self):
        if self.sent:
            self.r = self.sent[-1].copy()

    def stop(self):
        self.stops += 1

    def is_settled(self):
        return not self.sent or bool(np.all(self.r == self.sent[-1]))

    def speed_limits(self):
        return np.full(3, 100.0)


SPEC = EnvelopeSpec(workspace={"x": (-10, 10), "y": (-10, 10), "z": (0, 5)},
                    max_step={"x": 1.0, "y": 1.0, "z": 0.5}, max_blind_ticks=2,
                    max_blind_distance={"x": 1.5, "y": 1.5, "z": 1.5})


def guarded(spec=SPEC, r0=(0.0, 0.0, 1.0)):
    robot, events, seen = FakeRobot(r0), [], {"now": True}
    guard = guard_robot(robot, Envelope.resolve(spec, NAMES, PERIOD), PERIOD,
                        observation=lambda: seen["now"], event=lambda s, m: events.append((s, m)))
    return guard, robot, events, seen


def inside(env: Envelope, target) -> bool:
    return bool(np.all(target >= env.lower) and np.all(target <= env.upper))


def test_a_target_outside_the_workspace_is_clipped_onto_it_with_an_event():
    guard, robot, events, _ = guarded(r0=(0.0, 0.0, 0.2))
    guard.command([0.5, 0.0, -3.0])
    assert robot.sent[-1].tolist() == [0.5, 0.0, 0.0]
    assert events == [("CLIP", "target clipped to the workspace: axis z -3 → 0")]
    assert guard.counts.clipped_workspace == 1


def test_a_long_step_is_shortened_along_its_direction_and_pursued_until_reached():
    guard, robot, events, _ = guarded()
    guard.command([4.0, 2.0, 1.0])                   # 4 × max_step on x
    np.testing.assert_allclose(robot.sent[-1], [1.0, 0.5, 1.0])
    assert not guard.is_settled()                    # not where it was asked to go
    for _ in range(5):
        robot.arrive()
        guard.begin_tick()
    np.testing.assert_allclose(robot.sent[-1], [4.0, 2.0, 1.0])
    robot.arrive()
    assert guard.is_settled()
    assert all(np.all(np.abs(b - a) <= np.array([1.0, 1.0, 0.5]) + 1e-12) for a, b in zip(robot.sent, robot.sent[1:]))
    assert [s for s, _ in events] == ["CLIP"]        # one event for the streak; counts have each
    assert guard.counts.clipped_step == 3


def test_max_speed_caps_the_speed_limits_and_one_ticks_step():
    spec = EnvelopeSpec(max_speed={"x": 3.0})
    guard, robot, _, _ = guarded(spec)
    assert guard.speed_limits().tolist() == [3.0, 100.0, 100.0]
    guard.command([1.0, 0.0, 1.0])
    assert robot.sent[-1][0] == pytest.approx(3.0 * PERIOD)


@pytest.mark.parametrize("bad", [[np.nan, 0, 1], [0, np.inf, 1], [0, 0]])
def test_a_non_finite_or_misshapen_target_is_refused_and_the_robot_stopped(bad):
    guard, robot, events, _ = guarded()
    with pytest.raises(EnvelopeRefusal):
        guard.command(bad)
    assert robot.sent == [] and robot.stops == 1
    assert events[-1][0] == "REFUSE" and events[-1][1].endswith("robot stopped")


def test_no_command_while_the_robot_reports_non_finite_coordinates():
    guard, robot, _, _ = guarded()
    robot.r[1] = np.nan
    with pytest.raises(EnvelopeRefusal, match="non-finite coordinates"):
        guard.command([0.0, 0.0, 1.0])
    assert robot.sent == []


def test_blind_motion_is_bounded_in_commands_and_in_distance_from_where_the_features_were_seen():
    guard, robot, events, seen = guarded()
    guard.command([0.5, 0.0, 1.0])                  # seen: fine
    robot.arrive()
    seen["now"] = False
    guard.command([1.0, 0.0, 1.0])                  # blind 1: 1.0 from where last seen (0.5)... fine
    robot.arrive()
    with pytest.raises(EnvelopeRefusal, match="from where the features were last seen"):
        guard.command([2.5, 0.0, 1.0])              # 2.0 > 1.5 from the last seen position
    guard, robot, events, seen = guarded()
    seen["now"] = False
    guard.command([0.1, 0.0, 1.0])
    guard.command([0.2, 0.0, 1.0])
    with pytest.raises(EnvelopeRefusal, match="3 commands in a row without a fresh detection"):
        guard.command([0.3, 0.0, 1.0])
    seen["now"] = True                              # seen again: the count starts over
    guard.command([0.3, 0.0, 1.0])
    assert guard.counts.refused == {"blind_ticks": 1}


def test_a_guarded_robot_keeps_exactly_the_capabilities_of_the_robot():
    class Spinning(FakeRobot):
        def spin(self, rate_deg_s): self.rate = rate_deg_s
        def spin_angle_deg(self): return 0.0
        def spin_refusal(self): return ""
    env = Envelope.resolve(None, NAMES, PERIOD)
    assert not isinstance(guard_robot(FakeRobot(), env, PERIOD), Spinner)
    spinning = guard_robot(Spinning(), env, PERIOD)
    assert isinstance(spinning, Spinner)
    with pytest.raises(EnvelopeRefusal):
        spinning.spin(float("nan"))


# -- property tests: nothing outside the envelope ever reaches the robot -------------------------
commands = st.lists(st.tuples(
    st.lists(st.one_of(st.floats(-1e6, 1e6), st.just(np.nan), st.just(np.inf), st.floats(-20, 20)),
             min_size=3, max_size=3),
    st.sampled_from([True, False, None]), st.booleans()), max_size=40)


@settings(max_examples=300, deadline=None)
@given(commands)
def test_no_sequence_of_commands_and_observations_sends_anything_outside_the_envelope(seq):
    guard, robot, _, seen = guarded()
    env = guard.envelope
    for target, observation, arrives in seq:
        seen["now"] = observation
        guard.begin_tick()
        before = robot.coordinates()
        n = len(robot.sent)
        try:
            guard.command(target)
        except EnvelopeRefusal:
            assert len(robot.sent) == n             # a refusal sends nothing
        for sent in robot.sent[n:]:
            assert np.all(np.isfinite(sent)) and inside(env, sent)
            assert np.all(np.abs(sent - before) <= env.max_step * (1 + 1e-12))
        if arrives:
            robot.arrive()


class ProjectedPoint:
    """Pixel features of a linear camera model, with injected faults (a test double)."""

    def __init__(self, A, goal_r):
        self.A, self.goal = A, A @ goal_r

    def features(self, r, fault, rng):
        f = (self.A @ r).reshape(2, 2)
        if fault == "noise":
            f = f + rng.normal(0, 1.0, f.shape)
        if fault == "jump":
            f = f + rng.uniform(-100, 100, f.shape)
        if fault == "nan":
            f[0, 0] = np.nan
        pts = [None if fault == "missing" else f[0:1], f[1:2]]
        return point_features(pts, names=("a", "b"), points_per_camera=1)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(["ok", "ok", "ok", "noise", "jump", "nan", "missing"]), min_size=5,
                max_size=80), st.integers(0, 2**16))
def test_no_sequence_of_detections_makes_the_servo_command_outside_the_envelope(faults, seed):
    """A real ServoLoop (probe, Broyden, coasting) fed noisy, jumping, NaN and missing features."""
    rng = np.random.default_rng(seed)
    guard, robot, _, seen = guarded(r0=(0.0, 0.0, 2.0))
    env = guard.envelope
    camera = ProjectedPoint(np.array([[20.0, 1, 0], [0, 20, 2], [15, 0, 5], [1, 0, 18]]), np.array([3.0, -2, 3]))
    loop = ServoLoop(camera.goal, BroydenEstimator(), ControllerConfig(max_step=np.full(3, 50.0)),
                     probe_steps=np.full(3, 0.3), coast_when_lost=True)
    for fault in faults:
        guard.begin_tick()
        r = robot.coordinates()
        f = camera.features(r, fault, rng)
        f_ok = f.complete and np.all(np.isfinite(f.values))
        seen["now"] = bool(f_ok)
        n = len(robot.sent)
        try:
            tick = loop.tick(r, f, settled=guard.is_settled())
        except Exception:           # the loop refusing bad input is fine: it sent nothing
            break
        if tick.outcome.finished:
            break
        if tick.target is not None:
            try:
                guard.command(tick.target)
            except EnvelopeRefusal:
                break
        for sent in robot.sent[n:]:
            assert np.all(np.isfinite(sent)) and inside(env, sent)
            assert np.all(np.abs(sent - r) <= env.max_step * (1 + 1e-12))
        robot.arrive()


# -- the envelope in rig files and runs -----------------------------------------------------------
BASE_RIG = (RIGS / "projective_stage.yaml").read_text().split("\nenvelope:")[0] + "\n"   # without its own


def write_rig(tmp_path, envelope: str) -> Path:
    path = tmp_path / "rig.yaml"
    path.write_text(BASE_RIG + textwrap.dedent(envelope))
    return path


@pytest.mark.parametrize("envelope, message", [
    ("envelope: {workspace: {x: [10, 1]}}", "min must be < max"),
    ("envelope: {max_step: {x: -1}}", "must be > 0, got -1.0"),
    ("envelope: {max_step: {x: .nan}}", "finite number"),
    ("envelope: {max_speed: {y: .inf}}", "finite number"),
    ("envelope: {max_blind_ticks: -2}", "greater than or equal to 0"),
    ("envelope: {max_step: {x: yes}}", "expected a number, got True"),
    ("envelope: {workspaces: {}}", "unknown parameter 'workspaces'"),
    ("envelope: [1, 2]", "envelope must be a mapping"),
])
def test_an_inconsistent_envelope_is_an_error_at_its_line(tmp_path, envelope, message):
    path = write_rig(tmp_path, envelope)
    with pytest.raises(InvalidFile) as exc:
        load_rig(path, default_registry())
    text = str(exc.value)
    assert message in text
    line = len(BASE_RIG.splitlines()) + 1
    assert f"{path}:{line}:" in text


def test_an_envelope_axis_the_robot_lacks_is_an_error_at_its_line(tmp_path):
    path = write_rig(tmp_path, "envelope:\n  max_step:\n    x: 1\n    w: 2\n")
    spec = load_rig(path, default_registry())
    with pytest.raises(InvalidFile) as exc:
        build_rig(spec, default_registry(), seed=0)
    line = len(BASE_RIG.splitlines()) + 4
    assert f"{path}:{line}:" in str(exc.value) and "has no axis 'w'" in str(exc.value)


def test_a_hardware_robot_without_an_envelope_is_refused_at_validation(tmp_path, monkeypatch):
    reg = default_registry()
    factory = reg.get("robots", "projective_stage").factory
    monkeypatch.setattr(factory, "REQUIRES_ENVELOPE", True, raising=False)
    with pytest.raises(InvalidFile, match="moves real hardware: the rig needs an envelope"):
        load_rig(write_rig(tmp_path, ""), reg)
    partial = write_rig(tmp_path, "envelope: {workspace: {x: [0, 1e5]}, max_step: {x: 1000}}")
    with pytest.raises(InvalidFile, match="axis 'y' .* has no workspace or max_step"):
        build_rig(load_rig(partial, reg), reg, seed=0)


def test_a_servo_whose_steps_leave_the_workspace_is_clipped_and_the_clips_are_events(tmp_path):
    """The home goal lies outside a workspace drawn too small: the servo cannot reach it, every
    command stays inside, and events.jsonl says what the envelope did."""
    reg = default_registry()
    rig_path = write_rig(tmp_path, "envelope: {workspace: {z: [0, 40000]}}\n")
    spec = load_rig(rig_path, reg)
    sent = []

    def spy(tick, ctx):
        robot = ctx.rig.robot
        if not hasattr(robot, "_spied"):
            real = robot.command
            robot._spied = True
            robot.command = lambda t: (sent.append(np.array(t)), real(t))[1]
    task = load_task(ROOT / "tasks" / "calibrate_points.yaml", reg, spec.roles())
    result = run_task(task, spec, reg, out=tmp_path, seed=0, progress=None, on_tick=spy, max_ticks=400)
    assert result.status == "failed"
    assert sent and all(0 <= s[2] <= 40000 for s in sent)
    events = [json.loads(x) for x in (result.run_dir / "events.jsonl").read_text().splitlines()]
    assert any(e["node"] == "envelope" and e["status"] == "CLIP" and "axis z" in e["message"] for e in events)


class StaleCamera:
    """Serves the same frame again on some ticks (a frozen driver), else the real camera's."""

    def __init__(self, camera, freeze_after):
        self.camera, self.freeze_after, self.name, self.last = camera, freeze_after, camera.name, None
        self.grabs = 0

    def grab(self):
        self.grabs += 1
        if self.last is None or self.grabs < self.freeze_after:
            self.last = self.camera.grab()
        return self.last


def test_stale_frames_are_not_news_the_servo_stops_and_says_why(tmp_path):
    reg = default_registry()
    spec = load_rig(RIGS / "projective_stage.yaml", reg)
    rig, _ = build_rig(spec, reg, seed=0)
    rig.cameras["side"] = StaleCamera(rig.cameras["side"], freeze_after=60)
    events = []
    ctx = RunContext(rig, event=lambda t, node, status, msg: events.append((node, status, msg)))
    ctx.begin_tick(1)
    first = ctx.detect("forceps_tip", ("overhead", "side"))
    assert all(d.found for d in first)
    for tick in range(2, 70):
        rig.clock.wait_next()
        ctx.begin_tick(tick)
        dets = ctx.detect("forceps_tip", ("overhead", "side"))
    assert dets[0].found and not dets[1].found and "stale frame from camera side" in dets[1].reason
    assert ("side", "STALE") in [(n, s) for n, s, _ in events]


def test_a_detector_that_returns_nan_counts_as_not_found():
    class NaNDetector:
        def detect(self, frame):
            return Detection(True, np.array([[np.nan, 1.0]]))

    class Cam:
        name = "c"
        t = 0.0

        def grab(self):
            Cam.t += 1
            return Frame("c", int(Cam.t), Cam.t)

    class Clock:
        period_s = PERIOD

        def now(self): return 0.0

    ctx = RunContext(Rig("r", FakeRobot(), {"c": Cam()}, {"d": NaNDetector()}, Clock()))
    ctx.begin_tick(1)
    d = ctx.detect("d", ("c",))[0]
    assert not d.found and "non-finite" in d.reason


def test_the_servo_step_may_be_unlimited_where_the_envelope_bounds_motion():
    from uibvs_bt.servo import ServoInputError
    config = ControllerConfig(max_step=[np.inf, np.inf])
    f = point_features([np.array([[0.0, 0.0]])], names=("c",), points_per_camera=1)
    step = ServoController(config).step(f, np.array([100.0, 0.0]), np.eye(2))
    assert np.allclose(step.step, [50.0, 0.0], rtol=1e-4) and not step.clamped    # gain 0.5, damped; no clamp
    for bad in ([np.nan, 1.0], [0.0, 1.0], [-1.0, 1.0], []):
        with pytest.raises(ServoInputError, match="max_step"):
            ControllerConfig(max_step=bad)


def test_a_robot_outside_its_workspace_is_only_commanded_back_towards_it():
    guard, robot, _, _ = guarded(r0=(0.0, 0.0, -3.0))          # 3 below the floor z = 0
    guard.command([0.0, 0.0, 1.0])
    assert robot.sent[-1][2] == pytest.approx(-2.5)              # towards it, one max_step (0.5)
    guard.command([0.0, 0.0, -9.0])                              # further out: clipped, still towards it
    assert -3.0 <= robot.sent[-1][2] <= 0.0


class FreezingCamera:
    """A test double wrapping a real camera: frames `start` .. `start + length - 1` repeat the
    frame before them (a frozen stream), then the real frames come back."""

    def __init__(self, camera, start, length):
        self.camera, self.start, self.length, self.name = camera, start, length, camera.name
        self.grabs, self.last = 0, None

    def grab(self):
        self.grabs += 1
        if self.last is None or not self.start <= self.grabs < self.start + self.length:
            self.last = self.camera.grab()
        return self.last


@pytest.mark.parametrize("lost", ["", ", lost_ticks: 30"])
def test_a_camera_frozen_mid_servo_stops_the_robot_which_waits_and_then_servos_on(tmp_path, lost):
    """15 stale frames mid-servo (more than the 3 blind commands the envelope allows): the robot
    coasts 3 ticks, is stopped — even when the task would coast 30 (`lost_ticks`), the envelope
    does not have to refuse anything — nothing is commanded while the camera is frozen, and the
    servo converges once it is back."""
    reg = default_registry()
    spec = load_rig(RIGS / "projective_stage.yaml", reg)
    task_file = tmp_path / "t.yaml"
    task_file.write_text("task: t\ntree:\n  sequence:\n    children:\n"
                         "      - detect: {detector: cone_vertex, output: '{home}'}\n"
                         f"      - point_servo: {{tool: forceps_tip, goal: '{{home}}'{lost}}}\n")
    task = load_task(task_file, reg, spec.roles())
    log = []

    def on_rig(rig):
        rig.cameras["side"] = FreezingCamera(rig.cameras["side"], start=80, length=15)

    def spy(tick, ctx):
        robot = ctx.rig.robot
        if not hasattr(robot, "_spied"):
            robot._spied = True
            real_command, real_stop = robot.command, robot.stop
            robot.command = lambda t: (log.append(("command", ctx.tick)), real_command(t))[1]
            robot.stop = lambda: (log.append(("stop", ctx.tick)), real_stop())[1]
    result = run_task(task, spec, reg, out=tmp_path, seed=0, progress=None, on_rig=on_rig, on_tick=spy,
                      max_ticks=1500)
    assert result.status == "succeeded", result.reason
    events = (result.run_dir / "events.jsonl").read_text()
    assert '"status": "HOLD", "message": "robot stopped: feature not seen by side' in events and "STALE" in events
    assert "REFUSE" not in events
    stops = [t for kind, t in log if kind == "stop"]
    assert stops, "the robot was never stopped while the camera was frozen"
    held = range(stops[0], stops[0] + 10)           # stopped: no command until the frames are news
    assert not [t for kind, t in log if kind == "command" and t in held]


def test_probe_settle_frames_come_from_the_robot_backend():
    """A backend says how many frames after is_settled() a frame shows it there; 1 when silent
    (a real camera lags by about a frame), 0 for the simulators (they render after moving)."""
    from uibvs_bt.interfaces import DeadReckoning, settle_frames
    env = Envelope.resolve(None, NAMES, PERIOD)
    assert settle_frames(FakeRobot()) == 1
    assert guard_robot(FakeRobot(), env, PERIOD).settle_frames == 1

    class Instant(FakeRobot):
        settle_frames = 0
    assert guard_robot(Instant(), env, PERIOD).settle_frames == 0
    for bad in (-1, 1.5, True):
        class Bad(FakeRobot):
            settle_frames = bad
        with pytest.raises(ValueError, match="settle_frames"):
            settle_frames(Bad())
    reg = default_registry()
    for rig_file in ("projective_stage.yaml", "projective_eye_in_hand.yaml"):
        rig, _ = build_rig(load_rig(RIGS / rig_file, reg), reg, seed=0)
        assert rig.robot.settle_frames == 0, rig_file
    assert isinstance(rig.robot, DeadReckoning)       # the eye-in-hand camera: forwarded through it
