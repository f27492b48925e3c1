"""OpenCV EXP-1 detectors (uibvs_plugins.detectors) on synthetic images with exactly known geometry.

Shapes are convex polygons filled anti-aliased at 16× resolution (shrunk by the fill's half-pixel
bias) and area-averaged down, so every edge is sub-pixel exact; the scene then gets mild Gaussian
blur and noise. Ground truth is the polygon's geometry: the cone's *geometric* vertex (beyond its
rounded tip), the forceps' and shadow's taper tips, the analytic area centroids.
"""
from __future__ import annotations

import math
import time

import cv2
import numpy as np
import pytest
from pydantic import ValidationError

from uibvs_bt.interfaces import Frame
from uibvs_plugins.detectors.blade_centre import BladeCentre
from uibvs_plugins.detectors.color_patch import ColorPatchCentroid
from uibvs_plugins.detectors.cone_vertex import ConeVertex
from uibvs_plugins.detectors.taper_tip import TaperTip, tip_shadow_distance

SS = 16
TRAY = np.array([215.0, 205.0, 185.0])
CONE = np.array([230.0, 200.0, 30.0])
BLADE = np.array([190.0, 50.0, 170.0])
STEEL = np.array([60.0, 70.0, 95.0])
BLUE = np.array([40.0, 80.0, 220.0])
SHADOW_FACTOR = 0.62


# -- synthetic rendering ---------------------------------------------------------------------------


def _shrink(poly: np.ndarray, d: float) -> np.ndarray:
    """Offset a convex polygon inward by d (cancels cv2.fillPoly's outward bias)."""
    P = np.asarray(poly, float)
    area2 = np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1])
    s = 1.0 if area2 > 0 else -1.0
    nrm, cs = [], []
    for i in range(len(P)):
        t = P[(i + 1) % len(P)] - P[i]
        t /= np.linalg.norm(t)
        n = s * np.array([t[1], -t[0]])             # outward for either orientation
        nrm.append(n)
        cs.append(n @ P[i] - d)
    out = []
    for i in range(len(P)):
        A = np.array([nrm[i - 1], nrm[i]])
        if abs(np.linalg.det(A)) < 1e-9:
            out.append(P[i] - d * nrm[i])
        else:
            out.append(np.linalg.solve(A, np.array([cs[i - 1], cs[i]])))
    return np.array(out)


def coverage(polys, shape) -> np.ndarray:
    """Fraction of each pixel covered by the union of convex polygons (pixel-centre coordinates)."""
    H, W = shape
    allp = np.vstack(polys)
    x0 = int(max(0, math.floor(allp[:, 0].min()) - 2))
    y0 = int(max(0, math.floor(allp[:, 1].min()) - 2))
    x1 = int(min(W, math.ceil(allp[:, 0].max()) + 3))
    y1 = int(min(H, math.ceil(allp[:, 1].max()) + 3))
    out = np.zeros((H, W), np.float32)
    if x1 <= x0 or y1 <= y0:
        return out
    hi = np.zeros(((y1 - y0) * SS, (x1 - x0) * SS), np.uint8)
    for poly in polys:
        q = _shrink(poly, 0.7 / SS) - [x0, y0]
        q = (q + 0.5) * SS - 0.5
        cv2.fillPoly(hi, [np.round(q * 16).astype(np.int32)], 255, lineType=cv2.LINE_AA, shift=4)
    out[y0:y1, x0:x1] = cv2.resize(hi.astype(np.float32) / 255.0, (x1 - x0, y1 - y0),
                                   interpolation=cv2.INTER_AREA)
    return out


def tray(shape, rng=None) -> np.ndarray:
    """Beige tray with a mild lighting gradient."""
    H, W = shape
    g = 1.0
    if rng is not None:
        yy, xx = np.mgrid[0:H, 0:W]
        a, b = rng.uniform(-0.04, 0.04, 2)
        g = (1.0 + a * (xx / W - 0.5) + b * (yy / H - 0.5))[..., None]
    return np.broadcast_to(TRAY, (H, W, 3)) * g


def paint(img, cov, colour):
    return img * (1.0 - cov[..., None]) + np.asarray(colour) * cov[..., None]


def darken(img, cov, factor=SHADOW_FACTOR, penumbra_sigma=1.0):
    if penumbra_sigma > 0:
        cov = cv2.GaussianBlur(cov, (0, 0), penumbra_sigma)
    return img * (1.0 - cov[..., None] * (1.0 - factor))


def finish(img, rng, blur=0.7, noise=2.0) -> np.ndarray:
    img = np.asarray(img, np.float32)
    if blur > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur)
    if noise > 0:
        img = img + rng.normal(0.0, noise, img.shape).astype(np.float32)
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


def frame(img, camera="side") -> Frame:
    return Frame(camera=camera, index=0, time_s=0.0, image=img)


def polygon_centroid(P) -> np.ndarray:
    P = np.asarray(P, float)
    x, y = P[:, 0], P[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    A = cr.sum() / 2
    return np.array([((x + xn) * cr).sum(), ((y + yn) * cr).sum()]) / (6 * A)


def unit(angle):
    return np.array([math.cos(angle), math.sin(angle)])


def rounded_cone(V, axis_angle, half_angle, height, gap, bulge=0.0):
    """Cone silhouette with geometric vertex V: flanks at ±half_angle about the axis (pointing from
    V into the cone), the tip rounded by the circle that leaves `gap` px between V and the apex, and
    a straight (bulge 0) or elliptical base. Returns (polygon, rounded apex point)."""
    a = unit(axis_angle)
    p = np.array([-a[1], a[0]])
    th = half_angle
    r = gap / (1.0 / math.sin(th) - 1.0)
    O = V + a * r / math.sin(th)
    front = math.atan2(-a[1], -a[0])
    phis = front + np.linspace(-(math.pi / 2 - th), math.pi / 2 - th, 25)
    arc = O + r * np.column_stack([np.cos(phis), np.sin(phis)])
    b = height * math.tan(th)
    Bp, Bm = V + a * height + p * b, V + a * height - p * b
    if bulge > 0:
        psi = np.linspace(0.0, math.pi, 31)
        base = V + a * height + np.outer(np.cos(psi), p * b) + np.outer(np.sin(psi), a * bulge * b)
    else:
        base = np.array([Bp, Bm])
    if np.linalg.norm(arc[-1] - Bp) > np.linalg.norm(arc[-1] - Bm):
        base = base[::-1]
    poly = np.vstack([arc, base])
    return poly, O - a * r


def taper(T, pointing_angle, half_width, taper_len, shaft_len):
    """Forceps-like silhouette: a shaft of half_width ending in a sharp taper with tip T."""
    q = unit(pointing_angle)
    p = np.array([-q[1], q[0]])
    s0 = T - q * taper_len
    s1 = T - q * (taper_len + shaft_len)
    return np.array([T, s0 + p * half_width, s1 + p * half_width, s1 - p * half_width, s0 - p * half_width])


# -- fixtures ---------------------------------------------------------------------------------------


def _cone_case(rng, shape=(240, 320)):
    H, W = shape
    th = math.radians(rng.uniform(12.0, 40.0))
    h = rng.uniform(35.0, 85.0)
    gap = rng.uniform(3.0, 7.0)
    ang = rng.uniform(0.0, 2 * math.pi)
    bulge = 0.0 if rng.random() < 0.5 else rng.uniform(0.1, 0.35)
    poly, apex = rounded_cone(np.zeros(2), ang, th, h, gap, bulge)
    lo, hi = poly.min(axis=0), poly.max(axis=0)
    shift = np.array([rng.uniform(6 - lo[0], W - 7 - hi[0]), rng.uniform(6 - lo[1], H - 7 - hi[1])])
    poly, apex, V = poly + shift, apex + shift, shift
    img = paint(tray(shape, rng), coverage([poly], shape), CONE)
    return finish(img, rng, blur=rng.uniform(0.5, 0.9), noise=2.0), V, apex, poly


@pytest.fixture(scope="module")
def cone_cases():
    rng = np.random.default_rng(20240611)
    return [_cone_case(rng) for _ in range(60)]


# -- ConeVertex -------------------------------------------------------------------------------------


def test_cone_vertex_finds_geometric_vertex_not_the_rounded_apex(cone_cases):
    det = ConeVertex({})
    errs, apex_off, naive_errs = [], [], []
    for img, V, apex, _ in cone_cases:
        d = det.detect(frame(img))
        assert d.found, d.reason
        assert d.points.shape == (1, 2)
        errs.append(np.linalg.norm(d.points[0] - V))
        apex_off.append(np.linalg.norm(apex - V))
        # the naive detector: the mask's extreme point towards the tip
        hsv = cv2.cvtColor(img, cv2.COLOR_RGB2HSV)
        m = cv2.inRange(hsv, np.array(ConeVertex.Params().hsv_low, np.uint8),
                        np.array(ConeVertex.Params().hsv_high, np.uint8))
        ys, xs = np.nonzero(m)
        pix = np.column_stack([xs, ys]).astype(float)
        axis = (V - pix.mean(axis=0)) / np.linalg.norm(V - pix.mean(axis=0))
        naive_errs.append(np.linalg.norm(pix[np.argmax(pix @ axis)] - V))
    errs = np.array(errs)
    print(f"\ncone_vertex over {len(errs)} cones: median {np.median(errs):.3f} px, "
          f"p90 {np.quantile(errs, 0.9):.3f}, max {errs.max():.3f}; rounded apex {min(apex_off):.1f}–"
          f"{max(apex_off):.1f} px from the vertex, naive extreme point ≥ {min(naive_errs):.2f} px off")
    assert np.median(errs) < 0.3
    assert errs.max() < 1.0
    assert min(naive_errs) >= 2.0
    assert min(apex_off) >= 2.0


def test_cone_vertex_reports_pointing_direction(cone_cases):
    img, V, apex, poly = cone_cases[0]
    d = ConeVertex({}).detect(frame(img))
    toward = (V - apex) / np.linalg.norm(V - apex)
    assert np.dot(toward, [math.cos(d.angle), math.sin(d.angle)]) > 0.99
    assert 0.0 < d.confidence <= 1.0


def test_cone_vertex_with_other_objects_and_partial_base():
    """Cone sitting on a magenta blade-coloured block, with the forceps nearby: only the flanks count."""
    rng = np.random.default_rng(5)
    shape = (240, 320)
    V = np.array([150.3, 60.7])
    poly, _ = rounded_cone(V, math.pi / 2, math.radians(20), 70, 5.0)
    block = np.array([[110.0, 125.0], [190.0, 125.0], [190.0, 160.0], [110.0, 160.0]])
    img = tray(shape, rng)
    img = paint(img, coverage([poly], shape), CONE)
    img = paint(img, coverage([block], shape), BLADE)      # hides the cone's base corners
    img = paint(img, coverage([taper(np.array([230.0, 80.0]), math.pi / 2, 5, 25, 200)], shape), STEEL)
    d = ConeVertex({}).detect(frame(finish(img, rng)))
    assert d.found, d.reason
    assert np.linalg.norm(d.points[0] - V) < 0.5


@pytest.mark.parametrize("half_angle_deg", [30.0, 35.0, 45.0, 55.0])
def test_cone_vertex_blunt_cones(half_angle_deg):
    """Blunt cones: a base corner is then as sharp as or sharper than the vertex; the mirror
    symmetry of the silhouette (and, at 30°, the rounded tip's gap) still picks the vertex."""
    rng = np.random.default_rng(int(half_angle_deg))
    shape = (240, 320)
    for ang in (0.3, 2.0, 4.0):
        poly, _ = rounded_cone(np.zeros(2), ang, math.radians(half_angle_deg), 55.0, 4.0, 0.2)
        shift = np.array([160.0, 120.0]) - poly.mean(axis=0)
        img = finish(paint(tray(shape, rng), coverage([poly + shift], shape), CONE), rng)
        d = ConeVertex({}).detect(frame(img))
        assert d.found, d.reason
        assert np.linalg.norm(d.points[0] - shift) < 0.5


# -- centroids ----------------------------------------------------------------------------------------


def test_color_centroid_matches_analytic_centroid():
    rng = np.random.default_rng(7)
    shape = (240, 320)
    det = ColorPatchCentroid({})
    errs = []
    for k in range(30):
        c = rng.uniform([80, 70], [240, 170])
        if k % 3 == 0:   # ellipse
            t = np.linspace(0, 2 * np.pi, 90, endpoint=False)
            a, b, phi = rng.uniform(12, 40), rng.uniform(8, 30), rng.uniform(0, np.pi)
            P = np.column_stack([a * np.cos(t), b * np.sin(t)]) @ np.array([[np.cos(phi), np.sin(phi)],
                                                                           [-np.sin(phi), np.cos(phi)]]) + c
        else:            # random convex polygon (triangle ... hexagon)
            n = 3 + k % 4
            while True:   # no slivers: the targets are patches of a few hundred px or more
                ang = np.sort(rng.uniform(0, 2 * np.pi, n))
                r = rng.uniform(20, 45, n)
                P = c + np.column_stack([r * np.cos(ang), r * np.sin(ang)])
                P = P[cv2.convexHull(P.astype(np.float32), returnPoints=False).ravel()]
                if cv2.contourArea(P.astype(np.float32)) >= 400:
                    break
        img = finish(paint(tray(shape, rng), coverage([P], shape), CONE), rng)
        d = det.detect(frame(img))
        assert d.found, d.reason
        errs.append(np.linalg.norm(d.points[0] - polygon_centroid(P)))
    errs = np.array(errs)
    print(f"\ncolor_centroid over {len(errs)} shapes: median {np.median(errs):.3f} px, max {errs.max():.3f} px")
    assert errs.max() < 0.1


def test_color_centroid_largest_patch_wins():
    rng = np.random.default_rng(8)
    shape = (240, 320)
    big = np.array([[40.0, 40.0], [100.0, 40.0], [100.0, 90.0], [40.0, 90.0]])
    small = np.array([[200.0, 150.0], [220.0, 150.0], [220.0, 170.0], [200.0, 170.0]])
    img = finish(paint(tray(shape), coverage([big], shape) + coverage([small], shape), CONE), rng)
    d = ColorPatchCentroid({}).detect(frame(img))
    assert np.linalg.norm(d.points[0] - [70.0, 65.0]) < 0.1


def test_blade_centre_moments_and_rectangle():
    rng = np.random.default_rng(9)
    shape = (240, 320)
    for k in range(10):
        c = rng.uniform([80, 60], [240, 180])
        phi = math.pi / 2 + rng.uniform(-0.3, 0.3)             # a thin, nearly vertical plate
        L, w = rng.uniform(40, 80), rng.uniform(6, 12)
        u, n = unit(phi), unit(phi + math.pi / 2)
        P = np.array([c + u * L / 2 + n * w / 2, c - u * L / 2 + n * w / 2,
                      c - u * L / 2 - n * w / 2, c + u * L / 2 - n * w / 2])
        img = finish(paint(tray(shape, rng), coverage([P], shape), BLADE), rng)
        dm = BladeCentre({"method": "moments"}).detect(frame(img))
        dr = BladeCentre({"method": "min_area_rect"}).detect(frame(img))
        assert dm.found and dr.found
        assert np.linalg.norm(dm.points[0] - c) < 0.1
        assert np.linalg.norm(dr.points[0] - c) < 0.5


def plate_view(yaw_deg, elev_deg, az_deg=0.0, f=1636.0, dist=150.0, size=(6.0, 3.0, 0.2), centre=(160.0, 120.0)):
    """Pinhole view of an upright box plate (width, height, thickness mm; yaw about z) standing on
    z = 0: its visible faces as image polygons with a brightness each (top lit, front and end
    shaded differently), and the image of the top face's centre — the `top_edge` goal."""
    e, a = math.radians(elev_deg), math.radians(az_deg)
    fwd = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), -math.sin(e)])
    C = np.array([0.0, 0.0, 1.5]) - dist * fwd
    right = np.cross(fwd, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(fwd, right)

    def proj(X):
        d = (np.atleast_2d(X) - C)
        return np.column_stack([centre[0] + f * (d @ right) / (d @ fwd), centre[1] + f * (d @ down) / (d @ fwd)])

    W, H, T = size
    y = math.radians(yaw_deg)
    ex, ey = np.array([math.cos(y), math.sin(y), 0.0]), np.array([-math.sin(y), math.cos(y), 0.0])
    corner = lambda sx, sy, sz: sx * W / 2 * ex + sy * T / 2 * ey + np.array([0.0, 0.0, sz * H])
    faces = {   # outward normal, corners (in order), brightness
        "top": (np.array([0.0, 0.0, 1.0]),
                [corner(-1, -1, 1), corner(1, -1, 1), corner(1, 1, 1), corner(-1, 1, 1)], 1.0),
        "front-": (-ey, [corner(-1, -1, 0), corner(1, -1, 0), corner(1, -1, 1), corner(-1, -1, 1)], 0.4),
        "front+": (ey, [corner(-1, 1, 0), corner(1, 1, 0), corner(1, 1, 1), corner(-1, 1, 1)], 0.4),
        "end-": (-ex, [corner(-1, -1, 0), corner(-1, 1, 0), corner(-1, 1, 1), corner(-1, -1, 1)], 0.7),
        "end+": (ex, [corner(1, -1, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, -1, 1)], 0.7),
    }
    polys = []
    for n, quad, k in faces.values():
        if n @ (C - np.mean(quad, axis=0)) > 0:
            polys.append((proj(np.array(quad)), k))
    return polys, proj(np.array([0.0, 0.0, H]))[0]


def test_blade_top_edge_middle_of_a_shaded_box():
    """top_edge (the default): a 6 × 3 × 0.2 mm plate seen from 10–50° above, yawed 35–65°, its
    top face lit, front and one end face shaded, ~65 px long: the middle of the top face (not of
    the silhouette's upper edge, which is its far edge, nor the midpoint of the projected ends)."""
    rng = np.random.default_rng(19)
    shape = (240, 320)
    det = BladeCentre({})
    errs, naive = [], []
    for _ in range(12):
        polys, goal = plate_view(rng.uniform(35, 65) * rng.choice([-1, 1]), rng.uniform(10, 50))
        covs = [coverage([P], shape) for P, _ in polys]     # faces tile the plate: mix them, not paint over
        img = tray(shape, rng) * (1.0 - sum(covs))[..., None]
        for cv, (_, k) in zip(covs, polys):
            img = img + cv[..., None] * (BLADE * k)
        img = finish(img, rng, blur=rng.uniform(0.5, 0.9))
        d = det.detect(frame(img))
        assert d.found, d.reason
        errs.append(np.linalg.norm(d.points[0] - goal))
        naive.append(np.linalg.norm(BladeCentre({"method": "moments"}).detect(frame(img)).points[0] - goal))
    errs = np.array(errs)
    print(f"\nblade top_edge over {len(errs)} plates: median {np.median(errs):.3f} px, max {errs.max():.3f} px "
          f"(patch centroid ≥ {min(naive):.1f} px off)")
    assert np.median(errs) < 0.15
    assert errs.max() < 0.4
    assert min(naive) > 5.0


# -- TaperTip -----------------------------------------------------------------------------------------


def _forceps_case(rng, shape=(240, 320), with_shadow=False):
    H, W = shape
    ang = math.pi / 2 + rng.uniform(-0.5, 0.5)                 # pointing down, ± 30°
    hw, tl = rng.uniform(3.5, 6.0), rng.uniform(18.0, 35.0)
    T = np.array([rng.uniform(60, W - 60), rng.uniform(tl + 60, H - 30)])
    img = tray(shape, rng)
    S = None
    if with_shadow:
        side = 1.0 if T[0] < W / 2 else -1.0                    # the shadow's body stays in view
        S = T + np.array([rng.uniform(25, 45) * side, rng.uniform(5, 20)])
        g = math.atan2(-rng.uniform(0.0, 0.3), side)           # away from the tool, rising slightly
        img = darken(img, coverage([taper(S, g + math.pi, hw * 0.9, tl, 400)], shape))
    img = paint(img, coverage([taper(T, ang, hw, tl, 400)], shape), STEEL)
    return finish(img, rng, blur=rng.uniform(0.5, 0.9)), T, S


def test_taper_tip_on_forceps():
    rng = np.random.default_rng(11)
    det = TaperTip({})
    errs = []
    for _ in range(40):
        img, T, _ = _forceps_case(rng)
        d = det.detect(frame(img))
        assert d.found, d.reason
        errs.append(np.linalg.norm(d.points[0] - T))
    errs = np.array(errs)
    print(f"\ntaper_tip (color) over {len(errs)} forceps: median {np.median(errs):.3f} px, max {errs.max():.3f} px")
    assert np.median(errs) < 0.5
    assert errs.max() < 1.5


def test_taper_tip_shadow_mode_finds_shadow_tip():
    rng = np.random.default_rng(12)
    det_s = TaperTip({"mode": "shadow"})
    errs = []
    for _ in range(25):
        img, T, S = _forceps_case(rng, with_shadow=True)
        d = det_s.detect(frame(img))
        assert d.found, d.reason
        errs.append(np.linalg.norm(d.points[0] - S))
    errs = np.array(errs)
    print(f"\ntaper_tip (shadow) over {len(errs)} shadows: median {np.median(errs):.3f} px, max {errs.max():.3f} px")
    assert np.median(errs) < 0.5
    assert errs.max() < 1.0


def descent_sequence(shape=(240, 320), steps=None, seed=13, shadow_deg=15.0):
    """A forceps descending onto its own shadow (side view): tip T = F − (0, z), shadow tip
    S = F + 0.9·z·g with the shadow strip extending along g (shadow_deg from the image's +u axis,
    negative = rising); both meet at the foot F at z = 0."""
    rng = np.random.default_rng(seed)
    F = np.array([140.4, 150.6])
    g = unit(math.radians(shadow_deg))
    hw, tl = 4.5, 28.0
    out = []
    for z in (steps if steps is not None else [40, 30, 20, 14, 10, 7, 5, 3, 2, 1, 0.5, 0.0]):
        T = F - np.array([0.0, z])
        S = F + 0.9 * z * g
        img = tray(shape)
        img = darken(img, coverage([taper(S, math.atan2(-g[1], -g[0]), hw * 0.9, tl, 400)], shape))
        img = paint(img, coverage([taper(T, math.pi / 2, hw, tl, 400)], shape), STEEL)
        out.append((z, finish(img, rng), T, S))
    return out


STEPS = [40, 20, 10, 7, 5, 4, 3, 2, 1, 0.5, 0.0]


def _descent_table(shadow_deg):
    tool, shadow = TaperTip({}), TaperTip({"mode": "shadow"})
    rows = []
    for z, img, T, S in descent_sequence(steps=STEPS, shadow_deg=shadow_deg):
        dt, ds = tool.detect(frame(img)), shadow.detect(frame(img))
        rows.append((z, float(np.linalg.norm(T - S)), dt, ds, T, S))
    print(f"\nshadow strip at {shadow_deg:+.0f}° — z, true px, measured px, tool err, shadow err")
    for z, true, dt, ds, T, S in rows:
        meas = tip_shadow_distance(dt, ds)
        et = f"{np.linalg.norm(dt.points[0] - T):.2f}" if dt.found else "not found"
        es = f"{np.linalg.norm(ds.points[0] - S):.2f}" if ds.found else f"not found ({ds.reason})"
        print(f"{z:5.1f} {true:7.2f} " + (f"{meas:8.2f}" if meas is not None else "       —") + f"  {et:>9}  {es}")
    return rows


def test_tool_and_shadow_tips_converge_consistently():
    """Shadow cast sideways (15° below the image's +u axis): as the tip descends the measured
    tip-to-shadow distance follows the true one down to contact. Near contact the shadow's own tip
    is hidden next to the tool (those pixels are excluded), and its tip is extrapolated from the
    visible shadow flanks, so the distance keeps going to ~0 instead of stalling."""
    for z, true, dt, ds, T, S in _descent_table(15.0):
        assert dt.found, dt.reason
        assert np.linalg.norm(dt.points[0] - T) < 0.5
        assert ds.found, (z, ds.reason)
        assert np.linalg.norm(ds.points[0] - S) < 1.0, (z, ds.points, S)
        assert abs(tip_shadow_distance(dt, ds) - true) < 1.0


def test_shadow_running_alongside_the_tool_is_reported_not_found():
    """Shadow strip rising at 65° (25° from the tool's axis, e.g. light behind the side camera):
    near contact it runs alongside the taper, closer than the blur. The shadow is then reported
    not found (from ~4 px tip-to-shadow distance on; the rare exception is accurate) and the tool
    tip loses accuracy — up to ~1.5 px here — before its rows are rejected too. Documented, not
    hidden: a rig should place the light so the shadow falls sideways in the side view."""
    rows = _descent_table(-65.0)
    for z, true, dt, ds, T, S in rows:
        if true > 8.0:
            assert dt.found and np.linalg.norm(dt.points[0] - T) < 0.5
            assert ds.found and np.linalg.norm(ds.points[0] - S) < 1.0
        if ds.found:
            assert np.linalg.norm(ds.points[0] - S) < 1.0
        else:
            assert "shadow" in ds.reason
        if dt.found:
            assert np.linalg.norm(dt.points[0] - T) < 2.0
    near = [(ds, S) for z, true, dt, ds, T, S in rows if true < 4.0]
    # near contact the shadow is (almost always) not found; when it is, it is where it should be
    assert sum(ds.found for ds, _ in near) <= len(near) // 4
    assert all(np.linalg.norm(ds.points[0] - S) < 0.5 for ds, S in near if ds.found)


# -- not found and bad parameters ------------------------------------------------------------------


@pytest.mark.parametrize("cls", [ColorPatchCentroid, BladeCentre, ConeVertex, TaperTip])
def test_frame_without_image(cls):
    d = cls({}).detect(Frame(camera="overhead", index=0, time_s=0.0))
    assert not d.found and d.points is None
    assert "needs an image" in d.reason and "overhead" in d.reason


@pytest.mark.parametrize("cls", [ColorPatchCentroid, BladeCentre, ConeVertex, TaperTip])
def test_no_patch(cls):
    d = cls({}).detect(frame(finish(tray((240, 320)), np.random.default_rng(0))))
    assert not d.found and d.points is None
    assert "no " in d.reason


def test_shadow_mode_without_shadow_or_tool():
    rng = np.random.default_rng(1)
    img, _, _ = _forceps_case(rng)                         # forceps, no shadow
    d = TaperTip({"mode": "shadow"}).detect(frame(img))
    assert not d.found and "shadow" in d.reason
    plain = finish(darken(tray((240, 320)), coverage([taper(np.array([100.0, 150.0]), 0.3, 4, 30, 300)],
                                                    (240, 320))), rng)
    d = TaperTip({"mode": "shadow"}).detect(frame(plain))  # shadow, but no tool to pick it by
    assert not d.found and "tool is not in the image" in d.reason
    assert TaperTip({"mode": "shadow", "select": "largest"}).detect(frame(plain)).found


def test_too_small_and_wrong_colour():
    rng = np.random.default_rng(2)
    shape = (240, 320)
    poly, _ = rounded_cone(np.array([100.0, 100.0]), 1.0, math.radians(20), 6.0, 1.0)
    tiny = finish(paint(tray(shape), coverage([poly], shape), CONE), rng)
    for cls in (ConeVertex, ColorPatchCentroid):
        d = cls({}).detect(frame(tiny))
        assert not d.found and "min_area_px" in d.reason
    poly, _ = rounded_cone(np.array([100.0, 60.0]), 1.2, math.radians(20), 60.0, 4.0)
    blue = finish(paint(tray(shape), coverage([poly], shape), BLUE), rng)
    for cls in (ConeVertex, ColorPatchCentroid):
        d = cls({}).detect(frame(blue))
        assert not d.found and "no cone-colour" in d.reason or "no colour" in d.reason


def test_geometry_failure_is_not_found():
    """A yellow disc has a centroid but no vertex; a plain bar has no taper."""
    rng = np.random.default_rng(3)
    shape = (240, 320)
    t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    disc = np.column_stack([160 + 30 * np.cos(t), 120 + 30 * np.sin(t)])
    img = finish(paint(tray(shape), coverage([disc], shape), CONE), rng)
    assert ColorPatchCentroid({}).detect(frame(img)).found
    d = ConeVertex({}).detect(frame(img))
    assert not d.found and d.reason.startswith("cone_vertex:")
    bar = np.array([[150.0, 0.0], [160.0, 0.0], [160.0, 150.0], [150.0, 150.0]])
    img = finish(paint(tray(shape), coverage([bar], shape), STEEL), rng)
    d = TaperTip({}).detect(frame(img))
    assert not d.found and d.points is None


def test_bad_images_are_not_found():
    gray = np.zeros((240, 320), np.uint8)
    assert "shape" in ConeVertex({}).detect(frame(gray)).reason
    flt = np.zeros((240, 320, 3), np.float32)
    assert "uint8" in ConeVertex({}).detect(frame(flt)).reason


@pytest.mark.parametrize("cls,bad,field", [
    (ConeVertex, {"hsv_low": [40, 0, 0], "hsv_high": [30, 255, 255]}, "hsv_low"),
    (ColorPatchCentroid, {"hsv_low": [0, 200, 0], "hsv_high": [179, 100, 255]}, "hsv_low"),
    (TaperTip, {"surface_hsv_low": [30, 0, 0], "surface_hsv_high": [20, 90, 255]}, "surface_hsv_low"),
    (BladeCentre, {"hsv_high": [200, 255, 255]}, "hsv_high"),
    (ConeVertex, {"min_wedge_deg": 90, "max_wedge_deg": 60}, "min_wedge_deg"),
    (ConeVertex, {"min_area_px": 0}, "min_area_px"),
    (TaperTip, {"mode": "silhouette"}, "mode"),
    (ColorPatchCentroid, {"hsv_lo": [0, 0, 0]}, "hsv_lo"),
])
def test_bad_params_name_the_field(cls, bad, field):
    with pytest.raises(ValidationError, match=field):
        cls(bad, None)


def test_params_are_documented():
    for cls in (ColorPatchCentroid, BladeCentre, ConeVertex, TaperTip):
        doc = (cls.__doc__ or "").strip()
        assert doc and "\n" not in doc
        assert cls.Params.model_config.get("extra") == "forbid"
        for name, f in cls.Params.model_fields.items():
            assert f.description, f"{cls.__name__}.{name} has no description"


# -- timing (printed, not asserted) -------------------------------------------------------------------


def _full_scene(shape, rng):
    H, W = shape
    k = W / 320
    img = tray(shape, rng)
    cone, _ = rounded_cone(np.array([70.0, 60.0]) * k, math.pi / 2, math.radians(20), 60 * k, 5 * k)
    blade = np.array([[230.0, 40.0], [240.0, 40.0], [240.0, 110.0], [230.0, 110.0]]) * k
    T = np.array([150.0, 150.0]) * k
    S = T + np.array([30.0, 12.0]) * k
    img = darken(img, coverage([taper(S, math.pi + 0.2, 4 * k, 35 * k, 600)], shape))
    img = paint(img, coverage([cone], shape), CONE)
    img = paint(img, coverage([blade], shape), BLADE)
    img = paint(img, coverage([taper(T, math.pi / 2, 5 * k, 28 * k, 600)], shape), STEEL)
    return finish(img, rng)


def test_timing_per_frame():
    rng = np.random.default_rng(21)
    dets = {"color_centroid": ColorPatchCentroid({}), "cone_vertex": ConeVertex({}),
            "taper_tip": TaperTip({}), "taper_tip(shadow)": TaperTip({"mode": "shadow"}),
            "blade_centre": BladeCentre({})}
    print()
    for shape in ((240, 320), (480, 640)):
        img = frame(_full_scene(shape, rng))
        for name, det in dets.items():
            d = det.detect(img)
            assert d.found, (name, shape, d.reason)
            n = 10
            t0 = time.perf_counter()
            for _ in range(n):
                det.detect(img)
            ms = (time.perf_counter() - t0) / n * 1e3
            print(f"{name:>18} {shape[1]}x{shape[0]}: {ms:6.2f} ms/frame")
