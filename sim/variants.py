"""Scene variants: seeded, plausible re-installations of the rendered dissector (EXP-1) and the
screwdriving cell (EXP-2), for measuring whether a task holds on a scene it was not tuned on.

A variant is the shipped scene file with its cameras, light and objects moved within `RANGES`
(every parameter is a change from the file's value: `d_…` is added, `…_scale` multiplies; the
screws' `tilt_deg` and `tilt_azimuth_deg` are absolute). Each draw is checked for solvability with
the world's own geometry and ground truth — the world is built from the drawn scene (which
already refuses goals out of view and starts it cannot place), then goals and tool poses are
tested for being hidden behind another body at the moment the task looks for them, and for reach
— and is accepted, or rejected with every reason found ("side: cone_vertex hidden by blade").
A rejected draw is not a failure of the task: nothing could solve it.

    v = dissector_variant(7)           # same seed -> identical scene data
    v.write("variant_7.yaml")          # a scene file: `--set rig.robot.params.scene=variant_7.yaml`
    for v in draw_variants("screwcell", n=5, seed=0): ...   # accepted and rejected draws, in order

Occluders are modelled as simple solids (cone, blade box, forceps taper and shaft; screw heads and
shanks as cylinders; the screwdriver's shaft and holder): the UR10's links above the flange are
not, as they stand behind the screws from cameras in front of the cell.
"""
from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
import yaml

from .worlds.rendered import in_view
from .worlds.scene_file import SCENES_DIR

Range = tuple[float, float]
SCENES = ("dissector", "screwcell")


def _camera_ranges(prefix: str) -> dict[str, Range]:
    return {f"{prefix}.d_azimuth_deg": (-25.0, 25.0), f"{prefix}.d_elevation_deg": (-10.0, 10.0),
            f"{prefix}.d_roll_deg": (-15.0, 15.0), f"{prefix}.distance_scale": (0.7, 1.3),
            f"{prefix}.fov_scale": (0.7, 1.3)}


_LIGHT_RANGES = {"light.d_azimuth_deg": (-30.0, 30.0), "light.d_tilt_deg": (-10.0, 10.0),
                 "light.intensity_scale": (0.7, 1.3)}

# The ranges (#15); a test or a study may pass narrower or forced ones (a parameter left
# out of the ranges is not varied).
DISSECTOR_RANGES: dict[str, Range] = {
    **_camera_ranges("cameras.overhead"), **_camera_ranges("cameras.side"), **_LIGHT_RANGES,
    "cone.dx_mm": (-1.5, 1.5), "cone.dy_mm": (-1.5, 1.5),
    "blade.dx_mm": (-1.5, 1.5), "blade.dy_mm": (-1.5, 1.5), "blade.d_yaw_deg": (-20.0, 20.0),
    "tray.dx_mm": (-1.5, 1.5), "tray.dy_mm": (-1.5, 1.5), "tray.dz_mm": (-1.5, 1.5),
    "stage.d_rx_deg": (-5.0, 5.0), "stage.d_ry_deg": (-5.0, 5.0), "stage.d_rz_deg": (-5.0, 5.0),
}

# The cell's scene file places its two cameras as a pair (a bisector direction, the angle between
# the optical axes, one distance and field of view): each camera's azimuth moves with the
# bisector's (±25°) and by half the angle's change (±10°) on top, elevation, distance and field of
# view move both cameras together, roll each on its own.
_SCREWS = ("screw1", "screw2", "screw3")
SCREWCELL_RANGES: dict[str, Range] = {
    "cameras.d_bisector_azimuth_deg": (-25.0, 25.0), "cameras.d_bisector_elevation_deg": (-10.0, 10.0),
    "cameras.d_angle_deg": (-20.0, 20.0), "cameras.distance_scale": (0.7, 1.3), "cameras.fov_scale": (0.7, 1.3),
    "cameras.overhead.d_roll_deg": (-15.0, 15.0), "cameras.side.d_roll_deg": (-15.0, 15.0), **_LIGHT_RANGES,
    **{k: v for s in _SCREWS for k, v in {f"{s}.dx_mm": (-20.0, 20.0), f"{s}.dy_mm": (-20.0, 20.0),
                                          f"{s}.tilt_deg": (0.0, 25.0), f"{s}.tilt_azimuth_deg": (0.0, 360.0)}.items()},
    **{f"{body}.d_{c}_levels": (-30.0, 30.0) for body in ("platform", "screw_head", "screw_shank") for c in "rgb"},
}
RANGES = {"dissector": DISSECTOR_RANGES, "screwcell": SCREWCELL_RANGES}


@dataclass
class Variant:
    """One drawn installation: `data` is a scene file's content (write it with `write`), `params`
    the drawn values (names as in RANGES), `problems` why it cannot be solved ([] = accepted)."""

    scene: str
    seed: int
    data: dict
    params: dict[str, float]
    problems: list[str] = field(default_factory=list)

    @property
    def accepted(self) -> bool:
        return not self.problems

    @property
    def reason(self) -> str:
        return "; ".join(self.problems)

    def to_yaml(self) -> str:
        head = (f"# {self.scene} scene variant, seed {self.seed} (uibvs_sim.variants): "
                + ("accepted" if self.accepted else f"REJECTED: {self.reason}") + "\n"
                + "".join(f"#   {k} = {v:g}\n" for k, v in self.params.items()))
        return head + yaml.safe_dump(self.data, sort_keys=False)

    def write(self, path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.to_yaml())
        return path


def _base_data(scene: str, base) -> dict:
    path = SCENES_DIR / f"{scene}.yaml" if base is None else Path(base)
    return yaml.safe_load(path.read_text())


def draw_params(ranges: dict[str, Range], seed: int, salt: int) -> dict[str, float]:
    """Uniform draws in key order, one per range whatever its width (forcing one range leaves the
    others' values unchanged), rounded to 4 decimals so the scene file stores them exactly."""
    rng = np.random.default_rng([int(seed), salt])
    out = {}
    for k, (lo, hi) in ranges.items():
        if lo > hi:
            raise ValueError(f"range {k}: low {lo} above high {hi}")
        out[k] = round(float(rng.uniform(lo, hi)), 4)
    return out


class _Unvaried(dict):
    """Drawn parameters; one the ranges left out is no change (0 added, scale 1)."""

    def __missing__(self, key):
        return 1.0 if key.endswith("_scale") else 0.0


def _rgb(base, d_levels) -> list[int]:
    return [int(np.clip(round(c + d), 0, 255)) for c, d in zip(base, d_levels)]


def _messages(exc: ValueError) -> list[str]:
    """A world builder's refusal as one problem per thing not in view, without the '<dict>: '
    source prefix (the variant is the source)."""
    msg = str(exc).removeprefix("<dict>: ")
    m = re.match(r"(layout not fully visible|at camera angle [^:]*): (.*)$", msg, flags=re.S)
    return m.group(2).split("; ") if m else [msg]


# -- occlusion geometry --------------------------------------------------------------------------------
Solid = Callable[[np.ndarray], np.ndarray]     # (N, 3) points -> (N,) inside


def _cylinder(a, b, radius: float) -> Solid:
    a, b = np.asarray(a, float), np.asarray(b, float)
    ab = b - a
    L2 = float(ab @ ab)

    def inside(X):
        t = (X - a) @ ab / L2
        d = np.linalg.norm(X - a - np.outer(t, ab), axis=1)
        return (t >= 0) & (t <= 1) & (d <= radius)
    return inside


def _hidden_by(cam, P, solids: dict[str, Solid], reach_mm: float, step_mm: float) -> str | None:
    """The first solid that the line of sight from P to the camera passes through (None: none)."""
    C = cam.center_w
    d = C - np.asarray(P, float)
    dist = float(np.linalg.norm(d))
    t = np.arange(step_mm, min(reach_mm, dist), step_mm)
    X = P + np.outer(t, d / dist)
    return next((name for name, inside in solids.items() if np.any(inside(X))), None)


# -- the dissector ---------------------------------------------------------------------------------------
def _apply_dissector(base: dict, p: dict[str, float]) -> dict:
    d, p = copy.deepcopy(base), _Unvaried(p)
    for name, c in d["cameras"].items():
        k = f"cameras.{name}."
        c["azimuth_deg"] = round(c["azimuth_deg"] + p[k + "d_azimuth_deg"], 4)
        c["below_horizontal_deg"] = round(c["below_horizontal_deg"] + p[k + "d_elevation_deg"], 4)
        c["roll_deg"] = round(c.get("roll_deg", 0.0) + p[k + "d_roll_deg"], 4)
        c["distance_mm"] = round(c["distance_mm"] * p[k + "distance_scale"], 4)
        c["field_of_view_mm"] = round(c["field_of_view_mm"] * p[k + "fov_scale"], 4)
    _apply_light(d["light"], p)
    cone, blade, tray, sr = d["cone"], d["blade"], d["tray"], d["start_region"]
    cone["base_centre_xy_mm"] = [round(v + p[f"cone.d{a}_mm"], 4) for v, a in zip(cone["base_centre_xy_mm"], "xy")]
    blade["centre_xy_mm"] = [round(v + p[f"blade.d{a}_mm"], 4) for v, a in zip(blade["centre_xy_mm"], "xy")]
    blade["yaw_deg"] = round(blade["yaw_deg"] + p["blade.d_yaw_deg"], 4)
    tray["centre_xy_mm"] = [round(v + p[f"tray.d{a}_mm"], 4) for v, a in zip(tray["centre_xy_mm"], "xy")]
    tray["top_z_mm"] = round(tray["top_z_mm"] + p["tray.dz_mm"], 4)
    # The operator puts the tool a few mm from the home cone: the start region follows the cone.
    shift = (p["cone.dx_mm"], p["cone.dy_mm"], p["tray.dz_mm"])
    sr["centre_mm"] = [round(v + s, 4) for v, s in zip(sr["centre_mm"], shift)]
    st = d["stage"]
    st["rotation_deg"] = [round(v + p[f"stage.d_r{a}_deg"], 4) for v, a in zip(st.get("rotation_deg", [0, 0, 0]), "xyz")]
    return d


def _apply_light(light: dict, p: dict[str, float]) -> None:
    light["azimuth_deg"] = round(light["azimuth_deg"] + p["light.d_azimuth_deg"], 4)
    light["tilt_deg"] = round(light["tilt_deg"] + p["light.d_tilt_deg"], 4)
    light["diffuse"] = round(light.get("diffuse", 0.75) * p["light.intensity_scale"], 4)


def _forceps(tip, f) -> Solid:
    """The closed forceps standing on its tip (taper, then the shaft), as the stage carries it."""
    tip = np.asarray(tip, float)

    def inside(X):
        z = X[:, 2] - tip[2]
        r = np.hypot(X[:, 0] - tip[0], X[:, 1] - tip[1])
        rad = np.clip(z / f.taper_length_mm, 0.0, 1.0) * f.shaft_radius_mm
        return (z >= 0) & (z <= f.taper_length_mm + f.shaft_length_mm) & (r <= rad + 0.02)
    return inside


def dissector_problems(world) -> list[str]:
    """What the default task (tasks/dissector_calibration.yaml) could not see or reach in this world,
    each goal checked with the tool where it is when the task looks for it: the cone's vertex and
    flanks with the tool at its start, the blade's top edge and ends with the tip on the cone
    vertex, the tip at the tray approach and its shadow on the tray (side view)."""
    s = world.spec
    tz = s.tray.top_z_mm
    base = np.array([*s.cone.base_centre_xy_mm, tz])
    h, r = s.cone.height_mm, s.cone.base_radius_mm

    def cone(X):
        z = X[:, 2] - tz
        return (z >= 0) & (z <= h) & (np.hypot(X[:, 0] - base[0], X[:, 1] - base[1]) <= r * (1 - z / h))

    b = s.blade
    yaw = np.deg2rad(b.yaw_deg)
    bx, by = np.array([np.cos(yaw), np.sin(yaw), 0.0]), np.array([-np.sin(yaw), np.cos(yaw), 0.0])
    bc = np.array([*b.centre_xy_mm, tz + 0.5 * b.height_mm])
    half = np.array([0.5 * b.width_mm, 0.5 * b.thickness_mm, 0.5 * b.height_mm])

    def blade(X):
        d = X - bc
        return (np.abs(d @ bx) <= half[0]) & (np.abs(d @ by) <= half[1]) & (np.abs(d[:, 2]) <= half[2])

    start, vertex, approach = world.robot.tip_world(), world.points["cone_vertex"], world.approach_world()
    problems = []

    def hidden(cam, P, solids):
        return _hidden_by(cam, P, solids, reach_mm=60.0, step_mm=0.02)

    ang = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    rim = base + r * np.column_stack([np.cos(ang), np.sin(ang), 0 * ang])
    ring_ang = ang[::60]
    for name, cam in world.cameras.items():
        # home: the vertex and >= 3 of 4 points along each silhouette flank (the detector fits them)
        occl = {"blade": blade, "forceps at its start": _forceps(start, s.forceps)}
        pv, _ = cam.project_ideal(vertex[None])
        pr, _ = cam.project_ideal(rim)
        rel = np.arctan2(*(pr - pv[0]).T[::-1]) - np.arctan2(*(pr.mean(0) - pv[0])[::-1])
        rel = np.angle(np.exp(1j * rel))
        why = hidden(cam, vertex, occl)
        for k in (np.argmin(rel), np.argmax(rel)):
            flank = [vertex + f * (rim[k] - vertex) + 0.02 * (rim[k] - base) for f in (0.3, 0.5, 0.7, 0.85)]
            whys = [hidden(cam, q, occl) for q in flank]
            if sum(w is None for w in whys) < 3:
                why = why or next(w for w in whys if w)
        if why:
            problems.append(f"{name}: cone_vertex hidden by {why}")
        # blade: top-face middle and corners, both ends of the face this camera sees
        occl = {"cone": cone, "forceps on the cone vertex": _forceps(vertex, s.forceps)}
        top = bc + [0, 0, half[2] + 0.01]
        pts = [top] + [top + sx * b.width_mm * bx + sy * b.thickness_mm * by for sx in (-.5, .5) for sy in (-.5, .5)]
        face = by if (cam.center_w - bc) @ by >= 0 else -by
        pts += [bc + sx * b.width_mm * bx + (half[1] + 0.01) * face + [0, 0, (fz - 0.5) * b.height_mm]
                for sx in (-0.5, 0.5) for fz in (0.25, 0.5, 0.75)]
        why = next((w for w in (hidden(cam, q, occl) for q in pts) if w), None)
        if why:
            problems.append(f"{name}: blade_centre hidden by {why}")
        # the tool's taper at its start and at the tray approach
        for where, tip in (("at its start", start), ("at the tray approach", approach)):
            why = next((w for w in (hidden(cam, tip + [0, 0, z], {"cone": cone, "blade": blade})
                                    for z in (0.0, 0.7, 1.5, 2.3)) if w), None)
            if why:
                problems.append(f"{name}: tool_tip {where} hidden by {why}")
    # tray: the taper's shadow falls on the tray and the side camera sees it, from the approach height
    # and half way down
    shadow_cams = {n: c for n, c in world.cameras.items() if n == "side"} or world.cameras
    L = world.light_dir

    def shadow_problem(tip) -> str | None:
        occl = {"cone": cone, "blade": blade, "forceps": _forceps(tip, s.forceps)}
        for z in (0.0, 0.5, 1.0, 2.0):
            P = tip + [0, 0, z]
            S = P + ((tz - P[2]) / L[2]) * L
            path = S + np.outer(np.linspace(0.01, 1.0, 300), P - S)
            for on, inside in (("cone", cone), ("blade", blade)):
                if np.any(inside(path)):
                    return f"tool_shadow at the tray approach falls on the {on}"
            for n, c in shadow_cams.items():
                if (w := hidden(c, S + [0, 0, 0.005], occl)):
                    return f"{n}: tool_shadow at the tray approach hidden by {w}"
        return None

    for frac in (1.0, 0.5):
        why = shadow_problem(np.array([*approach[:2], tz + frac * (approach[2] - tz)]))
        if why:
            problems.append(why)
            break
    # the forceps standing on the tray point (where the shadow servo ends) must not be in a body
    ring = world.points["tray_point"] + np.column_stack([np.cos(ring_ang), np.sin(ring_ang), 0 * ring_ang]) \
        * s.forceps.shaft_radius_mm
    foot = np.vstack([world.points["tray_point"], ring]) + [0, 0, 0.05]
    for on, inside in (("cone", cone), ("blade", blade)):
        if np.any(inside(foot)) or np.any(inside(ring + [0, 0, 0.5])):
            problems.append(f"tray_point: the forceps would stand in the {on} there")
    # reach: every goal inside the stage's travel
    st = world.stage
    goals = {"cone_vertex": vertex, "blade_centre": world.points["blade_centre"], "tray approach": approach,
             "tray_point": world.points["tray_point"]}
    for goal, p in goals.items():
        c = st.counts_for_tip_world(p)
        if np.any(c < st.limits_counts[:, 0]) or np.any(c > st.limits_counts[:, 1]):
            problems.append(f"{goal} outside the stage's travel (counts {np.round(c).astype(int).tolist()})")
    return problems


def dissector_variant(seed: int, ranges: dict[str, Range] | None = None, base=None,
                      image_size=(320, 240)) -> Variant:
    """A dissector installation drawn from `ranges` (default DISSECTOR_RANGES) around `base`
    (default sim/scenes/dissector.yaml), checked with the world built at `seed` (the seed its
    run uses: it places the tool's start)."""
    from .worlds.dissector import dissector_world
    params = draw_params(DISSECTOR_RANGES if ranges is None else ranges, seed, 0xD155)
    data = _apply_dissector(_base_data("dissector", base), params)
    v = Variant("dissector", int(seed), data, params)
    try:   # the layout first (start given: the tool is not judged), then the seeded start
        dissector_world(scene=copy.deepcopy(data), seed=seed, image_size=image_size,
                        start=data["stage"]["tip_at_origin_counts"]).close()
        world = dissector_world(scene=copy.deepcopy(data), seed=seed, image_size=image_size)
    except ValueError as exc:
        v.problems = _messages(exc)
        return v
    try:
        v.problems = dissector_problems(world)
    finally:
        world.close()
    return v


# -- the screw cell ----------------------------------------------------------------------------------
def _apply_screwcell(base: dict, p: dict[str, float]) -> dict:
    d, p = copy.deepcopy(base), _Unvaried(p)
    c = d["cameras"]
    c["bisector_azimuth_deg"] = round(c.get("bisector_azimuth_deg", 0.0) + p["cameras.d_bisector_azimuth_deg"], 4)
    c["bisector_elevation_deg"] = round(c.get("bisector_elevation_deg", 40.0) + p["cameras.d_bisector_elevation_deg"], 4)
    c["angle_deg"] = round(float(np.clip(c.get("angle_deg", 90.0) + p["cameras.d_angle_deg"], 30.0, 150.0)), 4)
    c["distance_mm"] = round(c["distance_mm"] * p["cameras.distance_scale"], 4)
    c["field_of_view_mm"] = round(c["field_of_view_mm"] * p["cameras.fov_scale"], 4)
    names = c.get("names", ["overhead", "side"])
    c["roll_deg"] = [round(r0 + p[f"cameras.{n}.d_roll_deg"], 4) for n, r0 in zip(names, c.get("roll_deg", [0, 0]))]
    _apply_light(d["light"], p)
    for name, s in d["screws"].items():
        s["position_xy_mm"] = [round(v + p[f"{name}.d{a}_mm"], 4) for v, a in zip(s["position_xy_mm"], "xy")]
        s["tilt_deg"] = p.get(f"{name}.tilt_deg", s["tilt_deg"])                  # absolute values
        s["tilt_azimuth_deg"] = p.get(f"{name}.tilt_azimuth_deg", s["tilt_azimuth_deg"])

    def levels(body):
        return [p[f"{body}.d_{ch}_levels"] for ch in "rgb"]
    d["platform"]["rgb"] = _rgb(d["platform"]["rgb"], levels("platform"))
    d["screw_shape"]["head_rgb"] = _rgb(d["screw_shape"]["head_rgb"], levels("screw_head"))
    d["screw_shape"]["shank_rgb"] = _rgb(d["screw_shape"]["shank_rgb"], levels("screw_shank"))
    return d


# The screw's image axis is fitted to its head and the shank below it: at least this fraction of
# the exposed shank (platform to head) must be in sight (the shipped cell shows 45-90 %; 25 % is
# ~3 mm, 4 px at 640x480).
MIN_SHANK_SEEN = 0.25
_SHANK_SAMPLES = np.linspace(0.025, 0.975, 20)


def screwcell_problems(world) -> list[str]:
    """What the default task (tasks/screwdriving.yaml, screws in the scene's order) could not see in
    this world: each screw's head and shank with the tool where it is when the task detects that
    screw (the first at the tool's start, each next one at the stand-off above the one before), and
    the tool's tip and marker band ends when aligned on each screw and at its stand-off."""
    spec = world.spec
    sh, sd = spec.screw_shape, spec.screwdriver
    standoff = sd.band_from_tip_mm[0]
    states = world.screw_states
    parts = {}
    for n, s in states.items():
        bottom = s.head_mm - sh.head_height_mm * s.axis
        parts[n] = {"head": _cylinder(bottom, s.head_mm, sh.head_radius_mm),
                    "shank": _cylinder(s.shank_mm, bottom, sh.shank_radius_mm)}

    def tool(tip, a) -> Solid:        # a: tool axis, flange -> tip
        shaft = _cylinder(tip, tip - (sd.length_mm - sd.holder_length_mm) * a, max(sd.band_radius_mm, sd.shaft_radius_mm))
        holder = _cylinder(tip - (sd.length_mm - sd.holder_length_mm) * a, tip - sd.length_mm * a, sd.holder_radius_mm)
        return lambda X: shaft(X) | holder(X)

    def tool_points(tip, a):          # what the task's tool detectors find: tip, band ends (tool_axis)
        lo, hi = sd.band_from_tip_mm
        return {"tool_tip": tip, "tool_band_lower": tip - lo * a, "tool_band_upper": tip - hi * a}

    problems = []
    names = list(states)
    pose, pose_name = (world.robot.tip_world(), world.robot.tool_axis_world()), "at its start"
    for k, n in enumerate(names):
        s = states[n]
        others = {f"{o} {part}": solid for o in names if o != n for part, solid in parts[o].items()}
        occl = {**others, f"the tool {pose_name}": tool(*pose)}
        bottom = s.head_mm - sh.head_height_mm * s.axis
        for cname, cam in world.cameras.items():
            why = _hidden_by(cam, s.head_mm + 0.05 * s.axis, occl, 1500.0, 0.5)
            if why:
                problems.append(f"{cname}: {n}_head hidden by {why}")
            whys = [_hidden_by(cam, s.shank_mm + f * (bottom - s.shank_mm), {**occl, "its head": parts[n]["head"]},
                               1500.0, 0.25) for f in _SHANK_SAMPLES]
            seen = sum(w is None for w in whys) / len(whys)
            if seen < MIN_SHANK_SEEN:
                worst = max(set(w for w in whys if w), key=whys.count)
                problems.append(f"{cname}: {n} shank hidden by {worst} ({seen:.0%} of it seen, "
                                f"need {MIN_SHANK_SEEN:.0%})")
        # the tool aligned on this screw (align near, detect stand-off), then at its stand-off, where
        # the next screw's alignment starts (after the last screw only the tip is servoed there)
        last = k == len(names) - 1
        for where, tip, keys in (("aligned on", s.head_mm, None),
                                 ("at the stand-off of", s.head_mm + standoff * s.axis, ["tool_tip"] if last else None)):
            pts = tool_points(tip, -s.axis)
            keys = keys or list(pts)
            for cname, i in in_view(world.cameras, np.array([pts[key] for key in keys])):
                problems.append(f"{cname}: {keys[i]} {where} {n} not in view")
        pose, pose_name = (s.head_mm + standoff * s.axis, -s.axis), f"at the stand-off of {n}"
    return problems


def screwcell_variant(seed: int, ranges: dict[str, Range] | None = None, base=None,
                      image_size=(640, 480)) -> Variant:
    """A screwdriving-cell installation drawn from `ranges` (default SCREWCELL_RANGES) around
    `base` (default sim/scenes/screwcell.yaml), checked with the world built at `seed` (the seed its
    run uses: it places the tool's start). The cell's own builder refuses screws out of view,
    starts it cannot place and screws the arm cannot reach aligned."""
    from .worlds.screwcell import screwcell_world
    params = draw_params(SCREWCELL_RANGES if ranges is None else ranges, seed, 0x5C2E)
    data = _apply_screwcell(_base_data("screwcell", base), params)
    v = Variant("screwcell", int(seed), data, params)
    try:
        world = screwcell_world(scene=copy.deepcopy(data), seed=seed, image_size=image_size)
    except ValueError as exc:
        v.problems = _messages(exc)
        return v
    try:
        v.problems = world.visibility_problems() + screwcell_problems(world)
    finally:
        world.close()
    return v


VARIANT = {"dissector": dissector_variant, "screwcell": screwcell_variant}


def draw_variants(scene: str, n: int, seed: int = 0, ranges: dict[str, Range] | None = None,
                  max_draws: int | None = None, **kw) -> Iterator[Variant]:
    """Draws with seeds seed, seed + 1, … in order — accepted and rejected — until `n` are accepted.
    Raises RuntimeError after `max_draws` (default 10·n + 10) draws with fewer accepted, naming the
    commonest reasons: the ranges are then wider than the task's scene can be."""
    if scene not in VARIANT:
        raise ValueError(f"scene: expected one of {', '.join(SCENES)}, got {scene!r}")
    limit = 10 * n + 10 if max_draws is None else int(max_draws)
    accepted, reasons = 0, {}
    for k in range(limit):
        if accepted >= n:
            return
        v = VARIANT[scene](seed + k, ranges, **kw)
        accepted += v.accepted
        for p in v.problems:
            reasons[p] = reasons.get(p, 0) + 1
        yield v
    if accepted < n:
        common = sorted(reasons.items(), key=lambda kv: -kv[1])[:5]
        raise RuntimeError(f"{scene}: only {accepted} of {n} variants accepted in {limit} draws (seeds {seed}–"
                           f"{seed + limit - 1}); commonest reasons: " + "; ".join(f"{r} ({c}×)" for r, c in common)
                           + " — narrow the ranges or raise max_draws")


__all__ = ["Variant", "DISSECTOR_RANGES", "SCREWCELL_RANGES", "RANGES", "SCENES", "draw_params", "dissector_variant",
           "screwcell_variant", "dissector_problems", "screwcell_problems", "draw_variants"]
