"""One self-contained HTML page of a run folder (`report.html`, `uibvs report RUN --html`).

Everything is inlined — styles, the plots and camera images as data URIs, the timeline as SVG —
so the page can be mailed or attached to an issue as one file and opens without a server or
JavaScript. It shows the summary (each servo's final error against the task's tolerance, the
stored results against the simulation's truth), the plots, the tool's path in each camera's
last key frame, the first and last frame of each servo leaf, and the event timeline.
"""
from __future__ import annotations

import base64
import html
from pathlib import Path

import numpy as np

from .layout import HTML_FILE
from .reader import RunData, leaf_segments, load_detections, load_key_frames, load_run
from .report import summarize

__all__ = ["write_html"]

# Statuses worth a mark on the timeline (the rest are RUNNING/SUCCESS/INVALID churn).
_NOTABLE = {"FAILURE": "#c62828", "STOP": "#6a1b9a", "HOLD": "#ef6c00", "REFUSE": "#c62828",
            "CLIP": "#f9a825", "STALE": "#8d6e63"}
_PALETTE = ["#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#17becf", "#d62728", "#8c564b", "#e377c2"]
_TRACK_COLOURS = [(255, 64, 64), (64, 200, 64), (64, 128, 255), (255, 160, 0), (200, 64, 255), (0, 200, 200)]

_CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;margin:24px auto;max-width:1280px;
color:#222;background:#fff;padding:0 16px}
h1{font-size:1.5em;margin-bottom:4px}h2{font-size:1.2em;border-bottom:1px solid #ddd;padding-bottom:4px;
margin-top:32px}
.status{display:inline-block;padding:2px 10px;border-radius:10px;color:#fff;font-weight:600}
.succeeded{background:#2e7d32}.failed,.error{background:#c62828}.interrupted,.running{background:#ef6c00}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;
font-size:.9em;vertical-align:top}th{background:#f5f5f5}
.pass{color:#2e7d32;font-weight:600}.fail{color:#c62828;font-weight:600}
pre{background:#f7f7f7;padding:10px;overflow-x:auto;font-size:.85em}
img{max-width:100%;border:1px solid #ddd}.frames img{width:300px}.path img{width:640px}
.muted{color:#777}
"""


def _e(x) -> str:
    return html.escape(str(x), quote=True)


def _data_uri(data: bytes, mime: str) -> str:
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _img_file(path: Path, alt: str, cls: str = "") -> str:
    mime = "image/png" if path.suffix.lower() == ".png" else "image/jpeg"
    cls_attr = f' class="{cls}"' if cls else ""
    return f'<img{cls_attr} alt="{_e(alt)}" src="{_data_uri(path.read_bytes(), mime)}">'


def _num(x, unit: str = "") -> str:
    if x is None:
        return "—"
    try:
        return f"{float(x):.4g} {unit}".rstrip()
    except (TypeError, ValueError):
        return _e(x)


def _header(run: RunData) -> str:
    res, meta = run.result, run.meta
    status = str(res.get("status", "unknown"))
    task = run.task.get("task", "?") if isinstance(run.task, dict) else "?"
    parts = [f"<h1>{_e(task)} <span class='status {_e(status)}'>{_e(status)}</span></h1>",
             f"<p class='muted'>{_e(run.run_dir)}</p><table>"]
    rows = [("reason", res.get("reason") or ""), ("task file", meta.get("task_file")),
            ("rig file", meta.get("rig_file")), ("started", meta.get("start_time")),
            ("seed", meta.get("seed"))]
    for k, v in rows:
        if v not in (None, ""):
            parts.append(f"<tr><th>{_e(k)}</th><td>{_e(v)}</td></tr>")
    parts.append("</table>")
    return "\n".join(parts)


def _servos_table(servos: list) -> str:
    if not servos:
        return "<p class='muted'>No servo leaf ran.</p>"
    rows = ["<table><tr><th>servo leaf</th><th>result</th><th>final error</th><th>tolerance</th>"
            "<th>pass</th><th>time [s]</th></tr>"]
    for s in servos:
        unit = s.get("unit", "")
        ok = bool(s.get("passed"))
        rows.append(f"<tr><td>{_e(s.get('leaf'))}</td><td>{_e(s.get('status'))}</td>"
                    f"<td>{_num(s.get('error'), unit)}</td><td>{_num(s.get('tolerance'), unit)}</td>"
                    f"<td class='{'pass' if ok else 'fail'}'>{'pass' if ok else 'FAIL'}</td>"
                    f"<td>{_num(s.get('start_s'))} – {_num(s.get('end_s'))}</td></tr>")
    rows.append("</table>")
    return "\n".join(rows)


def _stored_table(run: RunData) -> str:
    stored = run.result.get("stored") or {}
    if not stored:
        return "<p class='muted'>Nothing was stored.</p>"
    rows = ["<table><tr><th>label</th><th>axis</th><th>value</th><th>user units</th></tr>"]
    for label, entry in stored.items():
        values, units = entry.get("values") or {}, entry.get("units") or {}
        conv = entry.get("converted") or {}
        cv, cu = conv.get("values") or {}, conv.get("units") or {}
        for i, (k, v) in enumerate(values.items()):
            head = f"<td rowspan='{len(values)}'>{_e(label)}</td>" if i == 0 else ""
            rows.append(f"<tr>{head}<td>{_e(k)}</td><td>{_num(v, units.get(k, ''))}</td>"
                        f"<td>{_num(cv[k], cu.get(k, '')) if k in cv else '—'}</td></tr>")
    rows.append("</table>")
    return "\n".join(rows)


def _plots(run: RunData) -> str:
    folder = run.run_dir / "plots"
    pngs = sorted(folder.glob("*.png")) if folder.is_dir() else []
    if not pngs:
        why = run.result.get("summary", {}).get("plot_error") or "no plots in this run folder"
        return f"<p class='muted'>{_e(why)}</p>"
    return "\n".join(f"<h3>{_e(p.stem)}</h3>{_img_file(p, p.stem)}" for p in pngs)


def _tracks(detections: list[dict]) -> dict[str, dict[str, list[tuple[float, float]]]]:
    """camera → role → the role's first point over the ticks it was found."""
    out: dict[str, dict[str, list[tuple[float, float]]]] = {}
    for line in detections:
        for cam, roles in (line.get("cameras") or {}).items():
            for role, det in (roles or {}).items():
                pts = det.get("points") or []
                if pts and len(pts[0]) == 2:
                    out.setdefault(cam, {}).setdefault(role, []).append((float(pts[0][0]), float(pts[0][1])))
    return out


def _camera_paths(run: RunData, key_frames: list[dict]) -> str:
    """Each camera's last key frame with every moving detection's image path drawn on it."""
    import cv2
    last: dict[str, Path] = {}
    for e in key_frames:
        last[str(e.get("camera"))] = e["path"]
    if not last:
        return "<p class='muted'>No camera images were kept (a rig without pixels, or no servo leaf ran).</p>"
    tracks = _tracks(load_detections(run.run_dir))
    out = []
    for cam, path in sorted(last.items()):
        img = cv2.imread(str(path))
        if img is None:
            continue
        legend = []
        for i, (role, pts) in enumerate(sorted(tracks.get(cam, {}).items())):
            a = np.asarray(pts)
            if len(a) < 2 or float(np.ptp(a, axis=0).max()) < 3.0:    # static: a goal, not a path
                continue
            colour = _TRACK_COLOURS[i % len(_TRACK_COLOURS)]
            bgr = colour[::-1]
            poly = np.round(a[np.all(np.isfinite(a), axis=1)] * 4).astype(np.int32).reshape(-1, 1, 2)
            cv2.polylines(img, [poly], False, bgr, 1, cv2.LINE_AA, shift=2)
            cv2.circle(img, tuple(int(v) for v in poly[0, 0]), 12, bgr, 1, cv2.LINE_AA, shift=2)
            legend.append(f"<span style='color:rgb{colour}'>■</span> {_e(role)} ({len(a)} detections, "
                          f"start circled)")
        ok, jpg = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 85])
        if not ok:
            continue
        caption = "; ".join(legend) or "no detection moved in this camera"
        src = _data_uri(jpg.tobytes(), "image/jpeg")
        out.append(f'<figure class="path"><img alt="path in {_e(cam)}" src="{src}">'
                   f"<figcaption><b>{_e(cam)}</b>: {caption}</figcaption></figure>")
    return "\n".join(out)


def _key_frames(key_frames: list[dict]) -> str:
    if not key_frames:
        return "<p class='muted'>No key frames (they are kept for servo leaves on rigs with camera images).</p>"
    groups: list[tuple[str, list[dict]]] = []       # one per run of a leaf: its first and last frames
    for e in key_frames:
        leaf = str(e.get("leaf"))
        if groups and groups[-1][0] == leaf and not (e.get("which") == "first" and any(
                x.get("which") == "last" for x in groups[-1][1])):
            groups[-1][1].append(e)
        else:
            groups.append((leaf, [e]))
    out = []
    for leaf, entries in groups:
        out.append(f"<h3>{_e(leaf)}</h3><div class='frames'>")
        for e in entries:
            out.append(f"<figure style='display:inline-block;margin:4px'>{_img_file(e['path'], e['file'])}"
                       f"<figcaption>{_e(e.get('which'))} · {_e(e.get('camera'))} · tick {_e(e.get('tick'))}"
                       f" · t = {_num(e.get('time_s'), 's')}</figcaption></figure>")
        out.append("</div>")
    return "\n".join(out)


def _leaf_spans(run: RunData) -> list[tuple[float, float, str]]:
    """(start, end, leaf) in run time; a span lasts until the next one starts."""
    t = run.ticks.get("time_s")
    if t is None or not len(t):
        return []
    return [(float(t[a]), float(t[b + 1] if b + 1 < len(t) else t[b]), leaf)
            for a, b, leaf in leaf_segments(list(run.ticks.get("leaf") or []))]


def _timeline_svg(run: RunData) -> str:
    """One row per leaf (in order of first activity), a bar where it was the active leaf; marks
    for failures, stops, holds, refusals, clips and stale frames."""
    spans = [s for s in _leaf_spans(run) if s[2]]
    if not spans:
        return "<p class='muted'>No ticks were recorded.</p>"
    rows: list[str] = []
    for _, _, leaf in spans:
        if leaf not in rows:
            rows.append(leaf)
    passed = {s.get("leaf"): bool(s.get("passed")) for s in run.result.get("servos") or []}
    t0 = min(s[0] for s in spans)
    t1 = max(max(s[1] for s in spans), t0 + 1e-9)
    label_w, plot_w, row_h = 220, 900, 16
    height = row_h * len(rows) + 40
    x = lambda t: label_w + (float(t) - t0) / (t1 - t0) * plot_w          # noqa: E731
    parts = [f"<svg xmlns='http://www.w3.org/2000/svg' width='{label_w + plot_w + 20}' height='{height}' "
             f"font-family='sans-serif' font-size='11'>"]
    for i, leaf in enumerate(rows):
        y = i * row_h + 4
        parts.append(f"<text x='{label_w - 6}' y='{y + 11}' text-anchor='end'>{_e(leaf[:34])}</text>")
    for a, b, leaf in spans:
        i = rows.index(leaf)
        colour = {True: "#2e7d32", False: "#c62828"}.get(passed.get(leaf), _PALETTE[i % len(_PALETTE)])
        w = max(x(b) - x(a), 1.0)
        parts.append(f"<rect x='{x(a):.1f}' y='{i * row_h + 5}' width='{w:.1f}' height='{row_h - 4}' "
                     f"fill='{colour}' opacity='0.75'><title>{_e(leaf)}: {a:.3f}–{b:.3f} s</title></rect>")
    for ev in run.events:
        colour = _NOTABLE.get(str(ev.get("status")))
        if colour is None or not np.isfinite(float(ev.get("time_s", np.nan))):
            continue
        xe = x(min(max(float(ev["time_s"]), t0), t1))
        parts.append(f"<line x1='{xe:.1f}' x2='{xe:.1f}' y1='2' y2='{height - 30}' stroke='{colour}' "
                     f"stroke-width='1.5'><title>{_e(ev.get('status'))} {_e(ev.get('node'))}: "
                     f"{_e(ev.get('message', ''))}</title></line>")
    base = height - 24
    parts.append(f"<line x1='{label_w}' x2='{label_w + plot_w}' y1='{base}' y2='{base}' stroke='#999'/>")
    for k in range(6):
        tk = t0 + k * (t1 - t0) / 5
        parts.append(f"<text x='{x(tk):.1f}' y='{base + 14}' text-anchor='middle'>{tk:.3g} s</text>")
    parts.append("</svg>")
    legend = " ".join(f"<span style='color:{c}'>|</span> {s}" for s, c in _NOTABLE.items())
    return ("\n".join(parts) + f"<p class='muted'>Bars: the active leaf (servo leaves green when they "
            f"passed their tolerance, red when not). Marks: {legend}.</p>")


def _events_table(run: RunData) -> str:
    if not run.events:
        return "<p class='muted'>No events.</p>"
    rows = ["<table><tr><th>time [s]</th><th>node</th><th>status</th><th>message</th></tr>"]
    for ev in run.events:
        status = str(ev.get("status", ""))
        style = f" style='color:{_NOTABLE[status]}'" if status in _NOTABLE else ""
        rows.append(f"<tr{style}><td>{_num(ev.get('time_s'))}</td><td>{_e(ev.get('node'))}</td>"
                    f"<td>{_e(status)}</td><td>{_e(ev.get('message', ''))}</td></tr>")
    rows.append("</table>")
    return (f"<details><summary>all {len(run.events)} events</summary>" + "\n".join(rows) + "</details>")


def write_html(run_dir: Path | str) -> Path:
    """Write `report.html` into the run folder (replacing an older one) and return its path."""
    run = load_run(run_dir)
    key_frames = load_key_frames(run.run_dir)
    sections = [
        _header(run),
        "<h2>Servo leaves against the task's tolerances</h2>", _servos_table(run.result.get("servos") or []),
        "<h2>Stored results</h2>", _stored_table(run),
        "<h2>Summary</h2>", f"<pre>{_e(summarize(run.run_dir))}</pre>",
        "<h2>Timeline</h2>", _timeline_svg(run), _events_table(run),
        "<h2>Plots</h2>", _plots(run),
        "<h2>Tool path in each camera</h2>", _camera_paths(run, key_frames),
        "<h2>Key frames: first and last frame of each servo leaf</h2>", _key_frames(key_frames),
    ]
    title = run.task.get("task", "run") if isinstance(run.task, dict) else "run"
    page = (f"<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<title>{_e(title)} — {_e(run.run_dir.name)}</title><style>{_CSS}</style></head><body>\n"
            + "\n".join(sections) + "\n</body></html>\n")
    path = run.run_dir / HTML_FILE
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(page, encoding="utf-8")
    tmp.replace(path)
    return path
