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


def _blur_weights(sigma: float) -> np.ndarray:
    """Normalised Gaussian weights of the row offsets −3…3 (as `_count_model` computes them)."""
    g = np.exp(-0.5 * (_OFFS / sigma) ** 2)
    return g / g.sum()


_BLUR = {sg: _blur_weights(sg) for sg in _STAIR_SIGMAS if sg > 0.0}   # row offsets −3…3


def _stair_steps(r: np.ndarray, side: int, A: np.ndarray, B: np.ndarray):
    """Where the observed columns of point-sampled edges x = a·r + b step on the grid A × B (B a
    linspace): the columns at B[0] per (a, row, row offset −3…3), (nA, n, 7), and the first B
    index at which each has risen by s = 1, 2, …, (nA, n, S, 7) int32; nB where not on the grid.

    For a fixed a and row the column ceil(x) (left edge) or floor(x) (right) only rises with b,
    at most twice over the grid's ≤ 1.5 px of b, so these say everything the nA·nB·n·7 grid
    evaluation did in O(nA·n·7). A step's index comes from the line equation; where that lands
    within rounding of a grid point it is decided with the same floating-point operations as a
    direct evaluation, so the columns are exactly those of the grid points."""
    F = np.ceil if side < 0 else np.floor
    nB = len(B)
    v = A[:, None, None] * r[None, :, None]            # (nA, n, 1) a·r, as the direct evaluation
    w = A[:, None, None] * _OFFS                        # (nA, 1, 7) a·offset
    y0 = (v + B[0]) + w
    c0 = F(y0)
    per_px = (nB - 1) / (B[-1] - B[0])
    # ceil(y) ≥ c0 + s ⟺ y > c0 + s − 1: the first j > p; floor(y) ≥ c0 + s: the first j ≥ p
    rise = np.arange(0.0, math.floor(B[-1] - B[0]) + 1.0) + (0.0 if side < 0 else 1.0)
    p = ((c0 - y0) * per_px)[:, :, None, :] + (rise * per_px)[:, None]          # (nA, n, S, 7)
    q = np.rint(p)
    J = q + (q < p)
    near = np.abs(p - q) < 1e-6
    if near.any():                                      # within rounding of a grid point: exactly
        ia, ik, is_, io = np.nonzero(near)
        qn = q[near]
        y = (v[ia, ik, 0] + B[np.minimum(qn, nB - 1).astype(int)]) + w[ia, 0, io]
        reached = F(y) >= c0[ia, ik, io] + rise[is_] + (1.0 if side < 0 else 0.0)
        J[near] = np.where((qn <= nB - 1) & reached, qn, qn + 1.0)
    np.minimum(J, nB, out=J)
    J = J.astype(np.int32)
    on = (J < nB).any(axis=(0, 1, 3))                   # rises that happen on the grid
    return c0, (J if on.all() else J[:, :, on])


def _stair_costs(r, x, side, A, B, sigmas):
    """Cost Σ_rows min((model − x)², cap) of the point-sampled edge model on the grid A × B for each
    row-blur candidate in `sigmas`: {sigma: (nA, nB)}.

    The model column of a row is Σ_o g_o·(column at offset o ∓ 0.5) (g: the blur's weights over
    the row offsets −3…3; sigma 0: offset 0 alone). Along b it only changes where one of the
    columns steps (`_stair_steps`, shared by all sigmas), so each row's cost is evaluated once
    per step, in order along b, and its changes are summed into the grid: O(nA·n·steps) instead
    of O(nA·nB·n·7). Rows without a step on the grid (most, on a fine grid) cost the same at
    every b."""
    c0, J = _stair_steps(r, side, A, B)
    nA, n, S, _ = J.shape
    nB, rows, E = len(B), nA * n, S * 7
    q0 = (c0 - 0.5 if side < 0 else c0 + 0.5).reshape(rows, 7)
    xr = np.tile(x, nA)
    cell = np.arange(rows) // n * (nB + 1)                     # flat grid index of (a, b index 0)
    out = {}
    if any(sg <= 0.0 for sg in sigmas):
        # unblurred: the row's own column (offset 0) alone, its rises already in order along b
        d0 = q0[:, 3] - xr
        f0 = np.minimum(d0 ** 2, _STAIR_ROW_CAP)[None]
        J0 = J[..., 3].reshape(rows, S)
        act = np.flatnonzero(J0[:, 0] < nB) if S else np.zeros(0, int)   # rows that rise on the grid
        f = np.minimum((d0[act] + np.arange(1.0, S + 1.0)[:, None]) ** 2, _STAIR_ROW_CAP)[None]
        out[0.0] = _grid_sum(f, f0, act, (cell[act, None] + J0[act]).T, nA, nB)[0]
    blurred = [sg for sg in sigmas if sg > 0.0]
    if blurred:
        G = np.stack([_BLUR[sg] for sg in blurred])              # (nS, 7)
        d0 = np.stack([q0 @ g for g in G]) - xr                  # the model − x at b index 0, (nS, rows)
        f0 = np.minimum(d0 ** 2, _STAIR_ROW_CAP)
        J = J.reshape(rows, E)
        act = np.flatnonzero((J < nB).any(axis=1))               # the rows with a step on the grid
        # each such row's steps in order along b: one sort of (row, b index, step) keys; the
        # steps beyond the grid sort last, and the columns no row reaches are dropped
        eb = max(E - 1, 1).bit_length()
        start = (np.arange(len(act)) * (nB + 1))[:, None]
        key = np.sort((((start + J[act]) << eb) | np.arange(E)).ravel()).reshape(len(act), E)
        Js = (key >> eb) - start
        used = int(np.count_nonzero(Js < nB, axis=1).max()) if len(act) else 0
        # the model after each step: + the weights of the offsets stepped so far, (nS, steps, rows)
        f = np.take(G[:, np.arange(E) % 7], (key[:, :used] & ((1 << eb) - 1)).T, axis=1)
        for t in range(1, used):
            f[:, t] += f[:, t - 1]
        f += d0[:, None, act]
        np.square(f, out=f)
        np.minimum(f, _STAIR_ROW_CAP, out=f)
        out.update(zip(blurred, _grid_sum(f, f0, act, (cell[act, None] + Js[:, :used]).T, nA, nB)))
    return {sg: out[0.0 if sg <= 0.0 else sg] for sg in sigmas}


def _grid_sum(f, f0, act, at, nA, nB):
    """Σ_rows cost on the grid, (nS, nA, nB), from each (a, row)'s cost f0 (nS, rows) at b index 0
    and, for the rows `act`, their cost f (nS, steps, len(act)) after each of their steps, in
    order along b, which fall on the flat grid indices `at` (steps, len(act): a index·(nB + 1) +
    b index; b index nB: beyond the grid): the changes summed into the grid, then accumulated
    along b."""
    nS, size = len(f0), nA * (nB + 1)
    C = np.zeros((nS, nA, nB))
    if f.size:
        df = np.empty_like(f)                       # the cost's change at each step
        np.subtract(f[:, 1:], f[:, :-1], out=df[:, 1:])
        np.subtract(f[:, 0], f0[:, act], out=df[:, 0])
        at = at.ravel()
        for k in range(nS):
            C[k] = np.bincount(at, df[k].ravel(), minlength=size).reshape(nA, nB + 1)[:, :nB]
        np.cumsum(C, axis=-1, out=C)
    C += f0.reshape(nS, nA, -1).sum(axis=-1)[..., None]
    return C


def _stair_sets(r, x, side, a0, b0, sd_a):
    """Near-optimal lines x = a·r + b (r centred) for edge columns that are a point-sampled
    staircase, per row-blur candidate: {sigma: (A, B, cost)} of the grid points whose cost is
    within tolerance of that sigma's best. Brute force on a grid around the straight fit, refined
    once over the near-optimal box (blur candidates with the same box share the refined grid)."""
    n = len(r)
    da, db = max(0.02, 4.0 * sd_a), 0.75
    A = a0 + da * np.linspace(-1.0, 1.0, 31)
    B = b0 + db * np.linspace(-1.0, 1.0, 31)
    coarse = _stair_costs(r, x, side, A, B, _STAIR_SIGMAS)
    c_best = min(float(C.min()) for C in coarse.values())
    boxes = {}
    for sg, C in coarse.items():
        cmin = float(C.min())
        if cmin > 1.5 * c_best + 0.02 * n:
            continue                       # this blur does not explain the edges: not refined
        ia, ib = np.nonzero(C <= cmin + 0.1 * cmin + 0.02 * n)
        box = (max(ia.min() - 1, 0), min(ia.max() + 1, len(A) - 1),
               max(ib.min() - 1, 0), min(ib.max() + 1, len(B) - 1))
        boxes.setdefault(box, []).append(sg)
    fine = {}
    for (a_lo, a_hi, b_lo, b_hi), sgs in boxes.items():
        A2 = np.linspace(A[a_lo], A[a_hi], 25)
        B2 = np.linspace(B[b_lo], B[b_hi], 25)
        for sg, C2 in _stair_costs(r, x, side, A2, B2, sgs).items():
            c2 = float(C2.min())
            ia, ib = np.nonzero(C2 <= c2 + 0.1 * c2 + 0.02 * n)
            fine[sg] = (A2[ia], B2[ib], C2[ia, ib], (A2[1] - A2[0], B2[1] - B2[0]))
    return {sg: fine[sg] for sg in _STAIR_SIGMAS if sg in fine}


def _count_model(cl, fr, sigma):
    """Pixel centres between every left edge and right edge, (nL, nR, rows), blurred across rows,
    from the first inside column ceil(xl) (nL, rows, 7 row offsets −3…3; sigma 0: (nL, rows), the
    row itself) and one past the last, floor(xr) + 1 (nR, rows[, 7])."""
    if sigma <= 0.0:
        return np.maximum(fr[None] - cl[:, None], 0.0)
    g = np.exp(-0.5 * (np.arange(-3, 4) / sigma) ** 2)
    return np.maximum(fr[None] - cl[:, None], 0.0) @ (g / g.sum())


def _distinct(c: np.ndarray):
    """Distinct integer patterns c[i] of `c` (n, …) and, per i, which one it is: the lines of a
    near-optimal set mostly give the same pixel columns at the tip. (A hash of each pattern,
    checked; np.unique(axis=0) is slow.)"""
    flat = c.reshape(len(c), -1).astype(np.int64)
    h = _HASH[:flat.shape[1]] if flat.shape[1] <= len(_HASH) else \
        np.random.default_rng(0).integers(1, 2 ** 62, flat.shape[1])
    key = (flat - flat.min(axis=0)) @ h                             # wraps around: only a hash
    _, first, inv = np.unique(key, return_index=True, return_inverse=True)
    inv = inv.reshape(-1)
    if not np.array_equal(flat[first][inv], flat):                  # a collision: the slow way
        _, first, inv = np.unique(flat, axis=0, return_index=True, return_inverse=True)
        inv = inv.reshape(-1)
    return c[first], inv


_HASH = np.random.default_rng(0).integers(1, 2 ** 62, 64 * 7)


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
            cl = np.ceil(AL[:, None, None] * (re - rl) + BL[:, None, None])         # (nL, m, 7)
            fr = np.floor(AR[:, None, None] * (re - rr) + BR[:, None, None]) + 1.0  # (nR, m, 7)
            if sg <= 0.0:
                cl, fr = cl[..., 3], fr[..., 3]           # unblurred: only the row itself counts
            # the penalty depends on a line only through these columns: once per distinct pattern
            (ul, il), (ur, ir) = _distinct(cl), _distinct(fr)
            cnt = _count_model(ul, ur, sg)                                  # (uL, uR, m)
            pen = np.minimum((cnt - tip_w) ** 2, _STAIR_ROW_CAP).sum(axis=-1)[il[:, None], ir[None, :]]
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
    cov = _cov(tips) if len(tips) > 1 else np.zeros((2, 2))
    # floor: one grid step of each line, propagated roughly
    fl = (steps[0][1] ** 2 + steps[1][1] ** 2) / 12.0
    cov = cov + np.eye(2) * fl
    lines = ((float(AL[iL].mean()), float(BL[iL].mean()), rl), (float(AR[iR].mean()), float(BR[iR].mean()), rr))
    return lines, tip, cov, cmin


def _cov(points: np.ndarray) -> np.ndarray:
    """np.cov(points.T) for points (N ≥ 2, 2): the same operations, without its overhead."""
    X = np.array(points.T, ndmin=2, dtype=np.float64)
    X -= X.mean(axis=1)[:, None]
    c = np.dot(X, X.T.conj())
    c *= np.true_divide(1, X.shape[1] - 1)
    return c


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
