"""The model card written next to a weight file (.yaml and .md): what the model is, how it was trained
and on what data, its held-out figures against the issue's target, and its limits.
"""
from __future__ import annotations

import platform
from pathlib import Path

import numpy as np
import torch

from .config import REFERENCE_WIDTH, TrainConfig
from ..model import CROP_SIZE, WORK_SIZE, KeypointModel, count_parameters


LIMITS_SCREWCELL = (
    "Trained on renders of the EXP-2 screw cell only (pybullet TinyRenderer, no lens distortion, the scene file of "
    "the digest above, its three screws moved by up to 30 mm, tilted 0-25 deg, camera angle 30-150 deg); errors are "
    "against ideal projections of the geometric points, in 320x240 work pixels (a 640x480 frame is area-resized "
    "first, so its errors in its own pixels are about twice these). screw_head and screw_shank are read in a 96x96 "
    "window around the rig's `near` position: the screw meant is the one whose head is nearest it, and `near` must "
    "be within 28 work px of that head and nearer to it than 40 % of the way to any other head. The screw axis is "
    "a 5-12 px line at 320x240, so its angle from two learned points carries their errors magnified (median 0.7 deg "
    "as the rig renders, 1.7 deg randomised, tails of several degrees); the OpenCV screw_axis silhouette fit is "
    "0.6-0.8 deg median at 320x240. Occlusion is learned only roughly: a head or shank point hidden behind the "
    "screwdriver is usually still reported (false positives column, a few dozen cases), and a head mostly hidden by "
    "the shaft, with another head near the window, can be mistaken for that one (one 30 px outlier in the nominal "
    "set, `near` 12 px off).")
LIMITS = ("Trained on renders of the EXP-1 dissector scene only (pybullet TinyRenderer, no lens distortion, "
          "the scene file of the digest above); errors are against ideal projections of the geometric points. "
          "Occlusion is learned only roughly: a blade middle behind the thin forceps shaft is usually still "
          "reported (1-2 px off), and a tip hidden behind the cone or blade is sometimes mistaken for the "
          "visible end of the shaft. A keypoint whose defining parts leave the image (blade end, forceps "
          "taper) is meant to be not found. A few gross outliers remain on the randomised set (max column): "
          "backgrounds of the blade's own hue.")
TARGET_MEDIAN_PX = 1.0        # issue #6: held-out median and 95th percentile (px of the held-out frames;
                              # set at 320x240, so twice as strict for a model evaluated at 640x480)
TARGET_P95_PX = 3.0


def _description(model: KeypointModel) -> str:
    W, H = model.config.work_size
    cw, ch = model.config.coarse_size
    desc = (f"Coarse-to-fine heatmap keypoint CNN (uibvs_learned.model) working at {W}x{H} (other frame sizes are "
            f"resized to it): coarse net on the {cw}x{ch} image, fine net on {CROP_SIZE}x{CROP_SIZE} "
            "full-resolution crops, soft-argmax sub-pixel points, presence confidence per keypoint (min of both "
            "stages).")
    win = list(model.config.windowed)
    if win:
        desc += (f" Windowed keypoints {', '.join(win)}: not found by the coarse stage but by the fine net in a crop "
                 f"centred on a given position (`near`), for the instance whose {win[0]} is nearest it; "
                 f"{model.config.window_passes} passes re-centred on the found {win[0]}, confidence the minimum over "
                 f"the passes (for {', '.join(win[1:]) or 'the others'}: over the re-centred ones).")
    return desc


def model_card(model: KeypointModel, cfg: TrainConfig, report: dict, data_meta: dict, evaluations: dict,
               weights: Path, data_path: str | None) -> dict:
    W, H = model.config.work_size
    cw, ch = model.config.coarse_size
    desc = _description(model)
    win = list(model.config.windowed)
    scene = data_meta.get("scene")
    size = data_meta.get("image_size") or list(WORK_SIZE)
    regen = (f"python -m uibvs_learned.training.data{'' if scene in (None, 'dissector') else f' --scene {scene}'} "
             f"{'' if tuple(size) == tuple(WORK_SIZE) else f'--size {size[0]}x{size[1]} '}"
             f"--n {data_meta.get('n')} --seed {data_meta.get('seed')} --recipe {data_meta.get('recipe_name')} --out FILE")
    card = {
        "model": weights.stem,
        "description": desc,
        "keypoints": list(model.keypoints),
        "scene": data_meta.get("scene"),
        "scene_file_sha256": data_meta.get("scene_file_sha256"),
        "input": {"work_size": [W, H], "coarse_downsample": model.config.coarse_downsample,
                  "coarse_size": [cw, ch], "crop_size": CROP_SIZE,
                  "other_sizes": "resized to the work size; points mapped back"},
        "parameters": {"coarse": count_parameters(model.coarse), "fine": count_parameters(model.fine)},
        "weights_file_bytes": weights.stat().st_size if weights.is_file() else None,
        "training": {"config": cfg.to_dict(), "seed": cfg.seed,
                     "stages": {k: {kk: vv for kk, vv in v.items() if kk != "history"} for k, v in report.items()},
                     "total_seconds": round(sum(v["seconds"] for v in report.values()), 1),
                     "machine": f"{platform.machine()} {platform.processor() or ''}".strip(),
                     "torch": str(torch.__version__),
                     "threads": "auto (1 or all cores, by timing)" if cfg.threads == 0 else torch.get_num_threads()},
        "data": {"file": data_path, "images": data_meta.get("n"), "seed": data_meta.get("seed"),
                 "recipe": data_meta.get("recipe_name"), "scene_recipe": data_meta.get("scene_recipe"),
                 "appearance": data_meta.get("appearance"), "render_seconds": data_meta.get("render_seconds"),
                 "regenerate": regen},
        "held_out": evaluations,
        "targets": _targets(evaluations),
    }
    windowed = ({"keypoints": win, "anchor": win[0], "radius_px": model.config.window_radius_px,
                 "sep_frac": model.config.window_sep_frac, "passes": model.config.window_passes,
                 "instances": data_meta.get("instances"), "axes": data_meta.get("axes")} if win else None)
    card["limits"] = _limits({**card, "windowed": windowed})
    if win:
        card["windowed"] = windowed
    return card


def _limits(card: dict) -> str:
    """The card's limits text: the dissector's, or the screw cell's for the card's work size (at
    320x240 the text written for the first model; otherwise with its reach and axis figures)."""
    if card.get("scene") != "screwcell":
        return LIMITS
    W, H = (card.get("input") or {}).get("work_size") or WORK_SIZE
    if (W, H) == tuple(WORK_SIZE):
        return LIMITS_SCREWCELL
    radius = (card.get("windowed") or {}).get("radius_px")
    s = W / REFERENCE_WIDTH

    def axis_median(kind: str) -> str:
        vals = [ax["found"].get("median_deg") for ev in (card.get("held_out") or {}).values()
                if (ev.get("data") or {}).get("recipe_name") == kind for ax in (ev.get("axes") or {}).values()]
        vals = [v for v in vals if v is not None]
        return f"{vals[0]:.1f} deg" if vals else "?"
    return (f"Trained on renders of the EXP-2 screw cell only (pybullet TinyRenderer, no lens distortion, the scene "
            f"file of the digest above, its three screws moved by up to 30 mm, tilted 0-25 deg, camera angle 30-150 "
            f"deg), rendered at {W}x{H} (the rig's cameras); errors are against ideal projections of the geometric "
            f"points, in {W}x{H} pixels (frames of another size are resized to it first and the points mapped back). "
            f"The fine stage reads {CROP_SIZE}x{CROP_SIZE} crops of the full-resolution frame. screw_head and "
            f"screw_shank are read in a {CROP_SIZE}x{CROP_SIZE} window around the rig's `near` position: the screw "
            f"meant is the one whose head is nearest it, and `near` must be within {radius:g} px of that head "
            f"({100 * radius / np.hypot(W, H):.1f} % of the diagonal: the head must stay well inside the crop) and "
            f"nearer to it than 40 % of the way to any other head. The screw axis is a {5 * s:.0f}-{12 * s:.0f} px "
            f"line at {W}x{H}, so its angle from two learned points carries their errors magnified (median "
            f"{axis_median('nominal')} as the rig renders, {axis_median('randomised')} randomised, tails of several "
            "degrees). Occlusion is learned only roughly: a head or shank point hidden behind the screwdriver is "
            "often still reported (false positives column).")


def card_markdown(card: dict) -> str:
    lines = [f"# Model card: {card['model']}", "", card["description"], "",
             f"- keypoints: {', '.join(card['keypoints'])} (scene `{card['scene']}`)",
             f"- parameters: coarse {card['parameters']['coarse']}, fine {card['parameters']['fine']}; "
             f"file {card['weights_file_bytes']} bytes (float16)",
             f"- training: seed {card['training']['seed']}, {card['training']['total_seconds']} s wall clock, "
             f"CPU threads: {card['training']['threads']} (torch {card['training']['torch']}); machine load "
             + ", ".join(f"{k} {v.get('machine_load_5min')}" for k, v in card['training']['stages'].items())
             + " (5-min load average at the end of each stage, 2 cores)",
             f"- scene file sha256 {card.get('scene_file_sha256')}",
             f"- data: {card['data']['images']} images, seed {card['data']['seed']}, recipe "
             f"`{card['data']['recipe']}` — `{card['data']['regenerate']}`", "",
             f"## Held-out accuracy (px, at {_eval_sizes(card)})", "",
             f"Target (issue #6): median ≤ {card['targets']['median_px']} px and 95th percentile ≤ "
             f"{card['targets']['p95_px']} px over visible keypoints that are found. Visible = in the image, "
             "not occluded, and the parts defining it in view (see uibvs_learned.training.data). \"found\" = "
             "confidence ≥ threshold; \"all visible\" ignores the confidence."
             + ("" if _eval_sizes(card) == "320x240" else " The target was set at 320x240: in the pixels of larger "
                "frames it is stricter (twice at 640x480)."), "",
             "| test set | keypoint | visible | found | median | p95 | max | all visible median / p95 | false positives |",
             "|---|---|---|---|---|---|---|---|---|"]
    for tname, ev in card["held_out"].items():
        for k, r in ev["keypoints"].items():
            f, a = r["found"], r["all_visible"]
            fr = f"{100 * r['found_rate']:.1f} %" if r["found_rate"] is not None else "—"
            fp = (f"{100 * r['false_positive_rate']:.1f} % ({r.get('false_positives', '?')}/{r['hidden']})"
                  if r["false_positive_rate"] is not None else "—")
            d = ev.get("data") or {}
            lines.append(f"| {tname} ({ev['images']} img, {d.get('recipe_name', '?')}, seed {d.get('seed', '?')}) | {k} | {r['visible']} | {fr} | "
                         f"{f.get('median_px', '—')} | {f.get('p95_px', '—')} | {f.get('max_px', '—')} | "
                         f"{a.get('median_px', '—')} / {a.get('p95_px', '—')} | {fp} |")
    if any(ev.get("axes") for ev in card["held_out"].values()):
        lines += ["", "## Image axes from two keypoints (angle error, degrees)", "",
                  "Angle atan2(dv, du) from the first point to the second, against the same angle of the true "
                  "projections; over windows with both points visible (\"found\": both found).", "",
                  "| test set | axis | both visible | found | median | p95 | max | all visible median / p95 | "
                  "true axis length px (median) |", "|---|---|---|---|---|---|---|---|---|"]
        for tname, ev in card["held_out"].items():
            for ax, r in (ev.get("axes") or {}).items():
                f, a = r["found"], r["all_visible"]
                fr = f"{100 * r['found_rate']:.1f} %" if r["found_rate"] is not None else "—"
                lines.append(f"| {tname} | {ax} ({r['from']} → {r['to']}) | {r['both_visible']} | {fr} | "
                             f"{f.get('median_deg', '—')} | {f.get('p95_deg', '—')} | {f.get('max_deg', '—')} | "
                             f"{a.get('median_deg', '—')} / {a.get('p95_deg', '—')} | "
                             f"{r['axis_length_px'].get('median_px', '—')} |")
    if card.get("windowed"):
        w = card["windowed"]
        lines += ["", f"Windowed keypoints ({', '.join(w['keypoints'])}) are scored on one window per instance whose "
                      f"{w['anchor']} is in the image, centred on it plus a random offset uniform over a disc of radius "
                      f"min({w['radius_px']:g} px, {w['sep_frac']:g} × the distance to the nearest other "
                      f"{w['anchor']}): the whole reach the model was trained for, where a rig's `near` is usually "
                      "within a few px."]
    lines += ["", "## Inference time (CPU)", ""]
    for tname, ev in card["held_out"].items():
        t = ev["inference_ms"]
        extra = (f"; {t['windows_pair']} ms for {t['windows_per_frame']} windows in each frame of a pair"
                 if "windows_pair" in t else "")
        lines.append(f"- {tname}: {t['frame']} ms per frame, {t['pair']} ms per frame pair (batch of 2){extra}, "
                     f"{t['threads']} thread(s), machine load {t.get('machine_load_1min')}")
    if card.get("scene") in (None, "dissector"):
        lines.append("- `python benchmarks/learned_inference.py` compares with the OpenCV detectors on the same frames")

    lines += ["", "## Limits", "", card["limits"], ""]
    return "\n".join(lines)


def _eval_sizes(card: dict) -> str:
    """The held-out frames' size(s) (evaluations before sizes were recorded: the work size)."""
    work = (card.get("input") or {}).get("work_size") or WORK_SIZE
    sizes = []
    for ev in card["held_out"].values():
        sz = "x".join(str(v) for v in (ev.get("image_size") or work))
        if sz not in sizes:
            sizes.append(sz)
    return ", ".join(sizes) or "x".join(str(v) for v in work)


def _targets(evaluations: dict) -> dict:
    return {"median_px": TARGET_MEDIAN_PX, "p95_px": TARGET_P95_PX,
            "met": {t: {k: bool(r["found"].get("median_px", 1e9) <= TARGET_MEDIAN_PX
                                and r["found"].get("p95_px", 1e9) <= TARGET_P95_PX)
                        for k, r in ev["keypoints"].items()} for t, ev in evaluations.items()}}


def update_card(weights: Path, evaluations: dict, model: KeypointModel | None = None) -> tuple[Path, Path]:
    """Re-evaluated held-out figures into an existing card (training facts kept); with `model`
    (the weights' model) also its description and the file's size (e.g. after a copy)."""
    import yaml
    y = weights.with_suffix(".yaml")
    if not y.is_file():
        raise FileNotFoundError(f"no model card {y} to update (train with --out to write one)")
    card = yaml.safe_load(y.read_text())
    if model is not None:
        card["description"] = _description(model)
        card["weights_file_bytes"] = weights.stat().st_size
    card["held_out"] = evaluations
    card["targets"] = _targets(evaluations)
    card["limits"] = _limits(card)
    return write_card(card, weights)


def write_card(card: dict, weights: Path) -> tuple[Path, Path]:
    import yaml
    y = weights.with_suffix(".yaml")
    m = weights.with_suffix(".md")
    y.write_text("# Model card (generated by python -m uibvs_learned.training.train)\n"
                 + yaml.safe_dump(card, sort_keys=False, width=110))
    m.write_text(card_markdown(card))
    return y, m


__all__ = ["model_card", "card_markdown", "update_card", "write_card", "LIMITS", "LIMITS_SCREWCELL",
           "TARGET_MEDIAN_PX", "TARGET_P95_PX"]
