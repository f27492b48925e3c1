"""TEST DOUBLE of ur_rtde's two interfaces (rtde_control.RTDEControlInterface and
rtde_receive.RTDEReceiveInterface) — not the library, not a simulator of a UR arm.

`URControllerDouble` is one pretend controller that both interfaces talk to, on a fake clock. It
integrates commanded motion over the clock's time steps, lazily on every call:
- servoL(pose, ..., time, ...) reaches `pose` after `time` s, moving linearly (the real servo
  thread follows with look-ahead smoothing and a gain; that lag is not modelled),
- speedL(xd, ...) moves at xd (m/s, rad/s in the base frame) until speedStop (no acceleration ramp),
- moveL(pose, speed, ...) goes there at `speed` m/s (rotation in proportion),
- servoStop / speedStop / stopL stop at once (a real arm decelerates).
The TCP pose reads back as [x, y, z (m), rotation vector]; joints are a fixed arm pose except
wrist 3, which turns with every rotation about the tool (TCP z) axis — enough for the spin readout.

Faults as the real library shows them (per its rtde_control_interface.cpp): in a protective or
emergency stop, or with the control script stopped, motion commands return False (they do not
raise); with the socket gone the library tries reconnect(), which raises when the controller cannot
be reached — here a RuntimeError, and the receive side keeps answering its last values with a
frozen timestamp. Argument ranges are checked as the library does (ValueError, as pybind11 maps
std::range_error). Install it with `install(monkeypatch)`, which replaces the modules the plugin
imports; the plugin itself imports the real library.
"""
from __future__ import annotations

import sys
import types

import numpy as np
from scipy.spatial.transform import Rotation

HOME_Q = [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]      # a UR10 pose with the flange pointing down
DOWN = [np.pi, 0.0, 0.0]                                     # rotation vector: TCP z along base -z


class FakeClock:
    """Seconds that pass only when a test says so."""

    def __init__(self, t: float = 0.0):
        self.t = float(t)

    def __call__(self) -> float:
        return self.t

    def advance(self, dt: float) -> None:
        self.t += float(dt)


def _in_range(name: str, value: float, lo: float, hi: float) -> None:
    if not lo <= value <= hi:
        raise ValueError(f"{name}: {value} is outside [{lo}, {hi}]")


class URControllerDouble:
    """The pretend controller; tests drive its faults with the methods under "faults"."""

    def __init__(self, clock: FakeClock, pose=(0.6, 0.1, 0.3, *DOWN), q=HOME_Q, host: str = "10.0.0.2"):
        self.clock, self.host = clock, host
        self.pos = np.array(pose[:3], float)
        self.rot = Rotation.from_rotvec(pose[3:])
        self.q = np.array(q, float)
        self.speed = np.zeros(6)                # last integrated TCP speed (m/s, rad/s)
        self.motion: tuple = ("idle",)
        self.safety_mode, self.robot_mode, self.program_running = 1, 7, True
        self.connected, self.reachable, self.state_frozen = True, True, False
        self.timestamp, self._t = 1000.0, clock()
        self.watchdog_s: float | None = None
        self._kicked = clock()
        self.calls: list[tuple[str, tuple]] = []         # every interface call, in order

    # -- faults ------------------------------------------------------------------------------
    def protective_stop(self) -> None:
        """What a collision or a joint-limit violation does: the arm halts, the program stops."""
        self._integrate()
        self.safety_mode, self.program_running, self.motion = 3, False, ("idle",)

    def emergency_stop(self) -> None:
        self._integrate()
        self.safety_mode, self.robot_mode, self.program_running, self.motion = 7, 3, False, ("idle",)

    def stop_program(self) -> None:
        """Someone pressed stop on the pendant."""
        self._integrate()
        self.program_running, self.motion = False, ("idle",)

    def drop_connection(self) -> None:
        """The cable is pulled: both interfaces report disconnected, and reconnecting fails."""
        self._integrate()
        self.connected = self.reachable = False

    def freeze_state(self) -> None:
        """The receive stream stops updating (values and timestamp) while the socket looks open."""
        self._integrate()
        self.state_frozen = True

    # -- motion ------------------------------------------------------------------------------
    def tool_axis(self) -> np.ndarray:
        return self.rot.as_matrix()[:, 2]

    def pose(self) -> list[float]:
        """The TCP pose now [x, y, z (m), rotation vector]."""
        self._integrate()
        return [*self.pos, *self.rot.as_rotvec()]

    def _integrate(self) -> None:
        now = self.clock()
        dt, start, self._t = now - self._t, self._t, now
        if dt <= 0 or self.state_frozen:
            return
        fires = self.watchdog_s is not None and self.program_running and now - self._kicked > self.watchdog_s
        self._move(self._kicked + self.watchdog_s - start if fires else dt)   # until the watchdog fired
        if fires:                                 # "shutdown the control": the script stops
            self.program_running, self.motion, self.speed = False, ("idle",), np.zeros(6)
        self.timestamp += dt

    def _move(self, dt: float) -> None:
        if dt <= 0:
            return
        pos0, rot0 = self.pos.copy(), self.rot
        kind = self.motion[0]
        if kind == "servo":                     # reach the target when its time is up
            _, target, remaining = self.motion
            self._toward(target, 1.0 if remaining <= dt else dt / remaining)
            self.motion = ("servo", target, max(0.0, remaining - dt))
        elif kind == "speed":
            xd = self.motion[1]
            self.pos = self.pos + xd[:3] * dt
            self.rot = Rotation.from_rotvec(xd[3:] * dt) * self.rot
        elif kind == "move":
            _, target, speed = self.motion
            dist = np.linalg.norm(target[:3] - self.pos)
            self._toward(target, 1.0 if dist <= speed * dt or dist == 0 else speed * dt / dist)
        turned = (self.rot * rot0.inv()).as_rotvec()
        self.q[5] += float(turned @ self.tool_axis())          # wrist 3 turns with the tool
        self.speed = np.concatenate([(self.pos - pos0) / dt, turned / dt])

    def _toward(self, target: np.ndarray, fraction: float) -> None:
        self.pos = self.pos + fraction * (target[:3] - self.pos)
        rel = (Rotation.from_rotvec(target[3:]) * self.rot.inv()).as_rotvec()
        self.rot = Rotation.from_rotvec(rel * fraction) * self.rot

    def accepts_motion(self) -> bool:
        """The real sendCommand: reconnect (which fails) when the socket is gone; False when the
        script is not running or the robot is protective / emergency stopped."""
        if not self.connected:
            if not self.reachable:
                raise RuntimeError(f"RTDEControlInterface: Robot is disconnected, reconnecting... "
                                   f"connect: Connection refused ({self.host}:30004)")
            self.connected = True
        return self.program_running and self.safety_mode in (1, 2)

    # -- the two interfaces ------------------------------------------------------------------
    def modules(self) -> tuple[types.ModuleType, types.ModuleType]:
        """Module objects named rtde_control and rtde_receive whose classes talk to this controller."""
        ctrl = self

        class _Interface:
            def __init__(self, hostname, *args):
                ctrl._log(type(self).__name__, (hostname, *args))
                if hostname != ctrl.host or not ctrl.reachable:
                    raise RuntimeError(f"Timeout connecting to UR on {hostname}:30004")

        class RTDEControlInterface(_Interface):
            FLAG_UPLOAD_SCRIPT, FLAG_USE_EXT_UR_CAP = 1, 2

            def servoL(self, pose, speed, acceleration, time, lookahead_time, gain):
                ctrl._log("servoL", (list(pose), speed, acceleration, time, lookahead_time, gain))
                _in_range("speed", speed, 0, 3.14)
                _in_range("acceleration", acceleration, 0, 40.0)
                _in_range("lookahead_time", lookahead_time, 0.03, 0.2)
                _in_range("gain", gain, 100, 2000)
                if not ctrl.accepts_motion():
                    return False
                ctrl.motion = ("servo", np.array(pose, float), float(time))
                return True

            def speedL(self, xd, acceleration=0.25, time=0.0):
                ctrl._log("speedL", (list(xd), acceleration, time))
                _in_range("acceleration", acceleration, 0, 150.0)
                if not ctrl.accepts_motion():
                    return False
                ctrl.motion = ("speed", np.array(xd, float))
                return True

            def moveL(self, pose, speed=0.25, acceleration=1.2, asynchronous=False):
                ctrl._log("moveL", (list(pose), speed, acceleration, asynchronous))
                _in_range("speed", speed, 0, 3.0)
                if not ctrl.accepts_motion():
                    return False
                ctrl.motion = ("move", np.array(pose, float), float(speed))
                return True

            def servoStop(self, a=10.0):
                return self._stop("servoStop", a)

            def speedStop(self, a=10.0):
                return self._stop("speedStop", a)

            def stopL(self, a=10.0, asynchronous=False):
                self._stop("stopL", a)                  # returns None, as the library's does

            def _stop(self, name, a):
                ctrl._log(name, (a,))
                if not ctrl.accepts_motion():
                    return False
                ctrl.motion, ctrl.speed = ("idle",), np.zeros(6)
                return True

            def isProgramRunning(self):
                ctrl._log("isProgramRunning", ())
                return ctrl.program_running

            def getRobotStatus(self):
                ctrl._log("getRobotStatus", ())
                return 1 | (2 if ctrl.program_running else 0)

            def setTcp(self, tcp_offset):
                ctrl._log("setTcp", (list(tcp_offset),))
                return ctrl.accepts_motion()

            def setWatchdog(self, min_frequency=10.0):
                ctrl._log("setWatchdog", (min_frequency,))
                ctrl.watchdog_s, ctrl._kicked = 1.0 / min_frequency, ctrl.clock()
                return True

            def kickWatchdog(self):
                ctrl._log("kickWatchdog", ())
                if ctrl.connected:
                    ctrl._kicked = ctrl.clock()
                return ctrl.connected

            def triggerProtectiveStop(self):
                ctrl._log("triggerProtectiveStop", ())
                ctrl.protective_stop()
                return True

            def isConnected(self):
                ctrl._log("isConnected", ())
                return ctrl.connected

            def disconnect(self):
                ctrl._log("disconnect", ())

            def reconnect(self):
                ctrl._log("reconnect", ())
                if not ctrl.reachable:
                    raise RuntimeError(f"connect: Connection refused ({ctrl.host})")
                ctrl.connected = True
                return True

        class RTDEReceiveInterface(_Interface):
            def getActualTCPPose(self):
                ctrl._log("getActualTCPPose", ())
                return ctrl.pose()

            def getActualTCPSpeed(self):
                ctrl._log("getActualTCPSpeed", ())
                return list(ctrl.speed)

            def getActualQ(self):
                ctrl._log("getActualQ", ())
                return list(ctrl.q)

            def getSafetyMode(self):
                ctrl._log("getSafetyMode", ())
                return ctrl.safety_mode

            def getRobotMode(self):
                ctrl._log("getRobotMode", ())
                return ctrl.robot_mode

            def isProtectiveStopped(self):
                ctrl._log("isProtectiveStopped", ())
                return ctrl.safety_mode == 3

            def isEmergencyStopped(self):
                ctrl._log("isEmergencyStopped", ())
                return ctrl.safety_mode in (6, 7)

            def getTimestamp(self):
                ctrl._log("getTimestamp", ())
                return ctrl.timestamp

            def isConnected(self):
                ctrl._log("isConnected", ())
                return ctrl.connected

            def disconnect(self):
                ctrl._log("disconnect", ())

            def reconnect(self):
                return RTDEControlInterface.reconnect(self)

        control, receive = types.ModuleType("rtde_control"), types.ModuleType("rtde_receive")
        control.RTDEControlInterface, receive.RTDEReceiveInterface = RTDEControlInterface, RTDEReceiveInterface
        return control, receive

    def _log(self, name: str, args: tuple) -> None:
        self._integrate()
        self.calls.append((name, args))

    def count(self, name: str) -> int:
        return sum(1 for n, _ in self.calls if n == name)

    def sent(self, name: str) -> list[tuple]:
        return [args for n, args in self.calls if n == name]

    def install(self, monkeypatch) -> None:
        """Make `import rtde_control, rtde_receive` give this double (for the test's duration)."""
        control, receive = self.modules()
        monkeypatch.setitem(sys.modules, "rtde_control", control)
        monkeypatch.setitem(sys.modules, "rtde_receive", receive)
