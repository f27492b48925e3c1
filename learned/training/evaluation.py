"""Held-out evaluation of a model: per-keypoint error figures (windowed keypoints over `window_set`),
image-axis angle errors, inference time, and the printout of them (docs/learned.md, evaluation).
"""
from __future__ import annotations

import os
import sys
import time

import numpy as np
import torch

from .data import KeypointDataset
from ..model import KeypointModel


def _stats(e: np.ndarray) -> dict:
    if not len(e):
        return {"n": 0}
    return {"n": int(len(e)), "median_px": round(float(np.median(e)), 3), "p95_px": round(float(np.percentile(e, 95)), 3),
            "max_px": round(float(np.max(e)), 3)}


def _keypoint_stats(err, vis, found, cerr=None) -> dict:
    return {
        "visible": int(vis.sum()),
        "found_rate": round(float(np.mean(found[vis])), 4) if vis.any() else None,
        "found": _stats(err[vis & found]),
        "all_visible": _stats(err[vis]),
        "coarse_all_visible": _stats(cerr[vis]) if cerr is not None else {"n": 0},
        "false_positive_rate": round(float(np.mean(found[~vis])), 4) if (~vis).any() else None,
        "false_positives": int(np.sum(found[~vis])),
        "hidden": int((~vis).sum()),
    }


def _angle_stats(e: np.ndarray) -> dict:
    if not len(e):
        return {"n": 0}
    return {"n": int(len(e)), "median_deg": round(float(np.median(e)), 3),
            "p95_deg": round(float(np.percentile(e, 95)), 3), "max_deg": round(float(np.max(e)), 3)}


def _angle(p_from: np.ndarray, p_to: np.ndarray) -> np.ndarray:
    d = p_to - p_from
    return np.degrees(np.arctan2(d[..., 1], d[..., 0]))


def _axis_figures(pts, truth, vis, found, names, axes: dict) -> dict:
    """Image-angle errors (deg) of the axes (name -> (from, to)) whose ends are both among `names`."""
    out = {}
    for ax, (a, b) in axes.items():
        if a not in names or b not in names:
            continue
        ia, ib = names.index(a), names.index(b)
        err = np.abs((_angle(pts[:, ia], pts[:, ib]) - _angle(truth[:, ia], truth[:, ib]) + 180.0) % 360.0 - 180.0)
        both = vis[:, ia] & vis[:, ib]
        fnd = found[:, ia] & found[:, ib]
        length = np.linalg.norm(truth[:, ib] - truth[:, ia], axis=-1)
        out[ax] = {"from": a, "to": b, "both_visible": int(both.sum()),
                   "found_rate": round(float(np.mean(fnd[both])), 4) if both.any() else None,
                   "found": _angle_stats(err[both & fnd]), "all_visible": _angle_stats(err[both]),
                   "axis_length_px": _stats(length[both])}
    return out


def window_set(model: KeypointModel, ds: KeypointDataset, seed: int = 0, radius_px: float | None = None):
    """Held-out windows: one per (image, instance) whose anchor projects into the image, centred on
    the anchor plus a random offset anywhere in the trained reach (uniform over the disc), in the
    data set's pixels (the model's `window_radius_px` is in its work px: scaled by the images'
    width / the work width). `radius_px` (data set px) replaces the reach, e.g. to score models of
    different work sizes on the same windows. Returns (image index, centres, truth (Nw, Kw, 2),
    visible (Nw, Kw))."""
    inst = dict(ds.meta.get("instances") or {})
    win = model.config.windowed
    missing = [k for k in win if k not in inst]
    if missing:
        raise ValueError(f"the data set has no instances of {missing} (scene {ds.meta.get('scene')!r})")
    cols = [[ds.names.index(n) for n in inst[k]] for k in win]
    T = np.stack([ds.keypoints[:, c] for c in cols], axis=2).astype(np.float64)      # (N, I, Kw, 2)
    V = np.stack([ds.visible[:, c] for c in cols], axis=2)                           # (N, I, Kw)
    A = T[:, :, 0]
    N, I = A.shape[:2]
    D = np.linalg.norm(A[:, :, None] - A[:, None, :], axis=-1)
    D[:, np.arange(I), np.arange(I)] = np.inf
    D = np.where(np.isfinite(D), D, np.inf)
    H, W = ds.images.shape[1:3]
    if radius_px is None:
        radius_px = model.config.window_radius_px * W / model.config.work_size[0]
    reach = np.minimum(radius_px, model.config.window_sep_frac * D.min(axis=2))
    ok = np.isfinite(A).all(-1) & (A[..., 0] >= 0) & (A[..., 0] <= W - 1) & (A[..., 1] >= 0) & (A[..., 1] <= H - 1)
    j = np.argwhere(ok)
    rng = np.random.default_rng([seed, 0x3E1D])
    rho = reach[j[:, 0], j[:, 1]] * np.sqrt(rng.random(len(j)))
    phi = rng.uniform(0, 2 * np.pi, len(j))
    centres = A[j[:, 0], j[:, 1]] + np.column_stack([rho * np.cos(phi), rho * np.sin(phi)])
    return j[:, 0], centres, T[j[:, 0], j[:, 1]], V[j[:, 0], j[:, 1]]


def evaluate(model: KeypointModel, ds: KeypointDataset, threshold: float = 0.5, batch: int = 32,
             timing_frames: int = 40, window_radius_px: float | None = None) -> dict:
    """Held-out figures per keypoint (windowed ones over the `window_set` windows, `window_radius_px`
    its reach in the data set's px), image-axis angle errors, and inference time per frame and per
    frame pair (ms). Errors are in the data set's pixels (frames of another size than the model's
    are resized by `detect` and the points mapped back)."""
    glob = model.config.global_keypoints
    H, W = ds.images.shape[1:3]
    out = {"images": len(ds), "image_size": [int(W), int(H)], "threshold": threshold, "keypoints": {},
           "data": {k: ds.meta.get(k) for k in ("recipe_name", "seed", "scene_file_sha256")}}
    gds = ds.select(glob) if glob else None
    gi = [model.keypoints.index(k) for k in glob]
    if glob:
        pts, conf, cpts = [], [], []
        for s in range(0, len(ds), batch):
            r = model.detect(list(ds.images[s:s + batch]))
            pts.append(r.points[:, gi])
            conf.append(r.confidence[:, gi])
            cpts.append(r.coarse_points[:, gi])
        pts, conf, cpts = np.concatenate(pts), np.concatenate(conf), np.concatenate(cpts)
        for k, name in enumerate(glob):
            err = np.linalg.norm(pts[:, k] - gds.keypoints[:, k], axis=-1)
            cerr = np.linalg.norm(cpts[:, k] - gds.keypoints[:, k], axis=-1)
            out["keypoints"][name] = _keypoint_stats(err, gds.visible[:, k], conf[:, k] >= threshold, cerr)
        axes = _axis_figures(pts, gds.keypoints, gds.visible, conf >= threshold, list(glob), ds.meta.get("axes") or {})
    else:
        axes = {}
    if model.config.windowed:
        idx, centres, truth, vis = window_set(model, ds, radius_px=window_radius_px)
        radius = window_radius_px if window_radius_px is not None else \
            model.config.window_radius_px * W / model.config.work_size[0]
        wp, wc = np.full(truth.shape, np.nan), np.zeros(vis.shape)
        for s in range(0, len(ds), batch):
            sel = np.flatnonzero((idx >= s) & (idx < s + batch))
            if not len(sel):
                continue
            r = model.detect_windows(list(ds.images[s:s + batch]), idx[sel] - s, centres[sel])
            wp[sel], wc[sel] = r.points, r.confidence
        found = wc >= threshold
        for k, name in enumerate(model.config.windowed):
            err = np.linalg.norm(wp[:, k] - truth[:, k], axis=-1)
            out["keypoints"][name] = _keypoint_stats(err, vis[:, k], found[:, k])
        out["windows"] = {"n": int(len(idx)), "radius_px": round(float(radius), 3),
                          "offset": f"uniform over a disc of radius min({radius:g} px, "
                          f"{model.config.window_sep_frac:g} x distance to the nearest other anchor)"}
        axes.update(_axis_figures(wp, truth, vis, found, list(model.config.windowed), ds.meta.get("axes") or {}))
    if axes:
        out["axes"] = axes
    out["inference_ms"] = inference_times(model, ds.images, timing_frames)
    return out


def inference_times(model: KeypointModel, images: np.ndarray, frames: int = 40, threads: int | None = 1) -> dict:
    """Mean wall time (ms) of `detect` for one frame and for a pair (both cameras in one batch),
    with `threads` torch threads (the plugin's default, 1); for a windowed model also of
    `detect_windows` with 3 windows per frame on a pair (three screws in both views)."""
    saved = torch.get_num_threads()
    if threads:
        torch.set_num_threads(threads)
    try:
        return _inference_times(model, images, frames)
    finally:
        torch.set_num_threads(saved)


def _inference_times(model: KeypointModel, images: np.ndarray, frames: int) -> dict:
    n = min(frames, len(images) - 1)
    model.detect([images[0]])
    model.detect([images[0], images[1 % len(images)]])
    t0 = time.perf_counter()
    for i in range(n):
        model.detect([images[i]])
    single = (time.perf_counter() - t0) / max(n, 1)
    t0 = time.perf_counter()
    for i in range(n):
        model.detect([images[i], images[i + 1]])
    pair = (time.perf_counter() - t0) / max(n, 1)
    out = {"frame": round(1e3 * single, 2), "pair": round(1e3 * pair, 2)}
    if model.config.windowed:
        H, W = images.shape[1:3]
        c = np.array([[0.4 * W, 0.5 * H], [0.55 * W, 0.6 * H], [0.45 * W, 0.75 * H]] * 2)
        ii = np.repeat([0, 1], 3)
        model.detect_windows([images[0], images[1 % len(images)]], ii, c)
        t0 = time.perf_counter()
        for i in range(n):
            model.detect_windows([images[i], images[i + 1]], ii, c)
        out["windows_pair"] = round(1e3 * (time.perf_counter() - t0) / max(n, 1), 2)
        out["windows_per_frame"] = 3
    out.update({"threads": torch.get_num_threads(), "frames_timed": n,
                "machine_load_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None})
    return out


def print_evaluation(name: str, ev: dict, stream=sys.stdout) -> None:
    print(f"held-out {name}: {ev['images']} images, threshold {ev['threshold']}", file=stream)
    print(f"  {'keypoint':14} {'visible':>7} {'found':>6} {'median':>7} {'p95':>6} {'max':>6}  "
          f"{'all vis. med/p95':>16}  {'coarse med/p95':>14}  {'false pos.':>10}", file=stream)
    for k, r in ev["keypoints"].items():
        f, a, c = r["found"], r["all_visible"], r["coarse_all_visible"]
        fr = f"{100 * r['found_rate']:5.1f}%" if r["found_rate"] is not None else "    —"
        fp = f"{100 * r['false_positive_rate']:5.1f}%" if r["false_positive_rate"] is not None else "—"
        fm = f"{f['median_px']:7.3f} {f['p95_px']:6.3f} {f['max_px']:6.2f}" if f["n"] else f"{'—':>7} {'—':>6} {'—':>6}"
        am = f"{a['median_px']:.3f}/{a['p95_px']:.3f}" if a["n"] else "—"
        cm = f"{c['median_px']:.2f}/{c['p95_px']:.2f}" if c["n"] else "—"
        print(f"  {k:14} {r['visible']:7d} {fr:>6} {fm}  {am:>16}  {cm:>14}  {fp:>10}", file=stream)
    for ax, r in (ev.get("axes") or {}).items():
        f, a = r["found"], r["all_visible"]
        fm = f"median {f['median_deg']:.2f}°, p95 {f['p95_deg']:.2f}°, max {f['max_deg']:.1f}°" if f["n"] else "—"
        am = f"{a['median_deg']:.2f}°/{a['p95_deg']:.2f}°" if a["n"] else "—"
        fr = f"{100 * r['found_rate']:.1f}%" if r["found_rate"] is not None else "—"
        print(f"  {ax} ({r['from']} -> {r['to']}, {r['both_visible']} with both visible, found {fr}): angle error "
              f"{fm}; all visible median/p95 {am}", file=stream)
    t = ev["inference_ms"]
    extra = (f"; windows: {t['windows_pair']:.1f} ms per pair with {t['windows_per_frame']} windows per frame"
             if "windows_pair" in t else "")
    print(f"  inference: {t['frame']:.1f} ms/frame, {t['pair']:.1f} ms/pair ({t['threads']} threads){extra}",
          file=stream)


__all__ = ["evaluate", "window_set", "inference_times", "print_evaluation"]
