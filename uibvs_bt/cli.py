"""`uibvs` command line: run, replay, validate, show, plugins, schema, report, study.

Exit codes: 0 success, 1 task failed, 2 invalid input, 130 interrupted (robot stopped, records kept).
"""
from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

from . import __version__
from .registry import KINDS, STUDIES, PluginError, Registry, default_registry
from .rig import load_rig, parse_overrides
from .runner import EXIT_INVALID, EXIT_OK, run_task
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
        result = run_task(task, rig, reg, out=args.out, seed=args.seed,
                          progress=None if args.quiet else sys.stderr, max_ticks=args.max_ticks,
                          command_line=["uibvs"] + args.argv, save_frames=args.save_frames,
                          record=args.record)
    except InvalidFile as exc:
        _print_diags(exc.diagnostics)
        return EXIT_INVALID
    return _finished(result)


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


def cmd_study(args) -> int:
    reg = default_registry()
    if args.list or not args.name:
        print("studies:")
        for name in reg.names(STUDIES):
            print(f"  {name:<20} {reg.plugins[STUDIES][name].description}")
        _registry_problems(reg)
        return EXIT_OK
    try:
        study = reg.get(STUDIES, args.name)
    except PluginError as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    try:
        return int(study.factory(list(args.args)) or 0)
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
                                   "(uibvs study NAME --help lists them); --list or no NAME lists the studies")
    p.add_argument("--list", action="store_true", help="list the installed studies")
    p.add_argument("name", nargs="?", help="study name (see --list)")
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
