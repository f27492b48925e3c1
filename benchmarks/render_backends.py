"""pybullet's TinyRenderer vs its EGL renderer plugin (hardware OpenGL API, here on Mesa's llvmpipe)
behind the rendered worlds: speed, ground truth, shadows and detector accuracy on the same poses.

    OMP_NUM_THREADS=1 python benchmarks/render_backends.py [--sizes 320x240,640x480] [--frames 6]
                                                           [--poses 10] [--seed 0] [--parts truth,dissector,screwcell]

(`LP_NUM_THREADS=1` in front pins llvmpipe to one thread too; by default it may use every core.)

The EGL side is an adapter around `sim/worlds/render.py`, which renders with TinyRenderer only: while
an EGL world is built or renders, the module's `pb` is a proxy that loads the plugin into each new
client, writes the in-memory meshes (and boxes, with flat face normals) to OBJ files — pybullet
3.2.7's EGL plugin crashes on `createVisualShape(vertices=...)` and shades its own boxes with
normals from the box centre —, asks for `ER_BULLET_HARDWARE_OPENGL`, moves the projection half a
pixel (OpenGL samples pixel i at window x = i + ½, TinyRenderer at x = i), puts the near plane at
¾ of the nearest body or link origin (TinyRenderer's shadow-margin trick sets it near zero, and the
plugin's window has a 16-bit depth buffer: at far/300 the dissector's planar shadows, 4 µm over
the tray, z-fight with it) and the light 150 render units away (the plugin's shadow map is an
orthographic ±10 × ±10 units, 1–300 units deep, around the render origin). Nothing else of the
render pipeline changes (post-processing, segmentation → background colour).

Parts:

    truth      the ground-truth check of tests/test_sim_rendered.py (a flat-lit sphere's centroid
               on its projected centre: ≤ 0.15 px at supersample 1, ≤ 0.05 px at 3) with the
               test's weight (red / 255) and with plain coverage (red > 0 before the box filter);
               the red levels on the sphere (the test wants it flat-lit); partial pixels on the
               edge of a face-on square (anti-aliasing)
    dissector  `dissector_world` at each size: `--frames` tip positions per goal (cone, blade, tray;
               benchmarks/detectors.py's), both cameras, camera jitter ≤ 0.1°; both renderers on
               the same poses, alternately first; ms per render (wall and CPU) and the detectors
               TaperTip({}), ConeVertex({}), BladeCentre({}), TaperTip({'mode': 'shadow'}) vs
               the ground-truth projections (visible targets only, as benchmarks/detectors.py);
               pixel differences; the forceps' planar shadow over the lit tray next to it (side
               view, tip 3 mm up)
    screwcell  `screwcell_world` at each size: `--poses` poses (benchmarks/screw_detectors.py's),
               both cameras, jitter ≤ 0.2°; ms per render; ScrewdriverTip, ShaftAxis, ScrewHead,
               ScrewAxis vs the ground truth; pixel differences

Ratios are measured in one run (the machine may be shared): EGL ms / TinyRenderer ms < 1 is faster.
"""
from __future__ import annotations

import argparse
import contextlib
import ctypes
import importlib.util
import itertools
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import uibvs_sim.worlds.render as R  # noqa: E402  (imports pybullet quietly)
from uibvs_bt.interfaces import Frame  # noqa: E402
from uibvs_sim.models.camera import PinholeCamera  # noqa: E402
from uibvs_sim.worlds.dissector import dissector_world  # noqa: E402
from uibvs_sim.worlds.render import Light, Mesh, RenderCamera, RenderScene, sphere_mesh  # noqa: E402
from uibvs_sim.worlds.screwcell import screwcell_world  # noqa: E402

import detectors as exp1  # noqa: E402  (benchmarks/detectors.py)
import screw_detectors as exp2  # noqa: E402  (benchmarks/screw_detectors.py)

PB = R.pb
RENDERERS = ("tiny", "egl")
EGL_LIGHT_UNITS = 150.0     # light eye distance (render units): the plugin's shadow map is 1..300 units deep
EGL_NEAR_OF_FAR = 1.0 / 300.0    # near plane at least far / 300 ...
EGL_NEAR_OF_NEAREST = 0.75      # ... and at 3/4 of the nearest body or link origin


# -- the EGL adapter -------------------------------------------------------------------------------
_libc = ctypes.CDLL(None)


@contextlib.contextmanager
def quiet_c_output(keep=None):
    """Silence C-level stdout/stderr (the plugin prints GL strings); `keep`: a path to save them to."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    sink = os.open(keep or os.devnull, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600)
    for fd in saved:
        os.dup2(sink, fd)
    try:
        yield
    finally:
        _libc.fflush(None)
        for fd, k in saved.items():
            os.dup2(k, fd)
            os.close(k)
        os.close(sink)


def write_obj(path: str, vertices, normals, indices) -> None:
    v, n = np.asarray(vertices, float), np.asarray(normals, float)
    f = np.asarray(indices, int).reshape(-1, 3) + 1
    with open(path, "w") as fh:
        fh.write("".join(f"v {a:.9g} {b:.9g} {c:.9g}\n" for a, b, c in v))
        fh.write("".join(f"vn {a:.9g} {b:.9g} {c:.9g}\n" for a, b, c in n))
        fh.write("".join(f"f {a}//{a} {b}//{b} {c}//{c}\n" for a, b, c in f))


def flat_box(h) -> Mesh:
    """Closed box of half extents h, four vertices per face with the face normal, CCW from outside."""
    h = np.asarray(h, float)
    verts, norms, idx = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            n = np.zeros(3)
            n[axis] = sign
            u, w = np.roll(np.eye(3), -(axis + 1), axis=0)[:2]      # u x w = e_axis
            if sign < 0:
                u, w = w, u
            c = n * h
            base = len(verts)
            for su, sw in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                verts.append(c + su * u * h + sw * w * h)
                norms.append(n)
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return Mesh(np.array(verts), np.array(norms), np.array(idx))


class EGLProxy:
    """Stands in for the pybullet module inside render.py while an EGL world is built or renders."""

    def __init__(self):
        self.tmp = tempfile.mkdtemp(prefix="render_backends_")
        self.count = itertools.count()
        self.log = os.path.join(self.tmp, "plugin.log")

    def __getattr__(self, name):
        return getattr(PB, name)

    def connect(self, *a, **kw):
        cid = PB.connect(*a, **kw)
        spec = importlib.util.find_spec("eglRenderer")
        with quiet_c_output(self.log):
            pid = PB.loadPlugin(spec.origin, "_eglRendererPlugin", physicsClientId=cid) if spec else -1
            if pid < 0:
                pid = PB.loadPlugin("eglRendererPlugin", physicsClientId=cid)
        if pid < 0:
            PB.disconnect(physicsClientId=cid)
            raise RuntimeError("pybullet could not load its EGL renderer plugin (eglRenderer)")
        return cid

    def disconnect(self, *a, **kw):
        with quiet_c_output(self.log):
            return PB.disconnect(*a, **kw)

    def createVisualShape(self, shape, **kw):
        if shape == PB.GEOM_BOX:
            m = flat_box(kw.pop("halfExtents"))
            shape, kw["vertices"], kw["normals"], kw["indices"] = PB.GEOM_MESH, m.vertices, m.normals, m.indices
        if shape == PB.GEOM_MESH and "vertices" in kw:
            path = os.path.join(self.tmp, f"mesh{next(self.count)}.obj")
            write_obj(path, kw.pop("vertices"), kw.pop("normals"), kw.pop("indices"))
            kw["fileName"] = path
        return PB.createVisualShape(shape, **kw)

    @staticmethod
    def _nearest_depth(view, cid) -> float:
        """Smallest depth in front of the camera of the bodies' and links' origins (render units)."""
        pts = []
        for i in range(PB.getNumBodies(physicsClientId=cid)):
            uid = PB.getBodyUniqueId(i, physicsClientId=cid)
            pts.append(PB.getBasePositionAndOrientation(uid, physicsClientId=cid)[0])
            n = PB.getNumJoints(uid, physicsClientId=cid)
            if n:
                pts += [s[4] for s in PB.getLinkStates(uid, list(range(n)), computeForwardKinematics=True,
                                                       physicsClientId=cid)]
        V = np.asarray(view, float).reshape(4, 4).T
        depth = -(np.column_stack([np.asarray(pts, float), np.ones(len(pts))]) @ V.T)[:, 2]
        depth = depth[depth > 0]
        return float(depth.min()) if len(depth) else np.inf

    def getCameraImage(self, width, height, viewMatrix, projectionMatrix, **kw):
        P = np.asarray(projectionMatrix, float).reshape(4, 4).T
        far = P[2, 3] / (P[2, 2] + 1.0)
        # the plugin's framebuffer has a 16-bit depth buffer: put the near plane close to the scene
        near = max(far * EGL_NEAR_OF_FAR, min(EGL_NEAR_OF_NEAREST * self._nearest_depth(
            viewMatrix, kw.get("physicsClientId", 0)), 0.5 * far))
        P[2, 2] = -(far + near) / (far - near)
        P[2, 3] = -2.0 * far * near / (far - near)
        P[0, 2] -= 1.0 / width            # cx + ½: OpenGL pixel centres at window x = i + ½
        P[1, 2] -= 1.0 / height           # cy − ½: rows come back flipped, centres at y = H − 1 − j + ½
        kw["renderer"] = PB.ER_BULLET_HARDWARE_OPENGL
        kw["lightDirection"] = (np.asarray(kw["lightDirection"], float) * EGL_LIGHT_UNITS).tolist()
        with quiet_c_output(self.log):
            return PB.getCameraImage(width, height, viewMatrix=viewMatrix, projectionMatrix=P.T.ravel().tolist(),
                                     **kw)

    def gl_strings(self) -> str:
        try:
            lines = Path(self.log).read_text(errors="replace").splitlines()
        except OSError:
            return "?"
        want = [ln.split("=", 1)[1].strip() for ln in lines if ln.startswith(("GL_RENDERER=", "GL_VERSION="))]
        return ", ".join(dict.fromkeys(want)) or "?"

    def close(self):
        shutil.rmtree(self.tmp, ignore_errors=True)


EGL = None


@contextlib.contextmanager
def backend(name: str):
    """render.py renders through `name` inside the block."""
    R.pb = EGL if name == "egl" else PB
    try:
        yield
    finally:
        R.pb = PB


def timed(name, fn):
    with backend(name):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        return out, time.perf_counter() - t0, time.process_time() - c0


def stats(v) -> str:
    e = np.asarray(v, float)
    if not len(e):
        return f"{'—':>7} {'—':>7} {'—':>7}"
    return f"{np.median(e):7.3f} {np.percentile(e, 95):7.3f} {e.max():7.3f}"


# -- ground truth ---------------------------------------------------------------------------------------
GT_SIZE = (160, 120)
GT_PIXELS = [(80, 60), (25, 20), (135, 100), (20, 98), (140, 22), (101, 47), (60.3, 71.6)]


def centroid(weight):
    v, u = np.mgrid[0:weight.shape[0], 0:weight.shape[1]]
    return np.array([(weight * u).sum(), (weight * v).sum()]) / weight.sum()


def ground_truth(name: str) -> dict:
    """tests/test_sim_rendered.py::test_sphere_centroid_lands_on_the_projected_centre on one renderer."""
    out = {}
    with backend(name):
        scene = RenderScene(Light.from_angles(30.0, 0.0, ambient=1.0, diffuse=0.0), background_rgb=(0, 0, 0))
        scene.add_mesh("ball", sphere_mesh(1.0), (255, 0, 0))
        cam = PinholeCamera.look_at("test", eye=[3.0, -140.0, 55.0], target=[0.5, 0.2, -1.0], fx=820.0,
                                    width=GT_SIZE[0], height=GT_SIZE[1], cx=77.3, cy=63.9)
        for ss in (1, 3):
            rc = RenderCamera(cam, supersample=ss)
            err_w, err_c, levels = [], [], []
            for uv in GT_PIXELS:
                xc = np.array([(uv[0] - cam.cx) / cam.fx, (uv[1] - cam.cy) / cam.fy, 1.0]) * 150.0
                p = cam.R_cw.T @ (xc - cam.t_cw)
                scene.set_pose("ball", p)
                img = rc.render(scene)
                gt = cam.project_ideal(p)[0]
                err_w.append(np.linalg.norm(centroid(img[..., 0] / 255.0) - gt))
                # coverage: the sphere's pixels in the render before the box filter, in image pixels
                cov = centroid((rc.last_render.rgb[..., 0] > 0).astype(float))
                err_c.append(np.linalg.norm((cov - 0.5 * (ss - 1)) / ss - gt))
                levels.append(img[..., 0][img[..., 0] > 0])
            lv = np.concatenate(levels)
            out[ss] = (np.array(err_w), np.array(err_c), (int(lv.min()), int(lv.max())))
        scene.close()
        # anti-aliasing: a flat square seen face-on, edges at fractional pixels
        sq = RenderScene(Light.from_angles(30.0, 0.0, ambient=1.0, diffuse=0.0), background_rgb=(0, 0, 0))
        sq.add_mesh("sq", Mesh(np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0.0]]),
                               np.tile([0, 0, 1.0], (4, 1)),
                               np.array([0, 1, 2, 0, 2, 3])), (255, 255, 255))
        top = PinholeCamera.look_at("top", eye=[0.013, 0.029, 150.0], target=[0.013, 0.029, 0.0], fx=820.0,
                                    up=[0, 1, 0],
                                    width=GT_SIZE[0], height=GT_SIZE[1])
        r = RenderCamera(top).render(sq)[..., 0].astype(int)
        sq.close()
        inside = r[GT_SIZE[1] // 2, GT_SIZE[0] // 2]
        out["aa"] = (int(np.sum((r > 0) & (r < inside))), int(np.sum(r == inside)), int(inside))
    return out


def part_truth():
    print("\n== ground truth (tests/test_sim_rendered.py sphere check, 160x120, 7 positions) ==")
    print(f"{'renderer':8} {'ss':>2} {'tol':>5}  {'weight red/255: max':>19} {'mean':>6}  {'coverage: max':>13} "
          f"{'mean':>6}  {'red levels on the sphere':>24}")
    for name in RENDERERS:
        g = ground_truth(name)
        for ss, tol in ((1, 0.15), (3, 0.05)):
            ew, ec, (lo, hi) = g[ss]
            flag = lambda e: "ok " if e.max() < tol and e.mean() < 0.5 * tol else "BAD"  # noqa: E731
            print(f"{name:8} {ss:2d} {tol:5.2f}  {ew.max():15.3f} {flag(ew)} {ew.mean():6.3f}  "
                  f"{ec.max():9.3f} {flag(ec)} "
                  f"{ec.mean():6.3f}  {lo:>18d}–{hi:<5d}")
        part, full, level = g["aa"]
        print(f"{name:8} anti-aliasing: face-on white square (lit {level}): {full} full pixels, {part} partial "
              f"edge pixels")


# -- the dissector ----------------------------------------------------------------------------------------
DISSECTOR_DETS = [("tip", "TaperTip({})"), ("cone", "ConeVertex({})"), ("blade", "BladeCentre({})"),
                  ("shadow", "TaperTip({'mode':'shadow'})")]


def shadow_ratio(world, name) -> tuple[float, int]:
    """Side view, tip 3 mm over the tray point: median brightness of the forceps' planar-shadow pixels
    (its body in the segmentation) over the tray's pixels within 12 px of them, and how many."""
    tray = world.points["tray_point"]
    c = world.stage.counts_for_tip_world(tray + [0.0, 0.0, 3.0])
    world.stage._x, world.stage._target = c.copy(), c.copy()
    world.advance(0.0)
    with backend(name):
        img = world.render("side").astype(float).mean(axis=2)
    seg = world.render_cameras["side"].last_render.segmentation
    shadow = world.scene.mask(seg, "forceps_shadow")
    near = cv2.dilate(shadow.astype(np.uint8), np.ones((25, 25), np.uint8)) > 0
    lit = near & world.scene.mask(seg, "tray")
    if not shadow.any() or not lit.any():
        return float("nan"), 0
    return float(np.median(img[shadow]) / np.median(img[lit])), int(shadow.sum())


def part_dissector(size, frames, seed):
    worlds = {n: timed(n, lambda: dissector_world(seed=seed, image_size=size))[0] for n in RENDERERS}
    geo = exp1.Geometry(worlds["tiny"])
    rng = np.random.default_rng([seed, size[0]])
    dets = {k: (mk(), key, views, sets) for k, (mk, key, views, sets) in exp1.DETECTORS.items()}
    res = {n: {k: {"err": [], "miss": 0, "hidden_found": 0} for k in dets} for n in RENDERERS}
    wall = {n: [] for n in RENDERERS}
    cpu = {n: [] for n in RENDERERS}
    diff, big = [], []
    order = itertools.cycle([RENDERERS, RENDERERS[::-1]])
    for label, p in exp1.tip_targets(worlds["tiny"], rng, frames):
        for w in worlds.values():
            exp1.move_tip(w, p)
        tip = worlds["tiny"].robot.tip_world()
        for cam_name in worlds["tiny"].camera_names:
            axis = rng.normal(size=3) * [1.0, 1.0, 0.3]
            ang = rng.uniform(0, 0.1)
            imgs, projs = {}, {}
            for n in next(order):
                w = worlds[n]
                cam = w.camera(cam_name)
                saved = (cam.R_cw.copy(), cam.t_cw.copy())
                cam.perturb(ang, axis_cam=axis)
                imgs[n], dt, dc = timed(n, lambda: w.render(cam_name))
                wall[n].append(dt)
                cpu[n].append(dc)
                projs[n] = w.project(cam_name)
                cam.R_cw, cam.t_cw = saved
            d = np.abs(imgs["tiny"].astype(int) - imgs["egl"].astype(int))
            diff.append(d.mean())
            big.append(np.mean(d.max(axis=2) > 16))
            for k, (det, key, views, sets) in dets.items():
                if cam_name not in views or label not in sets:
                    continue
                vis = geo.visible(worlds["tiny"].camera(cam_name), key, tip)
                for n in RENDERERS:
                    dd = det.detect(Frame(cam_name, 0, 0.0, imgs[n], projs[n]))
                    r = res[n][k]
                    if not vis:
                        r["hidden_found"] += bool(dd.found)
                    elif dd.found:
                        r["err"].append(float(np.linalg.norm(dd.points[0] - projs[n][key])))
                    else:
                        r["miss"] += 1
    ratios = {n: shadow_ratio(worlds[n], n) for n in RENDERERS}
    for n, w in worlds.items():
        with backend(n):
            w.close()
    tag = f"{size[0]}x{size[1]}"
    print(f"\n== dissector {tag}: {len(wall['tiny'])} renders per renderer ==")
    _speed(tag, wall, cpu)
    print(f"{'renderer':8} {'detector':30} {'found':>7} {'median':>7} {'p95':>7} {'max':>7}  (px, visible targets)  "
          "hidden: found")
    for k, title in DISSECTOR_DETS:
        for n in RENDERERS:
            r = res[n][k]
            m = len(r["err"]) + r["miss"]
            print(f"{n:8} {title:30} {len(r['err']):3d}/{m:<3d} {stats(r['err'])}  {'':22} {r['hidden_found']:3d}")
    print(f"pixels: mean |EGL − Tiny| {np.mean(diff):.1f} levels, {100 * np.mean(big):.1f} % of pixels differ "
          "by > 16")
    print("planar shadow / lit tray next to it (side, tip 3 mm up; scene: 1 − shadow_darkness = 0.50): "
          + ", ".join(f"{n} {r:.3f} ({c} px)" for n, (r, c) in ratios.items()))


def _speed(tag, wall, cpu):
    t = {n: 1e3 * np.median(v) for n, v in wall.items()}
    c = {n: 1e3 * np.median(v) for n, v in cpu.items()}
    print(f"ms/render (median)  tiny {t['tiny']:6.1f} wall {c['tiny']:6.1f} cpu   egl {t['egl']:6.1f} wall "
          f"{c['egl']:6.1f} cpu   egl/tiny {t['egl'] / t['tiny']:.2f} wall {c['egl'] / c['tiny']:.2f} cpu")
    SPEED.append((tag, t, c))


# -- the screw cell ---------------------------------------------------------------------------------------
def part_screwcell(size, poses, seed):
    worlds = {n: timed(n, lambda: screwcell_world(seed=seed, image_size=size))[0] for n in RENDERERS}
    rng = np.random.default_rng([seed, 90, size[0]])
    W, H = size
    errors = {n: {m: [] for m in exp2.METRICS} for n in RENDERERS}
    tried = {m: 0 for m in exp2.METRICS}
    wall = {n: [] for n in RENDERERS}
    cpu = {n: [] for n in RENDERERS}
    diff, big = [], []
    order = itertools.cycle([RENDERERS, RENDERERS[::-1]])
    for kind, r in exp2.pose_targets(worlds["tiny"], rng, poses):
        try:
            for w in worlds.values():
                w.robot.command(r)
        except ValueError:
            continue
        if not all(exp2.settle(w) for w in worlds.values()):
            continue
        bumps = [(rng.normal(size=3), float(rng.uniform(0.0, 0.2))) for _ in worlds["tiny"].camera_names]
        for w in worlds.values():
            for cam, (axis, ang) in zip(w.cameras.values(), bumps):
                cam.perturb(ang, axis_cam=axis)
            w.advance(exp2.DT)
        for cam in worlds["tiny"].camera_names:
            imgs, projs = {}, {}
            for n in next(order):
                imgs[n], dt, dc = timed(n, lambda: worlds[n].render(cam))
                wall[n].append(dt)
                cpu[n].append(dc)
                projs[n] = worlds[n].project(cam)
            d = np.abs(imgs["tiny"].astype(int) - imgs["egl"].astype(int))
            diff.append(d.mean())
            big.append(np.mean(d.max(axis=2) > 16))
            proj = projs["tiny"]
            tool = all(exp2.in_image(proj[k], W, H) for k in ("tool_tip", "tool_band_lower", "tool_band_upper"))
            if tool:
                tried["tip"] += 1
                tried["shaft"] += 1
            for screw in worlds["tiny"].screw_states:
                for m in ("head", "shank", "screw ang"):
                    tried[m] += 1
            for n in RENDERERS:
                e = errors[n]
                fr = lambda: Frame(cam, worlds[n].frame_index, worlds[n].time_s, imgs[n].copy(), projs[n])  # noqa: E731
                if tool:
                    dt_, da = exp2.ScrewdriverTip().detect(fr()), exp2.ShaftAxis().detect(fr())
                    if dt_.found:
                        e["tip"].append(float(np.linalg.norm(dt_.points[0] - proj["tool_tip"])))
                    if da.found:
                        v = proj["tool_shaft"] - proj["tool_tip"]
                        e["shaft"].append(abs(exp2.wrap_deg(da.angle - np.arctan2(v[1], v[0]))))
                for screw in worlds[n].screw_states:
                    params = {"near": exp2.near_of(proj, screw, cam, W, H)}
                    dh, ds = exp2.ScrewHead(params).detect(fr()), exp2.ScrewAxis(params).detect(fr())
                    if dh.found:
                        e["head"].append(float(np.linalg.norm(dh.points[0] - proj[f"{screw}_head"])))
                    if ds.found:
                        e["shank"].append(float(np.linalg.norm(ds.points[0] - proj[f"{screw}_shank"])))
                        v = proj[f"{screw}_head"] - proj[f"{screw}_shank"]
                        e["screw ang"].append(abs(exp2.wrap_deg(ds.angle - np.arctan2(v[1], v[0]))))
        for w in worlds.values():
            for cam, (axis, ang) in zip(w.cameras.values(), bumps):
                cam.perturb(-ang, axis_cam=axis)
    for n, w in worlds.items():
        with backend(n):
            w.close()
    tag = f"{size[0]}x{size[1]}"
    print(f"\n== screw cell {tag}: {len(wall['tiny'])} renders per renderer ==")
    _speed(tag, wall, cpu)
    names = {"tip": "ScrewdriverTip", "shaft": "ShaftAxis (angle)", "head": "ScrewHead", "shank": "ScrewAxis (shank)",
             "screw ang": "ScrewAxis (angle)"}
    print(f"{'renderer':8} {'detector':30} {'found':>7} {'median':>7} {'p95':>7} {'max':>7}  unit")
    for m in exp2.METRICS:
        for n in RENDERERS:
            e = errors[n][m]
            print(f"{n:8} {names[m]:30} {len(e):3d}/{tried[m]:<3d} {stats(e)}  {exp2.UNITS[m]}")
    print(f"pixels: mean |EGL − Tiny| {np.mean(diff):.1f} levels, {100 * np.mean(big):.1f} % of pixels differ "
          "by > 16")


SPEED: list = []


def main(argv=None) -> int:
    global EGL
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="320x240,640x480")
    ap.add_argument("--frames", type=int, default=6, help="dissector tip positions per goal (cone, blade, tray)")
    ap.add_argument("--poses", type=int, default=10, help="screw-cell poses")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--parts", default="truth,dissector,screwcell")
    args = ap.parse_args(argv)
    sizes = [tuple(int(x) for x in s.lower().split("x")) for s in args.sizes.split(",")]
    parts = args.parts.split(",")
    EGL = EGLProxy()
    try:
        with backend("egl"):
            probe = RenderScene(Light.from_angles(30.0, 0.0))
            probe.close()
    except RuntimeError as exc:
        print(f"EGL renderer plugin not available: {exc}")
        return 1
    print(f"pybullet {PB.getAPIVersion()}, EGL plugin on {EGL.gl_strings()}; OMP_NUM_THREADS="
          f"{os.environ.get('OMP_NUM_THREADS', '-')}, LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', '-')}, "
          f"{os.cpu_count()} CPUs")
    try:
        if "truth" in parts:
            part_truth()
        for size in sizes:
            if "dissector" in parts:
                part_dissector(size, args.frames, args.seed)
            if "screwcell" in parts:
                part_screwcell(size, args.poses, args.seed)
            sys.stdout.flush()
        if SPEED:
            print("\n== speed summary: median ms per rendered frame (wall / CPU), same run ==")
            print(f"{'scene':10} {'size':>8} {'tiny':>15} {'egl':>15} {'egl/tiny':>11}")
            parts_speed = [p for p in ("dissector", "screwcell") if p in parts]
            for (tag, t, c), scene in zip(SPEED, itertools.cycle(parts_speed)):
                print(f"{scene:10} {tag:>8} {t['tiny']:7.1f} / {c['tiny']:5.1f} {t['egl']:7.1f} / {c['egl']:5.1f} "
                      f"{t['egl'] / t['tiny']:5.2f} / {c['egl'] / c['tiny']:.2f}")
    finally:
        EGL.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
