"""Accuracy and speed of the EXP-2 image detectors (plugins/detectors/screwdriver.py and screw.py)
on rendered screwdriving-cell frames (pybullet TinyRenderer, `sim/scenes/screwcell.yaml`).

    python benchmarks/screw_detectors.py [--poses 20] [--sizes 320x240,640x480] [--angles 60,90,120]
                                         [--jitter-deg 0.2] [--noise 0] [--blur 0] [--seed 0]

For every image size and camera angle it puts the screwdriver in `--poses` random poses — half of
them near its start (tip ±40/±30/±10 mm, axis ±6° about the seeded start), half aligned over a
random screw (tip 1–6 mm above the head along its axis, ±0.3 mm, axis ±2°: the tip next to the
head, the shaft in front of it) — and runs, in both views,

    tip        screwdriver_tip   vs tool_tip                         (px)
    shaft      shaft_axis        vs angle tool_tip -> tool_shaft      (deg)
    head       screw_head        vs screwN_head, all three screws     (px)
    shank      screw_axis        vs screwN_shank                      (px)
    screw ang  screw_axis        vs angle screwN_shank -> screwN_head (deg)

Each pose the cameras are turned by a random ≤ `--jitter-deg` (undone afterwards) so that the
static screws fall on different sub-pixel phases. It prints the found rate, median and 95th
percentile of the errors, and the median time per frame of each detector (each call on a fresh
copy of the image, so nothing is shared; in a rig, screw_head and screw_axis of the same screw,
and screwdriver_tip and shaft_axis, fit once per frame and share the result).
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from uibvs_bt.interfaces import Frame  # noqa: E402
from uibvs_plugins.detectors.screw import ScrewAxis, ScrewHead  # noqa: E402
from uibvs_plugins.detectors.screwdriver import ScrewdriverTip, ShaftAxis  # noqa: E402
from uibvs_sim.worlds.screwcell import screwcell_world  # noqa: E402
from uibvs_sim.models.ur10 import angles_from_axis  # noqa: E402

DT = 1 / 30
METRICS = ("tip", "shaft", "head", "shank", "screw ang")
UNITS = {"tip": "px", "shaft": "deg", "head": "px", "shank": "px", "screw ang": "deg"}


def settle(world, max_s: float = 30.0) -> bool:
    for _ in range(int(max_s / DT)):
        if world.is_settled():
            return True
        world.advance(DT)
    return False


def wrap_deg(a: float) -> float:
    return float(np.degrees((a + np.pi) % (2 * np.pi) - np.pi))


def pose_targets(world, rng, n: int):
    """n tool targets r: alternately near the start and aligned over a random screw."""
    r0 = world.arm.coordinates().copy()
    screws = list(world.screw_states)
    out = []
    for i in range(n):
        if i % 2 == 0:
            out.append(("approach", r0 + np.r_[rng.uniform(-40, 40), rng.uniform(-30, 30), rng.uniform(-10, 10),
                                               rng.uniform(-6, 6, 2)]))
        else:
            s = world.screw_states[screws[rng.integers(len(screws))]]
            r = np.concatenate([s.head_mm + rng.uniform(1.0, 6.0) * s.axis, angles_from_axis(-s.axis)])
            out.append(("aligned", r + np.r_[rng.normal(0.0, 0.3, 3), rng.uniform(-2.0, 2.0, 2)]))
    return out


def in_image(p, w: int, h: int, margin: float = 3.0) -> bool:
    return bool(np.all(np.isfinite(p)) and margin <= p[0] <= w - 1 - margin and margin <= p[1] <= h - 1 - margin)


def near_of(proj, screw, cam, w, h):
    u, v = proj[f"{screw}_head"]
    return {cam: [float(u / (w - 1)), float(v / (h - 1))]}


def run(size, angle, poses: int, jitter_deg: float, noise: float, blur: float, seed: int):
    world = screwcell_world(image_size=size, seed=seed, camera_angle_deg=angle, noise_std=noise, blur_sigma=blur)
    rng = np.random.default_rng([seed, int(angle), size[0]])
    errors = {m: [] for m in METRICS}
    tried = {m: 0 for m in METRICS}
    times = {k: [] for k in ("screwdriver_tip", "shaft_axis", "screw_head", "screw_axis")}
    tip_det, axis_det = ScrewdriverTip(), ShaftAxis()
    W, H = size
    try:
        for kind, r in pose_targets(world, rng, poses):
            try:
                world.robot.command(r)
            except ValueError:
                continue
            if not settle(world):
                continue
            bumps = []
            for cam in world.cameras.values():
                axis = rng.normal(size=3)
                ang = float(rng.uniform(0.0, jitter_deg))
                cam.perturb(ang, axis_cam=axis)
                bumps.append((cam, ang, axis))
            world.advance(DT)              # a new frame (the renderer caches per frame)
            for cam in world.camera_names:
                img, proj = world.render(cam), world.project(cam)

                def frame():
                    return Frame(cam, world.frame_index, world.time_s, img.copy(), proj)
                if all(in_image(proj[k], W, H) for k in ("tool_tip", "tool_band_lower", "tool_band_upper")):
                    t0 = time.perf_counter()
                    dt = tip_det.detect(frame())
                    times["screwdriver_tip"].append(time.perf_counter() - t0)
                    t0 = time.perf_counter()
                    da = axis_det.detect(frame())
                    times["shaft_axis"].append(time.perf_counter() - t0)
                    tried["tip"] += 1
                    tried["shaft"] += 1
                    if dt.found:
                        errors["tip"].append(float(np.linalg.norm(dt.points[0] - proj["tool_tip"])))
                    if da.found:
                        d = proj["tool_shaft"] - proj["tool_tip"]
                        errors["shaft"].append(abs(wrap_deg(da.angle - np.arctan2(d[1], d[0]))))
                for screw in world.screw_states:
                    params = {"near": near_of(proj, screw, cam, W, H)}
                    t0 = time.perf_counter()
                    dh = ScrewHead(params).detect(frame())
                    times["screw_head"].append(time.perf_counter() - t0)
                    t0 = time.perf_counter()
                    ds = ScrewAxis(params).detect(frame())
                    times["screw_axis"].append(time.perf_counter() - t0)
                    for m in ("head", "shank", "screw ang"):
                        tried[m] += 1
                    if dh.found:
                        errors["head"].append(float(np.linalg.norm(dh.points[0] - proj[f"{screw}_head"])))
                    if ds.found:
                        errors["shank"].append(float(np.linalg.norm(ds.points[0] - proj[f"{screw}_shank"])))
                        d = proj[f"{screw}_head"] - proj[f"{screw}_shank"]
                        errors["screw ang"].append(abs(wrap_deg(ds.angle - np.arctan2(d[1], d[0]))))
            for cam, ang, axis in bumps:
                cam.perturb(-ang, axis_cam=axis)
    finally:
        world.close()
    return errors, tried, times


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--poses", type=int, default=20)
    ap.add_argument("--sizes", default="320x240,640x480")
    ap.add_argument("--angles", default="60,90,120")
    ap.add_argument("--jitter-deg", type=float, default=0.2)
    ap.add_argument("--noise", type=float, default=0.0, help="sensor noise std (0–255 levels)")
    ap.add_argument("--blur", type=float, default=0.0, help="blur sigma (px)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    sizes = [tuple(int(x) for x in s.lower().split("x")) for s in args.sizes.split(",")]
    angles = [float(a) for a in args.angles.split(",")]
    print(f"EXP-2 image detectors vs ground truth: {args.poses} poses per size and angle (half approaching, "
          f"half aligned over a screw), both views, camera jitter ≤ {args.jitter_deg:g}°, noise {args.noise:g}, "
          f"blur {args.blur:g} px")
    head = f"{'size':>8} {'angle':>5} {'metric':>10} {'unit':>4} {'found':>9} {'median':>8} {'p95':>8} {'max':>8}"
    print(head)
    print("-" * len(head))
    all_times = {}
    for size in sizes:
        for angle in angles:
            errors, tried, times = run(size, angle, args.poses, args.jitter_deg, args.noise, args.blur, args.seed)
            for k, v in times.items():
                all_times.setdefault((size, k), []).extend(v)
            for m in METRICS:
                e = np.asarray(errors[m])
                found = f"{len(e)}/{tried[m]}"
                if len(e):
                    print(f"{size[0]}x{size[1]:<4} {angle:5.0f} {m:>10} {UNITS[m]:>4} {found:>9} {np.median(e):8.3f} "
                          f"{np.percentile(e, 95):8.3f} {e.max():8.3f}")
                else:
                    dash = "—"
                    print(f"{size[0]}x{size[1]:<4} {angle:5.0f} {m:>10} {UNITS[m]:>4} {found:>9} {dash:>8} {dash:>8} "
                          f"{dash:>8}")
            sys.stdout.flush()
    print()
    print(f"{'size':>8} {'detector':>16} {'ms/frame (median)':>18} {'p95':>8}")
    for (size, k), v in all_times.items():
        t = 1000 * np.asarray(v)
        print(f"{size[0]}x{size[1]:<4} {k:>16} {np.median(t):18.1f} {np.percentile(t, 95):8.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
