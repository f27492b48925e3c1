"""Rendering with pybullet's TinyRenderer (CPU, shadows) behind the projective simulation's cameras.

A `RenderCamera` renders what a `PinholeCamera` sees and applies the post-processing a real camera
adds (radial lens distortion, blur, sensor noise), so the rendered pixels agree with the camera's
own ground-truth projection to a small fraction of a pixel. A `RenderScene` owns one pybullet
DIRECT client with kinematic visual bodies (no collision shapes, no physics stepping) and a
directional light. All geometry is given in millimetres.

Conventions (checked by tests/test_sim_rendered.py):

- Pixel (i, j) of an image is the sample at u = i, v = j (OpenCV: centres at integers; a
  detector's centroid of pixel indices is directly comparable with `PinholeCamera.project`).
- TinyRenderer samples pixel i at window x = i (no half-pixel offset) and returns rows top-down,
  i.e. row j is window row H-1-j. The projection matrix below maps u ↦ window x = u and
  v ↦ window y = H-1-v, so any fx, fy, cx, cy render exactly where the pinhole model projects.

TinyRenderer's shadows need care, because they are not scale-free:

- The shadow map is rendered with the *camera's* projection matrix from a light placed at
  `lightDistance` along `lightDirection` from the render origin, looking at that origin. Points the
  map does not cover get the nearest edge texel, which paints false shadow bands. So each render
  places the render origin and picks the light distance such that the map covers every caster and
  the visible part of every receiver (`RenderScene.add_receiver`).
- The shadow test is ``map < -depth + 0.05`` in render units, and the near plane n subtracts about
  n from that margin (the test compares the clip z of the map with a mix of clip z and w). With
  mm as render units and n of a few mm, everything is in shadow; with a tiny n the margin is
  0.05 mm, too small for the texel size of this narrow field of view (shadow acne). The scene
  is therefore rendered in units of `unit_mm` mm (fixed when the bodies are built) and the near
  plane of each render is set so the margin equals `shadow_bias_texels` shadow-map texels. The
  depth buffer holds clip z, linear in distance, so a tiny near plane costs no precision.
- The shadow map is a perspective view from that light, so shadows fan out from one point. The
  light is put on the line through `light_anchor_w` (the tool tip) along the light direction,
  which makes the anchor's shadow exactly the directional shadow the ground truth computes.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Sequence

import cv2
import numpy as np


def _import_pybullet_quietly():
    """pybullet prints a build banner from C at import; keep the terminal (and JSON output) clean."""
    import ctypes
    import os
    import sys
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    devnull = os.open(os.devnull, os.O_WRONLY)
    for fd in saved:
        os.dup2(devnull, fd)
    try:
        import pybullet
        ctypes.CDLL(None).fflush(None)
    finally:
        for fd, keep in saved.items():
            os.dup2(keep, fd)
            os.close(keep)
        os.close(devnull)
    return pybullet


pb = _import_pybullet_quietly()

from ..models.camera import PinholeCamera

_TINY_SHADOW_MARGIN = 0.05      # TinyRenderer's hard-coded shadow test margin (render units)
_MAX_SHADOW_MARGIN_USE = 0.9    # never ask the near-plane trick for more than 90 % of it
_LIGHT_MAP_MARGIN_PX = 3.0      # shadow-map border kept free of needed points (px)

# OpenGL eye coordinates look along -z with y up; the pinhole camera looks along +z with y down.
_FLIP = np.diag([1.0, -1.0, -1.0])


# -- meshes ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Mesh:
    """Triangle mesh in a body frame (mm): vertices (N, 3), unit normals (N, 3), indices (3T,).

    Triangles wind counter-clockwise seen from outside (TinyRenderer culls back faces).
    """

    vertices: np.ndarray
    normals: np.ndarray
    indices: np.ndarray

    @staticmethod
    def concat(meshes: Sequence["Mesh"]) -> "Mesh":
        offset, idx = 0, []
        for m in meshes:
            idx.append(m.indices + offset)
            offset += len(m.vertices)
        return Mesh(np.vstack([m.vertices for m in meshes]), np.vstack([m.normals for m in meshes]),
                    np.concatenate(idx))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return self.vertices.min(axis=0), self.vertices.max(axis=0)


def lathe(profile: Sequence[tuple[float, float, float, float]], segments: int = 48) -> Mesh:
    """Surface of revolution about the body z axis.

    `profile` is a polyline of (r, z, n_r, n_z) points in the (r, z) half-plane with the surface
    normal at each point; consecutive points are joined by a band. Walk it so the outside lies
    to the right (bottom to top on the outside, outside to the axis on a top face); repeat a
    point with another normal to make a crease. Bands of zero width (a point repeated) are skipped.
    """
    prof = np.asarray(profile, dtype=float)
    if prof.ndim != 2 or prof.shape[1] != 4 or len(prof) < 2:
        raise ValueError(f"profile: expected at least two (r, z, n_r, n_z) points, got shape {prof.shape}")
    if np.any(prof[:, 0] < 0):
        raise ValueError("profile: radii must be >= 0")
    phi = 2.0 * np.pi * np.arange(segments) / segments
    c, s = np.cos(phi), np.sin(phi)
    verts, norms, idx = [], [], []
    base = 0
    for a, b in zip(prof[:-1], prof[1:]):
        if np.hypot(b[0] - a[0], b[1] - a[1]) < 1e-12:
            continue
        for r, z, nr, nz in (a, b):
            n = np.hypot(nr, nz)
            nr, nz = nr / n, nz / n
            verts.append(np.column_stack([r * c, r * s, np.full(segments, z)]))
            norms.append(np.column_stack([nr * c, nr * s, np.full(segments, nz)]))
        for j in range(segments):
            k = (j + 1) % segments
            a0, a1, b0, b1 = base + j, base + k, base + segments + j, base + segments + k
            if a[0] > 1e-12:
                idx.append((a0, a1, b1))
            if b[0] > 1e-12:
                idx.append((a0, b1, b0))
        base += 2 * segments
    return Mesh(np.vstack(verts), np.vstack(norms), np.asarray(idx, dtype=np.int64).ravel())


def sphere_mesh(radius: float, segments: int = 64, rings: int = 32) -> Mesh:
    """UV sphere centred on the body origin (fine enough for sub-pixel centroid tests)."""
    t = np.linspace(-0.5 * np.pi, 0.5 * np.pi, rings + 1)
    return lathe([(radius * np.cos(a), radius * np.sin(a), np.cos(a), np.sin(a)) for a in t], segments)


def rounded_cone_mesh(base_radius: float, height: float, tip_rounding: float, segments: int = 48,
                      cap_rings: int = 8) -> tuple[Mesh, dict]:
    """Upright cone, base on z = 0, whose tip is a sphere cap tangent to the flanks.

    The sphere is sized so the geometric vertex (0, 0, height) lies `tip_rounding` above the
    rounded apex: with half angle a (tan a = base_radius / height) a sphere of radius r touches the
    flanks with its centre r / sin a below the vertex, and its top lies r / sin a - r below it, so
    r = tip_rounding · sin a / (1 - sin a). Returns the mesh and those numbers.
    """
    if not (base_radius > 0 and height > 0 and 0 <= tip_rounding < height):
        raise ValueError("rounded cone: need base_radius > 0, height > 0 and 0 <= tip_rounding < height")
    a = np.arctan2(base_radius, height)
    sa, ca = np.sin(a), np.cos(a)
    r = tip_rounding * sa / (1.0 - sa)
    centre_z = height - r / sa
    slant = r / np.tan(a)                       # vertex -> tangent circle along a flank
    tangent_r, tangent_z = slant * sa, height - slant * ca
    profile = [(0.0, 0.0, 0.0, -1.0), (base_radius, 0.0, 0.0, -1.0),           # bottom disc
               (base_radius, 0.0, ca, sa), (tangent_r, tangent_z, ca, sa)]      # flank
    if r > 0:
        for psi in np.linspace(0.5 * np.pi - a, 0.0, cap_rings + 1)[1:]:       # cap, polar angle
            profile.append((r * np.sin(psi), centre_z + r * np.cos(psi), np.sin(psi), np.cos(psi)))
    else:
        profile.append((0.0, height, ca, sa))
    info = {"half_angle_deg": float(np.degrees(a)), "tip_sphere_radius_mm": float(r),
            "tip_sphere_centre_z_mm": float(centre_z), "rounded_apex_z_mm": float(centre_z + r),
            "tangent_circle": {"radius_mm": float(tangent_r), "z_mm": float(tangent_z)}}
    return lathe(profile, segments), info


def forceps_mesh(shaft_radius: float, shaft_length: float, taper_length: float, segments: int = 32) -> Mesh:
    """Closed micro-forceps along +z from its sharp tip at the body origin: cone, then the shaft."""
    if not (shaft_radius > 0 and shaft_length > 0 and taper_length > 0):
        raise ValueError("forceps: radius, shaft length and taper length must be > 0")
    b = np.arctan2(shaft_radius, taper_length)
    top = taper_length + shaft_length
    return lathe([(0.0, 0.0, np.cos(b), -np.sin(b)), (shaft_radius, taper_length, np.cos(b), -np.sin(b)),
                  (shaft_radius, taper_length, 1.0, 0.0), (shaft_radius, top, 1.0, 0.0),
                  (shaft_radius, top, 0.0, 1.0), (0.0, top, 0.0, 1.0)], segments)


def tray_mesh(half_x: float, half_y: float, thickness: float) -> Mesh:
    """Box without its bottom face, top face on z = 0 (a tray: the bottom is never seen, and
    leaving it out saves TinyRenderer two full-frame triangles in the shadow pass)."""
    hx, hy, z0 = float(half_x), float(half_y), -float(thickness)
    quads = [([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]], [0, 0, 1]),
             ([[-hx, -hy, z0], [hx, -hy, z0], [hx, -hy, 0], [-hx, -hy, 0]], [0, -1, 0]),
             ([[hx, hy, z0], [-hx, hy, z0], [-hx, hy, 0], [hx, hy, 0]], [0, 1, 0]),
             ([[hx, -hy, z0], [hx, hy, z0], [hx, hy, 0], [hx, -hy, 0]], [1, 0, 0]),
             ([[-hx, hy, z0], [-hx, -hy, z0], [-hx, -hy, 0], [-hx, hy, 0]], [-1, 0, 0])]
    verts = np.array([c for q, _ in quads for c in q], dtype=float)
    norms = np.repeat(np.array([n for _, n in quads], dtype=float), 4, axis=0)
    idx = np.concatenate([np.array([0, 1, 2, 0, 2, 3]) + 4 * i for i in range(len(quads))])
    return Mesh(verts, norms, idx)


def box_corners(half_extents) -> np.ndarray:
    h = np.asarray(half_extents, dtype=float)
    return np.array([[sx * h[0], sy * h[1], sz * h[2]] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])


def _quaternion(R: np.ndarray) -> list[float]:
    """(x, y, z, w) quaternion of a rotation matrix."""
    R = np.asarray(R, dtype=float)
    w = np.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2.0
    x = np.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2.0
    y = np.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2.0
    z = np.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2.0
    x = np.copysign(x, R[2, 1] - R[1, 2])
    y = np.copysign(y, R[0, 2] - R[2, 0])
    z = np.copysign(z, R[1, 0] - R[0, 1])
    q = np.array([x, y, z, w])
    return (q / np.linalg.norm(q)).tolist()


# -- light ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Light:
    """Directional light. `direction_w` points from the light down to the scene (unit, z < 0).

    TinyRenderer shades ambient·c + shadow·(diffuse·max(n·l, 0) + specular·…)·c, with shadow = 0.8
    in shadow: a shadow removes at most a fifth of the direct light, so keep ambient low.
    """

    direction_w: np.ndarray
    ambient: float = 0.35
    diffuse: float = 0.75
    specular: float = 0.0

    @classmethod
    def from_angles(cls, tilt_deg: float, azimuth_deg: float, **kw) -> "Light":
        """Light `tilt_deg` from the vertical, standing at compass angle `azimuth_deg` (from +x towards +y)."""
        t, a = np.deg2rad(tilt_deg), np.deg2rad(azimuth_deg)
        to_light = np.array([np.sin(t) * np.cos(a), np.sin(t) * np.sin(a), np.cos(t)])
        return cls(direction_w=-to_light, **kw)

    def __post_init__(self):
        d = np.asarray(self.direction_w, dtype=float)
        if d.shape != (3,) or not np.all(np.isfinite(d)) or not d[2] < -1e-6:
            raise ValueError(f"light direction: expected a finite 3-vector pointing down, got {self.direction_w!r}")
        object.__setattr__(self, "direction_w", d / np.linalg.norm(d))

    @property
    def tilt_deg(self) -> float:
        return float(np.degrees(np.arccos(-self.direction_w[2])))


# -- the scene -----------------------------------------------------------------------------------------
@dataclass
class _Body:
    uid: int
    local_corners: np.ndarray          # (8, 3) body-frame bounding box (mm)
    position: np.ndarray
    rotation: np.ndarray
    caster: bool
    # URDF bodies only: per link index, (8, 3) link-frame bounding box (mm) of its visuals; which
    # links cast shadows; joint and link indices by name; link frames relative to the base (cache).
    link_corners: dict[int, np.ndarray] | None = None
    caster_links: frozenset[int] | None = None
    joints: dict[str, int] | None = None
    links: dict[str, int] | None = None
    link_frames: dict[int, tuple[np.ndarray, np.ndarray]] | None = None


@dataclass
class IdealRender:
    """One pybullet render before post-processing, and how it was lit (for diagnostics)."""

    rgb: np.ndarray                    # (H, W, 3) uint8
    light_distance_mm: float
    shadow_bias_mm: float
    shadow_texel_mm: float
    seconds: float
    segmentation: np.ndarray | None = None   # (H, W) int: pybullet body uid + ((link + 1) << 24), -1 = none


class RenderScene:
    """A pybullet DIRECT client holding kinematic visual bodies (mm) lit by one directional light.

    `unit_mm` is the size of one pybullet unit in mm; it bounds the shadow bias that can be set
    (5 % of a unit) and is fixed once bodies exist. `shadow_bias_texels` is the shadow test's
    margin in shadow-map texels (at the light's target distance).
    """

    def __init__(self, light: Light, background_rgb=(225, 228, 232), shadows: bool = True, unit_mm: float = 1.0,
                 shadow_bias_texels: float = 1.0, min_light_distance_mm: float = 100.0):
        if not unit_mm > 0:
            raise ValueError(f"unit_mm: must be > 0, got {unit_mm!r}")
        self.light = light
        self.background_rgb = np.clip(np.asarray(background_rgb, dtype=float), 0, 255)
        self.shadows = bool(shadows)
        self.unit_mm = float(unit_mm)
        self.shadow_bias_texels = float(shadow_bias_texels)
        self.min_light_distance_mm = float(min_light_distance_mm)
        self._cid = pb.connect(pb.DIRECT)
        if self._cid < 0:  # pragma: no cover - DIRECT never fails in practice
            raise RuntimeError("pybullet: could not open a DIRECT client")
        self._bodies: dict[str, _Body] = {}
        self._receivers: list[np.ndarray] = []
        self._placed_origin: np.ndarray | None = None
        self.last_render: IdealRender | None = None

    # -- building ------------------------------------------------------------------------------
    def _add(self, name: str, visual: int, corners: np.ndarray, position, rotation, caster: bool) -> None:
        if name in self._bodies:
            raise ValueError(f"body {name!r} already in the scene")
        if visual < 0:
            raise RuntimeError(f"pybullet refused the visual shape of {name!r}")
        uid = pb.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=visual,
                                 physicsClientId=self._cid)
        self._bodies[name] = _Body(uid, corners, np.zeros(3), np.eye(3), caster)
        self.set_pose(name, position, rotation)

    @staticmethod
    def _rgba(rgb) -> list[float]:
        c = np.asarray(rgb, dtype=float)
        if c.shape != (3,) or np.any(c < 0) or np.any(c > 255):
            raise ValueError(f"rgb: expected three values in 0..255, got {rgb!r}")
        return [*(c / 255.0).tolist(), 1.0]

    def add_box(self, name: str, half_extents_mm, rgb, position_mm=(0, 0, 0), rotation=None, caster=True) -> None:
        h = np.asarray(half_extents_mm, dtype=float)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=(h / self.unit_mm).tolist(), rgbaColor=self._rgba(rgb),
                                   physicsClientId=self._cid)
        self._add(name, vis, box_corners(h), position_mm, rotation, caster)

    def add_mesh(self, name: str, mesh: Mesh, rgb, position_mm=(0, 0, 0), rotation=None, caster=True) -> None:
        vis = pb.createVisualShape(pb.GEOM_MESH, vertices=(mesh.vertices / self.unit_mm).tolist(),
                                   indices=mesh.indices.astype(int).tolist(), normals=mesh.normals.tolist(),
                                   rgbaColor=self._rgba(rgb), physicsClientId=self._cid)
        lo, hi = mesh.bounds()
        corners = np.array([[(hi if (i >> k) & 1 else lo)[k] for k in range(3)] for i in range(8)])
        self._add(name, vis, corners, position_mm, rotation, caster)

    def add_receiver(self, corners_w) -> None:
        """A planar quad (4 corners, mm) that shows shadows; its visible part gets shadow-map coverage."""
        q = np.asarray(corners_w, dtype=float)
        if q.shape != (4, 3) or not np.all(np.isfinite(q)):
            raise ValueError(f"receiver: expected 4 corners (4, 3), got shape {q.shape}")
        self._receivers.append(q)

    def set_pose(self, name: str, position_mm, rotation=None) -> None:
        """Place a body (kinematically): body origin at position_mm, orientation R (body -> world)."""
        b = self._bodies[name]
        b.position = np.asarray(position_mm, dtype=float).copy()
        b.rotation = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float).copy()
        self._placed_origin = None  # re-place on the next render

    def corners_w(self, name: str, casters_only: bool = False) -> np.ndarray:
        """World corners (mm) of a body's bounding box; of each link's box for a URDF body
        (`casters_only`: only the links that cast shadows)."""
        b = self._bodies[name]
        if b.link_corners is None:
            return b.local_corners @ b.rotation.T + b.position
        frames = self._link_frames(b)
        pts = [c @ frames[i][0].T + frames[i][1] for i, c in b.link_corners.items()
               if not casters_only or b.caster_links is None or i in b.caster_links]
        if not pts:
            return np.zeros((0, 3))
        return np.vstack(pts) @ b.rotation.T + b.position

    # -- URDF bodies ---------------------------------------------------------------------------
    def add_urdf(self, name: str, urdf_path, position_mm=(0, 0, 0), rotation=None, urdf_unit_mm: float = 1000.0,
                 caster=True, caster_links=None) -> None:
        """Load a URDF (fixed base, kinematic: joints are set, never simulated) as body `name`.

        `urdf_unit_mm`: the file's length unit in mm (1000 for the usual metres). Shadow-map
        coverage uses the bounding boxes of the links' visuals; `caster_links` (link names)
        limits it to those links (the ones near the scene), `caster=False` to none.
        """
        if name in self._bodies:
            raise ValueError(f"body {name!r} already in the scene")
        uid = pb.loadURDF(str(urdf_path), basePosition=[0.0, 0.0, 0.0], useFixedBase=True,
                          globalScaling=float(urdf_unit_mm) / self.unit_mm, physicsClientId=self._cid)
        if uid < 0:  # pragma: no cover - loadURDF raises instead
            raise RuntimeError(f"pybullet could not load {urdf_path}")
        joints, links = {}, {}
        for j in range(pb.getNumJoints(uid, physicsClientId=self._cid)):
            info = pb.getJointInfo(uid, j, physicsClientId=self._cid)
            links[info[12].decode()] = j
            if info[2] != pb.JOINT_FIXED:
                joints[info[1].decode()] = j
        link_corners: dict[int, list[np.ndarray]] = {}
        for shape in pb.getVisualShapeData(uid, physicsClientId=self._cid):
            corners = self._visual_corners(shape)
            if corners is not None:
                link_corners.setdefault(int(shape[1]), []).append(corners)
        boxes = {}
        for i, cs in link_corners.items():
            c = np.vstack(cs)
            lo, hi = c.min(axis=0), c.max(axis=0)
            boxes[i] = np.array([[(hi if (k >> a) & 1 else lo)[a] for a in range(3)] for k in range(8)])
        if caster_links is None:
            casters = frozenset(boxes) if caster else frozenset()
        else:
            unknown = [n for n in caster_links if n not in links and n != "base"]
            if unknown:
                raise ValueError(f"caster_links: no links {unknown} in {urdf_path} (links: {', '.join(links)})")
            casters = frozenset(-1 if n == "base" else links[n] for n in caster_links) if caster else frozenset()
        body = _Body(uid, np.zeros((8, 3)), np.zeros(3), np.eye(3), bool(casters), link_corners=boxes,
                     caster_links=casters, joints=joints, links=links)
        self._bodies[name] = body
        self.set_pose(name, position_mm, rotation)

    def _visual_corners(self, shape) -> np.ndarray | None:
        """Link-frame box corners (mm) of one getVisualShapeData entry, None for unknown shapes."""
        geom, dims, mesh_file = shape[2], np.asarray(shape[3], dtype=float), shape[4]
        if geom == pb.GEOM_BOX:
            h = 0.5 * dims
        elif geom in (pb.GEOM_CYLINDER, pb.GEOM_CAPSULE):
            h = np.array([dims[1], dims[1], 0.5 * dims[0] + (dims[1] if geom == pb.GEOM_CAPSULE else 0.0)])
        elif geom == pb.GEOM_SPHERE:
            h = np.full(3, dims[0])
        elif geom == pb.GEOM_MESH and mesh_file:
            v = _obj_vertices(mesh_file.decode() if isinstance(mesh_file, bytes) else str(mesh_file))
            if v is None:
                return None
            v = v * dims  # mesh scale, already including the global scaling
            lo, hi = v.min(axis=0), v.max(axis=0)
            local = np.array([[(hi if (k >> a) & 1 else lo)[a] for a in range(3)] for k in range(8)])
            return self._visual_to_link(local, shape)
        else:
            return None
        return self._visual_to_link(box_corners(h), shape)

    def _visual_to_link(self, local: np.ndarray, shape) -> np.ndarray:
        R = np.asarray(pb.getMatrixFromQuaternion(shape[6]), dtype=float).reshape(3, 3)
        return (local @ R.T + np.asarray(shape[5], dtype=float)) * self.unit_mm

    def set_joints(self, name: str, positions: dict[str, float]) -> None:
        """Set joint angles (rad) of a URDF body by joint name."""
        b = self._bodies[name]
        if b.joints is None:
            raise ValueError(f"body {name!r} has no joints (not a URDF body)")
        for joint, value in positions.items():
            idx = b.joints.get(joint)
            if idx is None:
                raise ValueError(f"body {name!r}: no joint {joint!r} (joints: {', '.join(b.joints)})")
            pb.resetJointState(b.uid, idx, float(value), physicsClientId=self._cid)
        b.link_frames = None

    def link_frame_w(self, name: str, link: str) -> np.ndarray:
        """World 4x4 transform (mm) of a URDF body's link frame at the current joints."""
        b = self._bodies[name]
        if b.links is None or link not in b.links:
            raise ValueError(f"body {name!r}: no link {link!r}")
        i = b.links[link]
        R, p = self._link_frames(b, extra=(i,))[i]
        T = np.eye(4)
        T[:3, :3] = b.rotation @ R
        T[:3, 3] = b.rotation @ p + b.position
        return T

    def _link_frames(self, b: _Body, extra=()) -> dict[int, tuple[np.ndarray, np.ndarray]]:
        """Link frames relative to the base (rotation, position mm), for the links with boxes."""
        want = set(b.link_corners or ()) | set(extra)
        if b.link_frames is not None and want <= set(b.link_frames):
            return b.link_frames
        pos_b, orn_b = pb.getBasePositionAndOrientation(b.uid, physicsClientId=self._cid)
        Rb = np.asarray(pb.getMatrixFromQuaternion(orn_b), dtype=float).reshape(3, 3)
        pb_ = np.asarray(pos_b, dtype=float)
        frames = {-1: (np.eye(3), np.zeros(3))}
        for i in want - {-1}:
            st = pb.getLinkState(b.uid, i, computeForwardKinematics=True, physicsClientId=self._cid)
            Rl = np.asarray(pb.getMatrixFromQuaternion(st[5]), dtype=float).reshape(3, 3)
            frames[i] = (Rb.T @ Rl, Rb.T @ (np.asarray(st[4], dtype=float) - pb_) * self.unit_mm)
        b.link_frames = frames
        return frames

    def mask(self, segmentation: np.ndarray, name: str, links=None) -> np.ndarray:
        """Pixels of body `name` (optionally only the named URDF links) in a render's segmentation."""
        b = self._bodies[name]
        seg = np.asarray(segmentation)
        hit = (seg >= 0) & ((seg & 0xFFFFFF) == b.uid)
        if links is None:
            return hit
        idx = [-1 if n == "base" else (b.links or {}).get(n) for n in links]
        if any(i is None for i in idx):
            raise ValueError(f"body {name!r}: unknown links in {list(links)}")
        return hit & np.isin((seg >> 24) - 1, idx)

    @property
    def body_names(self) -> tuple[str, ...]:
        return tuple(self._bodies)

    def _seg_flags(self) -> dict:
        """Segmentation with link indices once a URDF body is in the scene (pixels per link)."""
        if any(b.links is not None for b in self._bodies.values()):
            return {"flags": pb.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX}
        return {}

    def _place(self, origin_w: np.ndarray) -> None:
        if self._placed_origin is not None and np.array_equal(origin_w, self._placed_origin):
            return
        for b in self._bodies.values():
            pb.resetBasePositionAndOrientation(b.uid, ((b.position - origin_w) / self.unit_mm).tolist(),
                                               _quaternion(b.rotation), physicsClientId=self._cid)
        self._placed_origin = origin_w.copy()

    # -- rendering -----------------------------------------------------------------------------
    def _needed_points(self, K: np.ndarray, R: np.ndarray, t: np.ndarray, size: tuple[int, int]) -> np.ndarray:
        """Casters' box corners and samples of the receivers' visible parts (mm)."""
        pts = [self.corners_w(n, casters_only=True) for n, b in self._bodies.items() if b.caster]
        W, H = size
        for quad in self._receivers:
            a, b, c = quad[1] - quad[0], quad[3] - quad[0], quad[2] - quad[0]
            s = np.linspace(0.0, 1.0, 33)
            S, T = np.meshgrid(s, s)
            grid = quad[0] + S.reshape(-1, 1) * a + T.reshape(-1, 1) * b \
                + (S * T).reshape(-1, 1) * (c - a - b)
            Xc = grid @ R.T + t
            z = Xc[:, 2]
            with np.errstate(divide="ignore", invalid="ignore"):
                u = K[0, 0] * Xc[:, 0] / z + K[0, 2]
                v = K[1, 1] * Xc[:, 1] / z + K[1, 2]
            inside = (z > 0) & (u >= -2) & (u <= W + 1) & (v >= -2) & (v <= H + 1)
            pts.append(grid[inside])
            # Where the image border meets the receiver plane (the grid is coarse there).
            n = np.cross(a, b)
            rows = [np.column_stack([np.linspace(0, W - 1, 33), np.full(33, y)]) for y in (0, H - 1)]
            cols = [np.column_stack([np.full(25, x), np.linspace(0, H - 1, 25)]) for x in (0, W - 1)]
            border = np.concatenate(rows + cols)
            rays_c = np.column_stack([(border[:, 0] - K[0, 2]) / K[0, 0], (border[:, 1] - K[1, 2]) / K[1, 1],
                                      np.ones(len(border))])
            rays_w = rays_c @ R          # R.T @ ray for each row
            centre = -R.T @ t
            denom = rays_w @ n
            with np.errstate(divide="ignore", invalid="ignore"):
                lam = ((quad[0] - centre) @ n) / denom
            hit = centre + lam[:, None] * rays_w
            ok = np.isfinite(lam) & (lam > 0)
            if np.any(ok):
                # keep hits inside the quad (convex): same side of all four edges
                h = hit[ok]
                inside_q = np.ones(len(h), dtype=bool)
                for i in range(4):
                    e0, e1 = quad[i], quad[(i + 1) % 4]
                    inside_q &= (np.cross(e1 - e0, h - e0) @ n) >= -1e-9
                pts.append(h[inside_q])
        return np.vstack([p for p in pts if len(p)]) if pts else np.zeros((0, 3))

    @staticmethod
    def _projection(fx, fy, cx, cy, W, H, near, far) -> np.ndarray:
        P = np.zeros((4, 4))
        P[0, 0] = 2.0 * fx / W
        P[0, 2] = 1.0 - 2.0 * cx / W
        P[1, 1] = 2.0 * fy / H
        P[1, 2] = 2.0 * (cy + 1.0) / H - 1.0
        P[2, 2] = -(far + near) / (far - near)
        P[2, 3] = -2.0 * far * near / (far - near)
        P[3, 2] = -1.0
        return P

    def _light_frame(self) -> np.ndarray:
        """Rows: the light view's right, up and backward (towards the light) axes, as TinyRenderer's lookat."""
        to_light = -self.light.direction_w
        f = -to_light
        s = np.cross(f, [0.0, 0.0, 1.0])
        s /= np.linalg.norm(s)
        u = np.cross(s, f)
        return np.vstack([s, u, to_light])

    def render_ideal(self, fx: float, fy: float, cx: float, cy: float, width: int, height: int, R_cw, t_cw,
                     light_anchor_w=None) -> IdealRender:
        """Render (H, W, 3) uint8 of an ideal pinhole camera (no distortion), pixel centres at integers.

        `light_anchor_w` (mm): a point whose shadow must fall exactly along the light direction
        (the tool tip); default: the middle of the region the shadow map covers.
        """
        t0 = time.perf_counter()
        R = np.asarray(R_cw, dtype=float)
        t = np.asarray(t_cw, dtype=float)
        W, H = int(width), int(height)
        K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1.0]])
        need = self._needed_points(K, R, t, (W, H))
        if not len(need):  # nothing casts or receives shadows: aim the light 100 mm in front of the camera
            need = (-R.T @ t + 100.0 * R[2])[None, :]
        L = self.light.direction_w
        to_light = -L
        lo, hi = need.min(axis=0), need.max(axis=0)
        mid = 0.5 * (lo + hi)
        if light_anchor_w is None:
            origin = mid
        else:
            a = np.asarray(light_anchor_w, dtype=float)
            origin = a + ((mid - a) @ to_light) * to_light   # on the anchor's light line, nearest the middle
        # Light distance covering every needed point (same projection as the camera).
        Fr = self._light_frame()
        rel = (need - origin) @ Fr.T        # (s, u, towards light)
        P0 = self._projection(fx, fy, cx, cy, W, H, 1.0, 2.0)
        mx, my = 2.0 * _LIGHT_MAP_MARGIN_PX / W, 2.0 * _LIGHT_MAP_MARGIN_PX / H
        # window x ∝ P00·a/(d - e) - P02 must stay in [-1 + m, 1 - m]
        req = [self.min_light_distance_mm]
        for col, Pk, Pc, m in ((0, P0[0, 0], P0[0, 2], mx), (1, P0[1, 1], P0[1, 2], my)):
            a = rel[:, col]
            pos, neg = a > 0, a < 0
            req.append(np.max(rel[pos, 2] + Pk * a[pos] / (1.0 - m + Pc), initial=0.0))
            req.append(np.max(rel[neg, 2] + Pk * (-a[neg]) / (1.0 - m - Pc), initial=0.0))
        d_light = float(max(req)) * 1.02
        # Far plane: beyond everything from the camera and from the light.
        body_pts = np.vstack([self.corners_w(n) for n in self._bodies] + [need])
        cam_depth = (body_pts @ R.T + t)[:, 2].max()
        light_depth = d_light - rel[:, 2].min()
        far_mm = 3.0 * max(cam_depth, light_depth, 1.0)
        texel = d_light / fx
        bias_mm = self.shadow_bias_texels * texel
        u = self.unit_mm
        bias = min(bias_mm / u, _MAX_SHADOW_MARGIN_USE * _TINY_SHADOW_MARGIN)
        d_r, f_r = d_light / u, far_mm / u
        # margin = 0.05 - n (f - d) / (f - n)  ->  solve for the near plane n (render units)
        k = _TINY_SHADOW_MARGIN - bias
        near_r = k * f_r / (f_r - d_r + k)
        P = self._projection(fx, fy, cx, cy, W, H, near_r, f_r)
        Vm = np.eye(4)
        Vm[:3, :3] = _FLIP @ R
        Vm[:3, 3] = _FLIP @ ((R @ origin + t) / u)
        self._place(origin)
        out = pb.getCameraImage(W, H, viewMatrix=Vm.T.ravel().tolist(), projectionMatrix=P.T.ravel().tolist(),
                                shadow=int(self.shadows), lightDirection=to_light.tolist(),
                                lightDistance=d_r, lightColor=[1.0, 1.0, 1.0],
                                lightAmbientCoeff=self.light.ambient, lightDiffuseCoeff=self.light.diffuse,
                                lightSpecularCoeff=self.light.specular, renderer=pb.ER_TINY_RENDERER,
                                physicsClientId=self._cid, **self._seg_flags())
        rgb = np.asarray(out[2], dtype=np.uint8).reshape(H, W, 4)[..., :3].copy()
        seg = np.asarray(out[4]).reshape(H, W)
        rgb[seg < 0] = np.round(self.background_rgb).astype(np.uint8)
        self.last_render = IdealRender(rgb, d_light, bias * u, texel, time.perf_counter() - t0, seg)
        return self.last_render

    def close(self) -> None:
        if getattr(self, "_cid", -1) >= 0:
            try:
                pb.disconnect(physicsClientId=self._cid)
            except Exception:  # pragma: no cover - already gone at interpreter exit
                pass
            self._cid = -1

    def __del__(self):
        self.close()


# -- the camera: rendering + post-processing + ground truth ---------------------------------------------
def undistort_normalised(xd: np.ndarray, yd: np.ndarray, k1: float, k2: float, iterations: int = 30):
    """Invert x_d = x·(1 + k1 r² + k2 r⁴) (Newton on the radius); ValueError where it is not invertible."""
    rd = np.hypot(xd, yd)
    r = rd.copy()
    for _ in range(iterations):
        r2 = r * r
        g = r * (1.0 + k1 * r2 + k2 * r2 * r2) - rd
        dg = 1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2
        r = r - g / np.where(dg > 1e-6, dg, np.nan)
    r2 = r * r
    err = np.abs(r * (1.0 + k1 * r2 + k2 * r2 * r2) - rd)
    slope = 1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2
    if not np.all(np.isfinite(err)) or np.max(err) > 1e-10 or np.any(slope <= 0) or np.any(r < 0):
        raise ValueError(f"lens distortion k1={k1}, k2={k2} cannot be inverted over the image "
                         "(too strong for this field of view)")
    scale = np.divide(r, rd, out=np.ones_like(rd), where=rd > 0)
    return xd * scale, yd * scale


class RenderCamera:
    """What a `PinholeCamera` sees in a `RenderScene`, as a real camera would deliver it.

    Pipeline per frame: TinyRenderer (at `supersample`× resolution, padded so lens distortion has
    pixels to pull in) → radial distortion k1, k2 of the pinhole camera by cv2.remap → box
    down-sampling → Gaussian blur (`blur_sigma` px) → Gaussian sensor noise (`noise_std` in 0–255
    levels, seeded) → uint8. Ground truth comes from the same `PinholeCamera`
    (`project`), so a `perturb` moves rendering and projection together.
    """

    def __init__(self, camera: PinholeCamera, blur_sigma: float = 0.0, noise_std: float = 0.0, seed=None,
                 supersample: int = 1):
        if not isinstance(camera, PinholeCamera):
            raise ValueError(f"camera: expected a PinholeCamera, got {type(camera).__name__}")
        for name, val in (("blur_sigma", blur_sigma), ("noise_std", noise_std)):
            if not np.isfinite(val) or val < 0:
                raise ValueError(f"{name}: must be finite and >= 0, got {val!r}")
        if int(supersample) != supersample or supersample < 1:
            raise ValueError(f"supersample: expected an integer >= 1, got {supersample!r}")
        self.camera = camera
        self.blur_sigma = float(blur_sigma)
        self.noise_std = float(noise_std)
        self.supersample = int(supersample)
        self._rng = np.random.default_rng(seed)
        self._maps_key = None
        self._maps = None
        self.last_render: IdealRender | None = None

    @property
    def name(self) -> str:
        return self.camera.name

    # -- ground truth ----------------------------------------------------------------------------
    def project(self, points_w):
        """Ideal pixels (distortion, no noise) and visibility, as `PinholeCamera.project_ideal`."""
        return self.camera.project_ideal(points_w)

    def perturb(self, rotation_deg: float, axis_cam=(0.0, 1.0, 0.0), translation_w=(0.0, 0.0, 0.0)) -> None:
        """Bump the camera (see `PinholeCamera.perturb`); the next render follows."""
        self.camera.perturb(rotation_deg, axis_cam, translation_w)

    # -- geometry of the ideal render ------------------------------------------------------------
    def _render_layout(self):
        """(render size, fx, fy, cx, cy of the ideal render, remap maps or None), cached per intrinsics."""
        c, S = self.camera, self.supersample
        key = (c.width, c.height, c.fx, c.fy, c.cx, c.cy, c.k1, c.k2, S)
        if key == self._maps_key:
            return self._maps
        W, H = S * c.width, S * c.height
        fx, fy = S * c.fx, S * c.fy
        cx0, cy0 = S * c.cx + 0.5 * (S - 1), S * c.cy + 0.5 * (S - 1)
        if c.k1 == 0.0 and c.k2 == 0.0:
            layout = ((W, H), fx, fy, cx0, cy0, None)
        else:
            # internal pixel i is at output coordinate (i - (S-1)/2) / S
            ii, jj = np.meshgrid(np.arange(W, dtype=float), np.arange(H, dtype=float))
            u = (ii - 0.5 * (S - 1)) / S
            v = (jj - 0.5 * (S - 1)) / S
            x, y = undistort_normalised((u - c.cx) / c.fx, (v - c.cy) / c.fy, c.k1, c.k2)
            mx, my = fx * x + cx0, fy * y + cy0
            pad_l = int(max(0, np.ceil(-mx.min() + 1)))
            pad_t = int(max(0, np.ceil(-my.min() + 1)))
            pad_r = int(max(0, np.ceil(mx.max() - (W - 1) + 1)))
            pad_b = int(max(0, np.ceil(my.max() - (H - 1) + 1)))
            maps = ((mx + pad_l).astype(np.float32), (my + pad_t).astype(np.float32))
            layout = ((W + pad_l + pad_r, H + pad_t + pad_b), fx, fy, cx0 + pad_l, cy0 + pad_t, maps)
        self._maps_key, self._maps = key, layout
        return layout

    def render(self, scene: RenderScene, light_anchor_w=None) -> np.ndarray:
        """The camera's image: RGB uint8 of shape (height, width, 3)."""
        c = self.camera
        (Wr, Hr), fx, fy, cx, cy, _ = self._render_layout()
        ideal = scene.render_ideal(fx, fy, cx, cy, Wr, Hr, c.R_cw, c.t_cw, light_anchor_w)
        self.last_render = ideal
        return self.expose(ideal)

    def expose(self, ideal: IdealRender) -> np.ndarray:
        """One exposure of an ideal render: lens distortion, down-sampling, blur, sensor noise (a
        new noise draw each call)."""
        c, S = self.camera, self.supersample
        maps = self._render_layout()[-1]
        img = ideal.rgb
        if maps is None and S == 1 and self.blur_sigma == 0 and self.noise_std == 0:
            return img.copy()
        if maps is not None:
            img = cv2.remap(img, maps[0], maps[1], interpolation=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        img = img.astype(np.float32)
        if S > 1:
            img = img.reshape(c.height, S, c.width, S, 3).mean(axis=(1, 3))
        if self.blur_sigma > 0:
            img = cv2.GaussianBlur(img, (0, 0), sigmaX=self.blur_sigma, sigmaY=self.blur_sigma,
                                   borderType=cv2.BORDER_REPLICATE)
        if self.noise_std > 0:
            img = img + self._rng.normal(0.0, self.noise_std, size=img.shape).astype(np.float32)
        return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def _obj_vertices(path: str) -> np.ndarray | None:
    """Vertices (N, 3) of a Wavefront OBJ file (file units), None if unreadable."""
    try:
        with open(path) as fh:
            v = [list(map(float, ln.split()[1:4])) for ln in fh if ln.startswith("v ")]
    except (OSError, ValueError):
        return None
    return np.asarray(v, dtype=float) if v else None


def time_renders(render, frames: int = 10) -> float:
    """Mean wall time (s) of `render()` over `frames` calls after one warm-up call."""
    render()
    t0 = time.perf_counter()
    for _ in range(frames):
        render()
    return (time.perf_counter() - t0) / frames


__all__ = ["Mesh", "lathe", "sphere_mesh", "rounded_cone_mesh", "forceps_mesh", "tray_mesh", "Light", "RenderScene",
           "RenderCamera", "IdealRender", "undistort_normalised", "time_renders"]
