"""The paper's 3-DoF Cartesian micro stage (the mosquito dissector) on a Galil DMC motion
controller, behind the `Robot` protocol: coordinates x, y, z in encoder counts (2000 counts = 1 mm
on that stage), spoken in Galil's ASCII command language over a TCP socket (Galil's gclib is not on
the package registry, and the few commands used here need no library).

Commands and replies (see docs/galil.md for the sources read): every command is answered with
``:`` when accepted, data first for a query (``TP ABC`` -> ``0, 0, 0`` then ``:``), or ``?`` when
refused; ``TC1`` then tells the error code and its text. Used: ``SP``/``AC``/``DC`` (speed,
acceleration, deceleration, counts/s and counts/s²) once at connect, ``PA`` (absolute target) and
``BG`` (begin) to move, ``ST`` (stop) to stop, ``TP`` (encoder position) and ``RP`` (commanded
position) to read, ``MG _BGn`` (1 while axis n's profile runs) to wait, ``SC`` (stop code) to tell
why an axis stopped short, ``TC1`` for the words of a refusal.

No preemption, and what it costs a servo. This controller does not retarget a running
independent move (the command reference marks PR "While Moving: No"; BG on a running axis is error
21, "Begin not valid while running"), so the paper's system stopped the axis first, and its servo
velocity drops to zero whenever a Jacobian update changes that axis's target. `command` does the
same, per axis: an axis whose target changes while it moves gets ``ST``, `command` waits (at most
`stop_timeout_s`) until that axis is at rest, then sends ``PA`` and ``BG``; an axis whose target is
unchanged keeps moving. Each restart at speed v costs a stop and a re-acceleration: about
v/(2·DC) + v/(2·AC) seconds against a blended move (v²/(2·DC) + v²/(2·AC) counts not travelled),
and the loop is blocked for the stop itself, v/DC (0.2 s at 8000 counts/s and DC 40960, six frames
at 30 Hz). A servo that retargets every frame never reaches cruise speed and moves slower than its
speed limit says. `retarget_tolerance_counts` lets a moving axis keep a target that changed by no
more than that (the move ends at the old target; the next command, at rest, is exact).

Faults: a refusal (``?`` and TC1's words), a reply that does not come within `reply_timeout_s`, and
a dropped connection raise `RobotFault` naming the controller (host:port) and what it said; so does
an axis the controller stopped on its own (a limit switch: its ``SC`` code). The backend never
reconnects: after a lost connection or a timeout (the reply stream may be out of step) every later
call raises at once. The loop is single-threaded, so nothing here is locked; every socket call has a
timeout.
"""
from __future__ import annotations

import socket
import time
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from uibvs_bt.interfaces import RigContext, RobotFault, validate_params

AXES = ("x", "y", "z")
LETTERS = "ABCDEFGH"                        # Galil's axis names, in the order of positional fields
INT32 = (-2 ** 31, 2 ** 31 - 1)             # PA/PR range in the command reference
ACCEL_RANGE = (1024, 1073740800)            # AC/DC range (the controller rounds down to 1024 multiples)
POLL_S = 0.002                              # between motion-complete queries while waiting for a stop
# SC codes of a normal end of an independent move: 1 = at the commanded position, 4 = by ST.
# (Codes and texts as in the stop-code tables of public Galil drivers; the controller's own
# command reference, SC, has the full list.)
NORMAL_STOP_CODES = {1, 4}
STOP_CODE_TEXT = {2: "stopped by the forward limit switch or soft limit FL",
                  3: "stopped by the reverse limit switch or soft limit BL",
                  6: "stopped by the abort input", 7: "stopped by an abort command (AB)",
                  8: "stopped by off-on-error (OE)"}

Axis = Literal["x", "y", "z"]
Letter = Literal["A", "B", "C", "D", "E", "F", "G", "H"]
PositiveFinite = Annotated[float, Field(gt=0, allow_inf_nan=False)]
PerAxis = PositiveFinite | dict[Axis, PositiveFinite]


def _per_axis(value, name: str) -> np.ndarray:
    """A scalar (every axis) or an {x, y, z} mapping as an (x, y, z) array."""
    if isinstance(value, dict):
        missing = [a for a in AXES if a not in value]
        if missing:
            raise ValueError(f"{name}: give a value for every axis (x, y, z) or one number; "
                             f"missing {', '.join(missing)}")
        return np.array([float(value[a]) for a in AXES])
    return np.full(3, float(value))


class GalilDMC:
    """Galil DMC motion controller driving a 3-axis Cartesian stage over TCP (encoder counts; real hardware)."""

    REQUIRES_ENVELOPE = True                 # moves real hardware: a rig must bound it (docs/safety.md)
    coordinate_names = AXES
    coordinate_units = ("counts",) * 3
    settle_frames = 1                        # a real camera's frame lags the stage by about a frame

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")

        host: str = Field(..., min_length=1, description="controller IP address or host name")
        port: int = Field(23, ge=1, le=65535, description="TCP command port of the controller (23)")
        axes: dict[Axis, Letter] = Field(default_factory=lambda: {"x": "A", "y": "B", "z": "C"},
                                         description="controller axis letter of each stage axis")
        counts_per_mm: PositiveFinite | None = Field(
            2000.0, description="encoder counts per mm, to report stored results in mm too; None = counts only")
        speed_counts_s: PerAxis = Field(8000.0, description="SP: speed per axis (counts/s; the paper's "
                                                            "1–4 mm/s = 2000–8000), one number or {x:, y:, z:}")
        accel_counts_s2: PerAxis = Field(40960.0, description="AC: acceleration per axis (counts/s², "
                                                              "1024–1073740800, rounded down to 1024 multiples)")
        decel_counts_s2: PerAxis | None = Field(None, description="DC: deceleration per axis (counts/s²); "
                                                                  "None = the acceleration")
        retarget_tolerance_counts: int = Field(
            0, ge=0, description="a moving axis keeps its target when a new one is at most this far from it "
                                 "(saves a stop and restart; 0 = always retarget, as the paper's system)")
        settle_tolerance_counts: int = Field(2, ge=0, description="at rest within this of the target = settled")
        connect_timeout_s: PositiveFinite = Field(3.0, description="to open the TCP connection (s)")
        reply_timeout_s: PositiveFinite = Field(1.0, description="for each reply (s)")
        stop_timeout_s: PositiveFinite = Field(2.0, description="for an axis to come to rest after ST (s)")

        @model_validator(mode="after")
        def _consistent(self):
            if set(self.axes) != set(AXES):
                raise ValueError(f"axes: map each of x, y, z to a controller axis letter, got {self.axes}")
            if len(set(self.axes.values())) != 3:
                raise ValueError(f"axes: each stage axis needs its own controller axis, got {self.axes}")
            speed = _per_axis(self.speed_counts_s, "speed_counts_s")
            accel = _per_axis(self.accel_counts_s2, "accel_counts_s2")
            decel = accel if self.decel_counts_s2 is None else _per_axis(self.decel_counts_s2, "decel_counts_s2")
            for name, v in (("accel_counts_s2", accel), ("decel_counts_s2", decel)):
                if np.any(v < ACCEL_RANGE[0]) or np.any(v > ACCEL_RANGE[1]):
                    raise ValueError(f"{name}: the controller takes {ACCEL_RANGE[0]}–{ACCEL_RANGE[1]} "
                                     f"counts/s², got {v.tolist()}")
            stop_s = float(np.max(speed / decel))
            if self.stop_timeout_s <= stop_s:
                raise ValueError(f"stop_timeout_s: {self.stop_timeout_s} s is not longer than a stop from full "
                                 f"speed takes ({stop_s:.3g} s); raise it or the deceleration")
            return self

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        self.device = f"{p.host}:{p.port}"
        self._letters = tuple(p.axes[a] for a in AXES)
        self._speed = _per_axis(p.speed_counts_s, "speed_counts_s")
        self._accel = _per_axis(p.accel_counts_s2, "accel_counts_s2")
        self._decel = self._accel if p.decel_counts_s2 is None else _per_axis(p.decel_counts_s2, "decel_counts_s2")
        self._rx = b""
        self._lost: str | None = None
        try:
            self._sock = socket.create_connection((p.host, p.port), timeout=p.connect_timeout_s)
        except OSError as exc:
            raise RobotFault(f"Galil DMC at {self.device}: cannot connect ({exc}); check that the controller "
                             f"is on, its IP address is {p.host} and it listens on TCP port {p.port}") from None
        self._sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        try:
            for cmd, values in (("SP", self._speed), ("AC", self._accel), ("DC", self._decel)):
                self._send(self._fields(cmd, dict(zip(self._letters, np.rint(values).astype(int)))))
            self._target = np.rint(self._tell("RP"))        # hold where the controller already is
        except BaseException:
            self.close()
            raise

    # -- Robot protocol ------------------------------------------------------------------------
    def coordinates(self) -> np.ndarray:
        """Encoder positions (TP) of x, y, z in counts."""
        return self._tell("TP")

    def command(self, target) -> None:
        """Move towards absolute `target` (counts, rounded to whole counts); ValueError if it is not
        3 finite values in the controller's range. Returns once the move has begun; an axis that
        was moving towards another target is stopped first (see the module docstring)."""
        goal = self._counts(target)
        change = [i for i in range(3) if goal[i] != self._target[i]]
        if not change:
            return
        moving = self._moving(change)
        tol = self.params.retarget_tolerance_counts
        change = [i for i in change if not (moving[i] and abs(goal[i] - self._target[i]) <= tol)]
        restart = [i for i in change if moving[i]]
        if restart:
            self._stop_axes(restart)
            self._target[restart] = np.rint(self._tell("RP"))[restart]
        if not change:
            return
        self._send(self._fields("PA", {self._letters[i]: int(goal[i]) for i in change}))
        self._send("BG " + "".join(sorted(self._letters[i] for i in change)))
        self._target[change] = goal[change]

    def stop(self) -> None:
        """Decelerate every axis to rest (ST, at DC) and wait for it; hold where it stopped."""
        self._stop_axes(range(3))
        self._target = np.rint(self._tell("RP"))

    def is_settled(self) -> bool:
        """At rest within `settle_tolerance_counts` of the last target. An axis the controller
        stopped short of it on its own (limit switch, abort) raises RobotFault with its stop code."""
        if any(self._moving(range(3)).values()):
            return False
        off = np.abs(self.coordinates() - self._target) > self.params.settle_tolerance_counts
        if not np.any(off):
            return True
        codes = self._tell("SC")
        for i in np.flatnonzero(off):
            code = int(codes[i])
            if code not in NORMAL_STOP_CODES:
                why = STOP_CODE_TEXT.get(code, "see SC in the controller's command reference")
                raise RobotFault(f"Galil DMC at {self.device}: axis {AXES[i]} ({self._letters[i]}) stopped short "
                                 f"of its target {int(self._target[i])} counts: stop code {code} ({why})")
        return False                            # the servo loop is still closing the last counts

    def speed_limits(self) -> np.ndarray:
        """SP of x, y, z (counts/s), as configured."""
        return self._speed.copy()

    def unit_conversions(self) -> dict[str, tuple[str, float]]:
        """Stored results in mm too (counts_per_mm), as for the simulated stage."""
        cpm = self.params.counts_per_mm
        return {a: ("mm", 1.0 / cpm) for a in AXES} if cpm else {}

    # -- connection ----------------------------------------------------------------------------
    def close(self) -> None:
        """Close the connection (the controller holds the stage where it is)."""
        self._lost = self._lost or "the connection was closed by this program"
        sock, self._sock = getattr(self, "_sock", None), None
        if sock is not None:
            sock.close()

    def __enter__(self) -> "GalilDMC":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"GalilDMC({self.device}, axes={self.params.axes})"

    # -- protocol ------------------------------------------------------------------------------
    def _send(self, cmd: str) -> str:
        """Send one command; its reply's data (stripped). A refusal raises RobotFault with TC1's words."""
        reply = self._exchange(cmd)
        if reply is None:
            why = self._exchange("TC1")
            raise RobotFault(f"Galil DMC at {self.device}: {cmd!r} refused: "
                             f"{why if why else 'TC1 gave no reason'}")
        return reply

    def _exchange(self, cmd: str) -> str | None:
        """The data before the reply's ':', or None for '?'; a timeout or a broken connection
        raises RobotFault and ends this connection for good."""
        if self._lost:
            raise RobotFault(f"Galil DMC at {self.device}: no connection ({self._lost}); this backend does not "
                             f"reconnect: start the run again once the controller answers")
        timeout = self.params.reply_timeout_s
        try:
            self._sock.settimeout(timeout)
            self._sock.sendall(cmd.encode("ascii") + b"\r")
            deadline = time.monotonic() + timeout
            while True:
                ends = [i for i in (self._rx.find(b":"), self._rx.find(b"?")) if i >= 0]
                if ends:
                    end = min(ends)
                    data, mark, self._rx = self._rx[:end], self._rx[end:end + 1], self._rx[end + 1:]
                    return data.decode("ascii", "replace").strip() if mark == b":" else None
                left = deadline - time.monotonic()
                if left <= 0:
                    raise TimeoutError
                self._sock.settimeout(left)
                chunk = self._sock.recv(4096)
                if not chunk:
                    raise ConnectionError("the controller closed the connection")
                self._rx += chunk
        except TimeoutError:
            self._lose(f"no reply to {cmd!r} within {timeout} s")
        except OSError as exc:
            self._lose(f"connection lost at {cmd!r}: {exc}")

    def _lose(self, reason: str):
        self.close()
        self._lost = reason
        raise RobotFault(f"Galil DMC at {self.device}: {reason}")

    def _tell(self, cmd: str) -> np.ndarray:
        """One value per stage axis (x, y, z) from an interrogation command (TP, RP, SC) of the
        three controller axes, asked in letter order so the reply's order is not in doubt."""
        letters = "".join(sorted(self._letters))
        reply = self._send(f"{cmd} {letters}")
        try:
            values = [float(v) for v in reply.split(",")]
        except ValueError:
            values = []
        if len(values) != 3:
            raise RobotFault(f"Galil DMC at {self.device}: unexpected reply to '{cmd} {letters}': {reply!r}")
        by_letter = dict(zip(letters, values))
        return np.array([by_letter[letter] for letter in self._letters])

    def _moving(self, axes) -> dict[int, bool]:
        """Whether the profile of each given axis (index) still runs (MG _BGn: 1 while moving)."""
        out = {}
        for i in axes:
            reply = self._send(f"MG _BG{self._letters[i]}")
            try:
                out[i] = float(reply) != 0.0
            except ValueError:
                raise RobotFault(f"Galil DMC at {self.device}: unexpected reply to 'MG _BG{self._letters[i]}': "
                                 f"{reply!r}") from None
        return out

    def _stop_axes(self, axes) -> None:
        """ST the given axes and wait until none of them moves (at most stop_timeout_s)."""
        axes = list(axes)
        self._send("ST " + "".join(sorted(self._letters[i] for i in axes)))
        deadline = time.monotonic() + self.params.stop_timeout_s
        while True:
            moving = [i for i, m in self._moving(axes).items() if m]
            if not moving:
                return
            if time.monotonic() > deadline:
                names = ", ".join(f"{AXES[i]} ({self._letters[i]})" for i in moving)
                raise RobotFault(f"Galil DMC at {self.device}: axis {names} still moving "
                                 f"{self.params.stop_timeout_s} s after ST; stop the stage by hand")
            time.sleep(POLL_S)

    @staticmethod
    def _fields(cmd: str, values: dict[str, int]) -> str:
        """Positional form, one field per axis letter from A, empty for an axis left as it is:
        {"B": 5} -> 'PA ,5'."""
        last = max(LETTERS.index(letter) for letter in values)
        return f"{cmd} " + ",".join(str(values[c]) if c in values else "" for c in LETTERS[:last + 1])

    @staticmethod
    def _counts(target) -> np.ndarray:
        """A target as whole counts (the controller's resolution); ValueError if not usable."""
        try:
            t = np.asarray(target, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"target: expected 3 finite numbers (x, y, z counts), got {target!r}") from None
        if t.shape != (3,) or not np.all(np.isfinite(t)):
            raise ValueError(f"target: expected 3 finite numbers (x, y, z counts), got {target!r}")
        counts = np.rint(t)
        if np.any(counts < INT32[0]) or np.any(counts > INT32[1]):
            raise ValueError(f"target: {t.tolist()} is outside the controller's position range "
                             f"[{INT32[0]}, {INT32[1]}] counts")
        return counts
