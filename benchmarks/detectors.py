"""Accuracy and speed of the EXP-1 OpenCV detectors on rendered dissector frames (pybullet).

    python benchmarks/detectors.py [--frames 8] [--sizes 320x240,640x480] [--noise 0,2] [--blur 0,0.7]
                                   [--jitter-deg 0.1] [--seed 0]

For every image size, noise level (0–255 levels) and blur (px) it renders the scene of
`sim/scenes/dissector.yaml` with the forceps tip at `--frames` random positions 1–3 mm around and
above each goal (cone vertex, blade top-edge middle; elevation 15–90°) and `--frames` positions
0.3–3 mm above the tray near the tray point (±1 mm sideways), in both cameras, and runs:

    cone     ConeVertex             vs `cone_vertex`   (both views)
    tip      TaperTip (colour)      vs `tool_tip`      (both views)
    blade    BladeCentre (top_edge) vs `blade_centre`  (both views)
    shadow   TaperTip (shadow)      vs `tool_shadow`   (side view, tray positions)

Each frame the cameras are turned by a random ≤ `--jitter-deg` (about a random axis, undone
afterwards) so that the static cone and blade fall on different sub-pixel phases; without it
(`--jitter-deg 0`) every frame shows them identically and their error is one sample repeated.
A target counts as visible when the geometry says it can be measured: the point and the parts of
its object the detector needs (cone flanks, the blade's top-face corners and both ends, the tip's
taper, the shadow of the taper on the tray) are in the image and not hidden by another body, and
a shadow falls on the tray, not on the cone or blade. Found rate and errors are over visible frames;
"hidden: found" counts detections (all views of a detector) on frames where the target is not
visible by that rule, with their largest error (a partly hidden target can still be measurable).
"""
from __future__ import annotations

import argparse
import itertools
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from uibvs_bt.interfaces import Frame  # noqa: E402
from uibvs_plugins.detectors.blade_centre import BladeCentre  # noqa: E402
from uibvs_plugins.detectors.cone_vertex import ConeVertex  # noqa: E402
from uibvs_plugins.detectors.taper_tip import TaperTip  # noqa: E402
from uibvs_sim.worlds.dissector import dissector_world  # noqa: E402

DETECTORS = {
    "cone": (lambda: ConeVertex({}), "cone_vertex", ("overhead", "side"), ("cone", "blade", "tray")),
    "tip": (lambda: TaperTip({}), "tool_tip", ("overhead", "side"), ("cone", "blade", "tray")),
    "blade": (lambda: BladeCentre({}), "blade_centre", ("overhead", "side"), ("cone", "blade", "tray")),
    "shadow": (lambda: TaperTip({"mode": "shadow"}), "tool_shadow", ("side",), ("tray",)),
}


# -- scene geometry for visibility -------------------------------------------------------------------


class Geometry:
    def __init__(self, world):
        s = world.spec
        self.w = world
        self.tz = s.tray.top_z_mm
        self.cone_base = np.array([*s.cone.base_centre_xy_mm, self.tz])
        self.cone_h, self.cone_r = s.cone.height_mm, s.cone.base_radius_mm
        b = s.blade
        self.blade = b
        yaw = np.deg2rad(b.yaw_deg)
        self.bx = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        self.by = np.array([-np.sin(yaw), np.cos(yaw), 0.0])
        self.bc = np.array([*b.centre_xy_mm, self.tz + 0.5 * b.height_mm])
        self.f = s.forceps

    def in_cone(self, X):
        z = X[:, 2] - self.tz
        r = np.hypot(X[:, 0] - self.cone_base[0], X[:, 1] - self.cone_base[1])
        return (z >= 0) & (z <= self.cone_h) & (r <= self.cone_r * (1 - z / self.cone_h))

    def in_blade(self, X):
        d = X - self.bc
        b = self.blade
        return ((np.abs(d @ self.bx) <= b.width_mm / 2) & (np.abs(d @ self.by) <= b.thickness_mm / 2)
                & (np.abs(d[:, 2]) <= b.height_mm / 2))

    def forceps_clearance(self, tip, X):
        z = X[:, 2] - tip[2]
        r = np.hypot(X[:, 0] - tip[0], X[:, 1] - tip[1])
        rad = np.clip(z / self.f.taper_length_mm, 0, 1) * self.f.shaft_radius_mm
        return np.where(z < 0, np.hypot(r, z), r - rad)

    def hidden(self, cam, P, tip, skip=(), margin_px=1.0):
        """Is point P hidden from camera `cam` (or out of the image)?"""
        px, vis = cam.project_ideal(P[None])
        if not vis[0] or not (2 <= px[0, 0] <= cam.width - 3 and 2 <= px[0, 1] <= cam.height - 3):
            return True
        C = cam.center_w
        d = np.linalg.norm(P - C)
        t = np.linspace(0.0, 1.0, 600)[:, None]
        X = (C + (P - C) * (1 - 40.0 / d)) + t * ((P - C) * (40.0 / d - 0.06 / d))
        if "forceps" not in skip and np.any(self.forceps_clearance(tip, X) < margin_px * d / cam.fx):
            return True
        if "cone" not in skip and np.any(self.in_cone(X)):
            return True
        return "blade" not in skip and bool(np.any(self.in_blade(X)))

    def cone_points(self, cam):
        """Vertex and points along the two silhouette flanks (seen from cam)."""
        V = self.cone_base + [0, 0, self.cone_h]
        ang = np.linspace(0, 2 * np.pi, 3600, endpoint=False)
        rim = self.cone_base + self.cone_r * np.column_stack([np.cos(ang), np.sin(ang), 0 * ang])
        pv, _ = cam.project_ideal(V[None])
        pr, _ = cam.project_ideal(rim)
        a = np.angle(np.exp(1j * (np.arctan2(*(pr - pv[0]).T[::-1]) - np.arctan2(*(pr.mean(0) - pv[0])[::-1]))))
        out = [V]
        for k in (np.argmin(a), np.argmax(a)):
            for f in (0.3, 0.5, 0.7, 0.85):
                out.append(V + f * (rim[k] - V) + 0.02 * (rim[k] - self.cone_base))   # just off the surface
        return out

    def blade_points(self, cam):
        """Top face middle and corners, and points up both ends of the face the camera sees."""
        b = self.blade
        top = self.bc + [0, 0, b.height_mm / 2 + 0.01]
        pts = [top]
        for sx in (-0.5, 0.5):
            for sy in (-0.5, 0.5):
                pts.append(top + sx * b.width_mm * self.bx + sy * b.thickness_mm * self.by)
        face = -self.by if (cam.center_w - self.bc) @ self.by < 0 else self.by
        for sx in (-0.5, 0.5):
            for fz in (0.25, 0.5, 0.75):
                pts.append(self.bc + sx * b.width_mm * self.bx + (0.5 * b.thickness_mm + 0.01) * face
                           + [0, 0, (fz - 0.5) * b.height_mm])
        return pts

    def visible(self, cam, key, tip):
        if key == "cone_vertex":
            pts = self.cone_points(cam)
            return not self.hidden(cam, pts[0], tip, skip=("cone",)) and \
                all(sum(not self.hidden(cam, q, tip, skip=("cone",)) for q in pts[1 + 4 * k:5 + 4 * k]) >= 3
                    for k in (0, 1))
        if key == "blade_centre":
            return all(not self.hidden(cam, q, tip, skip=("blade",)) for q in self.blade_points(cam))
        if key == "tool_tip":
            return all(not self.hidden(cam, tip + [0, 0, z], tip, skip=("forceps",)) for z in (0.0, 0.7, 1.5, 2.3))
        if key == "tool_shadow":
            L = self.w.light_dir
            for z in (0.0, 0.5, 1.0, 2.0):
                P = tip + [0, 0, z]
                S = P + ((self.tz - P[2]) / L[2]) * L
                path = S[None] + np.linspace(0.01, 1.0, 300)[:, None] * (P - S)[None]
                if np.any(self.in_cone(path)) or np.any(self.in_blade(path)) or self.hidden(cam, S, tip):
                    return False
            return True
        raise KeyError(key)


# -- frames ------------------------------------------------------------------------------------------


def tip_targets(world, rng, n):
    pts = world.points
    out = []
    for label, key in (("cone", "cone_vertex"), ("blade", "blade_centre")):
        for _ in range(n):
            az, el, d = rng.uniform(0, 2 * np.pi), np.deg2rad(rng.uniform(15, 90)), rng.uniform(1.0, 3.0)
            out.append((label, pts[key] + d * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])))
    for _ in range(n):
        p = pts["tray_point"] + np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0])
        p[2] = world.tray_z_mm + rng.uniform(0.3, 3.0)
        out.append(("tray", p))
    return out


def move_tip(world, p):
    world.robot.command(np.round(world.stage.counts_for_tip_world(p)))
    for _ in range(200):
        world.advance(0.25)
        if world.robot.is_settled():
            return
    raise RuntimeError("stage did not settle")


def run_config(size, noise, blur, frames, jitter_deg, seed, dets):
    world = dissector_world(seed=seed, image_size=size, noise_std=noise, blur_sigma=blur)
    geo = Geometry(world)
    rng = np.random.default_rng([seed, size[0], int(10 * noise), int(10 * blur)])
    res = {k: {"err": {}, "miss": {}, "hidden_found": [], "t": []} for k in dets}
    render_t = []
    for label, p in tip_targets(world, rng, frames):
        move_tip(world, p)
        tip = world.robot.tip_world()
        for name in world.camera_names:
            cam = world.camera(name)
            saved = (cam.R_cw.copy(), cam.t_cw.copy())
            if jitter_deg > 0:
                axis = rng.normal(size=3) * [1.0, 1.0, 0.3]
                cam.perturb(rng.uniform(0, jitter_deg), axis_cam=axis)
            t0 = time.perf_counter()
            img = world.render(name)
            render_t.append(time.perf_counter() - t0)
            proj = world.project(name)
            frame = Frame(name, 0, 0.0, img, proj)
            for k, (det, key, views, sets) in dets.items():
                if name not in views or label not in sets:
                    continue
                t0 = time.perf_counter()
                d = det.detect(frame)
                res[k]["t"].append(time.perf_counter() - t0)
                if not geo.visible(cam, key, tip):
                    if d.found:
                        gt = proj[key]
                        res[k]["hidden_found"].append(float(np.linalg.norm(d.points[0] - gt))
                                                      if np.all(np.isfinite(gt)) else np.inf)
                    continue
                if d.found:
                    res[k]["err"].setdefault(name, []).append(float(np.linalg.norm(d.points[0] - proj[key])))
                else:
                    res[k]["miss"].setdefault(name, []).append(d.reason)
            cam.R_cw, cam.t_cw = saved
    world.close()
    return res, float(np.mean(render_t))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=8, help="tip positions per goal (cone, blade, tray)")
    ap.add_argument("--sizes", default="320x240,640x480")
    ap.add_argument("--noise", default="0,2", help="noise std levels (0–255)")
    ap.add_argument("--blur", default="0,0.7", help="blur sigmas (px)")
    ap.add_argument("--jitter-deg", type=float, default=0.1, help="random camera turn per frame (deg)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--reasons", action="store_true", help="print why detections were not found")
    args = ap.parse_args(argv)
    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    noises = [float(v) for v in args.noise.split(",")]
    blurs = [float(v) for v in args.blur.split(",")]
    dets = {k: (mk(), key, views, sets) for k, (mk, key, views, sets) in DETECTORS.items()}
    print(f"frames/goal {args.frames}, camera jitter ≤ {args.jitter_deg:g}°, seed {args.seed}")
    print(f"{'size':>8} {'noise':>5} {'blur':>4}  {'detector':7} {'view':8} {'found':>7} {'rate':>5} "
          f"{'median':>7} {'p95':>6} {'max':>6} {'hidden: found (max err)':>23} {'ms/frame':>8}")
    for size, noise, blur in itertools.product(sizes, noises, blurs):
        res, rt = run_config(size, noise, blur, args.frames, args.jitter_deg, args.seed, dets)
        tag = f"{size[0]}x{size[1]:<4} {noise:5g} {blur:4g}"
        for k, r in res.items():
            ms = 1e3 * float(np.mean(r["t"])) if r["t"] else float("nan")
            for view in dets[k][2]:
                e = np.array(r["err"].get(view, []))
                miss = r["miss"].get(view, [])
                n = len(e) + len(miss)
                stats = (f"{np.median(e):7.3f} {np.percentile(e, 95):6.3f} {e.max():6.3f}" if len(e)
                         else f"{'—':>7} {'—':>6} {'—':>6}")
                rate = f"{len(e) / n:5.0%}" if n else "   —"
                hf = r["hidden_found"]
                hid = f"{len(hf):3d} ({max(hf):.2f} px)" if hf else "  0"
                print(f"{tag}  {k:7} {view:8} {len(e):3d}/{n:<3d} {rate} {stats} {hid:>23} {ms:8.1f}")
                if args.reasons:
                    for why in sorted(set(miss)):
                        print(f"{'':28}{miss.count(why)}× {why[:110]}")
        print(f"{tag}  render {1e3 * rt:.1f} ms/frame (mean over both cameras)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
