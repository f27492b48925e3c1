"""`cone_vertex`: the geometric vertex of the homing cone, beyond its rounded tip — Hough flank
lines, refined on sub-pixel cross-sections and intersected."""
from __future__ import annotations

import math

import cv2
import numpy as np
from pydantic import Field

from uibvs_bt.interfaces import Detection, Frame, RigContext, validate_params

from ..geometry.contours import (contour_tangents, longest_run, longest_runs, outer_contour, straight_part,
                                 usable_contour, weighted_centroid)
from ..geometry.coverage import image_noise, interior_colour
from ..geometry.lines import intersect, tls_line
from ..geometry.masks import Patch
from ..geometry.sections import coverage_sections, grid_sections, MIN_SECTION_WIDTH
from ..geometry.staircase import fit_grid_flanks
from ..geometry.wedge import MIN_EDGE_SIGMA_PX, Wedge, WedgeConfig
from .common import largest_patch, TipParams, wedge_detection


class ConeVertex:
    """Geometric vertex of the yellow homing cone: flank lines (Hough + least squares) intersected beyond the rounded tip."""

    class Params(TipParams):
        exclude_tip_gap_frac: float = Field(0.8, ge=0.0, le=5.0, description="also skip this fraction of the "
                                            "rounded apex's gap to the vertex beyond the apex (the rounding "
                                            "meets the flanks ≤ 0.65 × the gap beyond it for half-angles ≤ 40°)")
        exclude_base_frac: float = Field(0.05, ge=0.0, lt=0.9, description="far end of each flank (fraction of "
                                         "its straight length from the tip) not used")
        hough_min_votes: int = Field(8, ge=1, description="Hough accumulator votes a straight edge needs")
        hough_theta_deg: float = Field(1.0, gt=0.0, le=10.0, description="Hough angle resolution (deg)")
        hough_max_lines: int = Field(10, ge=2, le=50, description="strongest distinct Hough lines considered")
        line_tol_px: float = Field(1.0, gt=0.0, description="contour points this close to a Hough line "
                                                            "support it (px)")

    name = "cone_vertex"

    def __init__(self, params=None, context: RigContext | None = None):
        p = self.params = validate_params(type(self), params)
        self.cfg = p.wedge_config(hough_min_votes=p.hough_min_votes, hough_theta_deg=p.hough_theta_deg,
                                  hough_max_lines=p.hough_max_lines, line_tol_px=p.line_tol_px)

    def detect(self, frame: Frame) -> Detection:
        p = self.params
        patch = largest_patch(frame, p, self.name, "cone-colour",
                               margin=int(math.ceil(p.edge_window_px)) + 4)
        if isinstance(patch, Detection):
            return patch
        pts = outer_contour(patch.mask)
        usable = usable_contour(patch, pts)
        centroid = weighted_centroid(patch.mask)
        w = find_wedge(patch, pts, usable, centroid, self.cfg)
        if isinstance(w, str):
            return Detection.not_found(f"{self.name}: {w}")
        return wedge_detection(w, patch)


_COS_DUPLICATE = math.cos(math.radians(3.0))
_COS_TANGENT = math.cos(math.radians(30.0))


def _hough_lines(shape, pts: np.ndarray, usable: np.ndarray, cfg: WedgeConfig):
    """Distinct straight edges of the contour, strongest first: [(unit normal, c, contour run)]."""
    edge = np.zeros(shape, np.uint8)
    up = pts[usable].astype(int)
    edge[up[:, 1], up[:, 0]] = 255
    raw = cv2.HoughLinesWithAccumulator(edge, cfg.hough_rho_px, math.radians(cfg.hough_theta_deg),
                                        cfg.hough_min_votes)
    if raw is None or len(raw) == 0:
        return f"no straight edge with more than hough_min_votes={cfg.hough_min_votes} votes"
    raw = raw.reshape(-1, 3)
    raw = raw[np.argsort(-raw[:, 2], kind="stable")]
    tang = contour_tangents(pts)
    cand = raw[: 8 * cfg.hough_max_lines]
    normals = np.array([[math.cos(theta), math.sin(theta)] for theta in cand[:, 1]])
    rho = cand[:, 0].astype(float)
    # every candidate at once: its contour points, traversed one way or the other (a straight edge
    # is traversed in one direction: this keeps the two flanks of a thin tip apart), and the
    # longest run of them
    near = (np.abs(np.stack([pts @ n for n in normals]) - cand[:, :1]) <= cfg.line_tol_px) & usable
    along = np.stack([tang @ np.array([-n[1], n[0]]) for n in normals])
    ways = (near & (along > _COS_TANGENT), near & (along < -_COS_TANGENT))
    (len0, mem0), (len1, mem1) = longest_runs(ways[0]), longest_runs(ways[1])
    first = len0 >= len1                             # the longer run; the first way on a tie
    size = np.where(first, len0, len1)
    member = np.where(first[:, None], mem0, mem1)
    # the same edge again: a Hough neighbour (parallel, its run's middle on the line) or mostly
    # the same contour points
    mid = (member @ pts) / np.maximum(size, 1)[:, None]           # sums of whole pixels: exact
    same = (np.abs(normals @ normals.T) > _COS_DUPLICATE) & (np.abs(mid @ normals.T - rho) < cfg.line_tol_px)
    mf = member.astype(np.float32)
    same |= mf @ mf.T > 0.5 * np.minimum(size[:, None], size[None, :])
    kept = []
    for k in np.flatnonzero(size >= cfg.min_flank_points):
        if kept and same[k, kept].any():
            continue
        kept.append(k)
        if len(kept) >= cfg.hough_max_lines:
            break
    lines = []
    for k in kept:
        run = longest_run(ways[0][k] if first[k] else ways[1][k])
        lines.append((normals[k].copy(), float(rho[k]), run, set(run.tolist())))
    if len(lines) < 2:
        return f"found {len(lines)} straight edge(s); a tip needs two"
    best = max(len(l[2]) for l in lines)
    return [l for l in lines if len(l[2]) >= cfg.min_support_frac * best]


_CORNER_MERGE_PX = 5.0
_MIRROR_TIE_PX = 0.15
_TIE_SUPPORT_FRAC = 0.75


def _pick_pair(lines, pts, mask, centroid, cfg: WedgeConfig, axis_dir):
    """The tip among the line pairs: (P, i, j) or a reason. Valid pairs are grouped by corner
    (intersections within 5 px) and each corner keeps its best-supported pair; the corner about
    whose bisector the contour is most mirror-symmetric wins — the vertex of an isosceles
    silhouette, whatever the cone's half-angle; near-equilateral ties (within 0.15 px) go to the
    corner whose lines meet off the patch (the rounded tip's gap), then to the narrowest."""
    slack = cfg.line_tol_px + 1.0
    h, w = mask.shape
    cands = []
    pairs = [(i, j) for i in range(len(lines)) for j in range(i + 1, len(lines))
             if len(lines[i][3] & lines[j][3]) <= 0.2 * min(len(lines[i][3]), len(lines[j][3]))]
    P, side = _pair_geometry(lines, pairs, pts, slack)
    for k, (i, j) in enumerate(pairs):
        if side[k, 0] == 0 or side[k, 1] == 0:
            continue                     # no intersection, or a support on both sides of it
        (ni, ci, ri, si), (nj, cj, rj, sj) = lines[i], lines[j]
        # each line's direction away from the tip
        us = [np.array([-n[1], n[0]]) if sd > 0 else -np.array([-n[1], n[0]])
              for n, sd in ((ni, side[k, 0]), (nj, side[k, 1]))]
        wedge = math.degrees(math.acos(float(np.clip(us[0] @ us[1], -1.0, 1.0))))
        if not cfg.min_wedge_deg <= wedge <= cfg.max_wedge_deg:
            continue
        Pk = P[k].copy()
        gap = float(np.linalg.norm(pts - Pk, axis=1).min())
        if gap > cfg.max_tip_gap_px:
            continue
        pi = np.round(Pk).astype(int)
        if gap > 1.5 and 0 <= pi[0] < w and 0 <= pi[1] < h and mask[pi[1], pi[0]]:
            continue  # the lines cross inside the patch, not at a tip
        b = us[0] + us[1]
        b /= np.linalg.norm(b)
        if (centroid - Pk) @ b <= 0:
            continue
        if axis_dir is not None and float(-b @ axis_dir) < 0.5:
            continue
        cands.append((wedge, min(len(ri), len(rj)), i, j, Pk, b, gap))
    if not cands:
        return f"no two of the {len(lines)} straight edges meet at a tip"
    corners = []   # best-supported pair per corner, strongest corners first
    for cand in sorted(cands, key=lambda c: -c[1]):
        if all(np.linalg.norm(cand[4] - k[4]) > _CORNER_MERGE_PX for k in corners):
            corners.append(cand)
    if len(corners) > 1:
        # a cone's silhouette is mirror-symmetric about the axis through its vertex, not about a
        # base corner's bisector
        edge = np.full(mask.shape, 255, np.uint8)
        ip = pts.astype(int)
        edge[ip[:, 1], ip[:, 0]] = 0
        dist = cv2.distanceTransform(edge, cv2.DIST_L2, 3)
        sym = [_mirror_error(pts, k[4], k[5], dist) for k in corners]
        best = min(sym)
        corners = [k for k, e in zip(corners, sym) if e <= best + _MIRROR_TIE_PX]
    if len(corners) > 1:
        # still tied: a cone's flanks are long straight edges, the lines that approximate a curved
        # base (an ellipse seen obliquely) are short
        strongest = max(k[1] for k in corners)
        corners = [k for k in corners if k[1] >= _TIE_SUPPORT_FRAC * strongest]
    if len(corners) > 1:
        # still tied (a near-equilateral silhouette): a rounded tip leaves a gap, sharp corners don't
        widest_gap = max(k[6] for k in corners)
        if widest_gap > 1.5:
            corners = [k for k in corners if k[6] > widest_gap - 1.0]
    _, _, i, j, P, _, _ = min(corners, key=lambda c: c[0])
    return P, i, j


def _pair_geometry(lines, pairs, pts, slack):
    """For each pair of lines: their intersection P (`intersect`, all at once; NaN where they are
    parallel) and, per line, on which side of P along the line its supporting contour run lies:
    +1 (95 % of it beyond −slack), −1 (95 % before +slack), 0 (both sides, or no P)."""
    P = np.full((len(pairs), 2), np.nan)
    side = np.zeros((len(pairs), 2), int)
    if not pairs:
        return P, side
    ij = np.array(pairs)
    A = np.array([[lines[i][0], lines[j][0]] for i, j in pairs], dtype=float)     # (M, 2, 2)
    c = np.array([[lines[i][1], lines[j][1]] for i, j in pairs], dtype=float)
    det = A[:, 0, 0] * A[:, 1, 1] - A[:, 0, 1] * A[:, 1, 0]
    solvable = np.abs(det) >= 1e-9
    if solvable.any():
        P[solvable] = np.linalg.solve(A[solvable], c[solvable][..., None])[..., 0]
    good = np.all(np.isfinite(P), axis=1)
    for col in (0, 1):
        for l in np.unique(ij[good, col]):
            k = np.flatnonzero(good & (ij[:, col] == l))
            n, run = lines[l][0], lines[l][2]
            d = np.array([-n[1], n[0]])
            tt = ((pts[run][None] - P[k][:, None]) @ d)                       # (pairs, run)
            side[k, col] = np.where(_quantiles(tt, 0.05) >= -slack, 1, np.where(_quantiles(tt, 0.95) <= slack, -1, 0))
    return P, side


def _quantiles(a: np.ndarray, q: float) -> np.ndarray:
    """np.quantile(a, q, axis=1) (its default linear method, the same arithmetic) without its
    overhead."""
    n = a.shape[1]
    h = (n - 1) * q
    i = math.floor(h)
    if h >= n - 1:
        return a.max(axis=1)
    part = np.partition(a, (i, i + 1), axis=1)
    lo, hi = part[:, i], part[:, i + 1]
    g, d = h - i, hi - lo
    return hi - d * (1 - g) if g >= 0.5 else lo + d * g


def _mirror_error(pts: np.ndarray, P: np.ndarray, b: np.ndarray, dist: np.ndarray) -> float:
    """Mean distance (px, capped at 10) from the contour mirrored about the line through P along b
    to the contour itself."""
    r = pts - P
    refl = P + 2.0 * (r @ b)[:, None] * b - r
    h, w = dist.shape
    xi, yi = np.round(refl[:, 0]).astype(int), np.round(refl[:, 1]).astype(int)
    inside = (xi >= 0) & (xi < w) & (yi >= 0) & (yi < h)
    d = np.full(len(pts), 10.0)
    d[inside] = np.minimum(dist[yi[inside], xi[inside]], 10.0)
    return float(d.mean())


def _bisector(flanks, P, centroid):
    us = []
    for n, _c in flanks:
        d = np.array([-n[1], n[0]])
        us.append(d if (centroid - P) @ d > 0 else -d)
    b = us[0] + us[1]
    return b / np.linalg.norm(b), math.degrees(math.acos(float(np.clip(us[0] @ us[1], -1.0, 1.0))))


def _section_edges(patch: Patch, P, b, flanks, s_vals, c_in, cfg: WedgeConfig, blocked, noise=None):
    """Sub-pixel points of both flanks from cross-sections perpendicular to the bisector b
    (`noise`: image_noise(patch.rgb), when known)."""
    p = np.array([-b[1], b[0]])
    Q = P + s_vals[:, None] * b
    tk = [(c - Q @ n) / (n @ p) for n, c in flanks]
    lo, hi = np.minimum(tk[0], tk[1]), np.maximum(tk[0], tk[1])
    width, mid, ok = coverage_sections(patch, Q, p, lo, hi, c_in, cfg, blocked, noise)
    e_lo = Q + (mid - width / 2)[:, None] * p
    e_hi = Q + (mid + width / 2)[:, None] * p
    first_low = (tk[0] < tk[1])[:, None]
    return np.where(first_low, e_lo, e_hi)[ok], np.where(first_low, e_hi, e_lo)[ok]


def _fit_two_flanks(edges, cfg: WedgeConfig, ref_normals=None):
    """TLS line per flank → ((n, c), (n, c)), fits, or a reason."""
    out, fits = [], []
    for k, e in enumerate(edges):
        if len(e) < cfg.min_flank_points:
            return (f"a flank has {len(e)} clean cross-sections; need min_flank_points={cfg.min_flank_points} "
                    "(occluded, low contrast, cluttered or too short)")
        fit = tls_line(e)
        if fit is None:
            return "flank line fit failed"
        n, c, rms, used, m, stt = fit
        if ref_normals is not None and n @ ref_normals[k] < 0:
            n, c = -n, -c
        out.append((n, c))
        fits.append((rms, used, m, stt))
    return out, fits


def _tip_std(flanks, fits, P) -> float:
    """Predicted standard error (px, RMS over both axes) of the flank intersection P, from each
    line fit's scatter and lever arm: σ⊥(P) = σ·√(1/N + D²/Σt²), propagated through the 2×2
    intersection. Large when the flanks are seen only far from the tip or meet at a small angle."""
    A = np.array([flanks[0][0], flanks[1][0]])
    sig = []
    for (n, _c), (rms, used, m, stt) in zip(flanks, fits):
        D = float((P - m) @ np.array([-n[1], n[0]]))
        sig.append(max(rms, MIN_EDGE_SIGMA_PX) * math.sqrt(1.0 / used + D * D / max(stt, 1e-9)))
    Ai = np.linalg.inv(A)
    cov = Ai @ np.diag(np.square(sig)) @ Ai.T
    return float(math.sqrt(max(np.trace(cov), 0.0)))


def find_wedge(patch: Patch, pts: np.ndarray, usable: np.ndarray, centroid: np.ndarray, cfg: WedgeConfig,
               axis_dir: np.ndarray | None = None, blocked: np.ndarray | None = None) -> Wedge | str:
    """Geometric tip of the patch: Hough lines on its usable contour → the flank pair → each flank
    refined by a least-squares line through sub-pixel edge points (cross-sections, excluding the
    tip and the base) → intersection. Returns a reason instead when the geometry does not hold.

    The flank pair is the narrowest valid wedge: two lines whose supporting contour runs both lie
    beyond their intersection, meeting within `max_tip_gap_px` of the contour (not inside the
    patch) with the patch's centroid inside the wedge and, if given, pointing within 60° of
    `axis_dir`."""
    if usable.sum() < 2 * cfg.min_flank_points:
        return f"only {int(usable.sum())} usable contour points"
    lines = _hough_lines(patch.mask.shape, pts, usable, cfg)
    if isinstance(lines, str):
        return lines
    pick = _pick_pair(lines, pts, patch.mask, centroid, cfg, axis_dir)
    if isinstance(pick, str):
        return pick
    P, i, j = pick
    flanks, runs = [], []
    for k in (i, j):
        n, c, run, _ = lines[k]
        if centroid @ n - c > 0:
            n, c = -n, -c       # outward normals: the centroid is inside both flanks
        flanks.append((n, c))
        runs.append(run)
    b, _ = _bisector(flanks, P, centroid)

    # extent of the straight flanks along the bisector, from the contour
    far = []
    for (n, c), run in zip(flanks, runs):
        q = pts[run]
        d = np.array([-n[1], n[0]])
        tq = (q - P) @ d
        q = straight_part(q[np.argsort(np.abs(tq))])
        far.append(float(((q - P) @ b).max()))
    apex = pts[int(np.argmin(np.linalg.norm(pts - P, axis=1)))]
    far_point = P + (1.0 - cfg.exclude_base_frac) * min(far) * b
    c_in = interior_colour(patch)
    noise = image_noise(patch.rgb)                 # the same for every set of sections of this patch

    fits = None
    for _ in range(max(1, cfg.refine_iterations)):
        gap_s = max(0.0, float((apex - P) @ b))
        s_min = gap_s + max(cfg.exclude_tip_px, cfg.exclude_tip_gap_frac * gap_s)
        s_max = float((far_point - P) @ b)
        if s_max - s_min < cfg.min_flank_points * cfg.section_step_px:
            return (f"flanks too short: {max(0.0, s_max - s_min):.1f} px left after excluding the tip "
                    f"(exclude_tip_px={cfg.exclude_tip_px:g}) and base (exclude_base_frac={cfg.exclude_base_frac:g})")
        s_vals = np.arange(s_min, s_max, cfg.section_step_px)
        e0, e1 = _section_edges(patch, P, b, flanks, s_vals, c_in, cfg, blocked, noise)
        res = _fit_two_flanks((e0, e1), cfg, [n for n, _ in flanks])
        if isinstance(res, str):
            return res
        new, fits = res
        P2 = intersect(new[0][0], new[0][1], new[1][0], new[1][1])
        if P2 is None:
            return "refined flanks are parallel"
        moved = float(np.linalg.norm(P2 - P))
        if moved > 3.0 + 2 * cfg.line_tol_px:
            return f"refined tip moved {moved:.1f} px from the Hough estimate"
        flanks, P = new, P2
        b, wedge = _bisector(flanks, P, centroid)

    if not cfg.min_wedge_deg <= wedge <= cfg.max_wedge_deg:
        return f"refined flanks meet at {wedge:.1f}°, outside [{cfg.min_wedge_deg:g}, {cfg.max_wedge_deg:g}]°"
    gap = float(np.linalg.norm(pts - P, axis=1).min())
    if gap > cfg.max_tip_gap_px + 1.0:
        return f"refined tip lies {gap:.1f} px off the patch (max_tip_gap_px={cfg.max_tip_gap_px:g})"
    w = _finish(P, b, wedge, flanks, fits, apex, cfg)
    if isinstance(w, Wedge):
        g = _grid_refine(patch, P, b, flanks, s_min, s_max, c_in, cfg, blocked, noise)
        if g is not None and np.linalg.norm(g[0] - P) <= _GRID_MAX_MOVE_PX and g[1] <= cfg.max_tip_std_px:
            w.vertex, w.tip_std_px = g[0], g[1]
    return w


_GRID_MAX_MOVE_PX = 1.5
_GRID_MAX_TILT = math.cos(math.radians(35.0))   # bisector this close to a grid axis for row sections


def _grid_refine(patch: Patch, P, b, flanks, s_min, s_max, c_in, cfg: WedgeConfig, blocked, noise=None):
    """The vertex again from sections along whole pixel rows (or columns) — the grid of an aliased
    image, whose edges `fit_grid_flanks` then models as a staircase — when the wedge's bisector is
    within 35° of a grid axis: (vertex, predicted σ), or None when that does not apply or the
    image is not aliased (its edges lie on straight lines, not on a staircase)."""
    swap = abs(b[0]) > abs(b[1])
    if max(abs(b[0]), abs(b[1])) < _GRID_MAX_TILT:
        return None
    rgb, blk = patch.rgb, blocked
    Pw, bw = P.copy(), b.copy()
    fl = [(n.copy(), c) for n, c in flanks]
    if swap:
        rgb = rgb.transpose(1, 0, 2)
        blk = None if blk is None else blk.T
        Pw, bw = Pw[::-1].copy(), bw[::-1].copy()
        fl = [(n[::-1].copy(), c) for n, c in fl]
    # rows between the two section depths (measured along the bisector)
    r0, r1 = Pw[1] + s_min * bw[1], Pw[1] + s_max * bw[1]
    rows = np.arange(math.ceil(min(r0, r1)), math.floor(max(r0, r1)) + 1)
    if len(rows) < cfg.min_flank_points:
        return None
    xs = []
    for n, c in fl:
        if abs(n[0]) < 1e-6:
            return None
        xs.append((c - n[1] * rows) / n[0])
    lo, hi = np.minimum(xs[0], xs[1]), np.maximum(xs[0], xs[1])
    # (the noise of the transposed crop is measured along its rows, the original's columns)
    W, M, ok = grid_sections(rgb, rows, lo, hi, c_in, cfg, blk, None if swap else noise)
    ok &= W >= MIN_SECTION_WIDTH
    if ok.sum() < cfg.min_flank_points:
        return None
    res = fit_grid_flanks(rows[ok].astype(float), (M - W / 2)[ok], (M + W / 2)[ok], cfg, "auto")
    if isinstance(res, str):
        return None
    _lines, tip, std, _rms, _n, model = res
    if model != "point":
        return None           # not aliased: the perpendicular sections are as good and need no grid
    return (tip[::-1].copy() if swap else tip), std


def _finish(P, b, wedge, flanks, fits, apex, cfg: WedgeConfig) -> Wedge | str:
    std = _tip_std(flanks, fits, P)
    if std > cfg.max_tip_std_px:
        return (f"tip too uncertain: predicted error {std:.2f} px > max_tip_std_px={cfg.max_tip_std_px:g} "
                "(flanks seen only far from the tip, too few, or nearly parallel)")
    return Wedge(P, -b, wedge, (fits[0][0], fits[1][0]), (fits[0][1], fits[1][1]), apex,
                 tuple((n * c, n) for n, c in flanks), std)
