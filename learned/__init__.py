"""Learned keypoint detectors (issue #6): domain-randomised training data from the rendered
scenes, a small coarse-to-fine heatmap CNN (torch), its training, and detector plugins.

    python -m uibvs_learned.training.data  --n 6000 --out runs/learned/train.npz     # render a data set
    python -m uibvs_learned.training.train --data runs/learned/train.npz ...         # train, evaluate, ship

Shipped weights: `dissector_keypoints` (EXP-1: forceps_tip, blade_centre) and
`screwcell_keypoints` (EXP-2: tool_tip, and screw_head / screw_shank read in a window around a
screw's approximate image position — `--scene screwcell` for the data; detectors
`learned_keypoint` and `learned_axis`, rig rigs/screwcell_learned.yaml).

Importing this package (or `uibvs_learned.training.data`, or `uibvs_learned.plugin` for the registry)
does not import torch: only building a model or a learned detector does.
"""
from __future__ import annotations

from pathlib import Path

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"
DEFAULT_WEIGHTS = "dissector_keypoints"      # name in WEIGHTS_DIR (".pt" optional) or a path


def resolve_weights(name_or_path: str | Path) -> Path:
    """A weight file from a path, or a name of a shipped file in `WEIGHTS_DIR` (with or without
    ".pt"). Returns the path even when it does not exist (the loader says what is missing)."""
    p = Path(name_or_path).expanduser()
    if p.is_file():
        return p
    for cand in (WEIGHTS_DIR / p, WEIGHTS_DIR / f"{p}.pt"):
        if cand.is_file():
            return cand
    return p


def shipped_weights() -> list[str]:
    """Names of the weight files shipped in `WEIGHTS_DIR`."""
    return sorted(p.stem for p in WEIGHTS_DIR.glob("*.pt"))


__all__ = ["WEIGHTS_DIR", "DEFAULT_WEIGHTS", "resolve_weights", "shipped_weights"]
