"""Chords of a binary mask along the pixel rows or columns crossing a line. For point-sampled
images, where a pixel only says on which side of an edge its centre lies, many chords fitted
together give the sub-pixel geometry."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class Sections:
    """Chords of a mask along whole pixel rows (or columns) crossing a line p0 + s·a.

    `s`: axial coordinate of each row's crossing with the line; `found`: the mask holds a pixel at
    (or next to) the crossing; `mid`: chord middles (u, v); `chord`: chord pixel counts; `band`:
    the chord holds marker-band pixels; `open`: the chord ran into the search limit or the image
    border (its ends are not the object's)."""

    s: np.ndarray
    found: np.ndarray
    mid: np.ndarray
    chord: np.ndarray
    band: np.ndarray
    open: np.ndarray
    by_rows: bool

    def take(self, keep: np.ndarray) -> "Sections":
        return Sections(self.s[keep], self.found[keep], self.mid[keep], self.chord[keep], self.band[keep],
                        self.open[keep], self.by_rows)


def sections(mask: np.ndarray, band: np.ndarray, p0, a, s_lo: float, s_hi: float, half_search: int) -> Sections:
    """Chords of `mask` along the pixel rows (axis nearer the columns) or columns crossed by the
    line p0 + s·a for s in [s_lo, s_hi], ordered by s."""
    p0, a = np.asarray(p0, float), np.asarray(a, float)
    by_rows = abs(a[1]) >= abs(a[0])
    Hm, Wm = mask.shape
    if by_rows:
        x0, y0, ax, ay, H, W = p0[0], p0[1], a[0], a[1], Hm, Wm
    else:
        x0, y0, ax, ay, H, W = p0[1], p0[0], a[1], a[0], Wm, Hm
    ya, yb = sorted((y0 + s_lo * ay, y0 + s_hi * ay))
    ys = np.arange(max(0, math.ceil(ya)), min(H - 1, math.floor(yb)) + 1)
    s = (ys - y0) / ay
    xs = x0 + s * ax
    j0 = np.rint(xs).astype(int)
    n, L = len(ys), 2 * half_search + 1
    cols = j0[:, None] + np.arange(-half_search, half_search + 1)[None, :]
    # the windows' pixels, gathered by flat index (both masks the same way); `inside` only where a
    # window leaves the image
    inside = None if n == 0 or (cols.min() >= 0 and cols.max() < W) else (cols >= 0) & (cols < W)
    cc = cols if inside is None else np.clip(cols, 0, W - 1)
    flat = ys[:, None] * Wm + cc if by_rows else cc * Wm + ys[:, None]
    win = np.ascontiguousarray(mask).ravel().take(flat)
    bwin = np.ascontiguousarray(band).ravel().take(flat)
    if inside is not None:
        win &= inside
        bwin &= inside
    idx = np.arange(L, dtype=np.int16)[None, :]       # (small integers: less memory to stream)
    k0 = half_search
    start = np.full(n, -1)
    for k in (k0 + 1, k0 - 1, k0):                   # the crossing pixel first, then its neighbours
        start = np.where(win[:, k], k, start)
    found = start >= 0
    st = np.maximum(start, 0)[:, None]
    holes = ~win
    left = np.where(holes & (idx < st), idx, np.int16(-1)).max(axis=1)
    right = np.where(holes & (idx > st), idx, np.int16(L)).min(axis=1)
    first, last = left + 1, right - 1
    # open: the run reached the window's end (its ends are not the object's). NB a run cut by the
    # image border is not flagged (never was, despite `Sections`' docstring): the outside counts
    # as a hole, so the run's end pixels are always inside
    opened = found & ((left < 0) | (right >= L))
    # band pixels in the run: looked for only in the rows whose window holds any
    in_band = np.zeros(n, bool)
    rb = np.flatnonzero(bwin.any(axis=1) & found)
    if len(rb):
        in_band[rb] = (bwin[rb] & (idx >= first[rb, None]) & (idx <= last[rb, None])).any(axis=1)
    c = (j0 - half_search) + 0.5 * (first + last)
    mid = np.column_stack([c, ys.astype(float)])
    chord = (last - first + 1).astype(float)
    mid[~found] = np.nan
    chord[~found] = 0.0
    if not by_rows:
        mid = mid[:, ::-1].copy()
    order = np.argsort(s)
    return Sections(s[order], found[order], mid[order], chord[order], in_band[order], opened[order], by_rows)


def run_end(sec: Sections, max_gap: int = 1) -> tuple[int, bool]:
    """Index of the last found section of the run starting at index 0 (gaps of ≤ max_gap
    sections bridged), and whether the run reaches the end of the sections (image border)."""
    last, gap = -1, 0
    for i, f in enumerate(sec.found):
        if f:
            last, gap = i, 0
        else:
            gap += 1
            if gap > max_gap:
                return last, False
    return last, True


def proj(pts: np.ndarray, p0: np.ndarray, a: np.ndarray) -> np.ndarray:
    return (pts - p0) @ a


def sec_scale(a: np.ndarray, by_rows: bool) -> float:
    """Chord length along a row (column) of a strip of unit perpendicular width along a: 1/|a_v|."""
    return 1.0 / max(abs(a[1]) if by_rows else abs(a[0]), 1e-6)


def lateral(pts: np.ndarray, p0: np.ndarray, a: np.ndarray) -> np.ndarray:
    n = np.array([-a[1], a[0]])
    return (pts - p0) @ n


def line_exit(p0: np.ndarray, d: np.ndarray, W: int, H: int) -> float:
    """Distance from p0 along d to the image border (pixel-centre box)."""
    best = math.inf
    for k, lim in ((0, W - 1), (1, H - 1)):
        if d[k] > 1e-9:
            best = min(best, (lim - p0[k]) / d[k])
        elif d[k] < -1e-9:
            best = min(best, (0 - p0[k]) / d[k])
    return max(best, 0.0)
