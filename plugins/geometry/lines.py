"""Straight lines: intersections, robust line fits through edge points or chord middles, and
homogeneous lines (for vanishing points)."""
from __future__ import annotations

import numpy as np


def intersect(n1, c1, n2, c2) -> np.ndarray | None:
    A = np.array([n1, n2], dtype=float)
    det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    if abs(det) < 1e-9:
        return None
    return np.linalg.solve(A, np.array([c1, c2], dtype=float))


def tls_line(points: np.ndarray, iterations: int = 4):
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


def hline(n, c) -> np.ndarray:
    """Homogeneous line of n·x = c."""
    return np.array([n[0], n[1], -c], dtype=float)


def hcross(u, v) -> np.ndarray:
    """np.cross of two 3-vectors (the line through two homogeneous points, or the point where two
    lines meet), the same values without its overhead (~30 µs; called several times a frame)."""
    return np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]], dtype=float)


def hmeet(l1, l2) -> np.ndarray | None:
    p = hcross(l1, l2)
    if abs(p[2]) < 1e-12 * max(1.0, float(np.abs(p[:2]).max())):
        return None
    return p[:2] / p[2]


def robust_line(pts: np.ndarray, by_rows: bool, min_points: int, tol_px: float = 0.6,
                 iterations: int = 4) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Line through chord middles: lateral coordinate = α + β·(row or column), least squares with
    outlier rejection. Returns (point on line, unit direction, inlier mask) or None."""
    if by_rows:
        x, y = pts[:, 0], pts[:, 1]
    else:
        x, y = pts[:, 1], pts[:, 0]
    keep = np.ones(len(x), bool)
    coef = None
    for _ in range(iterations):
        if keep.sum() < min_points:
            return None
        coef = np.polyfit(y[keep], x[keep], 1)
        res = x - np.polyval(coef, y)
        mad = 1.4826 * np.median(np.abs(res[keep] - np.median(res[keep])))
        new = np.abs(res) <= max(tol_px, 3.0 * mad)
        if np.array_equal(new, keep):
            break
        keep = new
    if keep.sum() < min_points:
        return None
    beta, alpha = coef
    ym = float(np.mean(y[keep]))
    if by_rows:
        p, d = np.array([alpha + beta * ym, ym]), np.array([beta, 1.0])
    else:
        p, d = np.array([ym, alpha + beta * ym]), np.array([1.0, beta])
    return p, d / np.linalg.norm(d), keep
