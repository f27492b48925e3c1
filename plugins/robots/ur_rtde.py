"""Universal Robots arms (CB3 and e-Series, e.g. the paper's UR10) over RTDE with the `ur-rtde` library.

The arm is steered in the tool coordinates of the simulated UR10 (`sim/models/ur10.py`), so a task
written for `projective_ur10` / `rendered_ur10` runs unchanged on it: r = [x, y, z (mm), alpha,
beta (deg)], the tool tip in the world frame and the tool axis a = Rx(alpha)·Ry(beta)·(0, 0, -1),
so alpha = beta = 0 points straight down. The tool axis is the z axis of the controller's TCP: set
the TCP (on the pendant or with `tcp_offset`) at the screwdriver's tip with z along the bit. The
world frame is the robot's base frame with its axes renamed by `base_axes`. Rotation about the tool
axis is the spin (`Spinner`), read back from wrist 3.

Only the ur_rtde calls whose documentation was read are used (RTDEControlInterface: servoL,
speedL, servoStop, speedStop, isProgramRunning, isConnected, setTcp, setWatchdog, kickWatchdog,
disconnect; RTDEReceiveInterface: getActualTCPPose, getActualTCPSpeed, getActualQ,
getSafetyMode, getRobotMode, isProtectiveStopped, isEmergencyStopped, getTimestamp, isConnected,
disconnect). Tested only against the test double `tests/ur_rtde_double.py`, never on URSim or on
an arm: see docs/ur_rtde.md before moving one.
"""
from __future__ import annotations

import math
import time
from typing import Callable, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator
from scipy.spatial.transform import Rotation

from uibvs_bt.interfaces import RigContext, RobotFault, validate_params

# RTDE safety_mode values (UR's SafetyMode; ur_dashboard_msgs/SafetyStatus). Only the first two move.
SAFETY_MODES = {1: "NORMAL", 2: "REDUCED", 3: "PROTECTIVE_STOP", 4: "RECOVERY", 5: "SAFEGUARD_STOP",
                6: "SYSTEM_EMERGENCY_STOP", 7: "ROBOT_EMERGENCY_STOP", 8: "VIOLATION", 9: "FAULT",
                10: "VALIDATE_JOINT_ID", 11: "UNDEFINED_SAFETY_MODE", 12: "AUTOMATIC_MODE_SAFEGUARD_STOP",
                13: "SYSTEM_THREE_POSITION_ENABLING_STOP"}
MOVING_SAFETY_MODES = (1, 2)
# RTDEReceiveInterface.getRobotMode() values, as its documentation lists them.
ROBOT_MODES = {-1: "NO_CONTROLLER", 0: "DISCONNECTED", 1: "CONFIRM_SAFETY", 2: "BOOTING", 3: "POWER_OFF",
               4: "POWER_ON", 5: "IDLE", 6: "BACKDRIVE", 7: "RUNNING", 8: "UPDATING_FIRMWARE"}

INSTALL_HINT = "pip install 'uibvs_bt[ur]'"
REST_MM_S, REST_DEG_S = 0.5, 0.2       # actual TCP speeds below which the arm counts as at rest
SPIN_LIMIT_MARGIN_DEG = 5.0            # spinning is refused this close to wrist 3's joint limit
SPEEDL_GAIN_1_S = 5.0                  # speedL: pull from the measured pose back onto the setpoint
MIN_SEND_INTERVAL_S = 0.008            # at most one setpoint per CB3 control period (125 Hz)


def import_ur_rtde():
    """The two ur_rtde modules, imported only when a rig builds this robot (the registry loads
    without them); a clear ImportError naming the install command when they are missing."""
    try:
        import rtde_control
        import rtde_receive
    except ImportError as exc:
        raise ImportError(f"robot plugin ur_rtde needs the ur-rtde package (modules rtde_control, "
                          f"rtde_receive), which is not installed: {INSTALL_HINT}") from exc
    return rtde_control, rtde_receive


def world_from_base(base_axes) -> np.ndarray:
    """Rotation M (world = M · base): row i is the signed base axis that world axis i is."""
    M = np.zeros((3, 3))
    for i, name in enumerate(base_axes):
        M[i, "xyz".index(name[-1])] = -1.0 if name.startswith("-") else 1.0
    return M


def axis_from_angles(alpha_deg: float, beta_deg: float) -> np.ndarray:
    """Tool axis Rx(alpha)·Ry(beta)·(0, 0, -1), as in the simulated UR10."""
    a, b = math.radians(alpha_deg), math.radians(beta_deg)
    return np.array([-math.sin(b), math.sin(a) * math.cos(b), -math.cos(a) * math.cos(b)])


def angles_from_axis(axis) -> tuple[float, float]:
    """(alpha, beta) in deg of a tool axis: alpha = atan2(a_y, -a_z), beta = asin(-a_x)."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    return math.degrees(math.atan2(a[1], -a[2])), math.degrees(math.asin(min(1.0, max(-1.0, -a[0]))))


def tool_coordinates(pose, M: np.ndarray) -> np.ndarray:
    """[x, y, z (mm), alpha, beta (deg)] in the world frame of a UR pose [x, y, z (m), rotation vector]."""
    pose = np.asarray(pose, float)
    axis = M @ Rotation.from_rotvec(pose[3:]).as_matrix()[:, 2]
    return np.array([*(M @ pose[:3] * 1000.0), *angles_from_axis(axis)])


def _wrap_deg(x):
    return (np.asarray(x, float) + 180.0) % 360.0 - 180.0


def _tilt(frm: np.ndarray, to: np.ndarray) -> Rotation:
    """The smallest rotation taking unit vector `frm` onto `to` (keeps the spin about the axis)."""
    cross = np.cross(frm, to)
    s, c = np.linalg.norm(cross), float(np.dot(frm, to))
    return Rotation.from_rotvec(cross / s * math.atan2(s, c)) if s > 1e-12 else Rotation.identity()


class URRtde:
    """Universal Robots arm over RTDE (ur-rtde): 5-DoF tool coordinates like the simulated UR10, and spin.

    Motion: every command sets a target; the backend keeps a setpoint that approaches it per
    coordinate within `speed_*` and `accel_*` (the same braking law as the simulated UR10) and
    streams it to the controller whenever the run calls it (each tick reads `coordinates()`), one
    step of at most `max_step_s` of travel at a time.

    **servoL (default)** sends each setpoint as a pose target; the controller's servo thread
    follows it (smoothed over `lookahead_time_s`, stiffness `gain`) and *holds the last one*. So a
    late or stalled loop — a slow detector, a GC pause, a crashed process — leaves the arm at rest
    at most one bounded step from where it was, never moving on by itself. The price is latency
    (about the look-ahead time, 0.1 s ≈ 3 frames at 30 Hz, covered by `settle_frames`) and some
    unevenness at camera rates well below the controller's 125/500 Hz.
    **speedL** sends the setpoint's velocity plus a pull towards it: lower latency and smooth at
    low rates, but the controller keeps moving at the last velocity until told otherwise, so a
    late loop drifts on. In that mode the ur_rtde watchdog (`watchdog_min_hz`) stops the control
    script when the loop falls silent; the next call then fails as "program not running".

    A protective or emergency stop (any safety mode other than NORMAL / REDUCED), a control
    script that stopped running, a dropped connection or a robot state that stopped updating is a
    `RobotFault` naming the host and the controller's reason. The fault is latched: the arm is
    stopped if it can still be reached and every later call raises it again. Nothing reconnects or
    retries; clear the fault on the pendant and start a new run.
    """

    REQUIRES_ENVELOPE = True
    coordinate_names = ("x", "y", "z", "alpha", "beta")
    coordinate_units = ("mm", "mm", "mm", "deg", "deg")

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        host: str = Field(min_length=1, description="controller IP address or host name (URSim in docker: 127.0.0.1)")
        frequency_hz: float | None = Field(None, gt=0, description="RTDE data rate (Hz); None lets ur_rtde "
                                                                   "choose (500 on e-Series, 125 on CB3)")
        external_control: bool = Field(False, description="run through the ExternalControl URCap program "
                                                          "(press play on the pendant) instead of letting "
                                                          "ur_rtde upload its control script")
        ur_cap_port: int = Field(50002, ge=1, le=65535, description="ExternalControl URCap port")
        tcp_offset: list[float] | None = Field(
            None, min_length=6, max_length=6, description="flange → TCP pose [x, y, z (m), rx, ry, rz (rotation "
                                                          "vector, rad)] set with setTcp; its z axis is the tool "
                                                          "axis. None keeps the TCP set on the pendant")
        base_axes: tuple[str, str, str] = Field(
            ("x", "y", "z"), description="the signed robot-base axis that world x, y, z each are, e.g. [-x, -y, z] "
                                         "for a world turned 180° about the vertical; alpha = beta = 0 is the "
                                         "tool pointing along world -z")
        mode: Literal["servoL", "speedL"] = Field("servoL", description="how setpoints reach the controller "
                                                                        "(see the class docstring)")
        speed_mm_s: float = Field(20.0, gt=0, le=250, description="speed limit of x, y, z each (mm/s)")
        speed_deg_s: float = Field(5.0, gt=0, le=45, description="speed limit of alpha, beta each (deg/s)")
        accel_mm_s2: float = Field(100.0, gt=0, le=2000, description="acceleration limit of x, y, z (mm/s²)")
        accel_deg_s2: float = Field(20.0, gt=0, le=360, description="acceleration limit of alpha, beta (deg/s²)")
        spin_speed_deg_s: float = Field(90.0, gt=0, le=180, description="largest spin rate (deg/s)")
        spin_accel_deg_s2: float = Field(180.0, gt=0, le=720, description="spin acceleration (deg/s²)")
        stop_decel_mm_s2: float = Field(1000.0, gt=0, le=10000, description="tool deceleration of stop() (mm/s²)")
        lookahead_time_s: float = Field(0.1, ge=0.03, le=0.2, description="servoL look-ahead time (s)")
        gain: float = Field(300.0, ge=100, le=2000, description="servoL proportional gain")
        max_step_s: float = Field(0.1, gt=0, le=1.0, description="most time one streamed step covers: after "
                                                                 "a late tick the setpoint moves on this far only")
        state_timeout_s: float = Field(0.5, gt=0, description="no new robot state (controller timestamp) for "
                                                              "this long is a lost connection (s)")
        watchdog_min_hz: float = Field(10.0, gt=0, description="speedL only: the controller stops the control "
                                                               "script when no call arrives this often")
        settle_frames: int = Field(2, ge=0, description="camera frames between settling and a frame that shows it "
                                                        "(camera latency + servoL look-ahead)")
        settle_tolerance_mm: float = Field(0.2, gt=0, description="settled: measured within this of the target (mm)")
        settle_tolerance_deg: float = Field(0.1, gt=0, description="settled: alpha, beta within this of the target")
        wrist_limit_deg: float = Field(360.0, gt=0, description="wrist 3 joint limit (± deg) that bounds the spin")

        @field_validator("base_axes")
        @classmethod
        def _proper_rotation(cls, axes):
            names = ("x", "-x", "+x", "y", "-y", "+y", "z", "-z", "+z")
            bad = [a for a in axes if a not in names]
            if bad or len({a[-1] for a in axes}) != 3:
                raise ValueError(f"expected each of x, y, z once with an optional sign, e.g. [-x, -y, z]; "
                                 f"got {list(axes)}")
            if np.linalg.det(world_from_base(axes)) < 0:
                raise ValueError(f"{list(axes)} is a mirror image, not a rotation: flip the sign of one axis")
            return axes

    def __init__(self, params=None, context: RigContext | None = None, *,
                 clock: Callable[[], float] = time.monotonic):
        p = self.params = validate_params(type(self), params)
        self.settle_frames = p.settle_frames
        self._clock = clock
        self._M = world_from_base(p.base_axes)
        self._fault: str | None = None
        rtde_control, rtde_receive = import_ur_rtde()
        freq = -1.0 if p.frequency_hz is None else float(p.frequency_hz)
        flags = (rtde_control.RTDEControlInterface.FLAG_USE_EXT_UR_CAP if p.external_control
                 else rtde_control.RTDEControlInterface.FLAG_UPLOAD_SCRIPT)
        try:
            self._r = rtde_receive.RTDEReceiveInterface(p.host, freq)
            self._c = rtde_control.RTDEControlInterface(p.host, freq, flags, p.ur_cap_port)
        except RuntimeError as exc:   # unreachable, not in remote control, script upload refused, ...
            raise RobotFault(f"UR at {p.host}: could not connect over RTDE ({exc}); is the controller on, in "
                             f"remote control, and its RTDE port 30004 reachable? (docs/ur_rtde.md)") from exc
        if p.tcp_offset is not None and not self._call("setTcp", self._c.setTcp, list(p.tcp_offset)):
            self._fail("setTcp refused the tcp_offset")
        if p.mode == "speedL" and not self._call("setWatchdog", self._c.setWatchdog, p.watchdog_min_hz):
            self._fail("setWatchdog refused")
        self._state_time, self._state_seen = None, clock()
        self._check()
        self._sync_setpoint()
        self._target = self._sp.copy()
        self._q6_start = self._joints()[5]
        self._active = False            # streaming setpoints (a command or spin since the last stop)

    # -- Robot protocol ---------------------------------------------------------------------------
    def coordinates(self) -> np.ndarray:
        """Measured tool coordinates [x, y, z (mm), alpha, beta (deg)] (streams the setpoint first)."""
        self._tick()
        return tool_coordinates(self._pose(), self._M)

    def command(self, target) -> None:
        """Move towards absolute tool coordinates; non-blocking (a setpoint step is sent now)."""
        t = np.asarray(target, dtype=float)
        if t.shape != (5,) or not np.all(np.isfinite(t)):
            raise ValueError(f"target: expected 5 finite values [x, y, z, alpha, beta], got {target!r}")
        if abs(t[4]) >= 89.0:
            raise ValueError(f"target: beta must be within (-89, 89) deg (alpha is undefined at 90), got {t[4]}")
        self._check()
        self._start()
        t[3] = float(_wrap_deg(t[3]))
        self._target = t
        self._tick()

    def stop(self) -> None:
        """Stop streaming and decelerate (servoStop / speedStop at `stop_decel_mm_s2`). Raises
        RobotFault only when the stop cannot be sent (connection lost); after a protective or
        emergency stop the controller has stopped the arm already."""
        self._active, self._spin_cmd, self._spin_v = False, 0.0, 0.0
        self._halt(raise_if_unreachable=True)

    def is_settled(self) -> bool:
        """At rest (measured TCP speed) within the settle tolerances of the last target, not spinning."""
        self._tick()
        speed = np.asarray(self._call("getActualTCPSpeed", self._r.getActualTCPSpeed), float)
        at_rest = (np.linalg.norm(speed[:3]) * 1000.0 < REST_MM_S
                   and math.degrees(np.linalg.norm(speed[3:])) < REST_DEG_S)
        if not self._active:            # stopped: wherever it came to rest is the target
            if at_rest:
                self._target = tool_coordinates(self._pose(), self._M)
            return at_rest
        if self._spin_cmd != 0.0 or self._spin_v != 0.0 or np.any(self._sp != self._target) or not at_rest:
            return False
        e = self._target - tool_coordinates(self._pose(), self._M)
        e[3] = _wrap_deg(e[3])
        p = self.params
        return bool(np.all(np.abs(e[:3]) <= p.settle_tolerance_mm) and np.all(np.abs(e[3:]) <= p.settle_tolerance_deg))

    def speed_limits(self) -> np.ndarray:
        p = self.params
        return np.array([p.speed_mm_s] * 3 + [p.speed_deg_s] * 2)

    # -- Spinner ----------------------------------------------------------------------------------
    def spin(self, rate_deg_s: float) -> None:
        """Turn about the tool axis at rate_deg_s (positive: right-handed about the axis, which
        tightens a right-hand screw), clipped to `spin_speed_deg_s`, until told otherwise."""
        rate = float(rate_deg_s)
        if not math.isfinite(rate):
            raise ValueError(f"rate_deg_s: must be finite, got {rate_deg_s!r}")
        self._check()
        self._start()
        self._spin_cmd = float(np.clip(rate, -self.params.spin_speed_deg_s, self.params.spin_speed_deg_s))
        self._tick()

    def spin_angle_deg(self) -> float:
        """Rotation of wrist 3 since the robot was built (deg): the joint reading is not wrapped."""
        self._tick()
        return math.degrees(self._joints()[5] - self._q6_start)

    def spin_refusal(self) -> str:
        """Why spinning on would not work: wrist 3 near its joint limit in the commanded direction."""
        q6 = math.degrees(self._joints()[5])
        limit = self.params.wrist_limit_deg - SPIN_LIMIT_MARGIN_DEG
        if (self._spin_cmd > 0 and q6 >= limit) or (self._spin_cmd < 0 and q6 <= -limit):
            return (f"wrist 3 is at {q6:.0f}°, within {SPIN_LIMIT_MARGIN_DEG:.0f}° of its ±"
                    f"{self.params.wrist_limit_deg:.0f}° limit: turn it back before driving a screw")
        return ""

    # -- setpoint ---------------------------------------------------------------------------------
    def _start(self) -> None:
        """Begin streaming from where the arm is, if it was stopped."""
        if not self._active:
            self._sync_setpoint()
            self._active = True

    def _sync_setpoint(self) -> None:
        pose = self._pose()
        self._sp = tool_coordinates(pose, self._M)               # setpoint, tool coordinates
        self._v = np.zeros(5)                                    # its velocity
        self._rot = Rotation.from_rotvec(pose[3:])               # its orientation (base frame)
        self._spin_cmd, self._spin_v = 0.0, 0.0
        self._last_send = self._clock() - MIN_SEND_INTERVAL_S    # the first step goes out at once

    def _advance(self, dt: float) -> None:
        """Move the setpoint towards the target for dt s within the speed and acceleration limits
        (per coordinate; braking law sqrt(2·a·|e|), never past the target)."""
        p = self.params
        vmax, amax = self.speed_limits(), np.array([p.accel_mm_s2] * 3 + [p.accel_deg_s2] * 2)
        e = self._target - self._sp
        e[3] = _wrap_deg(e[3])
        v_des = np.sign(e) * np.minimum.reduce([vmax, np.sqrt(2.0 * amax * np.abs(e)), np.abs(e) / dt])
        self._v = self._v + np.clip(v_des - self._v, -amax * dt, amax * dt)
        step = self._v * dt
        arrived = np.abs(step) >= np.abs(e)
        self._sp = self._sp + step
        self._sp[3] = float(_wrap_deg(self._sp[3]))
        self._sp[arrived], self._v[arrived] = self._target[arrived], 0.0
        spin_dv = p.spin_accel_deg_s2 * dt
        self._spin_v += float(np.clip(self._spin_cmd - self._spin_v, -spin_dv, spin_dv))
        axis = self._M.T @ axis_from_angles(self._sp[3], self._sp[4])           # base frame
        self._rot = _tilt(self._rot.as_matrix()[:, 2], axis) * self._rot
        self._rot = Rotation.from_rotvec(axis * math.radians(self._spin_v * dt)) * self._rot

    def _setpoint_pose(self) -> list[float]:
        return [*(self._M.T @ self._sp[:3] / 1000.0), *self._rot.as_rotvec()]

    def _tick(self) -> None:
        """Check the controller, then stream one setpoint step if one is due. Every public call
        goes through here, so the arm follows as long as the run keeps calling (it does each tick)."""
        self._check()
        p = self.params
        if p.mode == "speedL":
            self._call("kickWatchdog", self._c.kickWatchdog)
        if not self._active:
            return
        now = self._clock()
        elapsed = now - self._last_send
        if elapsed < MIN_SEND_INTERVAL_S:       # sent this control period already
            return
        if elapsed > p.max_step_s:              # a late loop: the arm has been holding the last setpoint
            self._v[:], self._spin_v = 0.0, 0.0
        dt = min(elapsed, p.max_step_s)
        self._last_send = now
        before = (self._setpoint_pose(), self._rot)
        self._advance(dt)
        pose = self._setpoint_pose()
        if p.mode == "servoL":
            # speed and acceleration are "NOT used in current version" (ur_rtde docs), but range-checked.
            ok = self._call("servoL", self._c.servoL, pose, p.speed_mm_s / 1000.0, p.accel_mm_s2 / 1000.0,
                            dt, p.lookahead_time_s, p.gain)
        else:
            ok = self._call("speedL", self._c.speedL, self._velocity(before, pose, dt),
                            2.0 * p.accel_mm_s2 / 1000.0, 0.0)
        if not ok:
            self._check()                               # says why, when the controller does
            self._fail(f"{p.mode} was refused (returned False) without a fault the controller reports")

    def _velocity(self, before, pose, dt: float) -> list[float]:
        """speedL's tool velocity [m/s, rad/s, base frame]: the setpoint's, plus a pull from the
        measured pose onto it (so position errors do not accumulate)."""
        p = self.params
        (pose0, rot0), actual = before, self._pose()
        v = (np.subtract(pose[:3], pose0[:3])) / dt + SPEEDL_GAIN_1_S * (np.subtract(pose[:3], actual[:3]))
        w = ((self._rot * rot0.inv()).as_rotvec() / dt
             + SPEEDL_GAIN_1_S * (self._rot * Rotation.from_rotvec(actual[3:]).inv()).as_rotvec())
        v = np.clip(v, -p.speed_mm_s / 1000.0, p.speed_mm_s / 1000.0)
        w_max = math.radians(2.0 * p.speed_deg_s + p.spin_speed_deg_s)
        w_norm = np.linalg.norm(w)
        return [*v, *(w * min(1.0, w_max / w_norm) if w_norm > 0 else w)]

    # -- controller state and faults -------------------------------------------------------------
    def _pose(self) -> np.ndarray:
        return np.asarray(self._call("getActualTCPPose", self._r.getActualTCPPose), float)

    def _joints(self) -> np.ndarray:
        return np.asarray(self._call("getActualQ", self._r.getActualQ), float)

    def _call(self, name: str, fn, *args):
        """A library call; its exception (a socket error, a failed reconnect) becomes a RobotFault."""
        try:
            return fn(*args)
        except RobotFault:
            raise
        except (RuntimeError, OSError) as exc:
            self._fail(f"{name} failed: {type(exc).__name__}: {exc}")

    def _check(self) -> None:
        """Raise the latched fault, or a new one if the controller reports one."""
        if self._fault is not None:
            raise RobotFault(self._fault)
        if not (self._r.isConnected() and self._c.isConnected()):
            self._fail("connection lost (RTDE not connected); not reconnecting: check the network and the "
                       "controller, then start a new run")
        mode = int(self._call("getSafetyMode", self._r.getSafetyMode))
        if (mode not in MOVING_SAFETY_MODES or self._call("isProtectiveStopped", self._r.isProtectiveStopped)
                or self._call("isEmergencyStopped", self._r.isEmergencyStopped)):
            self._fail(f"{SAFETY_MODES.get(mode, 'safety mode')} (safety mode {mode}): the controller stopped "
                       f"the arm; clear it on the teach pendant, then start a new run")
        if not self._call("isProgramRunning", self._c.isProgramRunning):
            robot_mode = int(self._call("getRobotMode", self._r.getRobotMode))
            self._fail(f"the control script is not running on the controller (robot mode "
                       f"{ROBOT_MODES.get(robot_mode, robot_mode)}): stopped on the pendant, by the watchdog "
                       f"or by an error (see the pendant's log)")
        stamp, now = float(self._call("getTimestamp", self._r.getTimestamp)), self._clock()
        if stamp != self._state_time:
            self._state_time, self._state_seen = stamp, now
        elif now - self._state_seen > self.params.state_timeout_s:
            self._fail(f"no new robot state for {now - self._state_seen:.2f} s (controller time stuck at "
                       f"{stamp:.3f} s): connection lost")

    def _fail(self, reason: str) -> None:
        """Latch a fault, stop the arm if it can be reached, raise."""
        if self._fault is None:
            self._fault = f"UR at {self.params.host}: {reason}"
            self._active = False
            self._halt(raise_if_unreachable=False)
        raise RobotFault(self._fault)

    def _halt(self, raise_if_unreachable: bool) -> None:
        """servoStop / speedStop once, if the controller can be reached (never retried). In a
        protective or emergency stop it answers False: the controller has stopped the arm already."""
        try:
            if not (self._r.isConnected() and self._c.isConnected()):
                raise ConnectionError("connection lost")
            stop = self._c.servoStop if self.params.mode == "servoL" else self._c.speedStop
            stop(self.params.stop_decel_mm_s2 / 1000.0)
        except (RuntimeError, OSError) as exc:          # ConnectionError is an OSError
            if raise_if_unreachable:
                raise RobotFault(f"UR at {self.params.host}: the stop could not be sent ({exc})") from exc

    def close(self) -> None:
        """Stop and disconnect both interfaces (for scripts; a run ends with stop())."""
        try:
            self._halt(raise_if_unreachable=False)
        finally:
            self._c.disconnect()
            self._r.disconnect()
