"""Projective (numpy) simulation: pinhole cameras, a Cartesian stage and a UR10 arm with ground truth."""

from pathlib import Path as _Path

REPO_ROOT = _Path(__file__).resolve().parents[1]


def repo_relative(path) -> str:
    """`path` relative to the repository when it is inside it, so experiment results name their
    task and rig files in a way that stays valid in another clone."""
    try:
        return str(_Path(path).resolve().relative_to(REPO_ROOT))
    except ValueError:
        return str(path)
