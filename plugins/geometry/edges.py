"""One straight side of a patch to sub-pixel accuracy from coverage profiles across it, and the
width of a band of different brightness just inside a side (a lit face beside a shaded one).

Both run several times per frame in real time, on a few dozen profiles each: the small fits are
written out here (a closed-form line, Levenberg–Marquardt with analytic Jacobians) because the
general tools (np.cov + eigh, scipy's least_squares) spend far more on set-up than on the work."""
from __future__ import annotations

import math

import cv2
import numpy as np

from .coverage import image_noise, mix_coverage, other_chroma
from .masks import Patch

_SQRT_2PI = math.sqrt(2.0 * math.pi)
_POW3 = np.arange(4.0)


def _remap(rgb: np.ndarray, X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Colours (S, K, 3) sampled (bilinear) at the points (X, Y), each (S, K). The coordinates are
    kept apart, not as (S, K, 2): numpy runs its loops along the last axis, slow when it is 2 long."""
    return cv2.remap(rgb, X.astype(np.float32), Y.astype(np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE).astype(float)


def _in_crop(X: np.ndarray, Y: np.ndarray, w: int, h: int) -> np.ndarray:
    """Per profile (a row of X, Y: samples along a straight line, in order): do all lie in the
    w × h crop? A row's two ends are its extremes, so only they are tested."""
    x, y = X[:, [0, -1]], Y[:, [0, -1]]
    return ((x >= 0) & (x <= w - 1) & (y >= 0) & (y <= h - 1)).all(axis=1)


def _unblocked(X: np.ndarray, Y: np.ndarray, blocked: np.ndarray) -> np.ndarray:
    """Per profile (a row of X, Y): does none of its samples' nearest pixels lie on `blocked`?"""
    h, w = blocked.shape
    xi = np.clip(np.rint(X).astype(np.intp), 0, w - 1)
    yi = np.clip(np.rint(Y).astype(np.intp), 0, h - 1)
    return ~blocked[yi, xi].any(axis=1)


def _median(x: np.ndarray) -> float:
    """np.median of a 1-D float array, the same value (mean of the two middle ones), without its
    overhead — it is called for every trimming round of every side."""
    k = x.size
    p = np.partition(x, [(k - 1) // 2, k // 2])
    return 0.5 * (p[(k - 1) // 2] + p[k // 2])


def _tls(points: np.ndarray, iterations: int = 4):
    """`lines.tls_line`'s trimmed total-least-squares line n·x = c (the same trimming), with the
    2×2 eigenvector in closed form and without the extras: (n, c, rms) or None. n's sign is arbitrary."""
    if len(points) < 3:
        return None
    keep = np.ones(len(points), bool)
    p = points
    for _ in range(iterations):
        m = p.sum(axis=0) / len(p)
        q = p - m
        sxx, sxy, _, syy = (q.T @ q).ravel().tolist()
        phi = 0.5 * math.atan2(2.0 * sxy, sxx - syy)          # direction of the largest spread
        n = np.array([-math.sin(phi), math.cos(phi)])
        c = float(n @ m)
        r = np.abs(points @ n - c)
        sigma = 1.4826 * _median(r[keep])
        new = r <= max(3.0 * sigma, 0.15)
        if not (new ^ keep).any() or np.count_nonzero(new) < 3:
            break
        keep = new
        p = points[keep]
    r = p @ n - c
    return n, c, float(np.sqrt(np.mean(r * r)))


_SIDE_OUT_PX = 2.25   # the background of a side's edge is taken this far outside it


def side_line(patch: Patch, p0, p1, centroid, c_in, shaded: bool, blocked=None, R: float = 3.0,
               trim: float = 0.15, outside_chroma: bool = False, noise: float | None = None):
    """Sub-pixel line of one straight side of a patch between rough corners p0, p1: (outward n, c,
    rms, points) or None. Profiles across the side every pixel over its middle, ±R px, coverage
    from the colours against the profile's outer end (shaded model), edge = where the coverage
    integral puts it; total-least-squares line through the edge points, trimmed. R must cover how
    far the rough side is off the edge. `outside_chroma` (the background's chromaticity is not the
    object's): a profile whose outer end has the object's chromaticity is not used — it lies on
    the object, and a step in its shading (a lit face beside a shaded one) would pass for the edge.
    `noise`: `image_noise(patch.rgb)`, when the caller has it (it is the same for every side)."""
    return side_lines(patch, [(p0, p1)], centroid, c_in, shaded, blocked, [R], trim, outside_chroma, noise)[0]


def _offsets(ts: list[np.ndarray], counts: list[int]):
    """Per profile, its side's sample offsets ts[i] padded to the longest with the last one (a
    repeated sample changes no test), which steps between them are real (None: all) and its last
    sample's index."""
    K = max(len(t) for t in ts)
    if all(len(t) == K for t in ts):                 # the usual case: one R for all sides
        return np.broadcast_to(ts[0], (sum(counts), K)), None, K - 1
    T = np.array([np.concatenate([t, np.full(K - len(t), t[-1])]) for t in ts])
    last = np.array([len(t) - 1 for t in ts])
    steps = np.arange(K - 1) < last[:, None]
    return np.repeat(T, counts, axis=0), np.repeat(steps, counts, axis=0), np.repeat(last, counts)


def _pair_sums(v: np.ndarray, steps: np.ndarray | None) -> np.ndarray:
    """Per row, Σ (v[k] + v[k+1]) over its real steps (trapezoidal integral × 2/dt)."""
    pairs = v[:, 1:] + v[:, :-1]
    return (pairs if steps is None else np.where(steps, pairs, 0.0)).sum(axis=1)


def side_lines(patch: Patch, sides, centroid, c_in, shaded: bool, blocked=None, R=3.0, trim: float = 0.15,
               outside_chroma: bool = False, noise: float | None = None) -> list:
    """`side_line` of several sides (p0, p1) of a patch at once, R one for all or one per side: the
    list of their results. All their profiles go through each step together — a side's own cost
    is mostly per-call overhead."""
    Rs = np.broadcast_to(np.asarray(R, float), (len(sides),))
    h, w = patch.mask.shape
    out = [None] * len(sides)
    live, ns, bases, Rl = [], [], [], []
    for i, (p0, p1) in enumerate(sides):
        L = float(np.linalg.norm(p1 - p0))
        if L < 6:
            continue
        d = (p1 - p0) / L
        n = np.array([d[1], -d[0]])
        if (centroid - p0) @ n > 0:
            n = -n                                   # outward
        s = np.arange(trim * L, (1.0 - trim) * L, 1.0)
        live.append(i)
        ns.append(n)
        bases.append(p0 + s[:, None] * d)
        Rl.append(float(Rs[i]))
    if not live:
        return out
    counts = [len(b) for b in bases]
    ends = np.cumsum(counts)
    base, N = np.concatenate(bases), np.repeat(np.array(ns), counts, axis=0)      # per profile
    ar = np.arange(len(base))
    T, steps, last = _offsets([np.arange(-r, r + 1e-9, 0.5) for r in Rl], counts)   # inward offsets
    X, Y = base[:, :1] - T * N[:, :1], base[:, 1:] - T * N[:, 1:]
    prof = _remap(patch.rgb, X, Y)
    # one background colour per profile: the coverage model's per-profile terms are computed once
    bg = 0.5 * (prof[:, 0] + prof[:, 1])
    cov, _, gain = mix_coverage(prof, bg[:, None, :], c_in, shaded, with_resid=False)
    if noise is None:
        noise = image_noise(patch.rgb)
    slack = 4.0 * noise * gain[:, 0]
    ok = (_in_crop(X, Y, w, h) & (np.minimum(cov[ar, last - 1], cov[ar, last]) > 0.8 - slack)
          & (np.abs(cov[:, :2]).max(axis=1) < 0.2 + slack))
    if outside_chroma:
        ok &= other_chroma(bg, c_in)
    ok &= np.all((cov > -0.3 - slack[:, None]) & (cov < 1.3 + slack[:, None]), axis=1)
    if blocked is not None:
        ok &= _unblocked(X, Y, blocked)
    good = [k for k in range(len(live)) if ok[ends[k] - counts[k]:ends[k]].sum() >= max(5, 0.3 * counts[k])]
    if not good:
        return out
    integ = 0.25 * _pair_sums(cov, steps)                                # ∫ cov dt, dt = 0.5
    te = np.repeat(Rl, counts) - integ                                    # inward offset of the edge
    # second pass: the background just outside the edge (a shadow or another surface further out
    # must not count), the coverage integrated from there inwards
    T2, steps2, last2 = _offsets([np.arange(0.0, r + _SIDE_OUT_PX + 1e-9, 0.25) for r in Rl], counts)
    U = te[:, None] - _SIDE_OUT_PX + T2
    X, Y = base[:, :1] - U * N[:, :1], base[:, 1:] - U * N[:, 1:]
    prof2 = _remap(patch.rgb, X, Y)
    bg2 = (prof2[:, 0] + prof2[:, 1] + prof2[:, 2]) / 3.0
    cov2, _, _ = mix_coverage(prof2, bg2[:, None, :], c_in, shaded, with_resid=False)
    ok &= np.abs(cov2[:, :3]).max(axis=1) < 0.1 + slack
    if outside_chroma:
        ok &= other_chroma(bg2, c_in)
    ok &= _in_crop(X, Y, w, h)
    te = te - _SIDE_OUT_PX + (T2[ar, last2] - 0.125 * _pair_sums(cov2, steps2))
    pts = base - te[:, None] * N
    for k in good:
        rows = slice(ends[k] - counts[k], ends[k])
        p = pts[rows][ok[rows]]
        fit = _tls(p)
        if fit is not None:
            nn, c, rms = fit
            if nn @ ns[k] < 0:
                nn, c = -nn, -c
            out[live[k]] = (nn, c, rms, p)
    return out


def _box_lsq(fun, x0, lb, ub, xtol: float = 1e-10, max_iter: int = 100):
    """Minimise ½‖r(x)‖² over the box lb ≤ x ≤ ub from several starts at once (x0: (B, P)), for
    problems of a few parameters and a few dozen residuals, where scipy's least_squares spends
    ~1–2 ms a call on set-up and finite differences: Levenberg–Marquardt steps (Marquardt's
    scaling) with the analytic Jacobian, a coordinate on a bound that the gradient pushes against
    held there, steps clipped into the box, until a step moves no coordinate by more than xtol
    (relative) — the same optimum least_squares' trf converges to (its own spread is ~1e-8).
    Once the steps are below 1e-3 (relative) the full Hessian JᵀJ + Σ r·∇²r replaces JᵀJ: Gauss–
    Newton converges only linearly where the residuals stay large, Newton quadratically.
    fun(x (B, P)) → residuals (B, K), Jacobian (B, K, P), Σ_k r_k ∇²r_k (B, P, P).
    Returns x (B, P) and ½‖r‖² (B,)."""
    lb, ub = np.asarray(lb, float), np.asarray(ub, float)
    x = np.minimum(np.maximum(np.asarray(x0, float), lb), ub)
    scale = 1.0 + np.abs(x)
    r, J, S = fun(x)
    B, P = x.shape
    # the bookkeeping per start in plain floats: numpy's per-call overhead on (B,) arrays is most of the cost
    cost = np.einsum("bk,bk->b", r, r).tolist()          # 2 × ½‖r‖²
    lam, going, newton = [1e-3] * B, [True] * B, [False] * B
    bounded = bool(((x <= lb) | (x >= ub)).any())
    for _ in range(max_iter):
        Jt = J.transpose(0, 2, 1)
        M = Jt @ J
        if any(newton):
            M += S * np.array(newton, float)[:, None, None]
        g = Jt @ r[..., None]
        if not all(going):
            g *= np.array(going, float)[:, None, None]      # finished starts stay put
        dv = M.reshape(B, -1)[:, ::P + 1]                  # the diagonals (a view)
        dv *= np.array(lam)[:, None] + 1.0
        dv += 1e-300
        if bounded:
            free = ~(((x <= lb) & (g[..., 0] > 0)) | ((x >= ub) & (g[..., 0] < 0)))
            M = np.where(free[:, :, None] & free[:, None, :], M, np.eye(P))   # held coordinates: no step
            g = np.where(free[..., None], g, 0.0)
        try:
            xn = x - np.linalg.solve(M, g)[..., 0]
        except np.linalg.LinAlgError:                      # singular (Newton's term): damp more, retry
            newton, lam = [False] * B, [10.0 * v for v in lam]
            continue
        if ((xn < lb) | (xn > ub)).any():
            xn, bounded = np.minimum(np.maximum(xn, lb), ub), True
        rn, Jn, Sn = fun(xn)
        cn = np.einsum("bk,bk->b", rn, rn).tolist()
        step = (np.abs(xn - x) / scale).max(axis=1).tolist()
        better = [going[b] and cn[b] < cost[b] for b in range(B)]
        stay = [better[b] or not going[b] for b in range(B)]   # a finished start's xn is its x
        for b in range(B):
            # done: a step below xtol, or an accepted Newton step below √xtol (the next would be ~xtol)
            done = step[b] <= xtol or (better[b] and newton[b] and step[b] <= math.sqrt(xtol))
            if better[b]:
                newton[b] = newton[b] or step[b] <= 1e-3
                lam[b] = max(0.1 * lam[b], 1e-12)
            else:
                lam[b] *= 10.0
            going[b] = going[b] and not done and lam[b] < 1e10
        if all(stay):
            x, r, J, S = xn, rn, Jn, Sn
            cost = [cn[b] if better[b] else cost[b] for b in range(B)]
        elif any(better):
            sel = np.array(better)
            for a, an in ((x, xn), (r, rn), (J, Jn), (S, Sn)):
                a[sel] = an[sel]
            cost = [cn[b] if better[b] else cost[b] for b in range(B)]
        if not any(going):
            break
    return x, 0.5 * np.array(cost)


def strip_width(patch: Patch, n, c, p0, p1, c_in, depth: float = 6.0, trim: float = 0.15,
                 blocked: np.ndarray | None = None) -> float:
    """Width (px, along −n) of a band of different brightness just inside the side n·x = c (e.g. a
    lit top face above a shaded front face), 0 when there is none or it is not resolved: a
    blurred two-step brightness model fitted to the object's brightness (its colour's component
    along the object's chromaticity, after the background is removed) across the side."""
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
    X, Y = base[:, :1] - t * n[0], base[:, 1:] - t * n[1]
    keep = _in_crop(X, Y, w, h)
    if blocked is not None:
        keep &= _unblocked(X, Y, blocked)
    if keep.sum() < 5:
        return 0.0
    prof = _remap(patch.rgb, X[keep], Y[keep])
    c_out = (prof[:, 0] + prof[:, 1] + prof[:, 2]) / 3.0   # (S, 3): one background per profile
    a = c_in / max(float(np.linalg.norm(c_in)), 1e-9)
    ao = c_out @ a
    oo = np.maximum(np.einsum("sc,sc->s", c_out, c_out), 1e-9)
    det = np.maximum(oo - ao * ao, 1e-9)
    ap = (prof.reshape(-1, 3) @ a).reshape(prof.shape[:2])
    gamma = ((prof @ c_out[:, :, None])[..., 0] - ao[:, None] * ap) / det[:, None]
    alpha = (ap - gamma * ao[:, None]).mean(axis=0)       # brightness × coverage, averaged along the side
    cov = (1.0 - gamma).mean(axis=0)                      # coverage, whatever the brightness
    if not (np.all(np.isfinite(alpha)) and np.all(np.isfinite(cov))):
        return 0.0
    from scipy.special import ndtr      # here: scipy.special costs ~0.3 s to import

    # the silhouette's blur and position from the coverage, then the band from the brightness
    def edge(x):
        """Φ((t − d0)/σ) − coverage, its Jacobian and second-order term, x = (d0, σ)."""
        v = x[:, 1:]
        z = (t - x[:, :1]) / v
        phi = np.exp(-0.5 * z * z) / _SQRT_2PI
        r = ndtr(z) - cov
        J = np.empty(z.shape + (2,))
        J[..., 0] = -phi / v
        J[..., 1] = J[..., 0] * z
        m0, m1, m2, m3 = np.einsum("bk,bkj->jb", r * phi, z[..., None] ** _POW3) / (v[:, 0] * v[:, 0])
        S = np.empty((len(x), 2, 2))
        S[:, 0, 0] = -m1
        S[:, 0, 1] = S[:, 1, 0] = m0 - m2
        S[:, 1, 1] = 2.0 * m1 - m3
        return r, J, S

    d0, sg = _box_lsq(edge, [[0.0, 0.5]], [-1.5, 0.15], [1.5, 2.0])[0][0]
    C1 = ndtr((t - d0) / sg)
    tt, dphi = t - d0, 1.0 / (_SQRT_2PI * sg)

    def band(x):
        """The two-step brightness model − alpha, its Jacobian and second-order term, x = (ab, ad, wd)."""
        ab, step = x[:, :1], x[:, :1] - x[:, 1:2]           # step = ab − ad
        z = (tt - x[:, 2:]) / sg
        J = np.empty(z.shape + (3,))
        C2 = J[..., 1] = ndtr(z)
        J[..., 0] = C1 - C2
        phi = np.exp(-0.5 * z * z) * dphi                # −∂C2/∂wd
        J[..., 2] = step * phi
        r = ab * C1 - step * C2 - alpha                  # = ab·(C1 − C2) + ad·C2 − alpha
        rp = r * phi
        q = rp.sum(axis=1)
        S = np.zeros((len(x), 3, 3))
        S[:, 0, 2] = S[:, 2, 0] = q
        S[:, 1, 2] = S[:, 2, 1] = -q
        S[:, 2, 2] = (rp * z).sum(axis=1) * step[:, 0] / sg
        return r, J, S

    inner = float(np.median(alpha[t > depth - 2.0]))
    top = float(alpha.max())
    w0 = np.array([0.5, 1.5, 3.0]) * (depth / 6.0)
    # starts outside the bounds are not used (least_squares refuses them)
    w0 = w0[(w0 <= depth - 1.0)] if 0.0 <= top <= 1e4 and 0.0 <= inner <= 1e4 else w0[:0]
    if len(w0) == 0:
        return 0.0
    x0 = np.column_stack([np.full(len(w0), top), np.full(len(w0), inner), w0])
    lb, ub = [0.0, 0.0, 0.0], [1e4, 1e4, depth - 1.0]
    x, cost = _box_lsq(band, x0, lb, ub)
    if np.any(np.ptp(x, axis=0) > 1e-6 * (1.0 + np.abs(x).max(axis=0))):
        # the starts end in different minima: which one a start reaches depends on the path, so
        # here (rare: none in the rendered benchmark) scipy's trf from each start decides, as before
        from scipy.optimize import least_squares      # here: scipy.optimize costs ~0.6 s to import
        fits = [least_squares(lambda th: band(th[None])[0][0], s0, bounds=(lb, ub)) for s0 in x0]
        x, cost = np.array([f.x for f in fits]), np.array([f.cost for f in fits])
    ab, ad, wd = x[np.argmin(cost)]
    if abs(ab - ad) < 0.15 * max(ab, ad) or wd < 0.2:
        return 0.0
    return float(wd)
