"""`python -m uibvs_learned.export WEIGHTS…`: write the ONNX graphs of keypoint models beside
their weight files (see `uibvs_learned.runtime`; training calls `write_graphs` too)."""
from __future__ import annotations

from pathlib import Path

from . import resolve_weights
from .model import load_weights
from .runtime import export_graphs, graph_paths


def write_graphs(weights: str) -> list[Path]:
    """Export the graphs of a weight file beside it (removing graphs of earlier versions of it)."""
    path = resolve_weights(weights)
    model = load_weights(str(path), "cpu")
    stem = path.with_suffix("")
    for old in stem.parent.glob(f"{stem.name}.*.onnx"):
        old.unlink()
    out = []
    for stage, blob in export_graphs(model).items():
        p = graph_paths(path)[stage]
        p.write_bytes(blob)
        out.append(p)
    return out


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="Export a keypoint model's nets to ONNX beside its weight file.")
    ap.add_argument("weights", nargs="+", help="weight files or shipped names (e.g. dissector_keypoints)")
    args = ap.parse_args(argv)
    for w in args.weights:
        for p in write_graphs(w):
            print(p)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
