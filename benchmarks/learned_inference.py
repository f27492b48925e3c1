"""Inference time of the learned keypoint detector vs the OpenCV detectors, on the same rendered frames.

    python benchmarks/learned_inference.py [--frames 20] [--weights dissector_keypoints] [--threads 1]
                                           [--recipe nominal|randomised] [--seed 7]

Renders `--frames` states of the EXP-1 dissector (both cameras; `nominal` = the rig's cameras,
light and colours with the tip anywhere in both views, as in a servo run; `randomised` = the
training distribution, fresh seed) and runs on them:

    learned_keypoint <k>   the plugin for one keypoint: one frame, or both cameras' frames as one
                           batch of 2 (`detect_batch`); its result cache is cleared before each call
    learned, both roles    forceps_tip then blade_centre on the same frame(s): the second call is
                           served from the shared model's result cache
    OpenCV taper_tip / blade_centre / both   one call per frame; a pair is two calls

and prints ms per frame, ms per frame pair, found / visible and the error vs ground truth (median,
p95 px over visible frames where found). Times are wall-clock means after a warm-up call; other
load on the machine shows in them.

    python benchmarks/learned_inference.py --jitter

The servo's view of a detector instead: the forceps tip stepped 40 times by 3.4 µm (~0.04 px)
past the home and blade goals of the default rig; per detector (learned / OpenCV tip) the
error's std per image axis and the mean and max change of the error between neighbouring steps.
A servo cannot settle closer than that jitter (why `rigs/dissector_learned.yaml` sets
tolerance_px 0.5).

    python benchmarks/learned_inference.py --runtimes

The two runtimes of the learned detectors on the same frames: onnxruntime (the default) and
torch, for the whole-image model and for a tracked keypoint (the fine stage alone on a window),
ms per frame pair and the largest difference of their points.

    python benchmarks/learned_inference.py --scene screwcell [--frames 12] [--angle 90] [--views 1]

EXP-2 instead: the rendered UR10 cell of rigs/screwcell_rendered.yaml (640x480, cameras
`--angle` degrees apart) with the screwdriver where the screwdriving task takes it (on each
screw's axis 0.3-30 mm above the head, tool axis along the screw axis), per frame pair:

    learned tool_tip                  the tip alone (what the point servo reads each tick)
    learned tip + 3 heads + 3 axes    every learned role of rigs/screwcell_learned.yaml
    OpenCV screwdriver_tip / the same set with screw_head, screw_axis and shaft_axis

with the error vs ground truth in 640x480 px (tip, heads; axis angles in degrees). `--views`
sets the learned detectors' fine-stage views.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from uibvs_bt.interfaces import Frame  # noqa: E402
from uibvs_learned.training.data import generate  # noqa: E402
from uibvs_plugins.detectors.blade_centre import BladeCentre  # noqa: E402
from uibvs_plugins.detectors.taper_tip import TaperTip  # noqa: E402


def _mean_time(calls) -> float:
    calls[0]()                                   # warm-up
    t0 = time.perf_counter()
    for c in calls:
        c()
    return (time.perf_counter() - t0) / len(calls)


def _accuracy(dets, ds, k):
    vis = ds.visible[:, k]
    err = [float(np.linalg.norm(d.points[0] - ds.keypoints[i, k])) for i, d in enumerate(dets) if vis[i] and d.found]
    e = np.array(err) if err else np.array([np.nan])
    return f"{len(err):4d}/{int(vis.sum()):<4d} {np.median(e):10.3f} {np.percentile(e, 95):7.3f}"


def _jitter(args) -> int:
    from uibvs_learned.plugin import LearnedKeypoint
    from uibvs_sim.worlds.dissector import dissector_world

    world = dissector_world(seed=0)
    stage = world.stage
    dets = {"learned": LearnedKeypoint({"weights": args.weights, "keypoint": "forceps_tip",
                                        "threads": args.threads or 1, "views": args.views}),
            "OpenCV taper_tip": TaperTip({})}
    print("forceps tip stepped 40 x (6, 3, 0) counts (3.4 µm, ~0.04 px) from 10 µm above each goal, 320x240; "
          "error = detected − projected truth, px")
    print(f"{'goal':6} {'detector':18} {'std u/v overhead':>17} {'std u/v side':>14} {'mean |step|':>11} "
          f"{'max |step|':>10}")
    for goal in ("cone_vertex", "blade_centre"):
        g = stage.counts_for_tip_world(world.points[goal])
        errs = {k: [] for k in dets}
        for i in range(40):
            stage.teleport(np.round(g + np.array([6.0 * i, 3.0 * i, 20.0])))
            frames = [Frame(c, i, 0.0, world.render(c)) for c in ("overhead", "side")]
            truth = [world.project(c)["tool_tip"] for c in ("overhead", "side")]
            for k, det in dets.items():
                errs[k].append(np.concatenate([d.points[0] - t if d.found else [np.nan, np.nan]
                                               for d, t in zip((det.detect(f) for f in frames), truth)]))
        for k, e in errs.items():
            e = np.array(e)
            step = np.abs(np.diff(e, axis=0))
            sd = np.nanstd(e, axis=0)
            print(f"{goal.split('_')[0]:6} {k:18} {sd[0]:8.2f} /{sd[1]:5.2f} {sd[2]:7.2f} /{sd[3]:5.2f} "
                  f"{np.nanmean(step):11.2f} {np.nanmax(step):10.2f}")
    world.close()
    return 0


def _runtimes(args) -> int:
    """onnxruntime against torch on the same frames: ms per frame pair for the whole-image model
    (coarse + fine passes) and for a tracked keypoint (the fine stage alone on the 128 px window
    a run crops around the last point), and the largest difference of their points."""
    from uibvs_learned.plugin import LearnedKeypoint

    frames_n = args.frames or 20
    ds = generate(2 * frames_n, seed=args.seed, recipe=args.recipe, progress=False)
    k = ds.names.index("forceps_tip")
    frames = [Frame(str(c), i, 0.0, img) for i, (img, c) in enumerate(zip(ds.images, ds.cameras))]
    pairs = [[frames[i], frames[i + 1]] for i in range(0, len(frames) - 1, 2)]

    def window(f, i):                      # the window a run would cut around last frame's point
        h, w = f.image.shape[:2]
        u, v = np.round(ds.keypoints[i, k]).astype(int)
        return f.crop((max(u - 64, 0), max(v - 64, 0), min(u + 64, w), min(v + 64, h)))
    visible = [i for i in range(len(frames)) if ds.visible[i, k]]
    crops = [window(frames[i], i) for i in visible]
    crop_pairs = [crops[j:j + 2] for j in range(0, len(crops) - 1, 2)]
    dets = {rt: LearnedKeypoint({"weights": args.weights, "keypoint": "forceps_tip", "threads": args.threads or 1,
                                 "runtime": rt}) for rt in ("torch", "onnxruntime")}
    out = {}
    for rt, det in dets.items():
        cache = det._shared.results

        def fresh(fn, cache=cache):
            def call():
                cache.clear()
                return fn()
            return call
        t_full = _mean_time([fresh(lambda p=p, d=det: d.detect_batch(p)) for p in pairs])
        t_crop = _mean_time([lambda p=p, d=det: d.detect_batch(p) for p in crop_pairs])
        cache.clear()
        full = det.detect_batch(frames)
        tracked = det.detect_batch(crops)
        out[rt] = (t_full, t_crop, full, tracked)
    print(f"learned forceps_tip, {len(pairs)} frame pairs ({args.recipe}), {args.threads or 1} thread(s)")
    print(f"{'runtime':12} {'whole frame ms/pair':>20} {'tracked window ms/pair':>23}")
    for rt, (tf, tc, _, _) in out.items():
        print(f"{rt:12} {1e3 * tf:20.2f} {1e3 * tc:23.2f}")

    def diff(a, b):
        d = [float(np.max(np.abs(x.points - y.points))) for x, y in zip(a, b) if x.found and y.found]
        return max(d) if d else float("nan")
    (tf0, tc0, f0, c0), (tf1, tc1, f1, c1) = out["torch"], out["onnxruntime"]
    print(f"onnxruntime / torch time: whole frame {tf1 / tf0:.2f}, tracked {tc1 / tc0:.2f}; largest point "
          f"difference: whole frame {diff(f0, f1):.4f} px, tracked {diff(c0, c1):.4f} px")
    return 0


def _screwcell_pairs(world, frames: int, near: dict):
    """Frame pairs with the screwdriver on each screw's axis 0.3-30 mm above the head, and the truth."""
    from uibvs_sim.models.ur10 import angles_from_axis

    arm, screws = world.arm, world.screw_states
    distances = np.geomspace(0.3, 30.0, max(1, int(np.ceil(frames / len(screws)))))
    pairs, truths = [], []
    for d in distances:
        for s in screws.values():
            target = np.concatenate([s.head_mm + d * s.axis, angles_from_axis(-s.axis)])
            arm.teleport(arm.inverse_kinematics(target, arm.joint_positions()))
            pairs.append([Frame(c, len(pairs), 0.0, world.render(c)) for c in ("overhead", "side")])
            truths.append({c: world.project(c) for c in ("overhead", "side")})
    return pairs[:frames], truths[:frames]


def _point_errors(pairs, truths, det_of, key_of) -> np.ndarray:
    """|detected − truth| px over every frame where the point is found and in view."""
    err = []
    for pair, truth in zip(pairs, truths):
        for name, det in det_of.items():
            for f, d in zip(pair, det.detect_batch(pair) if hasattr(det, "detect_batch")
                            else [det.detect(f) for f in pair]):
                t = truth[f.camera][key_of(name)]
                if d.found and np.all(np.isfinite(t)):
                    err.append(float(np.linalg.norm(d.points[0] - t)))
    return np.array(err) if err else np.array([np.nan])


def _axis_errors(pairs, truths, det_of) -> np.ndarray:
    """|detected − true| image angle of each screw axis, degrees."""
    err = []
    for pair, truth in zip(pairs, truths):
        for name, det in det_of.items():
            for f, d in zip(pair, [det.detect(f) for f in pair]):
                t = truth[f.camera]
                du, dv = t[f"{name}_head"] - t[f"{name}_shank"]
                if d.found and np.isfinite(du):
                    e = np.degrees(d.angle - np.arctan2(dv, du))
                    err.append(abs((e + 180.0) % 360.0 - 180.0))
    return np.array(err) if err else np.array([np.nan])


def _screwcell(args) -> int:
    import torch
    from uibvs_learned.plugin import LearnedAxis, LearnedKeypoint
    from uibvs_plugins.detectors.screw import ScrewAxis, ScrewHead
    from uibvs_plugins.detectors.screwdriver import ScrewdriverTip, ShaftAxis
    from uibvs_sim.worlds.screwcell import screw_image_positions, screwcell_world

    world = screwcell_world(image_size=(640, 480), camera_angle_deg=args.angle)
    near = screw_image_positions(camera_angle_deg=args.angle)
    screws = world.screw_states
    lp = {"threads": args.threads or 1, "views": args.views}
    tip = {"learned": LearnedKeypoint({**lp, "weights": "screwcell_keypoints", "keypoint": "tool_tip"}),
           "OpenCV": ScrewdriverTip({})}
    heads = {"learned": {n: LearnedKeypoint({**lp, "weights": "screwcell_keypoints", "keypoint": "screw_head",
                                             "near": near[n]}) for n in screws},
             "OpenCV": {n: ScrewHead({"near": near[n]}) for n in screws}}
    axes = {"learned": {n: LearnedAxis({**lp, "near": near[n]}) for n in screws},
            "OpenCV": {n: ScrewAxis({"near": near[n]}) for n in screws}}
    shaft = ShaftAxis({})
    pairs, truths = _screwcell_pairs(world, args.frames, near)
    caches = [tip["learned"]._shared.results, tip["learned"]._shared.windows]

    def fresh(fn):
        def call():
            for c in caches:
                c.clear()
            return fn()
        return call

    def all_roles(kind):
        def call(pair):
            out = [tip[kind].detect_batch(pair) if kind == "learned" else [tip[kind].detect(f) for f in pair]]
            for n in screws:
                for det in (heads[kind][n], axes[kind][n]):
                    out.append(det.detect_batch(pair) if kind == "learned" else [det.detect(f) for f in pair])
            if kind == "OpenCV":
                out.append([shaft.detect(f) for f in pair])
            return out
        return call

    for c in caches:
        c.clear()
    rows = []
    for kind in ("learned", "OpenCV"):
        t_tip = _mean_time([fresh(lambda p=p: [tip[kind].detect(f) for f in p]) for p in pairs])
        t_all = _mean_time([fresh(lambda p=p: all_roles(kind)(p)) for p in pairs])
        e_tip = _point_errors(pairs, truths, {"tool": tip[kind]}, lambda n: "tool_tip")
        e_head = _point_errors(pairs, truths, heads[kind], lambda n: f"{n}_head")
        e_axis = _axis_errors(pairs, truths, axes[kind])
        rows.append((kind, t_tip, t_all, e_tip, e_head, e_axis))
    print(f"{len(pairs)} frame pairs (screw cell, 640x480, cameras {args.angle:g} deg apart, tool on the screw "
          f"axes 0.3-30 mm above the heads), torch {torch.__version__}, {args.threads or 1} thread(s), "
          f"learned views {args.views}")
    print(f"{'detectors':10} {'ms/pair tip':>12} {'ms/pair all':>12} {'tip px med/p95':>16} "
          f"{'head px med/p95':>16} {'axis deg med/p95':>17}")
    for kind, t_tip, t_all, e_tip, e_head, e_axis in rows:
        stats = [f"{np.median(e):.2f} / {np.percentile(e, 95):.2f}" for e in (e_tip, e_head, e_axis)]
        print(f"{kind:10} {1e3 * t_tip:12.1f} {1e3 * t_all:12.1f} {stats[0]:>16} {stats[1]:>16} {stats[2]:>17}")
    print("'all' = tool tip + 3 screw heads + 3 screw axes (+ OpenCV shaft_axis, which the learned rig also uses)")
    world.close()
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", default="dissector", choices=["dissector", "screwcell"])
    ap.add_argument("--frames", type=int, default=None,
                    help="rendered states, each one frame per camera (default 20 dissector, 12 screwcell)")
    ap.add_argument("--weights", default="dissector_keypoints", help="dissector: the learned model")
    ap.add_argument("--threads", type=int, default=1, help="torch CPU threads (the plugin's default: 1)")
    ap.add_argument("--recipe", default="nominal", choices=["nominal", "randomised"], help="dissector frames")
    ap.add_argument("--seed", type=int, default=7, help="dissector frames")
    ap.add_argument("--angle", type=float, default=90.0, help="screwcell: degrees between the cameras")
    ap.add_argument("--views", type=int, default=1, help="the learned detectors' fine-stage views")
    ap.add_argument("--jitter", action="store_true", help="dissector: the tip detectors' jitter as the tip moves")
    ap.add_argument("--runtimes", action="store_true", help="dissector: onnxruntime against torch, whole frames "
                                                            "and tracked windows")
    args = ap.parse_args(argv)
    if args.jitter:
        return _jitter(args)
    if args.runtimes:
        return _runtimes(args)
    if args.scene == "screwcell":
        args.frames = args.frames or 12
        return _screwcell(args)
    args.frames = args.frames or 20

    import torch
    from uibvs_learned.plugin import LearnedKeypoint
    threads = args.threads or 1
    ds = generate(2 * args.frames, seed=args.seed, recipe=args.recipe, progress=False)
    frames = [Frame(str(c), i, 0.0, img) for i, (img, c) in enumerate(zip(ds.images, ds.cameras))]
    pairs = [[frames[i], frames[i + 1]] for i in range(0, len(frames) - 1, 2)]
    learned = {k: LearnedKeypoint({"weights": args.weights, "keypoint": k, "threads": threads})
               for k in ("forceps_tip", "blade_centre")}
    cache = learned["forceps_tip"]._shared.results

    def fresh(fn):
        def call():
            cache.clear()
            return fn()
        return call

    rows = []
    for k, det in learned.items():
        kidx = ds.names.index(k)
        t_frame = _mean_time([fresh(lambda f=f, d=det: d.detect(f)) for f in frames])
        t_pair = _mean_time([fresh(lambda p=p, d=det: d.detect_batch(p)) for p in pairs])
        cache.clear()
        rows.append((f"learned_keypoint {k}", t_frame, t_pair, _accuracy([det.detect(f) for f in frames], ds, kidx)))
    both_f = _mean_time([fresh(lambda f=f: [d.detect(f) for d in learned.values()]) for f in frames])
    both_p = _mean_time([fresh(lambda p=p: [d.detect_batch(p) for d in learned.values()]) for p in pairs])
    rows.append(("learned, both roles (shared model)", both_f, both_p, ""))
    opencv = {"forceps_tip": TaperTip({}), "blade_centre": BladeCentre({})}
    total = 0.0
    for k, det in opencv.items():
        t = _mean_time([lambda f=f, d=det: d.detect(f) for f in frames])
        total += t
        rows.append((f"OpenCV {det.name} ({k})", t, 2 * t, _accuracy([det.detect(f) for f in frames], ds,
                                                                      ds.names.index(k))))
    rows.append(("OpenCV, both roles", total, 2 * total, ""))

    print(f"{len(frames)} frames ({args.recipe} recipe, 320x240, seed {args.seed}), torch {torch.__version__}, "
          f"{torch.get_num_threads()} threads")
    print(f"{'detector':36} {'ms/frame':>9} {'ms/pair':>8} {'found/vis':>9} {'median px':>10} {'p95 px':>7}")
    for name, tf, tp, acc in rows:
        print(f"{name:36} {1e3 * tf:9.1f} {1e3 * tp:8.1f} {acc}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
