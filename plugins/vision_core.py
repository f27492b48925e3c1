"""Segmentation and sub-pixel geometry shared by the OpenCV detectors in `vision.py`.

Conventions: images are RGB uint8 (H, W, 3); HSV follows OpenCV (H 0–179, S and V 0–255); point
coordinates are (u, v) = (column, row) floats with (0, 0) the centre of the top-left pixel, which
is what `cv2.moments`, `cv2.findContours`, `cv2.HoughLines` and `cv2.remap` use as well.

Sub-pixel accuracy comes from the colours, not from the thresholded mask: the HSV mask only finds
the patch and seeds the geometry. Colours are then turned into coverage (the fraction of a pixel
the object covers) by projecting them onto the inside→outside colour difference, which is linear
under anti-aliasing and blur: centroids weight the boundary pixels by it, and tips come from
cross-sections whose coverage integral (chord length) and first moment (chord middle) locate both
flanks at once (`_coverage_sections`).

Colours are turned into coverage by `mix_coverage`: against one inside colour (flat), or — for a
lit 3-D object, the default — as the object's chromaticity at any brightness plus the local
background, which is exact across a shading gradient; `grid_sections` also handles a row whose
two ends see different backgrounds (the object in front of a scene edge).

Tip finders: `find_wedge` (Hough lines on the contour pick the flank pair at any orientation;
the cone; perpendicular cross-sections, refined along pixel rows on aliased images),
`find_taper` (principal axis → narrow end → sections along whole pixel rows; slender tapers) and
`find_symmetric_taper` (a few-pixel taper in front of a strip: a shadow). `fit_grid_flanks` fits
the two edge lines from row chords: least squares for anti-aliased images, or, for aliased ones
(point-sampled renderers: every edge a half-pixel staircase), the lines consistent with the
staircase and with the pixel counts of the rows at the tip. `plate_top_middle` finds the middle
of an upright plate's top face from its outline.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

# -- frames and masks ---------------------------------------------------------------------------


def frame_rgb(frame, detector: str) -> np.ndarray | str:
    """The frame's RGB uint8 (H, W, 3) image, or the reason it cannot be used."""
    img = getattr(frame, "image", None)
    cam = getattr(frame, "camera", "?")
    if img is None:
        return (f"{detector} needs an image, but the frame from camera {cam!r} has none (a projective "
                "camera gives only projections; use a rendered or real camera)")
    img = np.asarray(img)
    if img.ndim != 3 or img.shape[2] != 3:
        return f"{detector}: expected an RGB image of shape (H, W, 3), got shape {img.shape} from {cam!r}"
    if img.dtype != np.uint8:
        return f"{detector}: expected a uint8 RGB image, got dtype {img.dtype} from {cam!r}"
    if min(img.shape[:2]) < 8:
        return f"{detector}: image {img.shape[1]}x{img.shape[0]} is too small"
    return np.ascontiguousarray(img)


def hsv_image(rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)


def hsv_mask(hsv: np.ndarray, low, high) -> np.ndarray:
    """uint8 mask (0/255) of the pixels inside the HSV box [low, high] (inclusive)."""
    return cv2.inRange(hsv, np.array(low, np.uint8), np.array(high, np.uint8))


def _disk(diameter_px: int) -> np.ndarray:
    d = max(1, int(diameter_px))
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (d, d))


def morphology(mask: np.ndarray, open_px: int = 0, close_px: int = 0) -> np.ndarray:
    """Opening (drops specks narrower than open_px) then closing (fills gaps narrower than close_px)."""
    if open_px > 1:
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, _disk(open_px))
    if close_px > 1:
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, _disk(close_px))
    return mask


def dilate(mask: np.ndarray, px: float) -> np.ndarray:
    r = int(math.ceil(px))
    return mask if r <= 0 else cv2.dilate(mask, _disk(2 * r + 1))


# -- patches -------------------------------------------------------------------------------------


@dataclass
class Patch:
    """One connected patch, cut out of the image with a margin: `mask` (uint8 0/1) and `rgb`
    (float32) share the crop; (x0, y0) is the crop's top-left pixel in the full image."""

    mask: np.ndarray
    rgb: np.ndarray
    x0: int
    y0: int
    area: int
    image_shape: tuple[int, int]

    @property
    def offset(self) -> np.ndarray:
        return np.array([self.x0, self.y0], dtype=float)


def components(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Labels image and stats (label, x, y, w, h, area) of the 8-connected patches, largest first."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    if n <= 1:
        return labels, np.zeros((0, 6), dtype=np.int64)
    rows = np.column_stack([np.arange(1, n), stats[1:, :5]])
    return labels, rows[np.argsort(-rows[:, 5], kind="stable")]


def cut_patch(rgb: np.ndarray, labels: np.ndarray, row: np.ndarray, margin: int) -> Patch:
    label, x, y, w, h, area = (int(v) for v in row)
    H, W = labels.shape
    x0, y0 = max(0, x - margin), max(0, y - margin)
    x1, y1 = min(W, x + w + margin), min(H, y + h + margin)
    mask = (labels[y0:y1, x0:x1] == label).astype(np.uint8)
    return Patch(mask, rgb[y0:y1, x0:x1].astype(np.float32), x0, y0, area, (H, W))


def too_small_reason(kind: str, stats: np.ndarray, min_area: int) -> str | None:
    if len(stats) == 0:
        return f"no {kind} pixels in the image"
    if stats[0, 5] < min_area:
        return f"largest {kind} patch has {int(stats[0, 5])} px < min_area_px={min_area}"
    return None


def soft_weights(patch: Patch, band_px: int = 2, min_contrast: float = 12.0) -> np.ndarray:
    """Per-pixel coverage of the patch: 1 inside, the colour-interpolated fraction in a band of
    `band_px` around the mask boundary, 0 outside. Makes moments sub-pixel accurate whatever the
    HSV thresholds cut through the anti-aliased edge. Falls back to the binary mask when the
    inside and outside colours are too alike."""
    m = patch.mask
    k = np.ones((3, 3), np.uint8)
    inner = cv2.erode(m, k, iterations=band_px)
    grown = cv2.dilate(m, k, iterations=band_px)
    ring = cv2.dilate(m, k, iterations=band_px + 2) & (1 - grown)
    if inner.sum() < 3 or ring.sum() < 3:
        return m.astype(np.float32)
    band = (grown > 0) & (inner == 0)
    yb, xb = np.nonzero(band)
    c_in = _planar_colour(patch.rgb, inner > 0, xb, yb)
    c_out = _planar_colour(patch.rgb, ring > 0, xb, yb)
    d = c_in - c_out
    dd = np.einsum("ij,ij->i", d, d)
    if np.median(dd) < min_contrast ** 2:
        return m.astype(np.float32)
    w = inner.astype(np.float32)
    w[yb, xb] = np.clip(np.einsum("ij,ij->i", patch.rgb[yb, xb] - c_out, d) / np.maximum(dd, 1e-9), 0.0, 1.0)
    return w


def _planar_colour(rgb: np.ndarray, where: np.ndarray, xq: np.ndarray, yq: np.ndarray) -> np.ndarray:
    """Colour of the `where` pixels as a plane c(x, y) (lighting gradients), fitted with one round
    of trimming, evaluated at (xq, yq)."""
    ys, xs = np.nonzero(where)
    col = rgb[ys, xs]
    if len(xs) < 12:
        return np.broadcast_to(np.median(col, axis=0), (len(xq), 3))
    cx, cy = xs.mean(), ys.mean()
    X = np.column_stack([np.ones(len(xs)), xs - cx, ys - cy])
    sel = np.ones(len(xs), bool)
    for _ in range(2):
        coef, *_ = np.linalg.lstsq(X[sel], col[sel], rcond=None)
        res = np.linalg.norm(col - X @ coef, axis=1)
        new = res <= 3.0 * max(float(np.median(res)), 1.0)
        if new.sum() < 12:
            break
        sel = new
    return np.column_stack([np.ones(len(xq)), xq - cx, yq - cy]) @ coef


def weighted_centroid(weights: np.ndarray) -> np.ndarray | None:
    mo = cv2.moments(weights.astype(np.float32))
    if mo["m00"] <= 0:
        return None
    return np.array([mo["m10"] / mo["m00"], mo["m01"] / mo["m00"]])


def principal_axis(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Centroid, unit major-axis direction and elongation (sqrt of the eigenvalue ratio) of a mask."""
    mo = cv2.moments(mask.astype(np.uint8), binaryImage=True)
    c = np.array([mo["m10"] / mo["m00"], mo["m01"] / mo["m00"]])
    cov = np.array([[mo["mu20"], mo["mu11"]], [mo["mu11"], mo["mu02"]]]) / mo["m00"]
    vals, vecs = np.linalg.eigh(cov)
    return c, vecs[:, 1], float(math.sqrt(vals[1] / max(vals[0], 1e-9)))


def outer_contour(mask: np.ndarray) -> np.ndarray:
    """Outer boundary pixels (N, 2) float, in contour order."""
    cs, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not cs:
        return np.zeros((0, 2))
    c = max(cs, key=len)
    return c.reshape(-1, 2).astype(float)


def usable_contour(patch: Patch, pts: np.ndarray) -> np.ndarray:
    """Contour points that are real edges of the object, i.e. not where the image border cuts it."""
    H, W = patch.image_shape
    gx, gy = pts[:, 0] + patch.x0, pts[:, 1] + patch.y0
    return (gx > 0) & (gx < W - 1) & (gy > 0) & (gy < H - 1)


# -- wedges: two straight edges meeting at a tip -------------------------------------------------


# cross-section sanity limits
_AWAY_FRAC, _AWAY_COVERAGE = 0.5, 0.15   # beyond max(1.5, 0.5·R) px outside the edges coverage must be < 0.15
_END_DIFF_MIN, _END_DIFF_FRAC = 10.0, 0.1  # both ends' colours within max(10, 0.1 × contrast)
_COS_DUPLICATE = math.cos(math.radians(3.0))
_MIN_EDGE_SIGMA_PX = 0.03   # floor on a flank fit's scatter (sub-pixel edges are not better than this)
_COS_TANGENT = math.cos(math.radians(30.0))


@dataclass(frozen=True)
class WedgeConfig:
    hough_rho_px: float = 1.0
    hough_theta_deg: float = 1.0
    hough_min_votes: int = 8
    hough_max_lines: int = 10
    line_tol_px: float = 1.0
    min_flank_points: int = 6
    min_wedge_deg: float = 4.0
    max_wedge_deg: float = 120.0
    max_tip_gap_px: float = 15.0
    exclude_tip_px: float = 8.0
    exclude_tip_gap_frac: float = 0.0   # also exclude this × the apex's gap to the vertex beyond the apex
    exclude_base_frac: float = 0.15
    edge_window_px: float = 5.0
    min_contrast: float = 15.0
    refine_iterations: int = 2
    section_step_px: float = 1.0
    max_tip_std_px: float = 0.5
    min_support_frac: float = 0.2     # lines with less support than this × the best are not flanks
    shaded: bool = True               # coverage from the shaded (chromaticity) model, see mix_coverage


@dataclass
class Wedge:
    """The geometric tip of a wedge: intersection of two refined flank lines (crop coordinates)."""

    vertex: np.ndarray            # (2,)
    pointing: np.ndarray          # unit vector from the wedge's inside towards the vertex
    wedge_deg: float              # angle between the two flanks
    rms_px: tuple[float, float]   # residual of each flank's line fit
    n_points: tuple[int, int]     # sub-pixel edge points used per flank
    apex: np.ndarray              # contour point nearest the vertex (the rounded apex)
    lines: tuple                  # ((point, unit outward normal), ...) per flank
    tip_std_px: float = 0.0       # predicted standard error of the vertex


def _longest_run(flags: np.ndarray, max_gap: int = 2) -> np.ndarray:
    """Indices of the longest circular run of True in `flags`, bridging gaps of ≤ max_gap."""
    idx = np.flatnonzero(flags)
    n = flags.size
    if idx.size == 0:
        return idx
    nxt = np.diff(idx, append=idx[0] + n)
    breaks = np.flatnonzero(nxt > max_gap + 1)
    if breaks.size == 0:
        return idx
    start = (breaks[-1] + 1) % idx.size
    order = np.roll(idx, -start)
    gaps = np.roll(nxt, -start)
    cuts = np.flatnonzero(gaps > max_gap + 1) + 1
    runs = np.split(order, cuts[:-1])
    return max(runs, key=len)


def _intersect(n1, c1, n2, c2) -> np.ndarray | None:
    A = np.array([n1, n2], dtype=float)
    det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    if abs(det) < 1e-9:
        return None
    return np.linalg.solve(A, np.array([c1, c2], dtype=float))


def _tls_line(points: np.ndarray, iterations: int = 4):
    """Total-least-squares line n·x = c through points, trimming residuals beyond 3 robust σ:
    (n, c, rms, kept, centroid of the kept points, Σ of their squared positions along the line)."""
    keep = np.ones(len(points), bool)
    n = c = None
    for _ in range(iterations):
        if keep.sum() < 3:
            return None
        p = points[keep]
        m = p.mean(axis=0)
        _, vecs = np.linalg.eigh(np.cov((p - m).T))
        n = vecs[:, 0]
        c = float(n @ m)
        r = points @ n - c
        sigma = 1.4826 * np.median(np.abs(r[keep]))
        new = np.abs(r) <= max(3.0 * sigma, 0.15)
        if np.array_equal(new, keep) or new.sum() < 3:
            break
        keep = new
    p = points[keep]
    r = p @ n - c
    m = p.mean(axis=0)
    t = (p - m) @ np.array([-n[1], n[0]])
    return n, c, float(np.sqrt(np.mean(r ** 2))), int(keep.sum()), m, float(t @ t)


def _straight_part(q: np.ndarray, kink_px: float = 1.0) -> np.ndarray:
    """The straight stretch of contour points q (sorted from the tip outward): a line through the
    nearer 60 % is followed outward until three consecutive points leave it by more than kink_px
    (where a taper turns into the shaft, or a flank into the base)."""
    if len(q) < 5:
        return q
    seed = q[: max(3, int(0.6 * len(q)))]
    m = seed.mean(axis=0)
    _, vecs = np.linalg.eigh(np.cov((seed - m).T))
    off = np.abs((q - m) @ vecs[:, 0]) > kink_px
    for i in range(len(seed), len(q) - 2):
        if off[i] and off[i + 1] and off[i + 2]:
            return q[:i]
    return q


def _contour_tangents(pts: np.ndarray, k: int = 3) -> np.ndarray:
    """Unit tangent of a closed contour at each point (chord over ±k points), in contour order."""
    if len(pts) < 2 * k + 1:
        k = max(1, len(pts) // 3)
    t = np.roll(pts, -k, axis=0) - np.roll(pts, k, axis=0)
    return t / np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)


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
    tang = _contour_tangents(pts)
    lines = []
    for rho, theta, _votes in raw[: 8 * cfg.hough_max_lines]:
        n = np.array([math.cos(theta), math.sin(theta)])
        near = (np.abs(pts @ n - rho) <= cfg.line_tol_px) & usable
        along = tang @ np.array([-n[1], n[0]])
        # a straight edge is traversed in one direction: this keeps the two flanks of a thin tip apart
        runs = [_longest_run(near & (along > _COS_TANGENT)), _longest_run(near & (along < -_COS_TANGENT))]
        run = max(runs, key=len)
        if run.size < cfg.min_flank_points:
            continue
        mid = pts[run].mean(axis=0)
        rs = set(run.tolist())
        if any((abs(n @ o[0]) > _COS_DUPLICATE and abs(o[0] @ mid - o[1]) < cfg.line_tol_px)
               or len(rs & o[3]) > 0.5 * min(len(rs), len(o[3])) for o in lines):
            continue  # the same edge again (a Hough neighbour, or mostly the same contour points)
        lines.append((n, float(rho), run, rs))
        if len(lines) >= cfg.hough_max_lines:
            break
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
    for i in range(len(lines)):
        for j in range(i + 1, len(lines)):
            (ni, ci, ri, si), (nj, cj, rj, sj) = lines[i], lines[j]
            if len(si & sj) > 0.2 * min(len(si), len(sj)):
                continue
            P = _intersect(ni, ci, nj, cj)
            if P is None or not np.all(np.isfinite(P)):
                continue
            us = []
            for n, run in ((ni, ri), (nj, rj)):          # both supports beyond the intersection
                d = np.array([-n[1], n[0]])
                tt = (pts[run] - P) @ d
                if np.quantile(tt, 0.05) >= -slack:
                    us.append(d)
                elif np.quantile(tt, 0.95) <= slack:
                    us.append(-d)
                else:
                    break
            if len(us) < 2:
                continue
            wedge = math.degrees(math.acos(float(np.clip(us[0] @ us[1], -1.0, 1.0))))
            if not cfg.min_wedge_deg <= wedge <= cfg.max_wedge_deg:
                continue
            gap = float(np.linalg.norm(pts - P, axis=1).min())
            if gap > cfg.max_tip_gap_px:
                continue
            pi = np.round(P).astype(int)
            if gap > 1.5 and 0 <= pi[0] < w and 0 <= pi[1] < h and mask[pi[1], pi[0]]:
                continue  # the lines cross inside the patch, not at a tip
            b = us[0] + us[1]
            b /= np.linalg.norm(b)
            if (centroid - P) @ b <= 0:
                continue
            if axis_dir is not None and float(-b @ axis_dir) < 0.5:
                continue
            cands.append((wedge, min(len(ri), len(rj)), i, j, P, b, gap))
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


def _interior_colour(patch: Patch) -> np.ndarray:
    k = np.ones((3, 3), np.uint8)
    for it in (2, 1, 0):
        core = cv2.erode(patch.mask, k, iterations=it) if it else patch.mask
        if core.sum() >= 10 or it == 0:
            return np.median(patch.rgb[core > 0], axis=0)
    return np.median(patch.rgb[patch.mask > 0], axis=0)  # pragma: no cover


def _bisector(flanks, P, centroid):
    us = []
    for n, _c in flanks:
        d = np.array([-n[1], n[0]])
        us.append(d if (centroid - P) @ d > 0 else -d)
    b = us[0] + us[1]
    return b / np.linalg.norm(b), math.degrees(math.acos(float(np.clip(us[0] @ us[1], -1.0, 1.0))))


def image_noise(rgb: np.ndarray) -> float:
    """Robust per-channel pixel-noise σ of an image (from horizontal neighbour differences, so
    edges, a minority, do not count)."""
    if rgb.shape[1] < 2:
        return 0.0
    d = np.abs(np.diff(rgb, axis=1))
    return float(1.4826 * np.median(d) / math.sqrt(2.0))


_MIN_CHROMA_SIN = 0.15   # shaded model only where object and background colours differ in hue/saturation


def mix_coverage(prof: np.ndarray, c_out: np.ndarray, c_in: np.ndarray, shaded: bool):
    """Coverage of the object in colours `prof` (..., 3) seen against background `c_out` (same
    shape): (coverage, residual, gain), gain = coverage change per unit of colour noise.

    Flat model: coverage = projection of (colour − outside) onto (inside − outside). Shaded model
    (a lit 3-D object: one chromaticity, any brightness; colours mix linearly): colour = α·ĉ +
    γ·outside with ĉ the object's unit colour direction, coverage = 1 − γ whatever the brightness
    α — exact under blur and anti-aliasing even across a shading gradient. Where ĉ and the
    outside colour are nearly parallel (sin < 0.15, e.g. a shadow on its own surface) the flat
    model is used."""
    d = c_in - c_out
    dd = np.maximum(np.einsum("...c,...c->...", d, d), 1e-9)
    diff = prof - c_out
    cov = np.einsum("...c,...c->...", diff, d) / dd
    resid = np.linalg.norm(diff - cov[..., None] * d, axis=-1)
    gain = 1.0 / np.sqrt(dd)
    if not shaded:
        return cov, resid, gain
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    ao = c_out @ a
    oo = np.maximum(np.einsum("...c,...c->...", c_out, c_out), 1e-9)
    det = oo - ao * ao
    sin = np.sqrt(np.maximum(det, 0.0) / oo)
    use = sin >= _MIN_CHROMA_SIN
    det = np.where(use, det, 1.0)
    ap = prof @ a
    op = np.einsum("...c,...c->...", prof, c_out)
    gamma = (op - ao * ap) / det
    alpha = ap - gamma * ao
    res2 = np.linalg.norm(prof - alpha[..., None] * a - gamma[..., None] * c_out, axis=-1)
    return (np.where(use, 1.0 - gamma, cov), np.where(use, res2, resid),
            np.where(use, 1.0 / (np.sqrt(oo) * np.maximum(sin, 1e-3)), gain))


def _coverage_sections(patch: Patch, Q: np.ndarray, p: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                       c_in: np.ndarray, cfg: WedgeConfig, blocked: np.ndarray | None):
    """Width and middle of the object along parallel cross-sections: (width, mid, ok) per section.

    Section k runs through Q[k] along p; the object is expected between offsets lo[k] and hi[k]
    and the section is sampled from lo − R to hi + R (R = `edge_window_px`). Colours are turned
    into coverage by projecting them onto (inside − outside), the outside colour interpolated
    between the section's two ends. The coverage integral is the chord length and its first
    moment the chord's middle; along straight flanks both are linear in the section position, so
    a symmetric blur leaves them exact and the chord ends middle ± width/2 lie on the flanks, even
    where the object is narrower than the blur. A uniform error in the inside colour only scales
    the widths, which does not move the point where they reach zero. Sections that cross anything
    the two colours do not explain, leave the crop, touch a blocked pixel, or see coverage beyond
    blur beyond the measured edges are marked not ok."""
    R = cfg.edge_window_px
    length = hi - lo + 2 * R
    K = int(math.ceil(length.max() / 0.5)) + 1
    frac = np.linspace(0.0, 1.0, K)
    t = (lo - R)[:, None] + length[:, None] * frac[None, :]
    xy = Q[:, None, :] + t[:, :, None] * p
    h, w = patch.mask.shape
    ok = np.all((xy[..., 0] >= 0) & (xy[..., 0] <= w - 1) & (xy[..., 1] >= 0) & (xy[..., 1] <= h - 1), axis=1)
    if blocked is not None:
        xi = np.clip(np.round(xy[..., 0]).astype(int), 0, w - 1)
        yi = np.clip(np.round(xy[..., 1]).astype(int), 0, h - 1)
        ok &= ~np.any(blocked[yi, xi] > 0, axis=1)
    prof = cv2.remap(patch.rgb, np.ascontiguousarray(xy[..., 0], np.float32),
                     np.ascontiguousarray(xy[..., 1], np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE).astype(float)          # (S, K, 3)
    cL, cR = prof[:, :2].mean(axis=1), prof[:, -2:].mean(axis=1)
    c_out = cL[:, None, :] + (cR - cL)[:, None, :] * frac[None, :, None]
    d = c_in[None, None, :] - c_out
    dd = np.einsum("skc,skc->sk", d, d)
    diff = prof - c_out
    contrast = np.sqrt(dd)
    noise = 4.0 * image_noise(patch.rgb)          # ~4σ of the pixel noise, so tests scale with it
    cov, resid, gain = mix_coverage(prof, c_out, c_in, cfg.shaded)
    ok &= contrast.min(axis=1) >= cfg.min_contrast
    # both ends must see the same background: a section whose one end lies in, e.g., a shadow
    # would get a wrong background model across the object and a biased width
    ok &= np.linalg.norm(cL - cR, axis=1) <= np.maximum(max(_END_DIFF_MIN, noise),
                                                         _END_DIFF_FRAC * contrast.mean(axis=1))
    ok &= np.all(resid <= np.maximum(max(20.0, 1.5 * noise), 0.5 * contrast), axis=1)
    slack = noise * gain
    ok &= np.all((cov >= -0.3 - slack) & (cov <= 1.3 + slack), axis=1)
    dt = length / (K - 1)
    width = dt * (cov.sum(axis=1) - 0.5 * (cov[:, 0] + cov[:, -1]))
    mom = dt * ((cov * t).sum(axis=1) - 0.5 * (cov[:, 0] * t[:, 0] + cov[:, -1] * t[:, -1]))
    ok &= width > 0.5
    mid = np.where(ok, mom / np.where(ok, width, 1.0), 0.0)
    # beyond the measured edges (plus the blur, which the window is sized for) nothing may remain:
    # catches e.g. a shadow running alongside the object, which the colour model cannot tell apart
    margin = max(1.5, _AWAY_FRAC * R)
    away = np.abs(t - mid[:, None]) - 0.5 * width[:, None] > margin
    ok &= ~np.any(away & (np.abs(cov) > np.maximum(_AWAY_COVERAGE, slack)), axis=1)
    return width, mid, ok


def _section_edges(patch: Patch, P, b, flanks, s_vals, c_in, cfg: WedgeConfig, blocked):
    """Sub-pixel points of both flanks from cross-sections perpendicular to the bisector b."""
    p = np.array([-b[1], b[0]])
    Q = P + s_vals[:, None] * b
    tk = [(c - Q @ n) / (n @ p) for n, c in flanks]
    lo, hi = np.minimum(tk[0], tk[1]), np.maximum(tk[0], tk[1])
    width, mid, ok = _coverage_sections(patch, Q, p, lo, hi, c_in, cfg, blocked)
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
        fit = _tls_line(e)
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
        sig.append(max(rms, _MIN_EDGE_SIGMA_PX) * math.sqrt(1.0 / used + D * D / max(stt, 1e-9)))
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
        q = _straight_part(q[np.argsort(np.abs(tq))])
        far.append(float(((q - P) @ b).max()))
    apex = pts[int(np.argmin(np.linalg.norm(pts - P, axis=1)))]
    far_point = P + (1.0 - cfg.exclude_base_frac) * min(far) * b
    c_in = _interior_colour(patch)

    fits = None
    for _ in range(max(1, cfg.refine_iterations)):
        gap_s = max(0.0, float((apex - P) @ b))
        s_min = gap_s + max(cfg.exclude_tip_px, cfg.exclude_tip_gap_frac * gap_s)
        s_max = float((far_point - P) @ b)
        if s_max - s_min < cfg.min_flank_points * cfg.section_step_px:
            return (f"flanks too short: {max(0.0, s_max - s_min):.1f} px left after excluding the tip "
                    f"(exclude_tip_px={cfg.exclude_tip_px:g}) and base (exclude_base_frac={cfg.exclude_base_frac:g})")
        s_vals = np.arange(s_min, s_max, cfg.section_step_px)
        e0, e1 = _section_edges(patch, P, b, flanks, s_vals, c_in, cfg, blocked)
        res = _fit_two_flanks((e0, e1), cfg, [n for n, _ in flanks])
        if isinstance(res, str):
            return res
        new, fits = res
        P2 = _intersect(new[0][0], new[0][1], new[1][0], new[1][1])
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
        g = _grid_refine(patch, P, b, flanks, s_min, s_max, c_in, cfg, blocked)
        if g is not None and np.linalg.norm(g[0] - P) <= _GRID_MAX_MOVE_PX and g[1] <= cfg.max_tip_std_px:
            w.vertex, w.tip_std_px = g[0], g[1]
    return w


_GRID_MAX_MOVE_PX = 1.5
_GRID_MAX_TILT = math.cos(math.radians(35.0))   # bisector this close to a grid axis for row sections


def _grid_refine(patch: Patch, P, b, flanks, s_min, s_max, c_in, cfg: WedgeConfig, blocked):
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
    W, M, ok = grid_sections(rgb, rows, lo, hi, c_in, cfg, blk)
    ok &= W >= _MIN_SECTION_WIDTH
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


# -- tapered objects -----------------------------------------------------------------------------


def narrow_end(mask: np.ndarray, end_frac: float = 0.15) -> tuple[np.ndarray, np.ndarray, float]:
    """Centroid, unit direction of the principal axis towards the patch's narrower end, and the
    patch's length along that axis. The narrow end is the one with fewer pixels in its end slab."""
    c, a, _ = principal_axis(mask)
    ys, xs = np.nonzero(mask)
    s = (np.column_stack([xs, ys]) - c) @ a
    lo, hi = s.min(), s.max()
    L = float(hi - lo)
    slab = end_frac * L
    n_lo = int(np.count_nonzero(s <= lo + slab))
    n_hi = int(np.count_nonzero(s >= hi - slab))
    return c, (a if n_hi <= n_lo else -a), L


# -- grid-aligned sections and aliasing-aware edge lines -----------------------------------------

_MIN_SECTION_WIDTH = 0.3     # px; thinner chords carry no edge positions
BEYOND_TIP_ROWS = 12        # rows sampled beyond the mask's tip (a faint tip is longer than its mask)
_STAIR_SIGMAS = (0.0, 0.4, 0.7, 1.0)   # row-to-row blur candidates of the point-sampled edge model
_STAIR_GAIN = 0.5            # the staircase model is used when it leaves < this × the straight fit's cost
_STAIR_MIN_RMS = 0.08        # ... and the straight fit leaves ≥ this rms (px): there are steps to explain
_STAIR_ROW_CAP = 1.0         # px²: one bad row costs at most this in the staircase fit


def _mix3(prof: np.ndarray, c_left: np.ndarray, c_right: np.ndarray, c_in: np.ndarray):
    """colour = α·ĉ + γL·left + γR·right per sample (S, K, 3), the backgrounds per row (S, 3):
    (coverage 1 − γL − γR, γL, γR, noise gain, well-conditioned per row)."""
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    B = np.stack([np.broadcast_to(a, c_left.shape), c_left, c_right], axis=2)     # (S, 3, 3) columns
    nrm = np.linalg.norm(B, axis=1, keepdims=True)
    sv = np.linalg.svd(B / np.maximum(nrm, 1e-9), compute_uv=False)
    good = sv[:, -1] >= 0.05 * sv[:, 0]
    Bs = np.where(good[:, None, None], B, np.eye(3)[None])
    Binv = np.linalg.inv(Bs)                                                      # (S, 3, 3)
    coef = np.einsum("sij,skj->ski", Binv, prof)
    gain = np.linalg.norm(Binv[:, 1] + Binv[:, 2], axis=1)
    return 1.0 - coef[..., 1] - coef[..., 2], coef[..., 1], coef[..., 2], gain, good


def grid_sections(rgb: np.ndarray, rows: np.ndarray, lo: np.ndarray, hi: np.ndarray, c_in: np.ndarray,
                  cfg: WedgeConfig, blocked: np.ndarray | None = None):
    """Chord length W, chord middle M (column units) and ok of the object along whole pixel rows.

    Row k is sampled at its pixel centres from column lo[k] − R to hi[k] + R (R = edge_window_px)
    and its colours turned into coverage: against one background interpolated between the row's
    two ends (`mix_coverage`), or, where the two ends differ (the object in front of an edge of
    the scene), against both (`_mix3`: each pixel a mix of the object and the two backgrounds).
    Sums over pixel centres make W and M exact for area-sampled (anti-aliased) images and equal to
    the pixel count and centre for point-sampled (aliased) ones, whose edges then lie on the
    half-pixel staircase `_edge_line` models. Rows whose ends are not plain background, that leave
    the crop, touch a blocked pixel, hold colours the model does not explain or coverage beyond
    the chord are not ok."""
    H, Wd = rgb.shape[:2]
    R = cfg.edge_window_px
    c0 = np.floor(lo - R).astype(int)
    c1 = np.ceil(hi + R).astype(int)
    n = np.maximum(c1 - c0 + 1, 4)
    c1 = c0 + n - 1
    S, K = len(rows), int(n.max())
    kk = np.arange(K)
    valid = kk[None, :] < n[:, None]
    cols = c0[:, None] + np.minimum(kk[None, :], (n - 1)[:, None])
    ok = (c0 >= 0) & (c1 <= Wd - 1) & (rows >= 0) & (rows <= H - 1)
    ri = np.clip(rows, 0, H - 1)
    ci = np.clip(cols, 0, Wd - 1)
    prof = rgb[ri[:, None], ci].astype(float)                                     # (S, K, 3)
    if blocked is not None:
        ok &= ~np.any((blocked[ri[:, None], ci] > 0) & valid, axis=1)
    sr = np.arange(S)
    cL = prof[:, :2].mean(axis=1)
    cR = prof[sr[:, None], np.stack([n - 2, n - 1], axis=1)].mean(axis=1)
    noise = 4.0 * image_noise(rgb)
    end_tol = max(_END_DIFF_MIN, noise)
    ok &= np.linalg.norm(prof[:, 0] - prof[:, 1], axis=1) <= end_tol
    ok &= np.linalg.norm(prof[sr, n - 1] - prof[sr, n - 2], axis=1) <= end_tol
    frac = np.minimum(kk[None, :], (n - 1)[:, None]) / (n - 1)[:, None]
    c_out = cL[:, None, :] + (cR - cL)[:, None, :] * frac[..., None]
    cov, resid, gain = mix_coverage(prof, c_out, c_in, cfg.shaded)
    contrast = np.minimum(np.linalg.norm(c_in - cL, axis=1), np.linalg.norm(c_in - cR, axis=1))
    ends_differ = np.linalg.norm(cL - cR, axis=1) > np.maximum(end_tol, _END_DIFF_FRAC * contrast)
    three = np.zeros(S, bool)
    gL = gR = None
    if cfg.shaded and ends_differ.any():
        cov3, gL, gR, gain3, good = _mix3(prof, cL, cR, c_in)
        three = ends_differ & good
        cov = np.where(three[:, None], cov3, cov)
        resid = np.where(three[:, None], 0.0, resid)
        gain = np.where(three[:, None], gain3[:, None], gain)
    ok &= ~ends_differ | three
    ok &= contrast >= cfg.min_contrast
    ok &= np.all((resid <= np.maximum(max(20.0, 1.5 * noise), 0.5 * contrast)[:, None]) | ~valid, axis=1)
    slack = noise * gain
    ok &= np.all(((cov >= -0.3 - slack) & (cov <= 1.3 + slack)) | ~valid, axis=1)
    cv = np.where(valid, cov, 0.0)
    W = cv.sum(axis=1)
    centre = 0.5 * (lo + hi)
    M = np.where(W > 1e-3, (cv * cols).sum(axis=1) / np.where(W > 1e-3, W, 1.0), centre)
    margin = max(1.5, _AWAY_FRAC * R)
    away = (np.abs(cols - M[:, None]) - 0.5 * W[:, None] > margin) & valid
    tol = np.maximum(_AWAY_COVERAGE, slack)
    ok &= ~np.any(away & (np.abs(cov) > tol), axis=1)
    if gL is not None:   # each background only on its own side of the object
        left = away & (cols < M[:, None])
        right = away & (cols > M[:, None])
        bad = (left & (np.abs(gR) > tol)) | (right & (np.abs(gL) > tol))
        ok &= ~(three & np.any(bad, axis=1))
    return W, M, ok


_OFFS = np.arange(-3, 4)


def _stair_model(X: np.ndarray, A: np.ndarray, side: int, sigma: float) -> np.ndarray:
    """Observed edge column of a point-sampled edge x = X (per row, broadcast), blurred across rows:
    the first inside pixel centre is ceil(x) (left edge, side −1) or the last floor(x) (right)."""
    if sigma <= 0.0:
        return np.ceil(X) - 0.5 if side < 0 else np.floor(X) + 0.5
    g = np.exp(-0.5 * (_OFFS / sigma) ** 2)
    Xo = X[..., None] + A[..., None] * _OFFS
    q = np.ceil(Xo) - 0.5 if side < 0 else np.floor(Xo) + 0.5
    return q @ (g / g.sum())


def _stair_grid(r, x, side, A, B, sigma):
    X = A[:, None, None] * r[None, None, :] + B[None, :, None]
    Em = _stair_model(X, A[:, None, None], side, sigma)
    return np.minimum((Em - x) ** 2, _STAIR_ROW_CAP).sum(axis=-1)


def _stair_sets(r, x, side, a0, b0, sd_a):
    """Near-optimal lines x = a·r + b (r centred) for edge columns that are a point-sampled
    staircase, per row-blur candidate: {sigma: (A, B, cost)} of the grid points whose cost is
    within tolerance of that sigma's best. Brute force on a grid around the straight fit, refined
    once over the near-optimal box."""
    n = len(r)
    da, db = max(0.02, 4.0 * sd_a), 0.75
    A = a0 + da * np.linspace(-1.0, 1.0, 31)
    B = b0 + db * np.linspace(-1.0, 1.0, 31)
    out = {}
    coarse = {sg: _stair_grid(r, x, side, A, B, sg) for sg in _STAIR_SIGMAS}
    c_best = min(float(C.min()) for C in coarse.values())
    for sg, C in coarse.items():
        cmin = float(C.min())
        if cmin > 1.5 * c_best + 0.02 * n:
            continue                       # this blur does not explain the edges: not refined
        ia, ib = np.nonzero(C <= cmin + 0.1 * cmin + 0.02 * n)
        A2 = np.linspace(A[max(ia.min() - 1, 0)], A[min(ia.max() + 1, len(A) - 1)], 25)
        B2 = np.linspace(B[max(ib.min() - 1, 0)], B[min(ib.max() + 1, len(B) - 1)], 25)
        C2 = _stair_grid(r, x, side, A2, B2, sg)
        c2 = float(C2.min())
        sel = C2 <= c2 + 0.1 * c2 + 0.02 * n
        AA, BB = np.meshgrid(A2, B2, indexing="ij")
        out[sg] = (AA[sel], BB[sel], C2[sel], (A2[1] - A2[0], B2[1] - B2[0]))
    return out


def _count_model(xl, xr, sigma):
    """Pixel centres between every left edge xl (nL, rows, 7 row offsets −3…3) and right edge xr
    (nR, rows, 7): (nL, nR, rows), blurred across rows."""
    cl = np.ceil(xl)[:, None]
    fr = np.floor(xr)[None, :] + 1.0
    if sigma <= 0.0:
        return np.maximum(fr[..., 3] - cl[..., 3], 0.0)
    g = np.exp(-0.5 * (np.arange(-3, 4) / sigma) ** 2)
    return np.maximum(fr - cl, 0.0) @ (g / g.sum())


_MAX_SET = 80


def _thin(*arrays):
    n = len(arrays[0])
    if n <= _MAX_SET:
        return arrays
    idx = np.linspace(0, n - 1, _MAX_SET).round().astype(int)
    return tuple(a[idx] for a in arrays)


def _joint_stair(fits, r, xl, xr, tip_rows, tip_w):
    """Joint staircase estimate of both edges (point-sampled image): the pairs of near-optimal
    edge lines that also reproduce the pixel counts of the rows at the tip (`tip_rows`, observed
    chord lengths `tip_w`: the last, often empty or one-pixel, rows the thin tip crosses) →
    ((a, b, r̄) × 2, tip, tip covariance, cost)."""
    best = None
    for side, x, f in ((-1, xl, fits[0]), (1, xr, fits[1])):
        keep = f[6]
        sets = _stair_sets(r[keep] - f[2], x[keep], side, f[0], f[1], math.sqrt(f[3]))
        best = [sets] if best is None else best + [sets]
    out = None
    offs = np.arange(-3, 4)
    common = [g for g in _STAIR_SIGMAS if g in best[0] and g in best[1]]
    if not common:
        return None
    edge_cost = {sg: float(best[0][sg][2].min() + best[1][sg][2].min()) for sg in common}
    c_best = min(edge_cost.values())
    for sg in [g for g in common if edge_cost[g] <= 1.5 * c_best + 0.02 * len(r)]:
        AL, BL, CL = _thin(*best[0][sg][:3])
        AR, BR, CR = _thin(*best[1][sg][:3])
        stepL, stepR = best[0][sg][3], best[1][sg][3]
        rl, rr = fits[0][2], fits[1][2]
        if len(tip_rows):
            re = tip_rows[:, None] + offs[None, :]                            # (m, 7)
            xlp = AL[:, None, None] * (re - rl) + BL[:, None, None]          # (nL, m, 7)
            xrp = AR[:, None, None] * (re - rr) + BR[:, None, None]          # (nR, m, 7)
            cnt = _count_model(xlp, xrp, sg)                                # (nL, nR, m)
            pen = np.minimum((cnt - tip_w) ** 2, _STAIR_ROW_CAP).sum(axis=-1)
        else:
            pen = np.zeros((len(AL), len(AR)))
        tot = CL[:, None] + CR[None, :] + pen
        if out is None or tot.min() < out[0]:
            out = (float(tot.min()), sg, tot, (AL, BL, AR, BR), (rl, rr), (stepL, stepR))
    cmin, sg, tot, (AL, BL, AR, BR), (rl, rr), steps = out
    iL, iR = np.nonzero(tot <= cmin + 0.1 * cmin + 0.02 * len(r))
    den = AL[iL] - AR[iR]
    good = np.abs(den) > 1e-9
    iL, iR, den = iL[good], iR[good], den[good]
    if not len(iL):
        return None
    tr = (BR[iR] - BL[iL] + AL[iL] * rl - AR[iR] * rr) / den
    tx = AL[iL] * (tr - rl) + BL[iL]
    tips = np.column_stack([tx, tr])
    tip = tips.mean(axis=0)
    cov = np.cov(tips.T) if len(tips) > 1 else np.zeros((2, 2))
    # floor: one grid step of each line, propagated roughly
    fl = (steps[0][1] ** 2 + steps[1][1] ** 2) / 12.0
    cov = cov + np.eye(2) * fl
    lines = ((float(AL[iL].mean()), float(BL[iL].mean()), rl), (float(AR[iR].mean()), float(BR[iR].mean()), rr))
    return lines, tip, cov, cmin


def _edge_line(r: np.ndarray, x: np.ndarray):
    """Straight fit x = a·(r − r̄) + b with one round of 3σ trimming: (a, b, r̄, var_a, var_b, ssr,
    kept mask)."""
    keep = np.ones(len(r), bool)
    for _ in range(3):
        rm = r[keep].mean()
        a, b = np.polyfit(r[keep] - rm, x[keep], 1)
        res = x - (a * (r - rm) + b)
        sig = 1.4826 * np.median(np.abs(res[keep]))
        new = np.abs(res) <= max(3.0 * sig, 0.6)
        if new.sum() < 3 or np.array_equal(new, keep):
            break
        keep = new
    rm = r[keep].mean()
    a, b = np.polyfit(r[keep] - rm, x[keep], 1)
    res = x[keep] - (a * (r[keep] - rm) + b)
    nk = int(keep.sum())
    ssr = float(res @ res)
    s2 = max(ssr / max(nk - 2, 1), _MIN_EDGE_SIGMA_PX ** 2)
    stt = float(((r[keep] - rm) ** 2).sum())
    return float(a), float(b), float(rm), s2 / max(stt, 1e-9), s2 / nk, ssr, keep


def _line_tip(lines):
    """Intersection (x, r) of x = a·(r − r̄) + b for two lines."""
    (aL, bL, rL), (aR, bR, rR) = lines
    den = aL - aR
    if abs(den) < 1e-9:
        return None
    r = (bR - bL + aL * rL - aR * rR) / den
    return np.array([aL * (r - rL) + bL, r])


def fit_grid_flanks(r, xl, xr, cfg: WedgeConfig, sampling: str = "auto", tip_rows=None, tip_w=None):
    """Both edge lines of a wedge from per-row edge columns: ((a, b, r̄) × 2, tip (x, r), tip σ,
    (rms, rms), (n, n), model) or a reason. `sampling`: "area" (straight least-squares lines),
    "point" (the half-pixel staircase of an aliased image, jointly with the pixel counts
    `tip_w` of the rows `tip_rows` at the tip) or "auto" (the staircase where it explains the
    edges markedly better than straight lines)."""
    fits = []
    for x in (xl, xr):
        if len(x) < cfg.min_flank_points:
            return (f"a flank has {len(x)} clean cross-sections; need min_flank_points={cfg.min_flank_points} "
                    "(occluded, low contrast, cluttered or too short)")
        fits.append(_edge_line(r, x))
    ls = [(f[0], f[1], f[2]) for f in fits]
    ssr = sum(f[5] for f in fits)
    npts = sum(int(f[6].sum()) for f in fits)
    rms = tuple(math.sqrt(f[5] / max(int(f[6].sum()), 1)) for f in fits)
    n_pts = (int(fits[0][6].sum()), int(fits[1][6].sum()))
    tip = _line_tip(ls)
    if tip is None:
        return "taper flanks are parallel (no taper found)"
    # predicted error of the straight-line tip: the line parameters' variances propagated
    J = []
    for k in range(2):
        for j, h in ((0, 1e-4), (1, 1e-3)):
            pert = [list(l) for l in ls]
            pert[k][j] += h
            t2 = _line_tip(pert)
            J.append((t2 - tip) / h if t2 is not None else np.zeros(2))
    J = np.array(J).T
    cov = J @ np.diag([fits[0][3], fits[0][4], fits[1][3], fits[1][4]]) @ J.T
    model = "area"
    if sampling != "area" and (sampling == "point" or math.sqrt(ssr / npts) >= _STAIR_MIN_RMS):
        tr = np.zeros(0) if tip_rows is None else np.asarray(tip_rows, float)
        tw = np.zeros(0) if tip_w is None else np.asarray(tip_w, float)
        js = _joint_stair(fits, r, xl, xr, tr, tw)
        if js is not None and (sampling == "point" or js[3] < _STAIR_GAIN * ssr):
            ls, tip, cov, cost = js
            model = "point"
            rms = (math.sqrt(cost / max(npts, 1)),) * 2
    std = float(math.sqrt(max(np.trace(cov), 0.0)))
    return ls, tip, std, rms, n_pts, model


def find_symmetric_taper(patch: Patch, cfg: WedgeConfig, window_frac: float, blocked: np.ndarray | None = None,
                         step: float = 0.5, toward=None) -> Wedge | str:
    """Tip of a taper that is mirror-symmetric about its axis (the shadow of a cone on a plane,
    with the strip of its shaft's shadow behind it): the axis from the chord middles of sections
    across the strip; along it, a ramp-and-plateau model of the chord lengths near the tip (the
    width grows linearly from zero at the tip and levels off into the strip) fitted by brute force
    over the tip and shoulder positions. Two unknowns for the taper instead of a line per flank,
    so a taper only a few pixels long still gives a tip; a taper longer than ~2.5 strip widths is
    left to `find_taper`."""
    end = _tip_end(patch, blocked, toward)
    if isinstance(end, str):
        return end
    c, a, length = end
    c_in = _interior_colour(patch)
    ys, xs = np.nonzero(patch.mask)
    pix = np.column_stack([xs, ys]).astype(float)
    for _ in range(2):                               # refine the axis from the strip's chord middles
        p = np.array([-a[1], a[0]])
        sp, qp = (pix - c) @ a, (pix - c) @ p
        s_tip = float(sp.max())
        s_vals = s_tip + 4.0 - step * np.arange(int((window_frac * length + 4.0) / step))
        idx = np.round((s_tip + 4.0 - sp) / step).astype(int)
        inside = (idx >= 0) & (idx < len(s_vals))
        lo = np.full(len(s_vals), np.inf)
        hi = np.full(len(s_vals), -np.inf)
        np.minimum.at(lo, idx[inside], qp[inside])
        np.maximum.at(hi, idx[inside], qp[inside])
        have = np.isfinite(lo)
        q0 = float(np.median(qp))
        lo = np.where(have, lo, q0)
        hi = np.where(have, hi, q0)
        Q = c + s_vals[:, None] * a
        width, mid, ok = _coverage_sections(patch, Q, p, lo, hi, c_in, cfg, blocked)
        good = ok & (width > 0.3)
        if good.sum() < cfg.min_flank_points:
            return (f"only {int(good.sum())} clean cross-sections along the taper; need min_flank_points="
                    f"{cfg.min_flank_points} (occluded, low contrast or cluttered)")
        w0 = float(np.median(width[good]))
        strip = good & (width >= 0.9 * w0) & (width <= 1.15 * w0)
        if strip.sum() < 3:
            return "no strip of constant width behind the taper"
        e = Q[strip] + mid[strip, None] * p
        fit = _tls_line(e)
        if fit is None:
            return "axis fit failed"
        n_ax, c_ax, *_ = fit
        a_new = np.array([n_ax[1], -n_ax[0]])
        if a_new @ a < 0:
            a_new = -a_new
        c = np.array(fit[4]) - ((np.array(fit[4]) - c) @ a_new) * a_new
        a = a_new
    # the taper: a ramp from the tip that levels off into the strip, W = Wp·clip((d − d_tip)/(d_h − d_tip), 0, 1)
    # with d the distance back from the first section, fitted over the sections near the tip by
    # brute force over (d_tip, d_h) and linear least squares for the plateau Wp
    order = np.flatnonzero(good)
    k0 = order[0]
    d_all = s_vals[k0] - s_vals
    span = 2.5 * w0 + 3.0
    k = np.flatnonzero(ok & (d_all >= -2.0) & (d_all <= span))
    if k.size < cfg.min_flank_points:
        return f"the taper has {k.size} clean cross-sections; need min_flank_points={cfg.min_flank_points}"
    dk, wk = d_all[k], width[k]
    DT, DH = np.meshgrid(np.arange(-1.5, 0.5 * span, 0.25), np.arange(-0.5, span, 0.25), indexing="ij")
    valid = DH >= DT + 1.0
    F = np.clip((dk[None, None, :] - DT[..., None]) / np.maximum(DH - DT, 1e-3)[..., None], 0.0, 1.0)
    FF = np.einsum("ijk,ijk->ij", F, F)
    WP = np.einsum("ijk,k->ij", F, wk) / np.maximum(FF, 1e-9)
    C2 = float(wk @ wk) - WP * WP * FF
    C2 = np.where(valid & (FF > 0) & (WP > 0), C2, np.inf)
    i, j = np.unravel_index(int(np.argmin(C2)), C2.shape)
    best = None if not np.isfinite(C2[i, j]) else (float(C2[i, j]), float(DT[i, j]), float(DH[i, j]), float(WP[i, j]))
    if best is None:
        return "no taper: the width does not grow from the tip"
    c2, dt, dh, wp = best
    if dh > span - 3.0:
        return "the taper is too long for the symmetric fit (its end is not in view of the tip)"
    slope = wp / (dh - dt)
    s_end = float(s_vals[k0] - dt)
    sig = max(math.sqrt(c2 / max(len(k) - 3, 1)), _MIN_EDGE_SIGMA_PX)
    nr = int(np.sum((dk > dt) & (dk < dh)))
    # tip along the axis from the ramp's zero: ~2σ/slope/√n, doubled for the model's simplicity
    # (a ramp and a plateau) and floored by the search grid
    var_s = 4.0 * ((sig / slope) ** 2 * 4.0 / max(nr, 1) + 0.25 ** 2 / 12.0)
    tip = c + s_end * a
    half = math.degrees(math.atan(0.5 * slope))
    wedge = 2 * half
    if wedge < cfg.min_wedge_deg or wedge > cfg.max_wedge_deg:
        return f"taper angle {wedge:.1f}° outside [{cfg.min_wedge_deg:g}, {cfg.max_wedge_deg:g}]°"
    gap = float(np.min(np.linalg.norm(pix - tip, axis=1)))
    if gap > cfg.max_tip_gap_px:
        return f"taper tip {gap:.1f} px off the patch (max_tip_gap_px={cfg.max_tip_gap_px:g})"
    std = float(math.sqrt(var_s))
    if std > cfg.max_tip_std_px:
        return (f"tip too uncertain: predicted error {std:.2f} px > max_tip_std_px={cfg.max_tip_std_px:g} "
                "(taper too short or too few clean sections)")
    p = np.array([-a[1], a[0]])
    t1 = math.tan(math.radians(half))
    normals = [(-p - t1 * a) / math.hypot(1, t1), (p - t1 * a) / math.hypot(1, t1)]
    apex = pix[int(np.argmax((pix - c) @ a))]
    return Wedge(tip, a, wedge, (sig, sig), (len(k), len(k)), apex, tuple((tip, nn) for nn in normals), std)


def _occluded_end(mask, blocked, c, a, length, end_frac=0.15):
    """Fraction of blocked pixels around the end of the patch that `a` points to."""
    ys, xs = np.nonzero(mask)
    s = (np.column_stack([xs, ys]) - c) @ a
    sel = s >= s.max() - end_frac * length
    end = np.zeros_like(mask, dtype=np.uint8)
    end[ys[sel], xs[sel]] = 1
    ring = (dilate(end, 3.0) > 0) & (mask == 0)
    return float(blocked[ring].mean()) if ring.any() else 0.0


def _tip_end(patch: Patch, blocked, toward):
    """Centroid, unit axis direction towards the tip end, and length of a tapered patch, or why
    there is no visible tip end.

    The tip end is the narrower end, unless that end is cut off by an occluder (`blocked`) and the
    other is not. With `toward` (a point in patch coordinates: the tool tip, for its shadow) the
    tip end must also be the end nearer that point; when it is not, the real tip is hidden next
    to the tool and the far end (a shadow's flat end) must not pass for it.
    """
    c, a, length = narrow_end(patch.mask)
    if blocked is not None and _occluded_end(patch.mask, blocked, c, a, length) > \
            _occluded_end(patch.mask, blocked, c, -a, length) + _HIDDEN_END:
        a = -a                                     # that end is cut off by an occluder, not a tip
    if toward is not None:
        ys, xs = np.nonzero(patch.mask)
        s = (np.column_stack([xs, ys]) - c) @ a
        ends = c + np.outer([s.max(), s.min()], a)
        d = np.linalg.norm(ends - np.asarray(toward, float), axis=1)
        if d[0] > d[1]:
            return "its tip end is hidden next to the tool (they nearly touch)"
    return c, a, length


_HIDDEN_END = 0.2            # fraction of the ring around a patch end on an occluder: that end is cut off


def find_taper(patch: Patch, cfg: WedgeConfig, window_frac: float, blocked: np.ndarray | None = None,
               sampling: str = "auto", toward=None) -> Wedge | str:
    """Geometric tip of a tapered patch (a shaft ending in a cone, or just a cone).

    Principal axis → narrow end → sections along whole pixel rows (or columns, for an axis nearer
    the rows) from beyond the tip back over `window_frac` of the patch (`grid_sections`) → the
    taper is the run of rows from the tip to where the width reaches the shaft's (95 % of the
    90th-percentile width), its far `exclude_base_frac` dropped → one line per side through the
    chord ends (`fit_grid_flanks`: straight least squares, or for an aliased image the
    half-pixel staircase it must produce) → their intersection. Rows follow the pixel grid so
    that a point-sampled renderer's steps are modelled exactly; a chord needs no perpendicular
    section to end on both flanks."""
    end = _tip_end(patch, blocked, toward)
    if isinstance(end, str):
        return end
    c, a, length = end
    rgb, mask, blk = patch.rgb, patch.mask, blocked
    swap = abs(a[0]) > abs(a[1])
    if swap:                                       # work with the axis nearer the columns
        rgb = rgb.transpose(1, 0, 2)
        mask = mask.T
        blk = None if blk is None else blk.T
        a, c = a[::-1].copy(), c[::-1].copy()
    ys, xs = np.nonzero(mask)
    pix = np.column_stack([xs, ys]).astype(float)
    sp = (pix - c) @ a
    tip_px = pix[int(np.argmax(sp))]
    dr = 1 if a[1] > 0 else -1                     # row step towards the tip
    n_back = int(math.ceil(window_frac * length * abs(a[1])))
    if n_back < cfg.min_flank_points:
        return f"patch too short ({length:.0f} px) for a taper"
    rows = int(tip_px[1]) + dr * (BEYOND_TIP_ROWS - np.arange(n_back + BEYOND_TIP_ROWS + 1))
    lo = np.full(len(rows), np.nan)
    hi = np.full(len(rows), np.nan)
    idx = (int(tip_px[1]) + BEYOND_TIP_ROWS * dr - ys) * dr
    inside = (idx >= 0) & (idx < len(rows))
    lo_v = np.full(len(rows), np.inf)
    hi_v = np.full(len(rows), -np.inf)
    np.minimum.at(lo_v, idx[inside], xs[inside].astype(float))
    np.maximum.at(hi_v, idx[inside], xs[inside].astype(float))
    have = np.isfinite(lo_v)
    axis_x = tip_px[0] + (rows - tip_px[1]) * a[0] / a[1]
    lo = np.where(have, lo_v, axis_x)
    hi = np.where(have, hi_v, axis_x)
    W, M, ok = grid_sections(rgb, rows, lo, hi, _interior_colour(patch), cfg, blk)
    use = ok & (W >= _MIN_SECTION_WIDTH)
    # the tip end: from the mask's tip row, follow the clean rows wide enough for edges outwards
    k = BEYOND_TIP_ROWS
    while k > 0 and (use[k - 1] or (k > 2 and use[k - 3] and (use[k - 2] or k > 3 and use[k - 4]))):
        k -= 1                                     # (gaps of up to two rows, e.g. behind a background edge)
    while k < len(use) and not use[k]:
        k += 1
    use[:k] = False
    k_ok = np.flatnonzero(use)
    if k_ok.size < cfg.min_flank_points:
        return (f"only {int(k_ok.size)} clean cross-sections near the narrow end; need min_flank_points="
                f"{cfg.min_flank_points} (occluded, low contrast or cluttered)")
    # the taper ends where its width stops growing: a hinge W = w0 − β·max(k_j − k, 0) fitted to
    # the chord lengths (rows counted from the tip), the hinge k_j searched on a half-row grid
    kf, Wf = k_ok.astype(float), W[k_ok]
    KJ = np.arange(kf[0] + 2.0, kf[-1] + 0.5, 0.5)
    best = (np.inf, float(k_ok[-1]))
    if KJ.size:
        X = -np.maximum(KJ[:, None] - kf[None, :], 0.0)               # (nJ, n): W = w0 + β·X
        n_ = float(len(kf))
        sx, sxx = X.sum(axis=1), (X * X).sum(axis=1)
        sy, sxy = float(Wf.sum()), X @ Wf
        den = n_ * sxx - sx * sx
        beta = np.where(den > 1e-9, (n_ * sxy - sx * sy) / np.where(den > 1e-9, den, 1.0), 0.0)
        w0_ = (sy - beta * sx) / n_
        ssr = ((w0_[:, None] + beta[:, None] * X - Wf[None, :]) ** 2).sum(axis=1)
        ssr = np.where(beta > 0, ssr, np.inf)
        j = int(np.argmin(ssr))
        if np.isfinite(ssr[j]):
            best = (float(ssr[j]), float(KJ[j]))
    k_end = best[1]
    k_first = int(k_ok[0])
    k_end -= max(2.0, cfg.exclude_base_frac * (k_end - k_first))
    taper = k_ok[k_ok <= k_end]
    r = rows[taper].astype(float)
    tip_k = np.arange(max(0, k_first - 4), min(k_first + 3, len(rows)))
    tip_ok = ok[tip_k]
    xl, xr = (M - W / 2)[taper], (M + W / 2)[taper]
    res = fit_grid_flanks(r, xl, xr, cfg, sampling, rows[tip_k][tip_ok], W[tip_k][tip_ok])
    if isinstance(res, str):
        return res
    if res[5] == "area" and cfg.exclude_tip_px > 0:
        # straight edges (not aliased): the rows next to the tip, where blur rounds it, are left out
        far = np.abs(r - res[1][1]) * abs(a[1]) >= cfg.exclude_tip_px
        if far.sum() >= cfg.min_flank_points and not far.all():
            res2 = fit_grid_flanks(r[far], xl[far], xr[far], cfg, "area")
            if not isinstance(res2, str):
                res = res2
    lines, tip, std, rms, n_pts, _model = res
    # wedge geometry in the working frame: edge directions towards the tip, outward normals
    dirs = [np.array([l[0], 1.0]) * dr for l in lines]
    dirs = [d / np.linalg.norm(d) for d in dirs]
    wedge = math.degrees(math.acos(float(np.clip(dirs[0] @ dirs[1], -1.0, 1.0))))
    u = dirs[0] + dirs[1]
    u /= np.linalg.norm(u)
    normals = [np.array([-1.0, lines[0][0]]), np.array([1.0, -lines[1][0]])]
    normals = [v / np.linalg.norm(v) for v in normals]
    pts = [np.array([l[1], l[2]]) for l in lines]
    if swap:
        tip, u, tip_px = tip[::-1].copy(), u[::-1].copy(), tip_px[::-1].copy()
        a = a[::-1].copy()
        normals = [v[::-1].copy() for v in normals]
        pts = [q[::-1].copy() for q in pts]
        pix = pix[:, ::-1]
    if wedge < cfg.min_wedge_deg:
        return (f"no taper: the edges near the narrow end are parallel ({wedge:.1f}° < min_wedge_deg="
                f"{cfg.min_wedge_deg:g}); the tip is hidden, cut off or blunt")
    if wedge > cfg.max_wedge_deg:
        return f"taper flanks meet at {wedge:.1f}° > max_wedge_deg={cfg.max_wedge_deg:g}"
    if float(u @ a) < 0.5 or float((tip - tip_px) @ a) < -max(3.0, 0.2 * len(r)):
        return "taper flanks do not point along the patch's axis"
    gap = float(np.min(np.linalg.norm(pix - tip, axis=1)))
    if gap > cfg.max_tip_gap_px:
        return f"taper flanks meet {gap:.1f} px off the patch (max_tip_gap_px={cfg.max_tip_gap_px:g})"
    if std > cfg.max_tip_std_px:
        return (f"tip too uncertain: predicted error {std:.2f} px > max_tip_std_px={cfg.max_tip_std_px:g} "
                "(flanks seen only far from the tip, too few, or nearly parallel)")
    return Wedge(tip, u, wedge, rms, n_pts, tip_px, tuple(zip(pts, normals)), std)


# -- plates ----------------------------------------------------------------------------------------


def _hline(n, c) -> np.ndarray:
    """Homogeneous line of n·x = c."""
    return np.array([n[0], n[1], -c], dtype=float)


def _hmeet(l1, l2) -> np.ndarray | None:
    p = np.cross(l1, l2)
    if abs(p[2]) < 1e-12 * max(1.0, float(np.abs(p[:2]).max())):
        return None
    return p[:2] / p[2]


def _quad_corners(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Four corners of the convex hull of a quadrilateral-like patch (all its pieces: an occluder
    may split it), in hull order, and for each side (corner k to k+1) how far the hull strays
    from it (px): the short sides the quadrilateral cuts (a box's top and end faces seen
    obliquely) make that several px, more the finer the image."""
    cs, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not cs:
        return None
    pts = np.vstack([c.reshape(-1, 2) for c in cs]).astype(float)
    if len(pts) < 8:
        return None
    hull = cv2.convexHull(pts.astype(np.float32))
    peri = cv2.arcLength(hull, True)
    for eps in np.linspace(0.005, 0.1, 40) * peri:
        q = cv2.approxPolyDP(hull, float(eps), True)
        if len(q) == 4:
            q = q.reshape(4, 2).astype(float)
            return q, _hull_deviation(hull.reshape(-1, 2).astype(float), q)
        if len(q) < 4:
            return None
    return None


def _hull_deviation(hull: np.ndarray, quad: np.ndarray) -> np.ndarray:
    """Per side of `quad`: the largest distance of the hull points nearest that side from it."""
    d = np.empty((len(hull), 4))
    for k in range(4):
        a, b = quad[k], quad[(k + 1) % 4]
        ab = b - a
        f = np.clip((hull - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
        d[:, k] = np.linalg.norm(hull - (a + f[:, None] * ab), axis=1)
    near = np.argmin(d, axis=1)
    return np.array([d[near == k, k].max(initial=0.0) for k in range(4)])


def _profiles(patch: Patch, base: np.ndarray, inward: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Colours (S, K, 3) sampled (bilinear) at base[s] + t[k]·inward."""
    xy = base[:, None, :] + t[None, :, None] * inward
    return cv2.remap(patch.rgb, np.ascontiguousarray(xy[..., 0], np.float32),
                     np.ascontiguousarray(xy[..., 1], np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE).astype(float)


_SIDE_OUT_PX = 2.25   # the background of a side's edge is taken this far outside it


def _other_chroma(colours: np.ndarray, c_in: np.ndarray) -> np.ndarray:
    """Per colour (..., 3): is its chromaticity apart from the object's (c_in), i.e. not the
    object itself at another brightness (same test as the shaded model of `mix_coverage`)?"""
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    oo = np.maximum(np.einsum("...c,...c->...", colours, colours), 1e-9)
    ao = colours @ a
    return np.sqrt(np.maximum(oo - ao * ao, 0.0) / oo) >= _MIN_CHROMA_SIN


def _side_line(patch: Patch, p0, p1, centroid, c_in, shaded: bool, blocked=None, R: float = 3.0,
               trim: float = 0.15, outside_chroma: bool = False):
    """Sub-pixel line of one straight side of a patch between rough corners p0, p1: (outward n, c,
    rms, points) or None. Profiles across the side every pixel over its middle, ±R px, coverage
    from the colours against the profile's outer end (shaded model), edge = where the coverage
    integral puts it; total-least-squares line through the edge points, trimmed. R must cover how
    far the rough side is off the edge. `outside_chroma` (the background's chromaticity is not the
    object's): a profile whose outer end has the object's chromaticity is not used — it lies on
    the object, and a step in its shading (a lit face beside a shaded one) would pass for the edge."""
    L = float(np.linalg.norm(p1 - p0))
    if L < 6:
        return None
    d = (p1 - p0) / L
    n = np.array([d[1], -d[0]])
    if (centroid - p0) @ n > 0:
        n = -n                                   # outward
    s = np.arange(trim * L, (1.0 - trim) * L, 1.0)
    base = p0 + s[:, None] * d
    t = np.arange(-R, R + 1e-9, 0.5)                     # inward offsets
    h, w = patch.mask.shape
    xy = base[:, None, :] - t[None, :, None] * n
    inside = np.all((xy[..., 0] >= 0) & (xy[..., 0] <= w - 1) & (xy[..., 1] >= 0) & (xy[..., 1] <= h - 1), axis=1)
    prof = _profiles(patch, base, -n, t)
    c_out = np.broadcast_to(prof[:, :2].mean(axis=1)[:, None, :], prof.shape)
    cov, _resid, gain = mix_coverage(prof, c_out, c_in, shaded)
    slack = 4.0 * image_noise(patch.rgb) * np.max(gain, axis=1)
    ok = inside & (cov[:, -2:].min(axis=1) > 0.8 - slack) & (np.abs(cov[:, :2]).max(axis=1) < 0.2 + slack)
    if outside_chroma:
        ok &= _other_chroma(prof[:, :2].mean(axis=1), c_in)
    ok &= np.all((cov > -0.3 - slack[:, None]) & (cov < 1.3 + slack[:, None]), axis=1)
    if blocked is not None:
        xi = np.clip(np.round(xy[..., 0]).astype(int), 0, w - 1)
        yi = np.clip(np.round(xy[..., 1]).astype(int), 0, h - 1)
        ok &= ~np.any(blocked[yi, xi], axis=1)
    if ok.sum() < max(5, 0.3 * len(s)):
        return None
    integ = 0.25 * ((cov[:, 1:] + cov[:, :-1]).sum(axis=1))                # ∫ cov dt, dt = 0.5
    te = R - integ                                                        # inward offset of the edge
    # second pass: the background just outside the edge (a shadow or another surface further out
    # must not count), the coverage integrated from there inwards
    t2 = np.arange(0.0, R + _SIDE_OUT_PX + 1e-9, 0.25)
    xy2 = base[:, None, :] - (te[:, None] - _SIDE_OUT_PX + t2[None, :])[..., None] * n
    prof2 = cv2.remap(patch.rgb, np.ascontiguousarray(xy2[..., 0], np.float32),
                      np.ascontiguousarray(xy2[..., 1], np.float32), cv2.INTER_LINEAR,
                      borderMode=cv2.BORDER_REPLICATE).astype(float)
    bg2 = prof2[:, :3].mean(axis=1)
    cov2, _r2, gain2 = mix_coverage(prof2, np.broadcast_to(bg2[:, None, :], prof2.shape), c_in, shaded)
    ok &= np.abs(cov2[:, :3]).max(axis=1) < 0.1 + slack
    if outside_chroma:
        ok &= _other_chroma(bg2, c_in)
    ok &= np.all((xy2[..., 0] >= 0) & (xy2[..., 0] <= w - 1) & (xy2[..., 1] >= 0) & (xy2[..., 1] <= h - 1), axis=1)
    te = te - _SIDE_OUT_PX + (t2[-1] - 0.125 * (cov2[:, 1:] + cov2[:, :-1]).sum(axis=1))
    pts = base - te[:, None] * n
    fit = _tls_line(pts[ok])
    if fit is None:
        return None
    nn, c, rms, _used, _m, _stt = fit
    if nn @ n < 0:
        nn, c = -nn, -c
    return nn, c, rms, pts[ok]


def _strip_width(patch: Patch, n, c, p0, p1, c_in, depth: float = 6.0, trim: float = 0.15,
                 blocked: np.ndarray | None = None) -> float:
    """Width (px, along −n) of a band of different brightness just inside the side n·x = c (e.g. a
    lit top face above a shaded front face), 0 when there is none or it is not resolved: a
    blurred two-step brightness model fitted to the object's brightness (its colour's component
    along the object's chromaticity, after the background is removed) across the side."""
    from scipy.optimize import least_squares
    d = np.array([-n[1], n[0]])
    L = float(np.linalg.norm(p1 - p0))
    s0 = float((p0 - c * n) @ d)
    s1 = float((p1 - c * n) @ d)
    lo, hi = min(s0, s1), max(s0, s1)
    s = np.arange(lo + trim * L, hi - trim * L, 1.0)
    if len(s) < 5:
        return 0.0
    base = c * n + s[:, None] * d
    t = np.arange(-2.5, depth + 1e-9, 0.25)
    h, w = patch.mask.shape
    xy = base[:, None, :] - t[None, :, None] * n
    keep = np.all((xy[..., 0] >= 0) & (xy[..., 0] <= w - 1) & (xy[..., 1] >= 0) & (xy[..., 1] <= h - 1), axis=1)
    if blocked is not None:
        xi = np.clip(np.round(xy[..., 0]).astype(int), 0, w - 1)
        yi = np.clip(np.round(xy[..., 1]).astype(int), 0, h - 1)
        keep &= ~np.any(blocked[yi, xi], axis=1)
    if keep.sum() < 5:
        return 0.0
    base = base[keep]
    prof = _profiles(patch, base, -n, t)
    c_out = np.broadcast_to(prof[:, :3].mean(axis=1)[:, None, :], prof.shape)
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    ao = c_out @ a
    oo = np.maximum(np.einsum("...c,...c->...", c_out, c_out), 1e-9)
    det = np.maximum(oo - ao * ao, 1e-9)
    gamma = (np.einsum("...c,...c->...", prof, c_out) - ao * (prof @ a)) / det
    alpha = (prof @ a - gamma * ao).mean(axis=0)          # brightness × coverage, averaged along the side
    cov = (1.0 - gamma).mean(axis=0)                      # coverage, whatever the brightness
    if not (np.all(np.isfinite(alpha)) and np.all(np.isfinite(cov))):
        return 0.0
    from scipy.special import ndtr
    # the silhouette's blur and position from the coverage, then the band from the brightness
    try:
        r1 = least_squares(lambda th: ndtr((t - th[0]) / th[1]) - cov, [0.0, 0.5],
                           bounds=([-1.5, 0.15], [1.5, 2.0]))
    except ValueError:
        return 0.0
    d0, sg = r1.x
    C1 = ndtr((t - d0) / sg)

    def model(th):
        ab, ad, wd = th
        C2 = ndtr((t - d0 - wd) / sg)
        return ab * (C1 - C2) + ad * C2

    inner = float(np.median(alpha[t > depth - 2.0]))
    best = None
    for w0 in np.array([0.5, 1.5, 3.0]) * (depth / 6.0):
        try:
            r = least_squares(lambda th: model(th) - alpha, [float(alpha.max()), inner, float(w0)],
                              bounds=([0.0, 0.0, 0.0], [1e4, 1e4, depth - 1.0]))
        except ValueError:
            continue
        if best is None or r.cost < best.cost:
            best = r
    if best is None:
        return 0.0
    ab, ad, wd = best.x
    if abs(ab - ad) < 0.15 * max(ab, ad) or wd < 0.2:
        return 0.0
    return float(wd)


def plate_top_middle(patch: Patch, shaded: bool = True, blocked: np.ndarray | None = None) -> np.ndarray | str:
    """Middle of the top edge of an upright thin plate (a box), from its silhouette: the four
    sides of the outline (convex hull → quadrilateral), each refined to a sub-pixel line (profiles
    as wide as the hull strays from the side), then again between those lines' corners → the top
    face's centre line = the upper long side moved inwards by half the width of the lit top face
    (`_strip_width`, 0 when seen edge-on) → its crossings with the two end sides → the image of
    their 3-D middle (harmonic conjugate of the long sides' vanishing point). A box shows one end
    face beside the front face: that end's side is the back edge, the other the front edge, and
    the midpoint of the centre line's crossings with them is still the top face's middle."""
    found = _quad_corners(patch.mask)
    if found is None:
        return "the plate's outline is not a quadrilateral"
    quad, stray = found
    centroid = weighted_centroid(patch.mask)
    c_in = _interior_colour(patch)
    # a profile still on the plate at its outer end is told by its colour (when the background's
    # chromaticity differs from the plate's)
    outside = patch.rgb[patch.mask == 0]
    chroma = bool(shaded and len(outside) and _other_chroma(np.median(outside, axis=0), c_in))
    lines = []
    for i in range(4):
        # the profiles reach as far off the rough side as the silhouette strays from it
        ln = _side_line(patch, quad[i], quad[(i + 1) % 4], centroid, c_in, shaded, blocked,
                        R=max(3.0, float(np.ceil(2.0 * stray[i] + 3.0)) / 2.0), outside_chroma=chroma)
        if ln is None:
            return (f"side {i + 1} of the plate's outline has too few clean edge points (hidden by another "
                    "object, cut by the image border or low contrast)")
        lines.append(ln)
    # second pass between the fitted lines' corners: the hull's corners cut the silhouette's short
    # sides (the top and end faces seen obliquely, a few px wide and wider the finer the image), so a
    # rough side can run several px off its edge at one end, beyond the profiles' window
    refined = [_hmeet(_hline(*lines[i - 1][:2]), _hline(*lines[i][:2])) for i in range(4)]
    if all(q is not None for q in refined):
        refined = np.array(refined)
        if np.all(np.linalg.norm(refined - quad, axis=1) < 0.25 * min(
                np.linalg.norm(quad - np.roll(quad, 1, axis=0), axis=1))):
            second = [_side_line(patch, refined[i], refined[(i + 1) % 4], centroid, c_in, shaded, blocked,
                                 outside_chroma=chroma) for i in range(4)]
            if all(ln is not None for ln in second):
                quad, lines = refined, second
    lens = [float(np.linalg.norm(quad[(i + 1) % 4] - quad[i])) for i in range(4)]
    pair = (0, 2) if lens[0] + lens[2] >= lens[1] + lens[3] else (1, 3)
    ends = tuple(k for k in range(4) if k not in pair)
    top_k = min(pair, key=lambda k: lines[k][0][1])           # outward normal most upwards
    bot_k = pair[0] if top_k == pair[1] else pair[1]
    n, c = lines[top_k][0], lines[top_k][1]
    # the band's width grows with the image's resolution: profiles deep enough to see past it
    height = abs(float(n @ (0.5 * (quad[bot_k] + quad[(bot_k + 1) % 4]))) - c)
    depth = max(6.0, 0.25 * height)
    w = _strip_width(patch, n, c, quad[top_k], quad[(top_k + 1) % 4], c_in, depth=depth, blocked=blocked)
    mid_line = _hline(n, c - 0.5 * w)
    E = [_hmeet(mid_line, _hline(lines[k][0], lines[k][1])) for k in ends]
    if E[0] is None or E[1] is None:
        return "the plate's end sides are parallel to its top edge"
    L = float(np.linalg.norm(E[1] - E[0]))
    if L < 6:
        return f"the plate's top edge is only {L:.1f} px long"
    u = (E[1] - E[0]) / L
    V = np.cross(_hline(n, c), _hline(lines[bot_k][0], lines[bot_k][1]))
    if abs(V[2]) > 1e-12:
        v = float((V[:2] / V[2] - E[0]) @ u)
        if abs(v) < 1e6 and abs(2 * v - L) > 1e-6:
            m = v * L / (2 * v - L)        # harmonic conjugate: image of the 3-D middle
            if 0 < m < L:
                return E[0] + m * u
    return E[0] + 0.5 * L * u


def shadow_mask(hsv: np.ndarray, surface_low, surface_high, shadow_ratio: float, background_px: int,
                tool_mask: np.ndarray, exclude_tool_px: float) -> tuple[np.ndarray, np.ndarray]:
    """(shadow mask 0/255, blocked mask 0/1): surface-coloured pixels darker than shadow_ratio ×
    the local surface brightness (a median over background_px, which must be wider than twice the
    shadow), minus the tool's own pixels grown by exclude_tool_px. Blocked = not surface or tool:
    a shadow boundary there is not a shadow edge."""
    surf = cv2.inRange(hsv, np.array(surface_low, np.uint8), np.array(surface_high, np.uint8))
    V = hsv[..., 2]
    if not surf.any():
        return np.zeros_like(surf), np.ones_like(surf)
    fill = np.uint8(np.median(V[surf > 0]))
    Vf = np.where(surf > 0, V, fill).astype(np.uint8)
    H, W = V.shape
    f = max(1, int(background_px) // 10)
    small = cv2.resize(Vf, (max(1, W // f), max(1, H // f)), interpolation=cv2.INTER_AREA)
    k = max(3, int(round(background_px / f)) | 1)
    k = min(k, (min(small.shape) - 1) | 1 if min(small.shape) > 3 else 3)
    bg_small = cv2.medianBlur(small, k)
    bg = cv2.resize(bg_small, (W, H), interpolation=cv2.INTER_LINEAR).astype(np.float32)
    dark = (surf > 0) & (V.astype(np.float32) < shadow_ratio * bg)
    excl = dilate(tool_mask, exclude_tool_px) > 0 if tool_mask is not None else np.zeros_like(dark)
    dark &= ~excl
    # not-surface specks from noise (a pale surface's hue is unstable) are not objects
    other = cv2.morphologyEx((surf == 0).astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    blocked = ((other > 0) | excl).astype(np.uint8)
    return dark.astype(np.uint8) * 255, blocked
