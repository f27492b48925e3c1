"""Where the keypoint model's two networks run at inference: torch, or onnxruntime.

The nets are small (a 96×96 fine crop is ~1–2 ms), so per-call overhead matters: onnxruntime runs
them ~2× faster than torch on this CPU (`python benchmarks/learned_inference.py --runtimes`), with
the same outputs (heatmap logits within ~1e-5, points within 0.05 px). So `onnxruntime` is the
learned detectors' default and `torch` the option (and what training uses).

ONNX graphs come from the torch weights: `python -m uibvs_learned.export WEIGHTS` writes
`<weights>.<sha>.coarse.onnx` and `.fine.onnx` beside the weight file, named by the first 16 hex
digits of the weight file's SHA-256, so a graph is only ever used with the weights it was exported
from (a retrained file simply has no graph yet). Without a matching graph, `onnx_stages` exports
one in memory (~1.5 s) and says so. The shipped weights ship their graphs.
"""
from __future__ import annotations

import hashlib
import io
import sys
import warnings
from pathlib import Path

import numpy as np

RUNTIMES = ("onnxruntime", "torch")
OPSET = 17


def normalise_np(images_u8: np.ndarray) -> np.ndarray:
    """(B, H, W, 3) uint8 RGB → (B, 3, H, W) float32 in about −2..2 (as `model.normalise`)."""
    x = np.ascontiguousarray(np.asarray(images_u8).transpose(0, 3, 1, 2), dtype=np.float32)
    return (x - np.float32(127.5)) / np.float32(64.0)


def soft_argmax_np(logits: np.ndarray, stride: int) -> np.ndarray:
    """Expected input pixel (B, K, 2) of the spatial softmax of `logits` (B, K, h, w), as
    `model.soft_argmax` (cell (i, j) at stride·(i, j) + (stride − 1)/2)."""
    B, K, h, w = logits.shape
    z = logits.reshape(B, K, h * w).astype(np.float64)
    z = z - z.max(axis=-1, keepdims=True)
    p = np.exp(z)
    p = (p / p.sum(axis=-1, keepdims=True)).reshape(B, K, h, w)
    xs = np.arange(w) * stride + 0.5 * (stride - 1)
    ys = np.arange(h) * stride + 0.5 * (stride - 1)
    return np.stack([(p.sum(axis=2) * xs).sum(-1), (p.sum(axis=3) * ys).sum(-1)], axis=-1)


def weights_digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def graph_paths(weights: Path) -> dict[str, Path]:
    """Where the ONNX graphs exported from this weight file live (beside it, named by its digest)."""
    weights = Path(weights)
    stem = weights.with_suffix("")
    d = weights_digest(weights)
    return {stage: stem.parent / f"{stem.name}.{d}.{stage}.onnx" for stage in ("coarse", "fine")}


def export_graphs(model) -> dict[str, bytes]:
    """The coarse and fine nets of a `KeypointModel` as ONNX graphs (batch size free)."""
    import torch
    try:
        import onnx  # noqa: F401  (the exporter writes through it)
    except ImportError:
        raise ValueError("exporting the model to ONNX needs the onnx package (pip install 'uibvs_bt[learned]' "
                         "installs it); or set the detector's runtime: torch") from None

    shapes = {"coarse": (1, 3, model.config.coarse_size[1], model.config.coarse_size[0]),
              "fine": (1, 3, 96, 96)}
    out = {}
    model.eval()
    for stage, shape in shapes.items():
        buf = io.BytesIO()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")           # the TorchScript exporter's deprecation notice
            torch.onnx.export(getattr(model, stage), (torch.zeros(shape),), buf, input_names=["x"],
                              output_names=["logits", "presence"], dynamic_axes={"x": {0: "n"}},
                              dynamo=False, opset_version=OPSET)
        out[stage] = buf.getvalue()
    return out


class OnnxStages:
    """The coarse and fine nets as onnxruntime CPU sessions: `coarse(x)`, `fine(x)` → (logits, presence)."""

    def __init__(self, graphs: dict[str, bytes | str], threads: int | None = 1):
        try:
            import onnxruntime as ort
        except ImportError:
            raise ValueError("runtime: onnxruntime is not installed (pip install 'uibvs_bt[learned]' installs "
                             "it); or set the detector's runtime: torch") from None
        so = ort.SessionOptions()
        if threads is not None:
            so.intra_op_num_threads = int(threads)
            so.inter_op_num_threads = 1
        so.log_severity_level = 3
        self._sessions = {stage: ort.InferenceSession(g, so, providers=["CPUExecutionProvider"])
                          for stage, g in graphs.items()}

    def coarse(self, x: np.ndarray):
        return self._sessions["coarse"].run(None, {"x": x})

    def fine(self, x: np.ndarray):
        return self._sessions["fine"].run(None, {"x": x})


def onnx_stages(model, weights: Path, threads: int | None = 1) -> OnnxStages:
    """Sessions for this model: the graphs shipped beside its weight file when they match it,
    else graphs exported now (in memory)."""
    paths = graph_paths(weights) if Path(weights).is_file() else {}
    if paths and all(p.is_file() for p in paths.values()):
        return OnnxStages({k: str(p) for k, p in paths.items()}, threads)
    print(f"uibvs_learned: no ONNX graphs for {weights} yet; exporting them now (write them once with "
          f"`python -m uibvs_learned.export {weights}`)", file=sys.stderr)
    return OnnxStages(export_graphs(model), threads)
