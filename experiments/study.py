"""One runner for every study: a list of independent, seeded runs, run in this process or on Ray,
streamed into one results store in the study folder, resumable with the same command.

A study (`Study`) says what its runs are (`Run`: a stable key and the parameters that decide the
result, the seed among them), how to execute one (a module-level function, so a Ray worker can
import it), the columns of its row and how to make its tables from rows. The runner owns the rest:

- ``OUT/study.yaml`` — the study's name and settings (task, rig, overrides); a second command on
  the same folder must have the same settings, so one folder is one study;
- ``OUT/results.csv`` — one row per finished run, appended as each run finishes (a run interrupted
  half-way leaves no row); the runner's columns first (`RUNNER_COLUMNS`), then the study's;
- ``OUT/runs/KEY/`` — each run's own run folder (when the study keeps them);
- ``OUT/table.md`` (and what the study's `finish` draws) — made from every row in the store, sorted
  by key, so they depend only on which runs ran, not on the order or the worker they ran on.

Running the same command again skips the runs in the store and runs the rest; asking for more runs
(more seeds, more angles) adds them. A run whose worker died (or whose node was lost) is retried
`retries` times, then stored as an *infrastructure* failure — never as a servo failure — and run
again by the next resume. A run whose own code raised is stored as an *error* with the exception.

Backends: ``workers=1`` with no address runs the runs one after another in this process (no Ray
needed); otherwise each run is a Ray task with one CPU — locally on `workers` CPUs, or on an
existing cluster at `address` (``auto`` or ``ray://host:port``). Ray is the optional extra
``cluster``. Inside a worker, OpenMP/BLAS, OpenCV and torch use one thread each.
"""
from __future__ import annotations

import csv
import io
import itertools
import json
import math
import os
import re
import shutil
import sys
import tarfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import yaml

RUNNER_COLUMNS = ["key", "runner", "error", "attempts", "wall_s", "cpu_s", "code", "run_dir"]
# code: the version of the project that ran it (`code_version`), so a store that mixes versions shows it.
# runner: "ok" the run ran to its end (whatever the task's outcome); "error" the study's own code
# raised (a bug: `error` has the exception); "infrastructure" its worker died or its node was lost
# `attempts` times — not a result, so a resume runs it again.
FINAL = ("ok", "error")
THREAD_ENV = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
INSTALL_HINT = "pip install 'uibvs_bt[cluster]'"


class StudyError(Exception):
    """A study cannot start as asked (another study in the folder, Ray missing, a bad grid)."""


@dataclass(frozen=True)
class Run:
    """One run of a study. `key` names its row and run folder (letters, digits, `.=_-`);
    `params` are everything besides the study's settings that decide its result (the seed too)."""

    key: str
    params: dict


@dataclass
class Study:
    """What a study is; see the module docstring for what the runner does with it."""

    name: str
    settings: dict                           # shared by every run; a resume must match it
    runs: list[Run]
    execute: Callable[[dict, dict, Path], dict]   # (settings, params, run_dir) -> row (the study's columns)
    columns: list[str]
    tables: Callable[[list[dict], dict], str]     # (rows sorted by key, settings) -> table.md
    describe: Callable[[dict], str] = lambda row: row.get("status", "")   # one line about a finished run
    finish: Callable[[list[dict], dict, Path], None] | None = None        # plots, at the end
    keep_runs: bool = True                   # keep each run's folder under OUT/runs/
    summary: Callable[[list[dict]], str] | None = None                    # last line printed
    check: Callable[[dict, list[Run]], None] | None = None   # before anything runs: raise on a bad task/rig


# -- keys and grids --------------------------------------------------------------------------------------
def safe_key(text: str) -> str:
    """`text` as a run key / folder name: anything but letters, digits and `.=_-` becomes `_`."""
    return re.sub(r"[^A-Za-z0-9.=_-]+", "_", text).strip("_") or "_"


def parse_grid(items: list[str]) -> dict[str, list]:
    """``--grid [rig.]PATH=V1,V2,...`` items as {PATH: [values]} (values read as YAML scalars)."""
    grid: dict[str, list] = {}
    for item in items:
        path, sep, values = item.partition("=")
        if not sep or not path.strip() or not values.strip():
            raise StudyError(f"--grid {item!r}: expected [rig.]PATH=V1,V2,...")
        grid[path.strip()] = [yaml.safe_load(v) for v in values.split(",")]
    return grid


def with_grid(runs: list[Run], grid: dict[str, list]) -> list[Run]:
    """Every run at every point of `grid` (the point's values in `params["grid"]`, its text in the key)."""
    if not grid:
        return runs
    out = []
    for values in itertools.product(*grid.values()):
        point = dict(zip(grid, values))
        tag = ",".join(f"{k}={v}" for k, v in point.items())
        out += [Run(safe_key(f"{tag}_{r.key}"), {**r.params, "grid": point}) for r in runs]
    return out


def grid_items(params: dict) -> list[str]:
    """A run's grid point as ``--set`` items, to add to the study's own."""
    return [f"{k}={json.dumps(v)}" for k, v in (params.get("grid") or {}).items()]


# -- the store -------------------------------------------------------------------------------------------
def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value, sort_keys=True)
    if hasattr(value, "item"):                # numpy scalar
        return _cell(value.item())
    return str(value)


def _value(text: str):
    if text == "":
        return None
    if text in ("true", "false"):
        return text == "true"
    if text[0] in "[{":
        try:
            return json.loads(text)
        except ValueError:
            return text
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


class Store:
    """results.csv: one row per finished run, appended and flushed as runs finish.

    Values go through text both ways (`_cell`, `_value`): lists and mappings as JSON, floats
    exactly (repr), so a table made from a fresh row and from a resumed store are the same."""

    def __init__(self, path: Path, columns: list[str]):
        self.path, self.columns = Path(path), list(columns)

    def load(self) -> dict[str, dict]:
        if not self.path.is_file():
            return {}
        text = self.path.read_text()
        lines = text.splitlines(keepends=True)
        if lines and not text.endswith("\n"):     # a row cut short by a kill: not finished
            lines = lines[:-1]
        rows = list(csv.reader(lines))
        if not rows:
            return {}
        if rows[0] != self.columns:
            raise StudyError(f"{self.path} has the columns {rows[0]}, this study writes {self.columns}: "
                             f"it was written by another version of the study; use another --out")
        good = "".join(lines)
        if good != text:
            self.path.write_text(good)
        return {r[0]: {c: _value(v) for c, v in zip(self.columns, r)} for r in rows[1:] if len(r) == len(self.columns)}

    def append(self, row: dict) -> dict:
        """Write one row; returns it as it reads back."""
        new = not self.path.is_file() or self.path.stat().st_size == 0
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        if new:
            w.writerow(self.columns)
        cells = [_cell(row.get(c)) for c in self.columns]
        w.writerow(cells)
        with self.path.open("a") as f:
            f.write(buf.getvalue())
            f.flush()
            os.fsync(f.fileno())
        return {c: _value(v) for c, v in zip(self.columns, cells)}


# -- executing one run (in this process or in a worker) -------------------------------------------------
_CODE: list[str] = []


def code_version() -> str:
    """This process's project version: the clone's commit (`+dirty` with uncommitted changes to
    tracked files), or the package version when it is not a git clone. Asked once per process."""
    if not _CODE:
        import subprocess
        from . import REPO_ROOT
        from uibvs_bt import __version__
        try:
            head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=REPO_ROOT, capture_output=True,
                                  text=True, timeout=10)
            dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO_ROOT,
                                   capture_output=True, text=True, timeout=10)
            ok = head.returncode == 0 and head.stdout.strip()
            _CODE.append(head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "") if ok else __version__)
        except (OSError, subprocess.SubprocessError):
            _CODE.append(__version__)
    return _CODE[0]


def _one_thread() -> None:
    import cv2
    cv2.setNumThreads(1)
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)


def execute_run(execute, settings: dict, run: Run, out: str, keep: bool, driver_node: str | None = None):
    """Run one run; (row, packed run folder or None). The row has the runner's columns filled.

    The run folder is written straight into OUT/runs/KEY when this process sees the study folder
    (this process, or a Ray worker on the driver's node); on another node it is written to a
    temporary folder and sent back packed, so a cluster needs no shared file system."""
    import tempfile
    _one_thread()
    remote = driver_node is not None and _node_id() != driver_node
    tmp = tempfile.mkdtemp(prefix="uibvs_study_") if remote or not keep else None
    run_dir = Path(tmp or Path(out) / "runs") / run.key
    if run_dir.exists():
        shutil.rmtree(run_dir)                # what an interrupted attempt left
    t0, c0 = time.perf_counter(), time.process_time()
    row = {k: v for k, v in run.params.items()}       # what the run was, also when it raised
    try:
        row.update(execute(settings, run.params, run_dir) or {})
        row.update(runner="ok", error="")
    except Exception as exc:                  # the study's own code raised: recorded, not retried
        tb = traceback.format_exception_only(type(exc), exc)[-1].strip()
        row.update(runner="error", error=tb[:300])
    row.update(key=run.key, attempts=1, wall_s=round(time.perf_counter() - t0, 3),
               cpu_s=round(time.process_time() - c0, 3), code=code_version())
    packed = None
    if keep and run_dir.is_dir():
        row["run_dir"] = f"runs/{run.key}"
        if remote:
            buf = io.BytesIO()
            with tarfile.open(fileobj=buf, mode="w:gz") as tar:
                tar.add(run_dir, arcname=run.key)
            packed = buf.getvalue()
    if tmp:
        shutil.rmtree(tmp, ignore_errors=True)
    return row, packed


def _node_id() -> str | None:
    """The Ray node this process runs on (None outside Ray)."""
    ray = sys.modules.get("ray")
    if ray is None or not ray.is_initialized():
        return None
    return ray.get_runtime_context().get_node_id()


def unpack(packed: bytes, out: Path) -> None:
    """A run folder sent back from another node, into OUT/runs/."""
    runs = out / "runs"
    runs.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=io.BytesIO(packed), mode="r:gz") as tar:
        try:
            tar.extractall(runs, filter="data")
        except TypeError:                      # Python without tarfile filters (< 3.10.12 / 3.11.4)
            tar.extractall(runs)


# -- backends -------------------------------------------------------------------------------------------
class InProcess:
    """The runs one after another in this process."""

    name = "in this process, one run at a time"

    def results(self, study: Study, todo: list[Run], out: Path) -> Iterator[tuple[dict, bytes | None]]:
        for run in todo:
            yield execute_run(study.execute, study.settings, run, str(out), study.keep_runs)

    def close(self) -> None:
        pass


class OnRay:
    """Each run a Ray task of one CPU: locally on `workers` CPUs, or on the cluster at `address`."""

    def __init__(self, workers: int | None, address: str | None, retries: int, log=print):
        try:
            import ray
        except ImportError:
            raise StudyError(f"running runs in parallel needs Ray, the optional extra `cluster`: {INSTALL_HINT}; "
                             f"or run them one at a time with --workers 1") from None
        self.ray, self.retries, self.log = ray, retries, log
        self.client = bool(address and address.startswith("ray://"))
        env = {"env_vars": dict(THREAD_ENV)}
        self.started = not ray.is_initialized()
        if self.started:
            if address:
                ray.init(address=address, runtime_env=env, logging_level="WARNING", log_to_driver=False)
            else:
                ray.init(num_cpus=workers, include_dashboard=False, runtime_env=env, logging_level="WARNING",
                         log_to_driver=False)
        cpus = int(ray.cluster_resources().get("CPU", 0))
        self.name = (f"on the Ray cluster at {address} ({cpus} CPUs)" if address
                     else f"on Ray, {cpus} worker(s) on this machine")
        self.task = ray.remote(num_cpus=1, max_retries=0)(execute_run)
        self.pending: dict = {}

    def results(self, study: Study, todo: list[Run], out: Path) -> Iterator[tuple[dict, bytes | None]]:
        ray = self.ray
        # The node that holds the study folder: the driver's — none over Ray Client (`ray://`),
        # whose driver process runs off the cluster: every run folder then comes back packed.
        driver = "" if self.client else ray.get_runtime_context().get_node_id()
        fn, settings = ray.put(study.execute), ray.put(study.settings)

        def submit(run: Run, attempt: int) -> None:
            ref = self.task.remote(fn, settings, run, str(out.resolve()), study.keep_runs, driver)
            self.pending[ref] = (run, attempt)

        for run in todo:
            submit(run, 1)
        while self.pending:
            ready, _ = ray.wait(list(self.pending), num_returns=1)
            ref = ready[0]
            run, attempt = self.pending.pop(ref)
            try:
                row, packed = ray.get(ref)
            except ray.exceptions.RayError as exc:        # the worker died, the node was lost, ...
                why = f"{type(exc).__name__}: {str(exc).strip().splitlines()[0][:200]}"
                if attempt <= self.retries:
                    self.log(f"run {run.key}: attempt {attempt} lost ({why}); retrying "
                             f"({attempt}/{self.retries})")
                    submit(run, attempt + 1)
                    continue
                row, packed = {**run.params, "key": run.key, "runner": "infrastructure", "error": why}, None
            row["attempts"] = attempt
            yield row, packed

    def close(self) -> None:
        for ref in list(self.pending):
            try:
                self.ray.cancel(ref, force=True)
            except Exception:
                pass
        self.pending.clear()
        if self.started:
            self.ray.shutdown()


def default_workers() -> int:
    """This machine's CPUs when Ray is installed, else 1 (in this process)."""
    import importlib.util
    if importlib.util.find_spec("ray") is None:
        return 1
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


# -- progress -------------------------------------------------------------------------------------------
class Progress:
    """Runs done / total, failures and an ETA: a live bar on a terminal, plain lines when piped
    (a run's own line at most every `every_s` seconds, failures always)."""

    def __init__(self, total: int, done: int, live: bool | None = None, every_s: float = 5.0, stream=None):
        self.stream = stream or sys.stderr
        self.total, self.done, self.failed, self.lost = total, done, 0, 0
        self.start_done, self.t0, self.every_s, self.last = done, time.perf_counter(), every_s, -math.inf
        self.live = self.stream.isatty() if live is None else live
        self.bar = None
        if self.live:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress as Bar, TextColumn, TimeRemainingColumn
            self.bar = Bar(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                           TextColumn("{task.fields[failed]}"), TimeRemainingColumn(),
                           console=Console(file=self.stream))
            self.bar.start()
            self.task = self.bar.add_task("runs", total=total, completed=done, failed="")

    def eta_s(self) -> float:
        ran = self.done - self.start_done
        if ran == 0:
            return math.nan
        return (time.perf_counter() - self.t0) / ran * (self.total - self.done)

    def status(self) -> str:
        eta = self.eta_s()
        return (f"[{self.done}/{self.total} runs, {self.failed} failed"
                + (f", {self.lost} lost to infrastructure" if self.lost else "")
                + (f", ETA {_duration(eta)}" if math.isfinite(eta) else "") + "]")

    def update(self, line: str, failed: bool, lost: bool) -> None:
        self.done += 1
        self.failed += failed
        self.lost += lost
        if self.bar is not None:
            if failed or lost:
                self.bar.console.print(line)
            self.bar.update(self.task, completed=self.done,
                            failed=f"{self.failed} failed" + (f", {self.lost} lost" if self.lost else ""))
            return
        now = time.perf_counter()
        if failed or lost or now - self.last >= self.every_s or self.done == self.total:
            print(f"{self.status()} {line}", file=self.stream, flush=True)
            self.last = now

    def message(self, line: str) -> None:
        if self.bar is not None:
            self.bar.console.print(line)
        else:
            print(line, file=self.stream, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.stop()


def _duration(s: float) -> str:
    return f"{s:.0f} s" if s < 120 else f"{s / 60:.0f} min" if s < 7200 else f"{s / 3600:.1f} h"


# -- the runner -----------------------------------------------------------------------------------------
def _check_folder(study: Study, out: Path) -> None:
    doc = {"study": study.name, "settings": study.settings}
    path = out / "study.yaml"
    if path.is_file():
        old = yaml.safe_load(path.read_text()) or {}
        if old.get("study") != study.name or old.get("settings") != json.loads(json.dumps(study.settings)):
            differ = [f"{k}: {old.get('settings', {}).get(k)!r} there, {v!r} now"
                      for k, v in json.loads(json.dumps(study.settings)).items()
                      if (old.get("settings") or {}).get(k) != v]
            raise StudyError(f"{out} holds another study ({old.get('study')}"
                             + (f"; {'; '.join(differ)}" if differ else "") + "): use another --out")
        return
    out.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(json.loads(json.dumps(doc)), sort_keys=False))


def sorted_rows(rows: dict[str, dict]) -> list[dict]:
    return [rows[k] for k in sorted(rows)]


def write_tables(study: Study, rows: dict[str, dict], out: Path) -> str:
    """table.md from the store's finished rows: one section per grid point when there is a grid."""
    done = [r for r in sorted_rows(rows) if r["runner"] in FINAL]
    groups: dict[str, list[dict]] = {}
    for r in done:
        groups.setdefault(json.dumps(r.get("grid") or {}, sort_keys=True), []).append(r)
    if len(groups) <= 1 and not any(r.get("grid") for r in done):
        text = study.tables(done, study.settings)
    else:
        parts = []
        for point, group in sorted(groups.items()):
            title = ", ".join(f"`{k}={v}`" for k, v in json.loads(point).items()) or "no grid values"
            parts.append(f"## {title}\n\n" + study.tables(group, study.settings))
        text = "\n".join(parts)
    lost = [r["key"] for r in sorted_rows(rows) if r["runner"] == "infrastructure"]
    if lost:
        text += (f"\nNot in the tables: {len(lost)} run(s) lost to infrastructure (a worker died or a node was "
                 f"lost every attempt; the same command runs them again): {', '.join(lost)}.\n")
    (out / "table.md").write_text(text)
    return text


def run_study(study: Study, out: Path, workers: int | None = None, address: str | None = None,
              retries: int = 2, replot: bool = False, live: bool | None = None, log=None) -> int:
    """Run what is missing of `study` into `out`; 0 when every run succeeded (status "succeeded"
    or the study's own judgement via `ok` in the row), 1 when some failed, 130 when interrupted."""
    out = Path(out)
    log = log or (lambda line: print(line, file=sys.stderr, flush=True))
    keys = [r.key for r in study.runs]
    if len(set(keys)) != len(keys):
        raise StudyError(f"study {study.name}: two runs share a key")
    if replot:                                    # the folder's own settings, whatever was typed
        doc = yaml.safe_load((out / "study.yaml").read_text()) if (out / "study.yaml").is_file() else None
        if not doc or doc.get("study") != study.name:
            raise StudyError(f"{out} holds no {study.name} study (no study.yaml naming it)")
        study.settings = doc["settings"]
    else:
        if study.check is not None:
            study.check(study.settings, study.runs)   # an invalid task or rig stops here, located
        _check_folder(study, out)
    header = (out / "results.csv").open().readline() if (out / "results.csv").is_file() else ""
    gridded = any("grid" in r.params for r in study.runs) or "grid" in next(csv.reader([header]), [])
    columns = RUNNER_COLUMNS + (["grid"] if gridded else []) + [c for c in study.columns if c not in RUNNER_COLUMNS]
    store = Store(out / "results.csv", columns)
    rows = store.load()
    todo = [] if replot else [r for r in study.runs if rows.get(r.key, {}).get("runner") not in FINAL]
    older = sorted({r["code"] for r in rows.values() if r.get("code") and r["code"] != code_version()})
    if todo and older:
        log(f"{study.name}: note — {out / 'results.csv'} has runs made by other code ({', '.join(older)}; "
            f"this is {code_version()}): the tables mix them")
    if replot:
        log(f"{study.name}: {len(rows)} run(s) in {out / 'results.csv'}; tables and plots made again")
    if workers is None:
        workers = default_workers()
    backend = None
    interrupted = False
    progress = None
    try:
        if todo:
            backend = InProcess() if workers == 1 and not address else OnRay(workers, address, retries, log)
            skipped = len(study.runs) - len(todo)
            log(f"{study.name}: {len(todo)} run(s) to go" + (f", {skipped} already in {out}" if skipped else "")
                + f"; {backend.name}")
            if isinstance(backend, InProcess) and default_workers() == 1:
                log(f"  (to run several at once: {INSTALL_HINT}, then --workers N; --address for a Ray cluster)")
            progress = Progress(len(study.runs), len(study.runs) - len(todo), live=live)
            if isinstance(backend, OnRay):
                backend.log = progress.message        # retries are said between the progress lines
            last_table = time.perf_counter()
            for row, packed in backend.results(study, todo, out):
                if packed:
                    unpack(packed, out)
                row = store.append(row)
                rows[row["key"]] = row
                lost = row["runner"] == "infrastructure"
                failed = not lost and not _succeeded(row)
                what = (f"lost — {row['error']}" if lost else f"error — {row['error']}"
                        if row["runner"] == "error" else study.describe(row))
                took = f" ({row['wall_s']:.1f} s)" if row.get("wall_s") is not None else ""
                text = f"{row['key']}: {what}{took}"
                progress.update(text, failed, lost)
                if time.perf_counter() - last_table > 10:
                    write_tables(study, rows, out)
                    last_table = time.perf_counter()
    except KeyboardInterrupt:
        interrupted = True
    finally:
        if progress:
            progress.close()
        if backend:
            backend.close()
    text = write_tables(study, rows, out)
    mine = [rows[k] for k in keys if k in rows]
    if interrupted:
        log(f"{study.name}: interrupted — {sum(r['runner'] in FINAL for r in mine)}/{len(keys)} runs finished and "
            f"kept in {out / 'results.csv'}; the same command runs the rest")
        return 130
    if study.finish is not None:
        study.finish(sorted_rows({k: r for k, r in rows.items() if r["runner"] in FINAL}), study.settings, out)
    print(text)
    if study.summary is not None:
        print(study.summary(sorted_rows(rows)))
    bad = [r for r in mine if not _succeeded(r)]
    cpu = [r["cpu_s"] for r in mine if r.get("cpu_s") is not None]
    log(f"{study.name}: {len(mine) - len(bad)}/{len(keys)} runs succeeded"
        + (f"; {sum(cpu) / len(cpu):.1f} s CPU a run" if cpu else "") + f"; results in {out}")
    return 1 if bad else 0


def _succeeded(row: dict) -> bool:
    if row["runner"] != "ok":
        return False
    if "ok" in row and row["ok"] is not None:
        return bool(row["ok"])
    return row.get("status") == "succeeded"


# -- the common command-line options -------------------------------------------------------------------
def add_runner_options(ap) -> None:
    """--workers, --address, --retries, --grid and --replot, the same for every study."""
    g = ap.add_argument_group("running the study")
    g.add_argument("--workers", type=int, default=None,
                   help="runs at once: 1 runs them in this process; more starts Ray on this machine "
                        "(default: this machine's CPUs when Ray is installed, else 1)")
    g.add_argument("--address", default=None,
                   help="an existing Ray cluster to run on: `auto` (this node's) or `ray://HOST:PORT`")
    g.add_argument("--retries", type=int, default=2,
                   help="times a run whose worker died is run again before it is stored as an "
                        "infrastructure failure [2]")
    g.add_argument("--grid", action="append", default=[], metavar="[rig.]PATH=V1,V2,...",
                   help="also sweep this task parameter or rig value: every run at each value "
                        "(repeat for a grid; the table gets a section per point)")
    g.add_argument("--replot", action="store_true",
                   help="make table.md and the plots again from OUT/results.csv, without running")


def run_from_args(ap, args, study: Study, out: Path) -> int:
    """Check the runner options, put the study's runs on the `--grid`, run it; a bad option is
    the parser's usage error (exit 2)."""
    from uibvs_bt.rig import parse_overrides
    from uibvs_bt.tree.source import InvalidFile
    if args.workers is not None and args.workers < 1:
        ap.error("--workers must be >= 1")
    if args.retries < 0:
        ap.error("--retries must be >= 0")
    try:
        grid = parse_grid(args.grid)
        parse_overrides([f"{k}={json.dumps(v[0])}" for k, v in grid.items()])
    except StudyError as exc:
        ap.error(str(exc))
    except InvalidFile as exc:
        ap.error(f"--grid: {exc.diagnostics[0].message}")
    study.runs = with_grid(study.runs, grid)
    try:
        return run_study(study, out, args.workers, args.address, args.retries, args.replot)
    except StudyError as exc:
        print(f"{ap.prog}: {exc}", file=sys.stderr)
        return 2


__all__ = ["Run", "Study", "Store", "StudyError", "run_study", "add_runner_options", "run_from_args", "with_grid",
           "parse_grid", "grid_items", "safe_key", "execute_run", "RUNNER_COLUMNS"]
