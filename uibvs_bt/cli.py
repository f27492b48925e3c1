"""`uibvs` command line: run, replay, detect, validate, show, plugins, schema, report, study.

Exit codes: 0 success, 1 task failed, 2 invalid input, 130 interrupted (robot stopped, records kept).
"""
from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import yaml

from . import __version__
from .dryrun import describe_envelope, moves_real_hardware
from .interfaces import Detection, Frame, RigContext, WallClock, detect_all
from .record import new_run_dir
from .registry import KINDS, STUDIES, PluginError, Registry, default_registry, did_you_mean
from .rig import build_plugin, build_rig, load_rig, parse_overrides
from .runner import EXIT_INTERRUPTED, EXIT_INVALID, EXIT_OK, first_motion, run_task
from .tree.build import render_dot, render_text
from .tree.schema import plugins_markdown, task_schema
from .tree.source import Diagnostic, InvalidFile
from .tree.spec import TaskFile, load_task, read_task_file


def _whole_number(minimum: int):
    """An argparse type: a whole number >= minimum (--seed: 0, numpy refuses negatives; --max-ticks: 1)."""
    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number >= {minimum}, got {text!r}") from None
        if n < minimum:
            raise argparse.ArgumentTypeError(f"expected a whole number >= {minimum}, got {n}")
        return n
    return parse


def _rig_path(args, task: TaskFile) -> Path | None:
    if getattr(args, "rig", None):
        return Path(args.rig)
    return task.rig_file()


def _print_diags(diags, stream=None) -> None:
    for d in diags:
        print(d, file=stream or sys.stderr)


def _registry_problems(reg: Registry) -> None:
    for p in reg.problems():
        print(f"warning: {p}", file=sys.stderr)


def cmd_run(args) -> int:
    reg = default_registry()
    _registry_problems(reg)
    task_file = Path(args.task)
    try:
        if Path(args.out).exists() and not Path(args.out).is_dir():
            raise InvalidFile([Diagnostic(None, f"--out {args.out}: exists and is not a folder",
                                          hint="name a folder (it is created if missing)")])
        task_sets, rig_sets = parse_overrides(args.set or [])
        read = read_task_file(task_file)
        rig_file = _rig_path(args, read)
        if rig_file is None:
            if read.diags:                                # a broken task says so, not "no rig"
                raise InvalidFile(read.diags)
            raise InvalidFile([Diagnostic(None, f"{task_file}: no rig given",
                                          hint="pass --rig RIG or name one in the task with 'rig:'")])
        rig = load_rig(rig_file, reg, rig_sets)
        task = load_task(read, reg, rig.roles(), task_sets, args.include_path, rig.task_params)
    except InvalidFile as exc:
        _print_diags(exc.diagnostics)
        return EXIT_INVALID
    if task.params_from_rig:
        print("task parameters from the rig: " + ", ".join(f"{k}={v}" for k, v in task.params_from_rig.items()),
              file=sys.stderr)
    try:
        if args.dry_run:
            print("dry run: the robot reports where it is and is sent no motion; every command is logged",
                  file=sys.stderr)
        elif moves_real_hardware(rig, reg):
            refused = _confirm_first_motion(args, task, rig, reg)
            if refused is not None:
                return refused
        result = run_task(task, rig, reg, out=args.out, seed=args.seed,
                          progress=None if args.quiet else sys.stderr, max_ticks=args.max_ticks,
                          command_line=["uibvs"] + args.argv, save_frames=args.save_frames,
                          record=args.record, dry_run=args.dry_run)
    except InvalidFile as exc:
        _print_diags(exc.diagnostics)
        return EXIT_INVALID
    return _finished(result)


def first_motion_prompt(rig, preview) -> str:
    """What `uibvs run` shows before a hardware robot's first motion: the envelope, and the first
    command the task gives when run dry up to it (`runner.first_motion`)."""
    lines = [f"rig {rig.name}: robot plugin {rig.robot.plugin!r} moves real hardware.",
             "safety envelope (every command is clipped to it or refused):"]
    lines += [f"  {line}" for line in describe_envelope(preview.envelope, preview.units)]
    if preview.motion is not None:
        lines += [f"first planned motion, as the envelope passes it on (the task run dry up to its first "
                  f"command; nothing was sent): tick {preview.tick}, leaf {preview.leaf!r}:",
                  f"  {preview.motion}",
                  "the run starts again from the beginning: its first command is this one unless what "
                  "the cameras see changes."]
    else:
        lines.append(f"no motion planned: run dry, the task ended after {preview.tick} ticks without "
                     f"commanding any ({preview.ended})")
    return "\n".join(lines) + "\nStart the run and move the robot? [y/N] "


def _confirm_first_motion(args, task, rig, reg) -> int | None:
    """Ask before a hardware robot's first motion; None to go on, else the exit code. Without a
    terminal to ask on, refuse unless --yes: an unattended first motion is what --yes is for."""
    if args.yes:
        print(f"rig {rig.name}: robot plugin {rig.robot.plugin!r} moves real hardware; --yes: "
              "starting without asking", file=sys.stderr)
        return None
    if not sys.stdin.isatty():
        _print_diags([Diagnostic(None, f"rig {rig.name}: robot plugin {rig.robot.plugin!r} moves real "
                                       "hardware, and uibvs run asks before its first motion, but stdin "
                                       "is not a terminal; nothing was moved",
                                 hint="pass --yes to start without asking, or --dry-run to see the "
                                      "commands without moving")])
        return EXIT_INVALID
    print("finding the first motion: running the task dry (nothing moves) ...", file=sys.stderr)
    preview = first_motion(task, rig, reg, seed=args.seed)
    if preview.status == "interrupted":          # Ctrl-C while it ran: the robot was stopped
        return EXIT_INTERRUPTED
    try:
        answer = input(first_motion_prompt(rig, preview))
    except EOFError:
        answer = ""
    except KeyboardInterrupt:
        print(file=sys.stderr)
        return EXIT_INTERRUPTED
    if answer.strip().lower() not in ("y", "yes"):
        print("not confirmed: the run did not start; nothing was moved", file=sys.stderr)
        return EXIT_INVALID
    return None


def _finished(result) -> int:
    """Summary and run folder of a finished run (or replay); its exit code."""
    from .record import summarize
    print(summarize(result.run_dir))
    print(f"run folder: {result.run_dir}")
    if result.status != "succeeded":
        print(f"{result.status}: {result.reason}", file=sys.stderr)
    return result.exit_code


def cmd_replay(args) -> int:
    from .record.recording import NoRecording
    from .replay import replay_run
    reg = default_registry()
    _registry_problems(reg)
    run_dir = Path(args.run_dir)
    try:
        if not (run_dir / "task.yaml").is_file():
            raise InvalidFile([Diagnostic(None, f"{run_dir}: not a run folder (no task.yaml)",
                                          hint="name a folder that `uibvs run TASK --record` wrote")])
        if Path(args.out).exists() and not Path(args.out).is_dir():
            raise InvalidFile([Diagnostic(None, f"--out {args.out}: exists and is not a folder")])
        rig = load_rig(Path(args.rig), reg) if args.rig else None
        result = replay_run(run_dir, reg, rig, out=args.out, max_ticks=args.max_ticks,
                            progress=None if args.quiet else sys.stderr, command_line=["uibvs"] + args.argv)
    except NoRecording as exc:
        _print_diags([Diagnostic(None, str(exc), hint="only a run made with `uibvs run TASK --record` "
                                                      "can be replayed")])
        return EXIT_INVALID
    except InvalidFile as exc:
        _print_diags(exc.diagnostics)
        return EXIT_INVALID
    return _finished(result)


def _roles(option: str, asked: list[str] | None, bound, rig) -> list[str]:
    """The rig roles asked for with --camera / --detector (default: all the rig binds, in file
    order); InvalidFile naming a role the rig does not bind."""
    for name in asked or []:
        if name not in bound:
            hint = did_you_mean(name, bound)
            raise InvalidFile([Diagnostic(None, f"--{option} {name}: rig {rig.name} has no {option} {name!r}",
                                          hint=(f"did you mean {hint!r}? " if hint else "")
                                          + f"its {option}s: {', '.join(bound) or 'none'}")])
    return list(dict.fromkeys(asked)) if asked else list(bound)


def _read_image(path: Path):
    """An image file as RGB uint8 (what cameras hand out), or InvalidFile saying why not."""
    import cv2
    if not path.is_file():
        raise InvalidFile([Diagnostic(None, f"--image {path}: no such file")])
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise InvalidFile([Diagnostic(None, f"--image {path}: not an image OpenCV can read",
                                      hint="give a PNG or JPEG file")])
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def _image_frames(args, rig) -> list[tuple[int, str, Frame, str | None]]:
    """--image files as frames: all of one camera (the one named, else the rig's first), or one
    per named camera, in order."""
    cams = _roles("camera", args.camera, list(rig.cameras), rig)
    if args.camera is None:
        cams = cams[:1]
    if len(cams) != 1 and len(cams) != len(args.image):
        raise InvalidFile([Diagnostic(None, f"--image: {len(args.image)} files for {len(cams)} cameras "
                                            f"({', '.join(cams)})",
                                      hint="give one --image per --camera, in order, or one --camera "
                                           "for all the images")])
    frames, seen = [], {}
    for i, name in enumerate(args.image):
        cam = cams[0] if len(cams) == 1 else cams[i]
        index = seen[cam] = seen.get(cam, -1) + 1
        frames.append((index, cam, Frame(cam, index, float(index), image=_read_image(Path(name))), name))
    return frames


def _detect_devices(rig, reg: Registry, cameras: list[str], detectors: list[str], live: bool):
    """(cameras, detectors, clock, devices to close) for `uibvs detect`. A simulated rig is built
    whole when it grabs live: its robot plugin makes the world its cameras show. Otherwise only
    the cameras asked for (live) and the detectors are built — never a hardware robot, so a
    camera is brought up without the robot's controller."""
    if live and not moves_real_hardware(rig, reg):
        built, _ = build_rig(rig, reg, seed=0)
        return ({c: built.cameras[c] for c in cameras}, {d: built.detectors[d] for d in detectors},
                built.clock, [*built.cameras.values(), built.robot])
    context = RigContext(seed=0, clock=WallClock(1.0 / rig.frame_rate_hz))
    context.shared["frame_rate_hz"] = rig.frame_rate_hz
    made: list = []

    def make(b):
        try:
            made.append(build_plugin(b, reg, context))
        except InvalidFile:
            for dev in made:
                _close(dev)
            raise
        return made[-1]
    cams = {c: make(rig.cameras[c]) for c in cameras} if live else {}
    dets = {d: make(rig.detectors[d]) for d in detectors}
    return cams, dets, context.clock, list(cams.values())


def _close(device) -> None:
    close = getattr(device, "close", None)
    if callable(close):
        try:
            close()
        except Exception:
            pass


def _detection_entry(cam: str, index: int, image: str | None, role: str, plugin: str, det: Detection,
                     ms: float) -> dict:
    found = bool(det.found and det.points is not None)
    angle = None if det.angle is None else float(det.angle)
    return {"camera": cam, "frame": index, "image": image, "detector": role, "plugin": plugin,
            "found": found, "reason": "" if found else (det.reason or "not found"),
            "points": np.atleast_2d(np.asarray(det.points, float)).tolist() if found else None,
            "angle": angle, "angle_deg": None if angle is None else math.degrees(angle),
            "confidence": float(det.confidence), "ms": round(ms, 3)}


def _table(headers: list[str], rows: list[list[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths)
    return "\n".join(fmt.format(*r).rstrip() for r in [headers, ["-" * w for w in widths], *rows])


def _detections_table(entries: list[dict]) -> str:
    rows = []
    for e in entries:
        pts = " ".join(f"({u:.1f}, {v:.1f})" for u, v in e["points"]) if e["found"] else ""
        reason = e["reason"] if len(e["reason"]) <= 70 else e["reason"][:67] + "..."
        rows.append([e["camera"], str(e["frame"]), e["detector"], "found" if e["found"] else "not found",
                     pts, "" if e["angle_deg"] is None else f"{e['angle_deg']:.2f}",
                     f"{e['confidence']:.2f}" if e["found"] else "", f"{e['ms']:.3g}", reason])
    return _table(["camera", "frame", "detector", "found", "points (px)", "angle (deg)", "confidence", "ms",
                   "reason"], rows)


def _spread(entries: list[dict]) -> list[dict]:
    """Per camera and detector over several frames: how often found, how much its points moved
    (the largest standard deviation of a point coordinate, px: the noise a servo tolerance must
    exceed) and the median time."""
    out = []
    for key in dict.fromkeys((e["camera"], e["detector"]) for e in entries):
        group = [e for e in entries if (e["camera"], e["detector"]) == key]
        pts = [e["points"] for e in group if e["found"]]
        same = pts and all(len(p) == len(pts[0]) for p in pts)
        std = float(np.max(np.std(np.array(pts, float), axis=0))) if same and len(pts) > 1 else None
        out.append({"camera": key[0], "detector": key[1], "frames": len(group), "found": len(pts),
                    "point_std_px": std, "ms_median": float(np.median([e["ms"] for e in group]))})
    return out


def _grab(rig, cams: dict, clock, n: int) -> list[tuple[int, str, Frame, str | None]]:
    """n frames of each camera, a frame period apart (the wall clock waits, a simulation steps)."""
    frames = []
    for index in range(n):
        if index:
            clock.wait_next()
        for name, camera in cams.items():
            try:
                frames.append((index, name, camera.grab(), None))
            except Exception as exc:           # a lost or broken camera: what bring-up is for
                raise InvalidFile([Diagnostic(rig.cameras[name].mark, f"camera {name}: grab failed: "
                                              f"{type(exc).__name__}: {exc}")]) from exc
    return frames


def _detect_frames(rig, dets: dict, frames, out: Path) -> tuple[list[dict], list[dict]]:
    """Every detector on every frame, timed, each frame drawn with its detections into `out`:
    (one entry per detection, one per frame)."""
    from .record.frames import save_frames            # cv2 only when detecting
    entries, images = [], []
    for index, cam, frame, image in frames:
        found = {}
        for role, detector in dets.items():
            t0 = time.perf_counter()
            try:
                det = detect_all(detector, [frame])[0]
            except Exception as exc:             # a detector that crashes is reported, not fatal
                det = Detection.not_found(f"{type(exc).__name__}: {exc}")
            entries.append(_detection_entry(cam, index, image, role, rig.detectors[role].plugin, det,
                                            (time.perf_counter() - t0) * 1e3))
            found[role] = det
        drawn = save_frames(out, f"{index:03d}", {cam: frame}, {cam: found})
        images.append({"camera": cam, "frame": index, "image": image, "annotated": drawn[0].name if drawn else None})
    return entries, images


def cmd_detect(args) -> int:
    """Bring-up: run the rig's detectors on its cameras' frames (or image files) and show what each
    finds, with annotated images and detections.json; the robot is never commanded."""
    reg = default_registry()
    _registry_problems(reg)
    live = not args.image
    devices: list = []
    try:
        rig = load_rig(Path(args.rig), reg)
        if args.image and args.frames is not None:
            raise InvalidFile([Diagnostic(None, "--frames is for --live: with --image each file is a frame")])
        out = Path(args.out) if args.out else None
        if out is not None and out.exists() and not out.is_dir():
            raise InvalidFile([Diagnostic(None, f"--out {out}: exists and is not a folder")])
        detectors = _roles("detector", args.detector, list(rig.detectors), rig)
        frames = [] if live else _image_frames(args, rig)
        cameras = _roles("camera", args.camera, list(rig.cameras), rig) if live else []
        cams, dets, clock, devices = _detect_devices(rig, reg, cameras, detectors, live)
        if live:
            frames = _grab(rig, cams, clock, args.frames or 1)
    except InvalidFile as exc:
        _print_diags(exc.diagnostics)
        for dev in devices:
            _close(dev)
        return EXIT_INVALID
    try:
        out = out or new_run_dir(Path("runs"), f"detect-{rig.name}")
        out.mkdir(parents=True, exist_ok=True)
        entries, images = _detect_frames(rig, dets, frames, out)
    finally:
        for dev in devices:
            _close(dev)
    print(_detections_table(entries))
    report = {"rig": rig.name, "rig_file": str(rig.file) if rig.file else None,
              "source": "live" if live else "images", "frames": images, "detections": entries}
    if len(images) > len({i["camera"] for i in images}):       # several frames of a camera
        report["over_frames"] = spread = _spread(entries)
        print(f"\nover {max(s['frames'] for s in spread)} frames:")
        print(_table(["camera", "detector", "found", "point std (px)", "median ms"],
                     [[s["camera"], s["detector"], f"{s['found']}/{s['frames']}",
                       "" if s["point_std_px"] is None else f"{s['point_std_px']:.3f}",
                       f"{s['ms_median']:.3g}"] for s in spread]))
    (out / "detections.json").write_text(json.dumps(report, indent=2) + "\n")
    drawn = [i for i in images if i["annotated"]]
    print(f"\nannotated images: {len(drawn)} in {out}" + ("" if drawn else " (no camera gave pixels)"))
    print(f"detections: {out / 'detections.json'}")
    return EXIT_OK


def cmd_validate(args) -> int:
    reg = default_registry()
    _registry_problems(reg)
    report, ok = [], True
    for name in args.tasks:
        task_file = Path(name)
        diags: list[Diagnostic] = []
        rig = None
        read = read_task_file(task_file)
        try:
            rig_file = _rig_path(args, read)
        except InvalidFile as exc:              # the task's rig: names a missing file
            diags += exc.diagnostics
            rig_file = None
        if rig_file is not None:
            try:
                rig = load_rig(rig_file, reg)
            except InvalidFile as exc:
                diags += exc.diagnostics
        try:
            load_task(read, reg, rig.roles() if rig else None, include_path=args.include_path,
                      rig_params=rig.task_params if rig else None)
        except InvalidFile as exc:
            diags += exc.diagnostics
        ok = ok and not diags
        report.append({"file": str(task_file), "rig": str(rig_file) if rig_file else None,
                       "valid": not diags, "errors": [d.as_dict() for d in diags]})
        if not args.json:
            if diags:
                _print_diags(diags, sys.stdout)
            else:
                print(f"{task_file}: ok" + (f" (rig {rig_file})" if rig_file else " (no rig: roles not checked)"))
    if args.json:
        print(json.dumps(report, indent=2))
    return EXIT_OK if ok else EXIT_INVALID


# `uibvs show TASK -o FILE`: formats Graphviz's dot writes, by the file's suffix.
PICTURE_FORMATS = ("svg", "png", "pdf")
DOT_TIMEOUT_S = 60
GRAPHVIZ_INSTALL = ("apt-get install graphviz (Debian/Ubuntu), brew install graphviz (macOS) "
                    "or conda install graphviz")


def _picture_format(output: Path) -> str | None:
    fmt = output.suffix.lower().lstrip(".")
    return fmt if fmt in PICTURE_FORMATS else None


def _render_picture(dot_text: str, output: Path) -> int:
    """Render the dot text to OUTPUT with Graphviz's `dot` program; one error line if it cannot."""
    def error(message: str, hint: str | None = None) -> int:
        _print_diags([Diagnostic(None, message, hint=hint)])
        return EXIT_INVALID
    fmt = _picture_format(output)
    dot = shutil.which("dot")
    if dot is None:
        return error(f"-o {output}: the Graphviz 'dot' program is not installed (not on PATH)",
                     hint=f"install Graphviz: {GRAPHVIZ_INSTALL}; without it, uibvs show TASK --dot "
                          "still prints the dot text")
    try:
        done = subprocess.run([dot, f"-T{fmt}"], input=dot_text.encode(), capture_output=True,
                              check=False, timeout=DOT_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return error(f"-o {output}: {dot} -T{fmt} did not finish in {DOT_TIMEOUT_S} s")
    except OSError as exc:
        return error(f"-o {output}: cannot run {dot}: {exc}")
    stderr = done.stderr.decode(errors="replace").strip()
    if done.returncode != 0 or not done.stdout:
        why = " ".join(stderr.split()) or f"exit status {done.returncode}, no output"
        return error(f"-o {output}: {dot} -T{fmt} failed: {why}")
    for line in stderr.splitlines():         # warnings of a successful run (e.g. a missing font)
        print(f"dot: {line}", file=sys.stderr)
    try:
        output.write_bytes(done.stdout)
    except OSError as exc:
        return error(f"-o {output}: cannot write it: {exc.strerror or exc}")
    print(output)
    return EXIT_OK


def cmd_show(args) -> int:
    if args.output and _picture_format(Path(args.output)) is None:
        suffix = Path(args.output).suffix
        _print_diags([Diagnostic(None, f"-o {args.output}: cannot draw "
                                       + (f"a {suffix!r} file" if suffix else "a file without a suffix"),
                                 hint="supported: ." + ", .".join(PICTURE_FORMATS))])
        return EXIT_INVALID
    reg = default_registry()
    try:
        task = load_task(Path(args.task), reg, include_path=args.include_path)
    except InvalidFile as exc:
        _print_diags(exc.diagnostics)
        return EXIT_INVALID
    if args.output:
        return _render_picture(render_dot(task.root), Path(args.output))
    if args.dot:
        print(render_dot(task.root))
    else:
        print(render_text(task.root, defaults=args.defaults))
        if not args.defaults:
            print("(parameters at their default values are not shown: uibvs show --defaults lists them)")
    return EXIT_OK


def cmd_plugins(args) -> int:
    reg = default_registry()
    if args.markdown:
        print(plugins_markdown(reg), end="")
        return EXIT_OK
    if args.json:
        data = {kind: [{"name": i.name, "description": i.description, "source": i.source,
                        "parameters": i.parameters()} for i in map(reg.plugins[kind].get, reg.names(kind))]
                for kind in KINDS}
        data["problems"] = reg.problems()
        print(json.dumps(data, indent=2))
        return EXIT_OK
    for kind in KINDS:
        print(f"{kind}:")
        for name in reg.names(kind):
            info = reg.plugins[kind][name]
            print(f"  {name:<20} {info.description}")
            for r in info.parameters():
                default = "required" if r["required"] else f"default {r['default']!r}"
                print(f"      {r['name']:<20} {r['type']:<24} {default}")
    for p in reg.problems():
        print(f"problem: {p}")
    return EXIT_OK


def cmd_schema(args) -> int:
    text = json.dumps(task_schema(default_registry()), indent=2)
    if args.output:
        Path(args.output).write_text(text + "\n")
    else:
        print(text)
    return EXIT_OK


def cmd_report(args) -> int:
    from .record import summarize
    from .record.plots import make_plots
    run_dir = Path(args.run_dir)
    if not (run_dir / "result.yaml").is_file():
        runs = sorted(p.parent for p in run_dir.glob("*/result.yaml")) if run_dir.is_dir() else []
        if not runs:
            print(f"{run_dir}: not a run folder (no result.yaml) and holds none", file=sys.stderr)
            return EXIT_INVALID
        from .record import runs_table
        runs_table(runs, sys.stdout)
        return EXIT_OK
    print(summarize(run_dir))
    if args.plots:
        for p in make_plots(run_dir):
            print(f"plot: {p}")
    if args.html:
        from .record import write_html
        print(f"html: {write_html(run_dir)}")
    return EXIT_OK


def study_file_argv(path: Path) -> tuple[str, list[str]]:
    """A study file (YAML: `study: NAME` and the study's options by their long names) as the
    study's name and command line; `set:` and `grid:` may be lists or mappings."""
    doc = yaml.safe_load(Path(path).read_text()) or {}
    if not isinstance(doc, dict) or not isinstance(doc.get("study"), str):
        raise ValueError(f"{path}: a study file is a mapping with `study: NAME` and the study's options")
    name = doc.pop("study")
    argv: list[str] = []
    for key, value in doc.items():
        opt = "--" + str(key).replace("_", "-")
        if key in ("set", "grid"):              # repeated options: a list of items, or a mapping
            if isinstance(value, dict):
                value = [f"{k}={','.join(map(json.dumps, v)) if key == 'grid' else json.dumps(v)}"
                         for k, v in value.items()]
            for item in value if isinstance(value, list) else [value]:
                argv += [opt, str(item)]
        elif value is True:
            argv.append(opt)
        elif value is False or value is None:
            continue
        elif isinstance(value, list):
            argv += [opt, *map(str, value)]
        else:
            argv += [opt, str(value)]
    return name, argv


def cmd_study(args) -> int:
    reg = default_registry()
    if args.list or not args.name:
        print("studies:")
        for name in reg.names(STUDIES):
            print(f"  {name:<20} {reg.plugins[STUDIES][name].description}")
        _registry_problems(reg)
        return EXIT_OK
    name, argv = args.name, list(args.args)
    if name.endswith((".yaml", ".yml")):     # a study file: the study's name and its options
        try:
            name, first = study_file_argv(Path(name))
        except (OSError, ValueError, yaml.YAMLError) as exc:
            print(f"uibvs study: {exc}", file=sys.stderr)
            return EXIT_INVALID
        argv = first + argv                   # options after the file add to or override it
    try:
        study = reg.get(STUDIES, name)
    except PluginError as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    try:
        return int(study.factory(argv) or 0)
    except InvalidFile as exc:              # a study's task or rig (or --set) is invalid: located
        print(exc, file=sys.stderr)
        return EXIT_INVALID


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="uibvs", description=__doc__.splitlines()[0])
    ap.add_argument("--version", action="version", version=f"uibvs_bt {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)

    def include_opt(p):
        p.add_argument("-I", "--include-path", action="append", type=Path, default=[],
                       help="extra folder to search for included task files")

    p = sub.add_parser("run", help="run a task on a rig")
    p.add_argument("task")
    p.add_argument("--rig", help="rig file (default: the task's 'rig:')")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="task parameter, or rig.<path>=VALUE for a rig value (YAML value)")
    p.add_argument("--out", default="runs", help="folder for run folders (default: ./runs)")
    p.add_argument("--seed", type=_whole_number(0), default=None,
                   help="seed for simulated rigs (default: one is drawn; meta.yaml and the summary say which)")
    p.add_argument("--max-ticks", type=_whole_number(1), default=None, help="stop (robot halted) after N ticks")
    p.add_argument("--quiet", action="store_true", help="no live progress line")
    p.add_argument("--save-frames", action="store_true",
                   help="write camera frames with detections drawn to RUN/frames/ when leaves finish")
    p.add_argument("--record", action="store_true",
                   help="record every frame grabbed (lossless) and the robot's state per tick in "
                        "RUN/recording/, for uibvs replay")
    p.add_argument("--dry-run", action="store_true",
                   help="the robot reports its real state but is sent no motion: every command is a "
                        "DRY-RUN event in RUN/events.jsonl (stop is sent: stopping is always safe)")
    p.add_argument("--yes", action="store_true",
                   help="on a robot that moves real hardware, start without showing the first motion "
                        "and asking (needed when stdin is not a terminal)")
    include_opt(p)
    p.set_defaults(fn=cmd_run)

    p = sub.add_parser("replay", help="run a recorded run's task again on its recorded frames and robot states",
                       description="uibvs replay RUN re-runs RUN/task.yaml on RUN/recording/ (uibvs run "
                                   "--record) with the detectors of RIG (default: RUN/rig.yaml) into a new "
                                   "run folder; the robot follows the recording and moves nothing")
    p.add_argument("run_dir", metavar="RUN", help="a run folder with a recording/")
    p.add_argument("--rig", help="rig file whose detectors to use (default: RUN/rig.yaml)")
    p.add_argument("--out", default="runs", help="folder for the replay's run folder (default: ./runs)")
    p.add_argument("--max-ticks", type=_whole_number(1), default=None,
                   help="stop after N ticks (default: every recorded tick)")
    p.add_argument("--quiet", action="store_true", help="no live progress line")
    p.set_defaults(fn=cmd_replay)

    p = sub.add_parser("detect", help="run a rig's detectors on its cameras' frames or on image files (bring-up)",
                       description="uibvs detect RIG runs each detector of RIG on a frame of each camera "
                                   "(grabbed live, or --image files), writes annotated images and "
                                   "detections.json to --out and prints what each found; the robot is "
                                   "never commanded (a hardware robot is not even connected)")
    p.add_argument("rig", metavar="RIG", help="rig file")
    p.add_argument("--camera", nargs="+", action="extend", metavar="NAME",
                   help="camera roles to use (default: every camera; with --image, the rig's first)")
    p.add_argument("--detector", nargs="+", action="extend", metavar="ROLE",
                   help="detector roles to run (default: every detector of the rig)")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--image", nargs="+", action="extend", metavar="FILE",
                     help="image files (PNG, JPEG) as the frames: all of one camera, or one per --camera")
    src.add_argument("--live", action="store_true",
                     help="grab from the rig's cameras (the default; a simulated rig builds its world)")
    p.add_argument("--out", metavar="DIR", help="folder for the annotated images and detections.json "
                                                "(default: runs/detect-<rig>-<date>-<time>/)")
    p.add_argument("--frames", type=_whole_number(1), default=None, metavar="N",
                   help="frames per camera with --live (default 1); several show each point's spread")
    p.set_defaults(fn=cmd_detect)

    p = sub.add_parser("validate", help="check task files (and their rig's roles) without moving")
    p.add_argument("tasks", nargs="+")
    p.add_argument("--rig", help="rig file to check roles against (default: each task's 'rig:')")
    p.add_argument("--json", action="store_true")
    include_opt(p)
    p.set_defaults(fn=cmd_validate)

    p = sub.add_parser("show", help="print a task's tree as text or Graphviz dot, or draw it to a file")
    p.add_argument("task")
    p.add_argument("--dot", action="store_true", help="print the tree as Graphviz dot text")
    p.add_argument("-o", "--output", metavar="FILE",
                   help="draw the tree to FILE (.svg, .png or .pdf, from its suffix) with Graphviz's dot "
                        "program; prints FILE's path (Graphviz: apt-get / brew / conda install graphviz)")
    p.add_argument("--defaults", action="store_true", help="also list parameters at their default values")
    include_opt(p)
    p.set_defaults(fn=cmd_show)

    p = sub.add_parser("plugins", help="list registered leaves, robots, cameras, detectors")
    p.add_argument("--json", action="store_true")
    p.add_argument("--markdown", action="store_true", help="reference tables (as in docs/plugins.md)")
    p.set_defaults(fn=cmd_plugins)

    p = sub.add_parser("schema", help="JSON Schema of the task format (from the registry)")
    p.add_argument("--output", "-o")
    p.set_defaults(fn=cmd_schema)

    p = sub.add_parser("report", help="summarise a run folder")
    p.add_argument("run_dir")
    p.add_argument("--plots", action="store_true", help="(re)make the plots")
    p.add_argument("--html", action="store_true", help="(re)write RUN_DIR/report.html, one self-contained "
                                                        "page: summary, plots, camera key frames, timeline")
    p.set_defaults(fn=cmd_report)

    p = sub.add_parser("study", help="run a study (experiment program) by name with its own arguments",
                       description="uibvs study NAME [ARGS ...] runs study NAME with ARGS "
                                   "(uibvs study NAME --help lists them); uibvs study FILE.yaml [ARGS ...] runs "
                                   "the study file FILE (`study: NAME` and NAME's options); --list or no NAME "
                                   "lists the studies")
    p.add_argument("--list", action="store_true", help="list the installed studies")
    p.add_argument("name", nargs="?", help="study name (see --list) or a study file (.yaml)")
    p.add_argument("args", nargs=argparse.REMAINDER, help="arguments passed on to the study")
    p.set_defaults(fn=cmd_study)
    return ap


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    args.argv = argv          # recorded in meta.yaml, so the run can be repeated
    return args.fn(args)


if __name__ == "__main__":
    sys.exit(main())
