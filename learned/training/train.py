"""Train the coarse-to-fine keypoint model on a rendered data set, evaluate it on held-out renders,
and write the weights with a model card: the command line.

    python -m uibvs_learned.training.train --data runs/learned/train.npz \\
        --test runs/learned/test.npz --test runs/learned/test_nominal.npz \\
        --out learned/weights/dissector_keypoints.pt --keypoints forceps_tip,blade_centre
    python -m uibvs_learned.training.train --evaluate learned/weights/dissector_keypoints.pt --test runs/learned/test.npz

The stages, losses, windowed keypoints, work size and the model card: docs/learned.md.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Sequence

import torch

from .. import resolve_weights
from .card import model_card, update_card, write_card
from .config import TrainConfig
from .data import KeypointDataset
from .evaluation import evaluate, print_evaluation
from .loop import train
from ..model import load_weights, save_weights
from ..export import write_graphs


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Train / evaluate the coarse-to-fine keypoint model.")
    ap.add_argument("--data", help="training data set (.npz from python -m uibvs_learned.training.data)")
    ap.add_argument("--test", action="append", default=[], help="held-out data set(s) (.npz); repeatable")
    ap.add_argument("--out", help="weight file to write (.pt); the card goes next to it (.yaml, .md)")
    ap.add_argument("--evaluate", metavar="WEIGHTS", help="only evaluate this weight file on --test")
    ap.add_argument("--update-card", action="store_true", help="with --evaluate: replace the held-out figures "
                                                                "in the weights' model card")
    ap.add_argument("--keypoints", default="forceps_tip,blade_centre")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--coarse-steps", type=int, default=TrainConfig.coarse_steps)
    ap.add_argument("--fine-steps", type=int, default=TrainConfig.fine_steps)
    ap.add_argument("--coarse-batch", type=int, default=TrainConfig.coarse_batch)
    ap.add_argument("--fine-batch", type=int, default=TrainConfig.fine_batch)
    ap.add_argument("--lr", type=float, default=TrainConfig.lr)
    ap.add_argument("--threads", type=int, default=None, help="torch CPU threads; 0 = choose 1 or all cores by "
                                                              "timing during training (shared machines)")
    ap.add_argument("--threshold", type=float, default=0.5, help="confidence threshold for the evaluation")
    ap.add_argument("--window-radius", type=float, default=None, metavar="PX",
                    help="with --evaluate: held-out windows' reach in the test frames' px (default: the model's "
                         "trained reach); the same value scores models of different work sizes on the same windows")
    ap.add_argument("--checkpoint", default=None, help="checkpoint file (default: OUT with .ckpt)")
    ap.add_argument("--checkpoint-every", type=int, default=200)
    ap.add_argument("--resume", action="store_true", help="continue from the checkpoint")
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    try:
        tests = {Path(t).stem: KeypointDataset.load(t) for t in args.test}
        if args.evaluate:
            model = load_weights(args.evaluate)
            evaluations = {}
            for name, ds in tests.items():
                evaluations[name] = evaluate(model, ds, args.threshold, window_radius_px=args.window_radius)
                print_evaluation(name, evaluations[name])
            if args.update_card:
                y, m = update_card(resolve_weights(args.evaluate), evaluations, model)
                print(f"updated {y} and {m}")
            return 0
        if not args.data or not args.out:
            ap.error("--data and --out are required to train (or use --evaluate WEIGHTS)")
        ds = KeypointDataset.load(args.data)
        cfg = TrainConfig(keypoints=tuple(k.strip() for k in args.keypoints.split(",") if k.strip()), seed=args.seed,
                          coarse_steps=args.coarse_steps, fine_steps=args.fine_steps, coarse_batch=args.coarse_batch,
                          fine_batch=args.fine_batch, lr=args.lr, threads=args.threads)
        H, W = ds.images.shape[1:3]
        cfg = cfg.for_work_size((W, H))           # the model works at the data's size; px settings for it
        out = Path(args.out)
        ckpt = Path(args.checkpoint) if args.checkpoint else out.with_suffix(".ckpt")
        print(f"training on {len(ds)} images {W}x{H} ({args.data}); keypoints {', '.join(cfg.keypoints)}; "
              f"{torch.get_num_threads()} threads", file=sys.stderr)
        model, report = train(ds, cfg, ckpt, args.checkpoint_every, args.resume)
        if cfg.threads == 0:
            torch.set_num_threads(max(1, os.cpu_count() or 1))
        data_meta = dict(ds.meta)
        del ds
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    save_weights(model, out, {"keypoints": list(model.keypoints), "seed": cfg.seed, "data": data_meta})
    saved = load_weights(out)                # evaluate what was written (float16 parameters)
    evaluations = {}
    for name, tds in tests.items():
        ev = evaluate(saved, tds, args.threshold)
        print_evaluation(name, ev)
        evaluations[name] = ev
    card = model_card(saved, cfg, report, data_meta, evaluations, out, args.data)
    y, m = write_card(card, out)
    graphs = write_graphs(str(out))          # what the detectors run by default (runtime: onnxruntime)
    print(f"wrote {out} ({out.stat().st_size / 1e3:.0f} kB), {y}, {m}, {', '.join(g.name for g in graphs)}; "
          f"training {card['training']['total_seconds']:.0f} s")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())


__all__ = ["main"]
