"""Render times per frame of the rendered scenes (pybullet TinyRenderer).

    uibvs study render_timing dissector [--frames 10] [--supersample 1]
    uibvs study render_timing screwcell [--frames 10] [--supersample 1] [--sizes 320x240 640x480] [--no-shadows]

(or ``python -m uibvs_experiments.render_timing ...``). The dissector is timed with shadows on, the
tip moving each frame; the screwdriving cell posing the URDF and screws, rendering and
post-processing, the arm moving between frames (its simulation is not timed).
"""
from __future__ import annotations

import argparse
import sys
import time

# The worlds (and pybullet) are imported when a timing runs, not when `uibvs study --list` loads this.


def dissector_render_times(image_sizes=((320, 240), (640, 480)), frames: int = 10, supersample: int = 1) -> dict:
    """Mean seconds per rendered frame (shadows on) per image size and camera, tip moving each frame."""
    from uibvs_sim.worlds.dissector import dissector_world
    from uibvs_sim.worlds.render import time_renders
    out = {}
    for size in image_sizes:
        w = dissector_world(image_size=size, supersample=supersample)
        for name in w.camera_names:
            step = iter(range(10 ** 6))

            def one():
                w.robot.command(w.robot.coordinates() + [0.0, 0.0, 40.0 * ((next(step) % 2) * 2 - 1)])
                w.advance(0.05)
                return w.render(name)
            out[(tuple(size), name)] = time_renders(one, frames)
        w.close()
    return out


def screwcell_render_times(image_sizes=((320, 240), (640, 480)), frames: int = 10, supersample: int = 1,
                           shadows: bool | None = None) -> dict:
    """Mean seconds per rendered frame (posing the URDF and screws, rendering, post-processing)
    per image size and camera, the arm moving between frames (its simulation is not timed)."""
    from uibvs_sim.worlds.screwcell import screwcell_world
    from uibvs_sim.worlds.screws import load_scene as load_screwcell_scene
    out = {}
    spec, _ = load_screwcell_scene(None)
    if shadows is not None:
        spec = spec.model_copy(update={"render": spec.render.model_copy(update={"shadows": bool(shadows)})})
    for size in image_sizes:
        w = screwcell_world(spec, image_size=size, supersample=supersample)
        for name in w.camera_names:
            w.render(name)                       # warm-up
            total = 0.0
            for i in range(frames):
                w.robot.command(w.robot.coordinates() + [0.0, 0.0, 20.0 * ((i % 2) * 2 - 1), 0.0, 0.0])
                w.advance(0.05)
                t0 = time.perf_counter()
                w.render(name)
                total += time.perf_counter() - t0
            out[(tuple(size), name)] = total / frames
        w.close()
    return out


def main(argv: list[str] | None = None) -> int:
    """Render times per frame of the rendered dissector scene or screwdriving cell."""
    ap = argparse.ArgumentParser(prog="uibvs study render_timing", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="scene", required=True)
    d = sub.add_parser("dissector", help="the dissector scene (TinyRenderer, shadows on)")
    s = sub.add_parser("screwcell", help="the screwdriving cell (TinyRenderer)")
    for p in (d, s):
        p.add_argument("--frames", type=int, default=10)
        p.add_argument("--supersample", type=int, default=1)
    s.add_argument("--sizes", nargs="+", default=["320x240", "640x480"], help="image sizes WxH")
    s.add_argument("--no-shadows", action="store_true", help="render without shadows")
    args = ap.parse_args(argv)
    if args.scene == "dissector":
        for (size, cam), t in dissector_render_times(frames=args.frames, supersample=args.supersample).items():
            print(f"{size[0]}x{size[1]} {cam:9s} {1000 * t:7.1f} ms/frame (supersample {args.supersample})")
        return 0
    shadows = False if args.no_shadows else None
    sizes = [tuple(int(x) for x in v.lower().split("x")) for v in args.sizes]
    for (size, cam), t in screwcell_render_times(sizes, frames=args.frames, supersample=args.supersample,
                                                 shadows=shadows).items():
        print(f"{size[0]}x{size[1]} {cam:9s} {1000 * t:7.1f} ms/frame (supersample {args.supersample}, "
              f"shadows {'off' if args.no_shadows else 'as in the scene'})")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
