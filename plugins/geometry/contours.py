"""Outlines and moments of a mask: contours, principal axis and narrow end, straight runs of a
contour, and the quadrilateral of a convex hull."""
from __future__ import annotations

import math

import cv2
import numpy as np

from .masks import Patch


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


def longest_run(flags: np.ndarray, max_gap: int = 2) -> np.ndarray:
    """Indices of the longest circular run of True in `flags`, bridging gaps of ≤ max_gap (the
    first longest, counting from the run after the last gap; a run across the end wraps)."""
    idx = np.flatnonzero(flags)
    m = idx.size
    if m == 0:
        return idx
    gap = np.empty(m, idx.dtype)                   # to the next True, circularly
    np.subtract(idx[1:], idx[:-1], out=gap[:-1])
    gap[-1] = idx[0] + flags.size - idx[-1]
    ends = np.flatnonzero(gap > max_gap + 1)       # last index of each run
    if ends.size == 0:
        return idx
    start = (int(ends[-1]) + 1) % m                # the runs start after the last gap
    first = (int(ends[0]) - start) % m + 1         # the run from `start`, wrapping if need be
    lens = np.diff(ends)
    if lens.size == 0 or first >= lens.max():
        return idx[start:start + first] if start + first <= m else np.concatenate([idx[start:], idx[:ends[0] + 1]])
    k = int(np.argmax(lens))
    return idx[ends[k] + 1:ends[k + 1] + 1]


def longest_runs(flags: np.ndarray, max_gap: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """`longest_run` of every row of `flags` (rows, n) at once: its length per row, and its
    members as a mask (rows, n)."""
    rows, n = flags.shape
    length = np.zeros(rows, int)
    member = np.zeros((rows, n), bool)
    r, c = np.nonzero(flags)
    if not r.size:
        return length, member
    cnt = np.bincount(r, minlength=rows)
    have = np.flatnonzero(cnt)
    first = np.cumsum(cnt) - cnt                   # each row's first True (in r, c)
    last = first + cnt - 1
    gap = np.empty_like(c)                         # to the next True of the row, circularly
    gap[:-1] = c[1:] - c[:-1]
    gap[last[have]] = c[first[have]] + n - c[last[have]]
    ends = np.flatnonzero(gap > max_gap + 1)       # last True of each run
    length[have] = cnt[have]                       # no gap: the whole row is one run
    lo, hi = np.zeros(rows, int), np.full(rows, n - 1)   # the best run's first and last column
    if ends.size:
        er = r[ends]
        k0 = np.searchsorted(er, np.arange(rows))  # each row's first and last run end
        k1 = np.searchsorted(er, np.arange(rows), side="right") - 1
        some = np.flatnonzero(k1 >= k0)
        # the run across the row's end (after its last gap, up to its first) comes first, then
        # the others in order; the first longest wins
        length[some] = cnt[some] + ends[k0[some]] - ends[k1[some]]
        nxt = ends[k1[some]] + 1
        lo[some] = c[np.where(nxt > last[some], first[some], nxt)]
        hi[some] = c[ends[k0[some]]]
        inner = np.flatnonzero(er[1:] == er[:-1])
        if inner.size:
            ilen = ends[inner + 1] - ends[inner]
            best = np.full(rows, -1)
            np.maximum.at(best, er[inner], ilen)
            row_i = er[inner]
            # the first inner run of its row with the row's best inner length, if longer than the wrap run
            win = (ilen == best[row_i]) & (ilen > length[row_i])
            wi = np.flatnonzero(win)
            wi = wi[np.unique(row_i[wi], return_index=True)[1]]
            rw = row_i[wi]
            length[rw] = ilen[wi]
            lo[rw] = c[ends[inner[wi]] + 1]
            hi[rw] = c[ends[inner[wi] + 1]]
    col = np.arange(n)
    wrap = lo > hi
    member = flags & np.where(wrap[:, None], (col >= lo[:, None]) | (col <= hi[:, None]),
                              (col >= lo[:, None]) & (col <= hi[:, None]))
    return length, member


def straight_part(q: np.ndarray, kink_px: float = 1.0) -> np.ndarray:
    """The straight stretch of contour points q (sorted from the tip outward): a line through the
    nearer 60 % is followed outward until three consecutive points leave it by more than kink_px
    (where a taper turns into the shaft, or a flank into the base)."""
    if len(q) < 5:
        return q
    seed = q[: max(3, int(0.6 * len(q)))]
    m = seed.mean(axis=0)
    _, vecs = np.linalg.eigh(np.cov((seed - m).T))
    off = np.abs((q - m) @ vecs[:, 0]) > kink_px
    i0 = len(seed)
    three = np.flatnonzero(off[i0:-2] & off[i0 + 1:-1] & off[i0 + 2:])   # three in a row off the line
    return q[:i0 + int(three[0])] if three.size else q


def contour_tangents(pts: np.ndarray, k: int = 3) -> np.ndarray:
    """Unit tangent of a closed contour at each point (chord over ±k points), in contour order."""
    if len(pts) < 2 * k + 1:
        k = max(1, len(pts) // 3)
    t = np.roll(pts, -k, axis=0) - np.roll(pts, k, axis=0)
    return t / np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)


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


def quad_corners(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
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
