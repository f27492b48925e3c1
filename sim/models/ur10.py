"""UR10 arm kinematics and a 5-DoF tool-coordinate robot for the projective simulation.

Standard DH parameters from Universal Robots, converted to mm. The arm is steered in
r = [x, y, z, alpha, beta]: tool-tip position (mm, base frame = world) and the tool axis
a = Rx(alpha)·Ry(beta)·(0, 0, -1) (deg), so alpha = beta = 0 points straight down. Rotation about
the tool axis ("spin", for turning screws) is a sixth, velocity-controlled coordinate.
"""
from __future__ import annotations

import numpy as np

# Universal Robots UR10 standard DH (mm, rad).
DH_A_MM = np.array([0.0, -612.0, -572.3, 0.0, 0.0, 0.0])
DH_D_MM = np.array([127.3, 0.0, 0.0, 163.941, 115.7, 92.2])
DH_ALPHA_RAD = np.array([np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0])

DEFAULT_JOINT_SPEED_LIMITS_DEG_S = (120.0, 120.0, 180.0, 180.0, 180.0, 180.0)
DEFAULT_JOINT_LIMITS_DEG = ((-360.0, 360.0),) * 6

MAX_SUBSTEP_S = 0.002
# Gain (1/s) of the linear zone of the approach law near the target; k·h <= 0.5 keeps the
# discrete loop monotone (no oscillation) for any sub-step h <= MAX_SUBSTEP_S.
_APPROACH_GAIN = 0.5 / MAX_SUBSTEP_S
_REST_SPEED = 1e-3  # mm/s and deg/s below which the arm counts as at rest


def dh_transform(a: float, alpha: float, d: float, theta: float) -> np.ndarray:
    """Standard DH link transform Rz(theta)·Tz(d)·Tx(a)·Rx(alpha) (mm, rad)."""
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct],
                     [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d],
                     [0.0, 0.0, 0.0, 1.0]])


def _joints(q) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    if q.shape != (6,) or not np.all(np.isfinite(q)):
        raise ValueError(f"q: expected 6 finite joint angles (rad), got {q}")
    return q


_CA, _SA = np.cos(DH_ALPHA_RAD), np.sin(DH_ALPHA_RAD)
_ZEROS, _ONES = np.zeros(6), np.ones(6)


def _frames(q, tool) -> list[np.ndarray]:
    """Base->frame_i transforms for i = 0..6 plus base->tool as the last entry."""
    ct, st = np.cos(q), np.sin(q)
    # All six dh_transform()s in one array build: this is the hot path of the simulation.
    links = np.array([[ct, -st * _CA, st * _SA, DH_A_MM * ct],
                      [st, ct * _CA, -ct * _SA, DH_A_MM * st],
                      [_ZEROS, _SA, _CA, DH_D_MM],
                      [_ZEROS, _ZEROS, _ZEROS, _ONES]]).transpose(2, 0, 1)
    T = np.eye(4)
    out = [T]
    for i in range(6):
        T = T @ links[i]
        out.append(T)
    out.append(T @ tool)
    return out


def forward_kinematics(q, tool=np.eye(4)) -> np.ndarray:
    """Base->tool 4x4 transform (mm) for joint angles q (rad); tool is the flange->tool transform."""
    return _frames(_joints(q), np.asarray(tool, dtype=float))[-1]


def _cross_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross product of (N,3) arrays (np.cross is slow for small inputs)."""
    return np.column_stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]])


def _geometric_jacobian_from_frames(frames) -> np.ndarray:
    stack = np.asarray(frames[:6])
    z = stack[:, :3, 2]
    d = frames[-1][:3, 3] - stack[:, :3, 3]
    return np.vstack([_cross_rows(z, d).T, z.T])


def geometric_jacobian(q, tool=np.eye(4)) -> np.ndarray:
    """6x6 [linear velocity of the tool point (mm/rad); angular velocity (rad/rad)] per joint rate."""
    return _geometric_jacobian_from_frames(_frames(_joints(q), np.asarray(tool, dtype=float)))


def axis_from_angles(alpha_deg: float, beta_deg: float) -> np.ndarray:
    """Tool axis a = Rx(alpha)·Ry(beta)·(0,0,-1) = (-sin b, sin a cos b, -cos a cos b)."""
    a, b = np.deg2rad(alpha_deg), np.deg2rad(beta_deg)
    return np.array([-np.sin(b), np.sin(a) * np.cos(b), -np.cos(a) * np.cos(b)])


def angles_from_axis(axis) -> tuple[float, float]:
    """Inverse of axis_from_angles: (alpha_deg, beta_deg) of a (not necessarily unit) axis."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    beta = np.arcsin(np.clip(-a[0], -1.0, 1.0))
    alpha = np.arctan2(a[1], -a[2])
    return float(np.degrees(alpha)), float(np.degrees(beta))


def _wrap_deg(x):
    return (np.asarray(x) + 180.0) % 360.0 - 180.0


def _tool_transform(tool_length_mm: float) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = tool_length_mm
    return T


def _coordinates_from_pose(T) -> np.ndarray:
    """r = [x, y, z, alpha, beta] of a base->tool transform (alpha = atan2(a_y, -a_z), beta = asin(-a_x))."""
    p, a = T[:3, 3], T[:3, 2]
    return np.array([p[0], p[1], p[2],
                     np.degrees(np.arctan2(a[1], -a[2])), np.degrees(np.arcsin(min(1.0, max(-1.0, -a[0]))))])


def _task_from_frames(frames):
    """Tool coordinates r (5,) and task Jacobian (6x6) from precomputed frames."""
    T = frames[-1]
    a = T[:3, 2]
    r = _coordinates_from_pose(T)
    Jg = _geometric_jacobian_from_frames(frames)
    Jw = Jg[3:]
    # da/dt = w x a  ->  da/dq = -[a]x Jw
    ax = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    dA = -ax @ Jw
    cb2 = a[1] ** 2 + a[2] ** 2  # cos(beta)^2
    cb = np.sqrt(cb2)
    d_alpha = (-a[2] * dA[1] + a[1] * dA[2]) / cb2
    d_beta = -dA[0] / cb
    J = np.empty((6, 6))
    J[:3] = Jg[:3]
    J[3] = np.degrees(d_alpha)
    J[4] = np.degrees(d_beta)
    J[5] = np.degrees(a @ Jw)
    return r, J, a


class UR10Arm:
    """Simulated UR10 with a straight tool (screwdriver) along the flange z axis.

    Tool coordinates r = [x, y, z (mm), alpha, beta (deg)]; satisfies `uibvs_bt.interfaces.Robot`.
    Motion: per-coordinate speed/acceleration-limited approach to the target, resolved to joint
    rates through the task Jacobian (damped near singularities), then scaled to the joint speed
    and acceleration limits. A joint that reaches its limit halts the arm there (never jumps).
    """

    coordinate_names = ("x", "y", "z", "alpha", "beta")
    coordinate_units = ("mm", "mm", "mm", "deg", "deg")

    def __init__(self, q0, tool_length_mm: float = 200.0, tool_speed_limits=(50.0, 50.0, 50.0, 10.0, 10.0),
                 tool_accel_limits=(200.0, 200.0, 200.0, 40.0, 40.0),
                 joint_speed_limits_deg_s=DEFAULT_JOINT_SPEED_LIMITS_DEG_S,
                 joint_accel_limit_deg_s2=360.0, joint_limits_deg=DEFAULT_JOINT_LIMITS_DEG,
                 name: str = "ur10"):
        self.name = str(name)
        q0 = np.asarray(q0, dtype=float)
        if q0.shape != (6,) or not np.all(np.isfinite(q0)):
            raise ValueError(f"q0: expected 6 finite joint angles (rad), got {q0}")
        L = np.asarray(tool_length_mm, dtype=float)
        if L.ndim != 0 or not np.isfinite(L) or L < 0:
            raise ValueError(f"tool_length_mm: must be a finite scalar >= 0, got {tool_length_mm!r}")
        self.tool_length_mm = float(L)
        self.tool = _tool_transform(self.tool_length_mm)
        self.tool_speed_limits = self._positive_vec(tool_speed_limits, "tool_speed_limits", 5)
        self.tool_accel_limits = self._positive_vec(tool_accel_limits, "tool_accel_limits", 5)
        self.joint_speed_limits_rad_s = np.deg2rad(
            self._positive_vec(joint_speed_limits_deg_s, "joint_speed_limits_deg_s", 6))
        self.joint_accel_limits_rad_s2 = np.deg2rad(
            self._positive_vec(joint_accel_limit_deg_s2, "joint_accel_limit_deg_s2", 6))
        lim = np.asarray(joint_limits_deg, dtype=float)
        if lim.shape != (6, 2) or not np.all(np.isfinite(lim)) or np.any(lim[:, 0] >= lim[:, 1]):
            raise ValueError("joint_limits_deg: expected 6 finite (low, high) pairs with low < high, "
                             f"got {joint_limits_deg!r}")
        self.joint_limits_rad = np.deg2rad(lim)
        if np.any(q0 < self.joint_limits_rad[:, 0]) or np.any(q0 > self.joint_limits_rad[:, 1]):
            raise ValueError(f"q0: {np.degrees(q0)} deg outside joint_limits_deg")
        self._q = q0.copy()
        self._qd = np.zeros(6)
        self._v = np.zeros(5)  # realised tool velocity (mm/s, deg/s)
        self._spin_rate = 0.0  # realised spin rate (deg/s)
        self._spin_cmd = 0.0  # commanded spin rate (deg/s)
        self._spin_angle = 0.0
        self._stopping = False
        self.at_joint_limit = False
        self.joints_at_limit: tuple[int, ...] = ()
        self.time_s = 0.0
        r, J, _ = self._task(self._q)
        if abs(r[4]) > 89.0:
            raise ValueError("q0: tool axis is horizontal (|beta| ~ 90 deg), where alpha is undefined")
        self._target = r.copy()
        # Row weights make the task Jacobian dimensionless for the singularity test.
        self._row_weights = 1.0 / np.append(self.tool_speed_limits, self.tool_speed_limits[3])

    @staticmethod
    def _positive_vec(value, name, n):
        arr = np.asarray(value, dtype=float)
        if arr.ndim == 0:
            arr = np.full(n, float(arr))
        if arr.shape != (n,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
            raise ValueError(f"{name}: expected a scalar or {n} finite values > 0, got {value!r}")
        return arr

    # -- kinematics ----------------------------------------------------------------------------
    def _task(self, q):
        return _task_from_frames(_frames(q, self.tool))

    def tool_coordinates(self, q) -> np.ndarray:
        """r = [x, y, z (mm), alpha, beta (deg)] for joint angles q (rad)."""
        return _coordinates_from_pose(_frames(_joints(q), self.tool)[-1])

    def task_jacobian(self, q) -> np.ndarray:
        """6x6 d[x, y, z, alpha, beta, spin]/dq; rows in mm/rad and deg/rad."""
        return _task_from_frames(_frames(_joints(q), self.tool))[1]

    def tool_pose(self, q=None) -> np.ndarray:
        """Base->tool 4x4 transform (mm) at the current (or given) joints."""
        return forward_kinematics(self._q if q is None else q, self.tool)

    def inverse_kinematics(self, target_r, q_guess=None, spin_deg: float | None = None,
                           iterations: int = 200) -> np.ndarray:
        """Joint angles (rad) reaching tool coordinates target_r, by damped Newton from q_guess.

        Spin is held at the guess's orientation unless spin_deg (relative rotation) is given.
        Raises ValueError if it does not converge to 1e-6 mm / deg.
        """
        tgt = self._check_target(target_r)
        q = self._q.copy() if q_guess is None else _joints(q_guess).copy()
        spin_goal = 0.0 if spin_deg is None else float(spin_deg)
        spin_done = 0.0
        for _ in range(iterations):
            r, J, _ = self._task(q)
            e = tgt - r
            e[3] = _wrap_deg(e[3])
            err = np.append(e, spin_goal - spin_done)
            if np.max(np.abs(err)) < 1e-7:
                return q
            step = np.linalg.lstsq(J, err, rcond=1e-10)[0]
            scale = min(1.0, 0.3 / max(np.max(np.abs(step)), 1e-12))
            q = q + scale * step
            spin_done += scale * (J[5] @ step)
        raise ValueError(f"target_r: inverse kinematics did not converge for {tgt}")

    # -- Robot protocol ------------------------------------------------------------------------
    def coordinates(self) -> np.ndarray:
        """Measured tool coordinates r (mm, deg), shape (5,)."""
        return _coordinates_from_pose(_frames(self._q, self.tool)[-1])

    def velocity(self) -> np.ndarray:
        """Realised tool-coordinate velocity (mm/s, deg/s), shape (5,)."""
        return self._v.copy()

    def speed_limits(self) -> np.ndarray:
        """Tool speed limits (mm/s, deg/s), shape (5,)."""
        return self.tool_speed_limits.copy()

    def target(self) -> np.ndarray:
        return self._target.copy()

    def _check_target(self, target_r) -> np.ndarray:
        tgt = np.asarray(target_r, dtype=float)
        if tgt.shape != (5,):
            raise ValueError(f"target_r: expected shape (5,) [x, y, z, alpha, beta], got {tgt.shape}")
        if not np.all(np.isfinite(tgt)):
            raise ValueError(f"target_r: must be finite, got {tgt}")
        if abs(tgt[4]) >= 89.0:
            raise ValueError(f"target_r: beta must be within (-89, 89) deg, got {tgt[4]}")
        return tgt

    def command(self, target_r) -> None:
        """Move (non-blocking) towards absolute tool coordinates [x, y, z, alpha, beta]."""
        self._target = self._check_target(target_r).copy()
        self._stopping = False
        self.at_joint_limit = False
        self.joints_at_limit = ()

    def spin(self, rate_deg_s: float) -> None:
        """Rotate about the tool axis at rate_deg_s (deg/s) until told otherwise (0 stops)."""
        rate = float(rate_deg_s)
        if not np.isfinite(rate):
            raise ValueError(f"rate_deg_s: must be finite, got {rate_deg_s!r}")
        self._spin_cmd = rate
        self.at_joint_limit = False  # a new motion request; it halts again if it pushes into a limit
        self.joints_at_limit = ()

    def spin_angle_deg(self) -> float:
        """Accumulated rotation about the tool axis (deg) since construction."""
        return self._spin_angle

    def spinning(self) -> bool:
        """A spin is commanded or still running down (tool motions alone are not a spin: their
        rotation about the tool axis is rounding noise in the resolved rates)."""
        return self._spin_cmd != 0.0 or abs(self._spin_rate) > _REST_SPEED

    def stop(self) -> None:
        """Decelerate every tool coordinate (and spin) at the tool acceleration limits, then hold."""
        self._stopping = True
        self._spin_cmd = 0.0

    def is_settled(self, tol_mm: float = 0.01, tol_deg: float = 0.01) -> bool:
        """At rest (no motion, no spin) and within tol_mm / tol_deg of the last target."""
        if self._stopping:
            return False
        e = self._target - self.coordinates()
        e[3] = _wrap_deg(e[3])
        at_rest = (np.all(np.abs(self._v) <= _REST_SPEED) and abs(self._spin_rate) <= _REST_SPEED
                   and self._spin_cmd == 0.0)
        return bool(at_rest and np.all(np.abs(e[:3]) <= tol_mm) and np.all(np.abs(e[3:]) <= tol_deg))

    def teleport(self, q) -> None:
        """Put the arm at joint angles `q` (rad), at rest, without simulating the motion (static
        studies and benchmarks that need frames at chosen poses; a task never calls this)."""
        q = _joints(q)
        lim = self.joint_limits_rad
        if np.any(q < lim[:, 0]) or np.any(q > lim[:, 1]):
            raise ValueError(f"q: {np.degrees(q)} deg outside joint_limits_deg")
        self._q, self._qd, self._v = q.copy(), np.zeros(6), np.zeros(5)
        self._stopping = False
        self._target = self.coordinates()

    # -- state ---------------------------------------------------------------------------------
    def joint_positions(self) -> np.ndarray:
        """Joint angles (rad), shape (6,)."""
        return self._q.copy()

    def joint_velocities(self) -> np.ndarray:
        """Joint rates (rad/s), shape (6,)."""
        return self._qd.copy()

    def tip_world(self) -> np.ndarray:
        """Tool-tip position (mm) in the base frame, which is the world frame."""
        return self.tool_pose()[:3, 3].copy()

    def tool_axis_world(self) -> np.ndarray:
        """Unit tool axis a (the direction the screwdriver points) in the world frame."""
        return self.tool_pose()[:3, 2].copy()

    # -- simulation ----------------------------------------------------------------------------
    def advance(self, dt_s: float) -> None:
        """Advance the simulated clock by dt_s seconds in sub-steps of at most 2 ms."""
        dt = float(dt_s)
        if not np.isfinite(dt) or dt < 0:
            raise ValueError(f"dt_s: must be finite and >= 0, got {dt_s!r}")
        if dt == 0:
            return
        n = int(np.ceil(dt / MAX_SUBSTEP_S - 1e-9))
        h = dt / n
        for _ in range(n):
            self._substep(h)
        self.time_s += dt

    def _approach_velocity(self, r: np.ndarray) -> np.ndarray:
        """Desired velocity per coordinate: sqrt braking law, linear near the target (no chatter)."""
        e = self._target - r
        e[3] = _wrap_deg(e[3])
        a = self.tool_accel_limits
        c = a / _APPROACH_GAIN
        # sqrt(2a|e| + c²) - c: ~ sqrt(2a|e|) far away, ~ gain·|e| close by; its braking demand
        # a·v/(v + c) never exceeds a.
        speed = np.sqrt(2.0 * a * np.abs(e) + c * c) - c
        return np.sign(e) * np.minimum(self.tool_speed_limits, speed)

    def _substep(self, h: float) -> None:
        r, J, a_axis = self._task(self._q)
        acc_tool = self.tool_accel_limits * h
        if self._stopping:
            v_des = np.zeros(5)
        else:
            v_des = self._approach_velocity(r)
        v_cmd = self._v + np.clip(v_des - self._v, -acc_tool, acc_tool)
        spin_cmd = self._spin_cmd
        x = np.append(v_cmd, spin_cmd)

        # Damped resolution in row-weighted (dimensionless) task space.
        W = self._row_weights
        U, S, Vt = np.linalg.svd(W[:, None] * J)
        eps, lam_max = 0.05, 0.05
        smin = S[-1]
        lam2 = 0.0 if smin >= eps else (1.0 - (smin / eps) ** 2) * lam_max ** 2
        qd_des = Vt.T @ ((S / (S * S + lam2)) * (U.T @ (W * x)))

        # Uniform scaling keeps the tool path direction when a joint would be too fast.
        qd_max = self.joint_speed_limits_rad_s
        ratio = np.max(np.abs(qd_des) / qd_max)
        if ratio > 1.0:
            qd_des = qd_des / ratio
        dq = qd_des - self._qd
        dq_max = self.joint_accel_limits_rad_s2 * h
        ratio = np.max(np.abs(dq) / dq_max)
        qd = self._qd + (dq / ratio if ratio > 1.0 else dq)

        q_new = self._q + qd * h
        lo, hi = self.joint_limits_rad[:, 0], self.joint_limits_rad[:, 1]
        beyond = (q_new < lo) | (q_new > hi)
        if np.any(beyond):
            # Halt at the limit: clamp, stop all motion, hold where we are.
            self._q = np.clip(q_new, lo, hi)
            self._qd = np.zeros(6)
            self._v = np.zeros(5)
            self._spin_rate = 0.0
            self._spin_cmd = 0.0
            self._stopping = False
            self.at_joint_limit = True
            self.joints_at_limit = tuple(int(i) for i in np.flatnonzero(beyond))
            self._target = self.coordinates()
            return
        task_rate = J @ qd
        self._q = q_new
        self._qd = qd
        self._v = task_rate[:5]
        self._spin_rate = float(task_rate[5])
        self._spin_angle += self._spin_rate * h
        if self._stopping and np.all(np.abs(self._v) <= _REST_SPEED) and abs(self._spin_rate) <= _REST_SPEED:
            self._stopping = False
            self._target = self.coordinates()
