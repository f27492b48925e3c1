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
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from uibvs_bt.interfaces import Frame  # noqa: E402
from uibvs_learned.data import generate  # noqa: E402
from uibvs_plugins.vision import BladeCentre, TaperTip  # noqa: E402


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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=20, help="rendered states (each = one frame per camera)")
    ap.add_argument("--weights", default="dissector_keypoints")
    ap.add_argument("--threads", type=int, default=1, help="torch CPU threads (the plugin's default: 1)")
    ap.add_argument("--recipe", default="nominal", choices=["nominal", "randomised"])
    ap.add_argument("--seed", type=int, default=7)
    args = ap.parse_args(argv)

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
