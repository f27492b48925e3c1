"""The two edge lines of a taper from per-row chord ends: straight least squares for anti-aliased
images, or — for point-sampled renderers, whose edges are half-pixel staircases — the lines that
reproduce the staircase and the pixel counts of the rows at the tip."""
from __future__ import annotations

import math

import numpy as np

from .wedge import MIN_EDGE_SIGMA_PX, WedgeConfig


_STAIR_SIGMAS = (0.0, 0.4, 0.7, 1.0)   # row-to-row blur candidates of the point-sampled edge model
_STAIR_GAIN = 0.5            # the staircase model is used when it leaves < this × the straight fit's cost
_STAIR_MIN_RMS = 0.08        # ... and the straight fit leaves ≥ this rms (px): there are steps to explain
_STAIR_ROW_CAP = 1.0         # px²: one bad row costs at most this in the staircase fit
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
    s2 = max(ssr / max(nk - 2, 1), MIN_EDGE_SIGMA_PX ** 2)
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
