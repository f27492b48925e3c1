"""Test double: an emulator of a Galil DMC controller's TCP command port (not Galil software).

It serves the command subset that `uibvs_plugins.robots.galil_dmc` speaks, on 127.0.0.1 at a free
port, with motion simulated in wall time (a trapezoidal profile per axis: AC up to SP, DC down)
and the controller's reply conventions: ``:`` after an accepted command (data first, ended by
``\\r\\n``, for a query), ``?`` after a refused one, whose code and text ``TC1`` then tells.

Commands: ``PA`` (positional ``PA 1,,3`` or ``PAA=1``), ``SP``/``AC``/``DC`` (same forms), ``BG`` and
``ST`` (axis letters, none = all), ``TP``/``RP``/``SC`` (axis letters, none = all; ``1, 2, 3``),
``MG _BGn``/``_TPn``/``_RPn``/``_SCn`` (`` 1.0000``), ``TC``/``TC0``/``TC1``. Refusals, with the code
numbers and texts of the TC tables transcribed in public Galil drivers: 1 "Unrecognized command"
(anything else, lower case too), 4 "Operand error" (a field that is not a number), 6 "Number out of
range", 7 "Command not valid while running" (PA on a moving axis; the command reference marks PR
"While Moving: No" and this emulator assumes the same of PA), 21 "Begin not valid while running".
Stop codes (SC): 0 running, 1 stopped at the commanded position, 4 stopped by ST, or what `halt`
sets. Simplifications: TP = RP (no following error); SP/AC/DC take effect at the next BG; ST
decelerates at DC; AC/DC round down to multiples of 1024; TC1 before any refusal answers
``0 No error`` (a stand-in).

Faults to inject: `fail_next` (a '?' with a chosen code and text), `mute_next` (no reply: the
client times out), `drop_connections` (the controller closes the socket), `halt` (the controller
stops an axis on its own, as a limit switch does). `log` records every command received, in order.

Lifetime is bounded: every socket has a timeout, the threads are daemons, and `close` (or the
context manager) stops them within about a second.
"""
from __future__ import annotations

import math
import re
import socket
import threading
import time
from dataclasses import dataclass

LETTERS = "ABCDEFGH"
ERRORS = {1: "Unrecognized command", 4: "Operand error", 6: "Number out of range",
          7: "Command not valid while running", 21: "Begin not valid while running"}
POSITION_RANGE = (-2 ** 31, 2 ** 31 - 1)
SPEED_RANGE = (0, 22_000_000)
ACCEL_RANGE = (1024, 1073740800)
POLL_S = 0.05                   # socket timeout of the server's loops: how fast close() is noticed


class Refused(Exception):
    def __init__(self, code: int):
        super().__init__(ERRORS[code])
        self.code = code


@dataclass
class Ramp:
    """Constant acceleration `a` from (t0, x0, v0) for `dur` seconds."""

    t0: float
    x0: float
    v0: float
    a: float
    dur: float

    def at(self, t: float) -> tuple[float, float]:
        tau = min(max(t - self.t0, 0.0), self.dur)
        return self.x0 + self.v0 * tau + 0.5 * self.a * tau * tau, self.v0 + self.a * tau

    @property
    def end(self) -> float:
        return self.t0 + self.dur


class EmulatedAxis:
    """One axis: at rest at `rest`, or following `ramps` (a trapezoid, or a stop)."""

    def __init__(self, position: float, speed: float, accel: float, decel: float):
        self.rest, self.target = float(position), float(position)
        self.sp, self.ac, self.dc = float(speed), float(accel), float(decel)
        self.ramps: list[Ramp] = []
        self.end_code = 1                   # SC once the current profile has ended

    def state(self, t: float) -> tuple[float, float, bool]:
        """(position, velocity, moving) at time t."""
        for r in self.ramps:
            if t < r.end:
                x, v = r.at(t)
                return x, v, True
        if self.ramps:
            return self.ramps[-1].at(self.ramps[-1].end)[0], 0.0, False
        return self.rest, 0.0, False

    def stop_code(self, t: float) -> int:
        moving = self.state(t)[2]
        return 0 if moving and self.end_code == 1 else self.end_code

    def _collapse(self, t: float) -> None:
        x, v, moving = self.state(t)
        if not moving:
            self.rest, self.ramps = x, []

    def begin(self, t: float) -> None:
        """Trapezoid from rest to `target` (the caller checked that the axis is at rest)."""
        self._collapse(t)
        d = self.target - self.rest
        self.end_code, self.ramps = 1, []
        if d == 0:
            return
        s, dist = math.copysign(1.0, d), abs(d)
        v = min(self.sp, math.sqrt(2.0 * dist * self.ac * self.dc / (self.ac + self.dc)))
        if v <= 0:                          # SP 0: the axis does not move
            return
        ta, td = v / self.ac, v / self.dc
        da, dd = v * v / (2 * self.ac), v * v / (2 * self.dc)
        tc = max(dist - da - dd, 0.0) / v
        x = self.rest
        self.ramps = [Ramp(t, x, 0.0, s * self.ac, ta),
                      Ramp(t + ta, x + s * da, s * v, 0.0, tc),
                      Ramp(t + ta + tc, x + s * (da + v * tc), s * v, -s * self.dc, td)]

    def stop(self, t: float, code: int = 4) -> None:
        """Decelerate at DC to rest (ST), or as the controller's own stop with `code`."""
        x, v, moving = self.state(t)
        if not moving:
            return
        self.end_code = code
        self.ramps = [Ramp(t, x, v, -math.copysign(self.dc, v), abs(v) / self.dc)] if v else []
        if not self.ramps:
            self.rest = x


class GalilEmulator:
    """Emulated Galil DMC command port on 127.0.0.1 (a test double; see the module docstring)."""

    def __init__(self, start=(0, 0, 0), axes: str = "ABC", speed: float = 25000.0,
                 accel: float = 256000.0, decel: float | None = None):
        self.axes = {letter: EmulatedAxis(p, speed, accel, accel if decel is None else decel)
                     for letter, p in zip(axes, start)}
        self.log: list[str] = []
        self.error = (0, "No error")        # TC's answer: the last refusal
        self._fail: dict[str, tuple[int, str]] = {}
        self._mute: set[str] = set()
        self._lock = threading.Lock()
        self._closing = threading.Event()
        self._clients: list[socket.socket] = []
        self._server = socket.create_server(("127.0.0.1", 0))
        self._server.settimeout(POLL_S)
        self.host, self.port = self._server.getsockname()[:2]
        self._threads = [threading.Thread(target=self._accept, name="galil-emulator", daemon=True)]
        self._threads[0].start()

    # -- what a test sees and does ------------------------------------------------------------
    def positions(self) -> dict[str, float]:
        """Where each axis really is now (ground truth, not rounded)."""
        now = time.monotonic()
        with self._lock:
            return {k: a.state(now)[0] for k, a in self.axes.items()}

    def moving(self, letter: str) -> bool:
        with self._lock:
            return self.axes[letter].state(time.monotonic())[2]

    def commands(self, name: str) -> list[int]:
        """Indices in `log` of the commands named `name` (e.g. "ST")."""
        with self._lock:
            return [i for i, c in enumerate(self.log) if c[:2] == name]

    def fail_next(self, name: str, code: int, text: str) -> None:
        """The next command `name` (e.g. "BG") is refused with '?', and TC1 says `code text`."""
        with self._lock:
            self._fail[name] = (code, text)

    def mute_next(self, name: str) -> None:
        """The next command `name` gets no reply at all."""
        with self._lock:
            self._mute.add(name)

    def halt(self, letter: str, stop_code: int = 2) -> None:
        """The controller stops axis `letter` on its own (2: forward limit switch)."""
        with self._lock:
            self.axes[letter].stop(time.monotonic(), stop_code)

    def drop_connections(self) -> None:
        """Close every client connection, as a controller that resets or loses its cable."""
        with self._lock:
            clients, self._clients = self._clients, []
        for c in clients:
            try:
                c.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            c.close()

    def close(self) -> None:
        self._closing.set()
        self._server.close()
        self.drop_connections()
        for t in self._threads:
            t.join(timeout=2.0)

    def __enter__(self) -> "GalilEmulator":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- the server ---------------------------------------------------------------------------
    def _accept(self) -> None:
        while not self._closing.is_set():
            try:
                conn, _ = self._server.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            conn.settimeout(POLL_S)
            with self._lock:
                self._clients.append(conn)
            t = threading.Thread(target=self._serve, args=(conn,), name="galil-emulator-client", daemon=True)
            self._threads.append(t)
            t.start()

    def _serve(self, conn: socket.socket) -> None:
        buf = b""
        while not self._closing.is_set():
            try:
                chunk = conn.recv(4096)
            except TimeoutError:
                continue
            except OSError:
                return
            if not chunk:
                return
            buf += chunk
            while (m := re.search(rb"[\r\n;]", buf)) is not None:
                cmd, buf = buf[:m.start()].decode("ascii", "replace").strip(), buf[m.end():]
                if not cmd:
                    continue
                reply = self._reply(cmd)
                if reply is None:
                    continue
                try:
                    conn.sendall(reply)
                except OSError:
                    return

    def _reply(self, cmd: str) -> bytes | None:
        with self._lock:
            self.log.append(cmd)
            name = cmd[:2]
            if name in self._mute:
                self._mute.discard(name)
                return None
            if name in self._fail:
                self.error = self._fail.pop(name)
                return b"?"
            try:
                data = self._execute(cmd, time.monotonic())
            except Refused as exc:
                self.error = (exc.code, ERRORS[exc.code])
                return b"?"
            return b":" if data is None else data.encode("ascii") + b"\r\n:"

    def _execute(self, cmd: str, now: float) -> str | None:
        m = re.fullmatch(r"([A-Z]{2})\s*(.*)", cmd)
        if m is None:
            raise Refused(1)
        name, rest = m.group(1), m.group(2).replace(" ", "")
        if name in ("TP", "RP", "SC"):
            return ", ".join(self._value(name, letter, now) for letter in self._letters(rest))
        if name == "MG":
            q = re.fullmatch(r"_(BG|TP|RP|SC)([A-H])", rest)
            if q is None or q.group(2) not in self.axes:
                raise Refused(1)
            return " " + f"{float(self._value(q.group(1), q.group(2), now)):.4f}"
        if name in ("PA", "SP", "AC", "DC"):
            self._assign(name, rest, now)
            return None
        if name == "BG":
            letters = self._letters(rest)
            if any(self.axes[k].state(now)[2] for k in letters):
                raise Refused(21)
            for k in letters:
                self.axes[k].begin(now)
            return None
        if name == "ST":
            for k in self._letters(rest):
                self.axes[k].stop(now)
            return None
        if name == "TC":
            if rest in ("", "0"):
                return str(self.error[0])
            if rest == "1":
                return f"{self.error[0]} {self.error[1]}"
        raise Refused(1)

    def _letters(self, rest: str) -> str:
        letters = rest or "".join(self.axes)
        if any(k not in self.axes for k in letters):
            raise Refused(1)
        return letters

    def _value(self, name: str, letter: str, now: float) -> str:
        axis = self.axes[letter]
        if name == "BG":
            return str(int(axis.state(now)[2]))
        if name == "SC":
            return str(axis.stop_code(now))
        return str(int(round(axis.state(now)[0])))          # TP, RP: whole counts

    def _assign(self, name: str, rest: str, now: float) -> None:
        """`PA 1,,3` or `PAA=1`: check every field first, then set (a refusal changes nothing)."""
        single = re.fullmatch(r"([A-H])=(.*)", rest)
        pairs = [(single.group(1), single.group(2))] if single else list(zip(LETTERS, rest.split(",")))
        if not single and len(rest.split(",")) > len(self.axes):
            raise Refused(4)
        values = {}
        for letter, text in pairs:
            if text == "":
                continue
            if letter not in self.axes:
                raise Refused(4)
            try:
                value = int(text)
            except ValueError:
                raise Refused(4) from None
            lo, hi = {"PA": POSITION_RANGE, "SP": SPEED_RANGE}.get(name, ACCEL_RANGE)
            if not lo <= value <= hi:
                raise Refused(6)
            if name == "PA" and self.axes[letter].state(now)[2]:
                raise Refused(7)
            values[letter] = value
        for letter, value in values.items():
            axis = self.axes[letter]
            if name == "PA":
                axis.target = float(value)
            elif name == "SP":
                axis.sp = float(value)
            else:
                setattr(axis, name.lower(), float(value - value % 1024))
