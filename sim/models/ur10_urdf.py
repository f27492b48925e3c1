"""A UR10 URDF with a screwdriver on the flange, written from the DH table of `uibvs_sim.models.ur10`.

The file is generated at run time (no downloads) into a cache directory and named by the hash of
its content, so every process that asks for the same arm reuses one file. Links are primitive
cylinders; the screwdriver's tip is a small cone mesh written next to the URDF.

Frames. URDF rotates a joint *after* its fixed origin, standard DH rotates *first*
(T_i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)), so the moving link of joint i does not carry DH frame i:
link i carries ``F_i = DH_{i-1}·Rz(θ_i)`` (origin on joint i, z along its axis), and joint i+1
sits in it at the fixed origin ``Tz(d_i)·Tx(a_i)·Rx(α_i)``. A fixed ``flange`` link after
wrist 3 is DH frame 6, and ``tool_tip`` is ``flange·Tz(length)``, the `UR10Arm` tool transform
(tool axis = flange z, pointing out of the flange). With a spinning bit, the continuous joint
``screwdriver_bit_joint`` turns the screwdriver about that axis; at bit angle 0 (and for any
angle, for the tip position and axis) `tool_tip` equals `UR10Arm.tool_pose`.

Lengths in the file are metres (the URDF convention); load it with ``globalScaling`` to work in
other units (`RenderScene.add_urdf` does).
"""
from __future__ import annotations

import hashlib
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .ur10 import (DEFAULT_JOINT_LIMITS_DEG, DEFAULT_JOINT_SPEED_LIMITS_DEG_S, DH_A_MM, DH_ALPHA_RAD,
                   DH_D_MM)

UR10_JOINT_NAMES = ("shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                    "wrist_2_joint", "wrist_3_joint")
UR10_LINK_NAMES = ("shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link",
                   "wrist_3_link")
BIT_JOINT = "screwdriver_bit_joint"
SCREWDRIVER_LINK = "screwdriver"
BAND_LINK = "marker_band"
TIP_CONE_LINK = "screwdriver_tip_cone"
TOOL_LINK = "tool_tip"
URDF_NAME = "ur10_screwdriver.urdf"
TIP_MESH_NAME = "screwdriver_tip.obj"

# Link radii (mm) of the primitive shapes: joint housings and the tubes between joints.
_HOUSING = ((0.0, 0.0), (75.0, 190.0), (62.0, 150.0), (48.0, 125.0), (46.0, 110.0), (46.0, 100.0))
_TUBE_RADIUS = (70.0, 56.0, 44.0, 45.0, 45.0, 45.0)


def _rgb(value, name: str) -> tuple[float, float, float]:
    c = np.asarray(value, dtype=float)
    if c.shape != (3,) or not np.all(np.isfinite(c)) or np.any(c < 0) or np.any(c > 255):
        raise ValueError(f"{name}: expected three values in 0..255, got {value!r}")
    return tuple(float(x) / 255.0 for x in c)


@dataclass(frozen=True)
class ScrewdriverGeometry:
    """The screwdriver on the flange, along the flange z axis (mm). Distances up the shaft are
    measured from the tip; `length_mm` (flange face -> tip) is the `UR10Arm` tool length."""

    length_mm: float = 250.0
    holder_radius_mm: float = 22.0
    holder_length_mm: float = 60.0
    shaft_radius_mm: float = 3.5
    tip_length_mm: float = 8.0
    tip_point_radius_mm: float = 0.4
    band_from_tip_mm: tuple[float, float] = (70.0, 120.0)
    band_radius_mm: float = 3.9
    holder_rgb: tuple[int, int, int] = (35, 35, 38)
    shaft_rgb: tuple[int, int, int] = (165, 165, 170)
    band_rgb: tuple[int, int, int] = (25, 70, 225)
    tip_rgb: tuple[int, int, int] = (120, 120, 125)
    spinning_bit: bool = True
    bit_speed_limit_deg_s: float = 720.0

    def __post_init__(self):
        pos = ("length_mm", "holder_radius_mm", "holder_length_mm", "shaft_radius_mm", "tip_length_mm",
               "band_radius_mm", "bit_speed_limit_deg_s")
        for name in pos:
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"screwdriver.{name}: must be finite and > 0, got {v!r}")
        if not 0 <= self.tip_point_radius_mm < self.shaft_radius_mm:
            raise ValueError("screwdriver.tip_point_radius_mm: must be >= 0 and below shaft_radius_mm")
        shaft_len = self.length_mm - self.holder_length_mm - self.tip_length_mm
        if shaft_len <= 0:
            raise ValueError(f"screwdriver: holder_length_mm + tip_length_mm ({self.holder_length_mm} + "
                             f"{self.tip_length_mm}) must be below length_mm ({self.length_mm})")
        lo, hi = self.band_from_tip_mm
        if not (self.tip_length_mm <= lo < hi <= self.length_mm - self.holder_length_mm):
            raise ValueError(f"screwdriver.band_from_tip_mm: expected tip_length_mm <= low < high <= "
                             f"length_mm - holder_length_mm = {self.length_mm - self.holder_length_mm}, "
                             f"got {self.band_from_tip_mm}")
        if self.band_radius_mm < self.shaft_radius_mm:
            raise ValueError("screwdriver.band_radius_mm: must be >= shaft_radius_mm (the band sits on the shaft)")
        for name in ("holder_rgb", "shaft_rgb", "band_rgb", "tip_rgb"):
            _rgb(getattr(self, name), f"screwdriver.{name}")


@dataclass(frozen=True)
class ArmAppearance:
    tube_rgb: tuple[int, int, int] = (196, 198, 202)
    joint_rgb: tuple[int, int, int] = (90, 94, 100)
    base_rgb: tuple[int, int, int] = (80, 84, 90)


@dataclass
class UR10Urdf:
    """A written URDF and what a caller needs to drive it."""

    path: Path
    joint_names: tuple[str, ...]
    spinning_bit: bool
    screwdriver: ScrewdriverGeometry
    link_names: tuple[str, ...] = field(default=())


# -- text --------------------------------------------------------------------------------------------
def _f(x: float) -> str:
    return repr(float(x))


def _xyz(v) -> str:
    return " ".join(_f(x) for x in v)


def _m(mm) -> np.ndarray:
    return np.asarray(mm, dtype=float) / 1000.0


def _material(name: str, rgb) -> str:
    r, g, b = _rgb(rgb, name)
    return f'<material name="{name}"><color rgba="{_f(r)} {_f(g)} {_f(b)} 1.0"/></material>'


def _cylinder(p0_mm, p1_mm, radius_mm: float, material: str, rgb) -> str:
    """A cylinder visual from p0 to p1 (link frame, mm); only axis-aligned segments are needed."""
    p0, p1 = np.asarray(p0_mm, float), np.asarray(p1_mm, float)
    d = p1 - p0
    length = float(np.linalg.norm(d))
    axis = int(np.argmax(np.abs(d)))
    if length <= 0 or np.count_nonzero(np.abs(d) > 1e-12) != 1:
        raise ValueError("internal: cylinder segments must be axis aligned")  # pragma: no cover
    rpy = {0: (0.0, np.pi / 2, 0.0), 1: (-np.pi / 2, 0.0, 0.0), 2: (0.0, 0.0, 0.0)}[axis]
    mid = _m(0.5 * (p0 + p1))
    return (f'<visual><origin xyz="{_xyz(mid)}" rpy="{_xyz(rpy)}"/>'
            f'<geometry><cylinder radius="{_f(radius_mm / 1000.0)}" length="{_f(length / 1000.0)}"/></geometry>'
            f'{_material(material, rgb)}</visual>')


_INERTIAL = ('<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/>'
             '<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>')


def _link(name: str, visuals: list[str]) -> str:
    return f'  <link name="{name}">{_INERTIAL}{"".join(visuals)}</link>\n'


def _joint(name: str, kind: str, parent: str, child: str, origin: np.ndarray, limit: str = "") -> str:
    """Joint whose fixed origin is the 4x4 transform `origin` (mm) of the child in the parent."""
    R = origin[:3, :3]
    # rpy (URDF: R = Rz(yaw)·Ry(pitch)·Rx(roll))
    pitch = np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))
    if abs(np.cos(pitch)) > 1e-9:
        roll, yaw = np.arctan2(R[2, 1], R[2, 2]), np.arctan2(R[1, 0], R[0, 0])
    else:  # pragma: no cover - never at these origins
        roll, yaw = np.arctan2(-R[1, 2], R[1, 1]), 0.0
    axis = '<axis xyz="0 0 1"/>' if kind != "fixed" else ""
    return (f'  <joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{_xyz(_m(origin[:3, 3]))}" rpy="{_xyz((roll, pitch, yaw))}"/>{axis}{limit}</joint>\n')


def _dh_fixed(i: int) -> np.ndarray:
    """Tz(d_i)·Tx(a_i)·Rx(α_i): the part of DH transform i after the joint rotation (mm)."""
    ca, sa = np.cos(DH_ALPHA_RAD[i]), np.sin(DH_ALPHA_RAD[i])
    T = np.eye(4)
    T[:3, :3] = [[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]]
    T[:3, 3] = [DH_A_MM[i], 0.0, DH_D_MM[i]]
    return T


def tip_cone_obj(geometry: ScrewdriverGeometry, segments: int = 24) -> str:
    """OBJ (metres) of the tip cone: base disc radius = shaft radius at z = 0, point at z = tip length."""
    R, r0, L = geometry.shaft_radius_mm / 1000, geometry.tip_point_radius_mm / 1000, geometry.tip_length_mm / 1000
    slope = np.arctan2(R - r0, L)
    nr, nz = np.cos(slope), np.sin(slope)
    phi = 2 * np.pi * np.arange(segments) / segments
    lines = ["# screwdriver tip cone, metres, z along the tool axis"]
    verts, norms, faces = [], [], []
    for z, r in ((0.0, R), (L, r0)):                                     # flank rings
        for p in phi:
            verts.append((r * np.cos(p), r * np.sin(p), z))
            norms.append((nr * np.cos(p), nr * np.sin(p), nz))
    for j in range(segments):
        k = (j + 1) % segments
        a0, a1, b0, b1 = j + 1, k + 1, segments + j + 1, segments + k + 1   # OBJ is 1-based
        faces.append(((a0, a0), (a1, a1), (b1, b1)))
        faces.append(((a0, a0), (b1, b1), (b0, b0)))
    base = len(verts)
    verts.append((0.0, 0.0, L))                                            # end cap at the point
    norms.append((0.0, 0.0, 1.0))
    for p in phi:
        verts.append((r0 * np.cos(p), r0 * np.sin(p), L))
        norms.append((0.0, 0.0, 1.0))
    for j in range(segments):
        k = (j + 1) % segments
        faces.append(((base + 1, base + 1), (base + 2 + j, base + 2 + j), (base + 2 + k, base + 2 + k)))
    lines += [f"v {_xyz(v)}" for v in verts] + [f"vn {_xyz(n)}" for n in norms]
    lines += ["f " + " ".join(f"{v}//{n}" for v, n in f) for f in faces]
    return "\n".join(lines) + "\n"


def ur10_urdf_text(screwdriver: ScrewdriverGeometry | None = None, joint_limits_deg=DEFAULT_JOINT_LIMITS_DEG,
                   joint_speed_limits_deg_s=DEFAULT_JOINT_SPEED_LIMITS_DEG_S,
                   appearance: ArmAppearance | None = None) -> str:
    """URDF text of the UR10 (DH of `uibvs_sim.models.ur10`) with the screwdriver; lengths in metres."""
    sd = ScrewdriverGeometry() if screwdriver is None else screwdriver
    look = ArmAppearance() if appearance is None else appearance
    lim = np.asarray(joint_limits_deg, dtype=float)
    vel = np.asarray(joint_speed_limits_deg_s, dtype=float)
    if lim.shape != (6, 2) or not np.all(np.isfinite(lim)) or np.any(lim[:, 0] >= lim[:, 1]):
        raise ValueError(f"joint_limits_deg: expected 6 (low, high) pairs with low < high, got {joint_limits_deg!r}")
    if vel.shape != (6,) or not np.all(np.isfinite(vel)) or np.any(vel <= 0):
        raise ValueError(f"joint_speed_limits_deg_s: expected 6 values > 0, got {joint_speed_limits_deg_s!r}")
    out = ['<?xml version="1.0"?>\n', "<!-- UR10 from its standard DH parameters, with a screwdriver; "
           "generated by uibvs_sim.models.ur10_urdf (lengths in metres) -->\n", '<robot name="ur10_screwdriver">\n']
    out.append(_link("base_link", [_cylinder((0, 0, 0), (0, 0, 85.0), 80.0, "base", look.base_rgb)]))
    parent = "base_link"
    for i in range(6):
        origin = np.eye(4) if i == 0 else _dh_fixed(i - 1)
        visuals = []
        r_h, h = _HOUSING[i]
        if r_h > 0:
            visuals.append(_cylinder((0, 0, -0.5 * h), (0, 0, 0.5 * h), r_h, "joint", look.joint_rgb))
        a, d = DH_A_MM[i], DH_D_MM[i]
        if a != 0.0:
            visuals.append(_cylinder((0, 0, 0), (a, 0, 0), _TUBE_RADIUS[i], "tube", look.tube_rgb))
        if d != 0.0:
            # wrist 3 stops at the flange face; the others run on to the next joint's housing
            start = 85.0 if i == 0 else 0.0
            visuals.append(_cylinder((0, 0, start), (0, 0, d), _TUBE_RADIUS[i], "tube", look.tube_rgb))
        out.append(_link(UR10_LINK_NAMES[i], visuals))
        lo, hi = np.deg2rad(lim[i])
        limit = (f'<limit lower="{_f(lo)}" upper="{_f(hi)}" effort="330.0" '
                 f'velocity="{_f(np.deg2rad(vel[i]))}"/>')
        out.append(_joint(UR10_JOINT_NAMES[i], "revolute", parent, UR10_LINK_NAMES[i], origin, limit))
        parent = UR10_LINK_NAMES[i]
    out.append(_link("flange", []))
    out.append(_joint("flange_joint", "fixed", parent, "flange", _dh_fixed(5)))

    L, tip, hl = sd.length_mm, sd.tip_length_mm, sd.holder_length_mm
    band_lo, band_hi = sd.band_from_tip_mm
    out.append(_link(SCREWDRIVER_LINK, [
        _cylinder((0, 0, 0), (0, 0, hl), sd.holder_radius_mm, "holder", sd.holder_rgb),
        _cylinder((0, 0, hl), (0, 0, L - band_hi), sd.shaft_radius_mm, "shaft", sd.shaft_rgb),
        _cylinder((0, 0, L - band_lo), (0, 0, L - tip), sd.shaft_radius_mm, "shaft", sd.shaft_rgb)]))
    kind = "continuous" if sd.spinning_bit else "fixed"
    limit = (f'<limit effort="10.0" velocity="{_f(np.deg2rad(sd.bit_speed_limit_deg_s))}"/>'
             if sd.spinning_bit else "")
    out.append(_joint(BIT_JOINT, kind, "flange", SCREWDRIVER_LINK, np.eye(4), limit))
    # The marker band is its own link so the renderer's segmentation tells its pixels apart.
    out.append(_link(BAND_LINK, [_cylinder((0, 0, L - band_hi), (0, 0, L - band_lo), sd.band_radius_mm,
                                           "band", sd.band_rgb)]))
    out.append(_joint("marker_band_joint", "fixed", SCREWDRIVER_LINK, BAND_LINK, np.eye(4)))
    r, g, b = _rgb(sd.tip_rgb, "tip")
    tip_visual = (f'<visual><origin xyz="0 0 {_f((L - tip) / 1000.0)}" rpy="0 0 0"/><geometry>'
                  f'<mesh filename="{TIP_MESH_NAME}" scale="1 1 1"/></geometry>'
                  f'<material name="tip"><color rgba="{_f(r)} {_f(g)} {_f(b)} 1.0"/></material></visual>')
    out.append(f'  <link name="{TIP_CONE_LINK}">{_INERTIAL}{tip_visual}</link>\n')
    out.append(_joint("tip_cone_joint", "fixed", SCREWDRIVER_LINK, TIP_CONE_LINK, np.eye(4)))
    T_tip = np.eye(4)
    T_tip[2, 3] = L
    out.append(_link(TOOL_LINK, []))
    out.append(_joint("tool_tip_joint", "fixed", SCREWDRIVER_LINK, TOOL_LINK, T_tip))
    out.append("</robot>\n")
    return "".join(out)


def default_cache_dir() -> Path:
    """Where generated robot files go: $UIBVS_SIM_CACHE, else <tmp>/uibvs_sim_cache."""
    env = os.environ.get("UIBVS_SIM_CACHE")
    return Path(env) if env else Path(tempfile.gettempdir()) / "uibvs_sim_cache"


def _write_atomic(path: Path, text: str) -> None:
    if path.is_file() and path.read_text() == text:
        return
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    os.replace(tmp, path)


def write_ur10_urdf(screwdriver: ScrewdriverGeometry | None = None, directory=None,
                    joint_limits_deg=DEFAULT_JOINT_LIMITS_DEG,
                    joint_speed_limits_deg_s=DEFAULT_JOINT_SPEED_LIMITS_DEG_S,
                    appearance: ArmAppearance | None = None) -> UR10Urdf:
    """Write the URDF (and its tip mesh) into `directory` (default: a content-named folder in
    `default_cache_dir()`) and return where it is and its joint names (the six arm joints, then
    the bit joint when the bit spins)."""
    sd = ScrewdriverGeometry() if screwdriver is None else screwdriver
    urdf = ur10_urdf_text(sd, joint_limits_deg, joint_speed_limits_deg_s, appearance)
    obj = tip_cone_obj(sd)
    if directory is None:
        digest = hashlib.sha1((urdf + obj).encode()).hexdigest()[:16]
        directory = default_cache_dir() / f"ur10_{digest}"
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    _write_atomic(d / TIP_MESH_NAME, obj)
    _write_atomic(d / URDF_NAME, urdf)
    joints = UR10_JOINT_NAMES + ((BIT_JOINT,) if sd.spinning_bit else ())
    links = UR10_LINK_NAMES + ("flange", SCREWDRIVER_LINK, BAND_LINK, TIP_CONE_LINK, TOOL_LINK)
    return UR10Urdf(d / URDF_NAME, joints, sd.spinning_bit, sd, links)


def link_frame_of_joint(q, i: int) -> np.ndarray:
    """Expected base->link transform (mm) of the link moved by arm joint i (0..5): DH_{i-1}·Rz(q_i)."""
    from .ur10 import dh_transform
    q = np.asarray(q, dtype=float)
    T = np.eye(4)
    for k in range(i):
        T = T @ dh_transform(DH_A_MM[k], DH_ALPHA_RAD[k], DH_D_MM[k], q[k])
    c, s = np.cos(q[i]), np.sin(q[i])
    Rz = np.eye(4)
    Rz[:2, :2] = [[c, -s], [s, c]]
    return T @ Rz


__all__ = ["ScrewdriverGeometry", "ArmAppearance", "UR10Urdf", "ur10_urdf_text", "write_ur10_urdf", "tip_cone_obj",
           "default_cache_dir", "link_frame_of_joint", "UR10_JOINT_NAMES", "UR10_LINK_NAMES", "BIT_JOINT",
           "SCREWDRIVER_LINK", "BAND_LINK", "TIP_CONE_LINK", "TOOL_LINK"]
