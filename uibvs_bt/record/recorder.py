"""The run folder: everything one behavior-tree run leaves behind.

Layout of a run folder::

    task.yaml rig.yaml meta.yaml   inputs, written once (write_inputs)
    ticks.csv                      one row per servo tick (buffered)
    events.jsonl                   tree status changes, one JSON object per line (unbuffered)
    result.yaml                    status, stored results, summary (rewritten atomically)
    ground_truth.yaml              simulation only: true positions of the stored points
    plots/*.png                    made by finish()

Every file is readable at any moment of the run, so a run that is interrupted or crashes
half-way still documents what it did and keeps every result stored so far.
"""
from __future__ import annotations

import copy
import csv
import datetime as _dt
import io
import json
import math
import os
import platform
import re
import shlex
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import yaml

__all__ = ["new_run_dir", "RunRecorder", "RunData", "load_run", "summarize",
           "RESULT_FILE", "TICKS_FILE", "EVENTS_FILE", "GROUND_TRUTH_FILE", "FINAL_STATUSES"]

RESULT_FILE = "result.yaml"
TICKS_FILE = "ticks.csv"
EVENTS_FILE = "events.jsonl"
GROUND_TRUTH_FILE = "ground_truth.yaml"
FINAL_STATUSES = ("succeeded", "failed", "interrupted", "error")

# Columns that are text in ticks.csv; every other column is numeric.
_TEXT_COLUMNS = ("leaf", "features", "goal")
# Keys of a stored entry that `extra` may not replace (they carry the result itself).
_RESERVED_STORE_KEYS = ("values", "units", "time_s")


def _column(name: str, unit: str) -> str:
    """Column name with its unit, so a CSV read on its own still says what the numbers mean."""
    return f"{name}_{unit}" if unit else name


def _plain(obj: Any) -> Any:
    """Turn numpy scalars/arrays, tuples, paths ... into plain YAML-safe data.

    Falls back to str() instead of raising: provenance must never crash a run.
    """
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, (int, float)):
        return obj
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, set, frozenset)):
        return [_plain(v) for v in obj]
    if isinstance(obj, Path):
        return str(obj)
    return str(obj)


def _atomic_write_text(path: Path, text: str) -> None:
    """Write via a temp file in the same folder + os.replace: readers never see half a file."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)             # mkstemp makes 0600; records are meant to be shared
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _dump_yaml(data: Any) -> str:
    return yaml.safe_dump(_plain(data), sort_keys=False, allow_unicode=True)


_UNSAFE_NAME = re.compile(r"[^A-Za-z0-9._-]+")


def new_run_dir(base: Path | str, task_name: str, clock=time.time) -> Path:
    """Create and return a fresh ``base/<task>-YYYYmmdd-HHMMSS[-N]`` folder.

    The folder is created here (mkdir without exist_ok) so two runs started in the same second,
    even in parallel processes, can never share one.
    """
    base = Path(base)
    base.mkdir(parents=True, exist_ok=True)
    safe = _UNSAFE_NAME.sub("_", str(task_name)).strip("._") or "run"
    stamp = time.strftime("%Y%m%d-%H%M%S", time.localtime(clock()))
    stem = f"{safe}-{stamp}"
    n = 1
    while True:
        candidate = base / (stem if n == 1 else f"{stem}-{n}")
        try:
            candidate.mkdir()
            return candidate
        except FileExistsError:
            n += 1


def _fmt_vector(values: Sequence[float] | None) -> str:
    if values is None:
        return ""
    return " ".join(repr(float(v)) for v in values)


def _fmt_scalar(value: float | None) -> str:
    return "" if value is None else repr(float(value))


class RunRecorder:
    """Writes one run folder. Cheap per tick; safe to interrupt at any point."""

    def __init__(self, run_dir: Path | str, coordinate_names: Sequence[str],
                 coordinate_units: Sequence[str], flush_every: int = 25):
        run_dir = Path(run_dir)
        names = [str(n) for n in coordinate_names]
        units = [str(u) for u in coordinate_units]
        if len(names) != len(units):
            raise ValueError(f"{len(names)} coordinate names but {len(units)} units")
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate coordinate names: {names}")
        if flush_every < 1:
            raise ValueError("flush_every must be >= 1")
        if run_dir.exists() and (not run_dir.is_dir() or any(run_dir.iterdir())):
            raise FileExistsError(f"run folder {run_dir} already exists and is not empty; "
                                  "refusing to overwrite a previous run's records")
        run_dir.mkdir(parents=True, exist_ok=True)

        self._dir = run_dir
        self._names = names
        self._units = units
        self._m = len(names)
        self._flush_every = int(flush_every)
        self._lock = threading.Lock()
        self._buffer: list[list[str]] = []
        self._n_ticks = 0
        self._n_events = 0
        self._first_time_s: float | None = None
        self._last_time_s: float | None = None
        self._wall_start = time.time()
        self._perf_start = time.perf_counter()
        self._finished = False

        coord_cols = [_column(n, u) for n, u in zip(names, units)]
        self.columns = (["time_s", "tick", "leaf"] + coord_cols
                        + ["target_" + c for c in coord_cols]
                        + ["error_px", "error_deg", "condition", "features", "goal"])
        if len(set(self.columns)) != len(self.columns):
            raise ValueError(f"coordinate names clash with fixed tick columns: {self.columns}")

        self._result: dict[str, Any] = {
            "status": "running",
            "reason": "",
            "stored": {},
            "summary": {},
            "coordinates": dict(zip(names, units)),
        }
        self._write_result()
        # Header goes out now so even a run that dies before its first flush leaves a valid CSV.
        self._ticks_file = open(run_dir / TICKS_FILE, "w", newline="", encoding="utf-8")
        csv.writer(self._ticks_file).writerow(self.columns)
        self._ticks_file.flush()
        self._events_file = open(run_dir / EVENTS_FILE, "w", encoding="utf-8")

    # ------------------------------------------------------------------ properties
    @property
    def run_dir(self) -> Path:
        return self._dir

    @property
    def result(self) -> dict:
        """A copy, so callers cannot change what gets written."""
        with self._lock:
            return copy.deepcopy(self._result)

    @property
    def finished(self) -> bool:
        return self._finished

    # ------------------------------------------------------------------ inputs
    def write_inputs(self, task: dict, rig: dict, meta: dict) -> None:
        """Record what the run was asked to do; meta gets start time and versions filled in."""
        meta = dict(_plain(meta or {}))
        meta.setdefault("start_time", _dt.datetime.fromtimestamp(self._wall_start)
                        .astimezone().isoformat(timespec="seconds"))
        meta.setdefault("command_line", list(sys.argv))
        versions = dict(meta.get("versions") or {})
        versions.setdefault("python", platform.python_version())
        versions.setdefault("numpy", np.__version__)
        versions.setdefault("pyyaml", getattr(yaml, "__version__", "?"))
        try:
            from .. import __version__ as core_version
        except ImportError:  # pragma: no cover - only when vendored without the package
            core_version = "?"
        versions.setdefault("uibvs_bt", core_version)
        meta["versions"] = versions
        for name, data in (("task.yaml", task), ("rig.yaml", rig), ("meta.yaml", meta)):
            _atomic_write_text(self._dir / name, _dump_yaml(data))
        if meta.get("seed") is not None:
            with self._lock:
                self._result["seed"] = meta["seed"]
                self._write_result_locked()

    # ------------------------------------------------------------------ per tick
    def tick(self, time_s: float, tick: int, leaf: str, r: Sequence[float],
             target: Sequence[float] | None, features: Sequence[float] | None,
             goal: Sequence[float] | None, error_px: float | None,
             condition: float | None, error_deg: float | None = None) -> None:
        """Buffer one ticks.csv row; written out every `flush_every` rows.

        `error_px` is the worst per-camera error of point/distance servos, `error_deg` that of
        orientation servos (each None when not applicable), so no column mixes units."""
        if self._finished:
            raise RuntimeError(f"recorder for {self._dir} is finished; tick() after finish()")
        m = self._m
        if len(r) != m:
            raise ValueError(f"r has {len(r)} values, expected {m} ({self._names})")
        if target is None:
            target_cells = [""] * m
        else:
            if len(target) != m:
                raise ValueError(f"target has {len(target)} values, expected {m}")
            target_cells = [repr(float(v)) for v in target]
        t = float(time_s)
        row = [repr(t), str(int(tick)), str(leaf)]
        row += [repr(float(v)) for v in r]
        row += target_cells
        row += [_fmt_scalar(error_px), _fmt_scalar(error_deg), _fmt_scalar(condition),
                _fmt_vector(features), _fmt_vector(goal)]
        self._buffer.append(row)
        self._n_ticks += 1
        if self._first_time_s is None:
            self._first_time_s = t
        self._last_time_s = t
        if len(self._buffer) >= self._flush_every:
            self.flush()

    def flush(self) -> None:
        """Write buffered tick rows in one write call, so an interrupt rarely splits a row."""
        with self._lock:
            if not self._buffer or self._ticks_file.closed:
                return
            out = io.StringIO()
            csv.writer(out).writerows(self._buffer)
            self._ticks_file.write(out.getvalue())
            self._ticks_file.flush()
            self._buffer.clear()

    # ------------------------------------------------------------------ events
    def event(self, time_s: float, node: str, status: str, message: str = "") -> None:
        """One JSON line per tree status change, flushed at once: events are rare and telling."""
        if self._finished:
            raise RuntimeError(f"recorder for {self._dir} is finished; event() after finish()")
        line = json.dumps({"time_s": float(time_s), "node": str(node), "status": str(status),
                           "message": str(message)})
        with self._lock:
            self._events_file.write(line + "\n")
            self._events_file.flush()
            self._n_events += 1

    # ------------------------------------------------------------------ results
    def store(self, label: str, values: dict[str, float], units: dict[str, str],
              extra: dict | None = None, *, time_s: float | None = None) -> str:
        """Record a result and rewrite result.yaml right away; returns the label used.

        A repeated label becomes ``label#2``, ``label#3`` ... so no result is ever replaced.
        `time_s` defaults to the time of the latest tick.
        """
        if self._finished:
            raise RuntimeError(f"recorder for {self._dir} is finished; store() after finish()")
        extra = dict(_plain(extra or {}))
        clash = [k for k in _RESERVED_STORE_KEYS if k in extra]
        if clash:
            raise ValueError(f"extra may not set {clash}: they hold the stored result")
        entry: dict[str, Any] = {
            "values": {str(k): float(v) for k, v in values.items()},
            "units": {str(k): str(v) for k, v in units.items()},
            "time_s": float(time_s) if time_s is not None else self._last_time_s,
        }
        entry.update(extra)
        with self._lock:
            stored = self._result["stored"]
            used = str(label)
            n = 2
            while used in stored:
                used = f"{label}#{n}"
                n += 1
            stored[used] = entry
            self._write_result_locked()
        return used

    def set_ground_truth(self, truth: dict) -> None:
        """Simulation only: true positions to compare stored results against."""
        _atomic_write_text(self._dir / GROUND_TRUTH_FILE, _dump_yaml(truth))

    # ------------------------------------------------------------------ end of run
    def finish(self, status: str, reason: str = "", summary: dict | None = None,
               plots: bool = True) -> None:
        """Flush, write the final result.yaml, then plot. Only the first call has an effect."""
        if status not in FINAL_STATUSES:
            raise ValueError(f"status must be one of {FINAL_STATUSES}, got {status!r}")
        with self._lock:
            if self._finished:
                return
            self._finished = True
        self.flush()
        with self._lock:
            for f in (self._ticks_file, self._events_file):
                if not f.closed:
                    f.close()
            final = {
                "ticks": self._n_ticks,
                "events": self._n_events,
                "stored": len(self._result["stored"]),
                "duration_s": round(time.perf_counter() - self._perf_start, 6),
                "first_time_s": self._first_time_s,
                "last_time_s": self._last_time_s,
            }
            final.update(_plain(summary or {}))
            self._result["status"] = status
            self._result["reason"] = str(reason)
            self._result["summary"] = final
            # Records are safe on disk before plotting starts.
            self._write_result_locked()
        if not plots:
            return
        try:
            from .plots import make_plots
            made = make_plots(self._dir)
            plot_info: dict[str, Any] = {"plots": [str(p.relative_to(self._dir)) for p in made]}
        except Exception as exc:  # plots are a convenience; never lose the run over them
            plot_info = {"plot_error": f"{type(exc).__name__}: {exc}"}
        with self._lock:
            self._result["summary"].update(plot_info)
            self._write_result_locked()

    def close(self) -> None:
        """Flush; a run closed without finish() is recorded as interrupted."""
        if self._finished:
            return
        self.flush()
        self.finish("interrupted", "closed before the run finished", plots=False)

    def __enter__(self) -> "RunRecorder":
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        if exc_type is None:
            self.close()
        else:
            status = "interrupted" if issubclass(exc_type, KeyboardInterrupt) else "error"
            self.finish(status, reason=repr(exc))
        return False

    # ------------------------------------------------------------------ internals
    def _write_result(self) -> None:
        with self._lock:
            self._write_result_locked()

    def _write_result_locked(self) -> None:
        _atomic_write_text(self._dir / RESULT_FILE, _dump_yaml(self._result))


# ====================================================================== reading back
@dataclass
class RunData:
    """A run folder read back. `ticks` maps column -> np.ndarray (numeric) or list[str] (text)."""

    run_dir: Path
    result: dict
    ticks: dict[str, Any]
    events: list[dict]
    meta: dict
    ground_truth: dict | None
    task: dict | None = None
    rig: dict | None = None
    coordinates: dict[str, str] = field(default_factory=dict)  # name -> unit, in order
    columns: list[str] = field(default_factory=list)           # ticks.csv header
    skipped_rows: int = 0                                       # damaged rows left out

    @property
    def coordinate_columns(self) -> list[str]:
        return [_column(n, u) for n, u in self.coordinates.items()]

    @property
    def n_ticks(self) -> int:
        return len(self.ticks.get("time_s", ()))


def _read_yaml(path: Path) -> Any:
    if not path.exists():
        return None
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def _read_ticks(path: Path) -> tuple[list[str], dict[str, Any], int]:
    """Parse ticks.csv, dropping rows that do not parse (e.g. a line cut by a killed process)."""
    if not path.exists():
        return [], {}, 0
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [], {}, 0
    header, body = rows[0], rows[1:]
    text_idx = [i for i, c in enumerate(header) if c in _TEXT_COLUMNS]
    num_idx = [i for i, c in enumerate(header) if c not in _TEXT_COLUMNS]
    numeric: list[list[float]] = []
    text: list[list[str]] = []
    skipped = 0
    for row in body:
        if len(row) != len(header):
            skipped += 1
            continue
        try:
            numeric.append([float(row[i]) if row[i] != "" else math.nan for i in num_idx])
        except ValueError:
            skipped += 1
            continue
        text.append([row[i] for i in text_idx])
    ticks: dict[str, Any] = {}
    num = np.array(numeric, dtype=float).reshape(len(numeric), len(num_idx))
    for j, i in enumerate(num_idx):
        ticks[header[i]] = num[:, j]
    if "tick" in ticks and np.all(np.isfinite(ticks["tick"])):
        ticks["tick"] = ticks["tick"].astype(np.int64)
    for j, i in enumerate(text_idx):
        ticks[header[i]] = [t[j] for t in text]
    return header, ticks, skipped


def _read_events(path: Path) -> list[dict]:
    if not path.exists():
        return []
    events = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                events.append(json.loads(line))
            except json.JSONDecodeError:  # a line cut short by a killed process
                continue
    return events


def load_run(run_dir: Path | str) -> RunData:
    """Read a run folder, complete or not; missing files give empty values, not errors."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise FileNotFoundError(f"no run folder at {run_dir}")
    result = _read_yaml(run_dir / RESULT_FILE) or {}
    header, ticks, skipped = _read_ticks(run_dir / TICKS_FILE)
    coords = result.get("coordinates")
    if isinstance(coords, dict) and coords:
        coordinates = {str(k): str(v or "") for k, v in coords.items()}
    elif len(header) >= 7:
        # No record of names/units: fall back to the header layout (3 + m + m + 4 columns).
        m = (len(header) - 7) // 2
        coordinates = {c: "" for c in header[3:3 + m]}
    else:
        coordinates = {}
    return RunData(
        run_dir=run_dir,
        result=result,
        ticks=ticks,
        events=_read_events(run_dir / EVENTS_FILE),
        meta=_read_yaml(run_dir / "meta.yaml") or {},
        ground_truth=_read_yaml(run_dir / GROUND_TRUTH_FILE),
        task=_read_yaml(run_dir / "task.yaml"),
        rig=_read_yaml(run_dir / "rig.yaml"),
        coordinates=coordinates,
        columns=header,
        skipped_rows=skipped,
    )


def _truth_for(label: str, points: dict) -> tuple[str, dict] | None:
    """Truth for a stored label; ``home#2`` falls back to the truth of ``home``."""
    if label in points:
        return label, points[label]
    base = label.split("#", 1)[0]
    if base in points:
        return base, points[base]
    return None


def _g(x: Any) -> str:
    return "—" if x is None else f"{x:.6g}" if isinstance(x, (int, float)) else str(x)


def reproduce_command(meta: dict) -> str | None:
    """The `uibvs …` command line of a run with its seed made explicit, or None when the run did
    not come from the command line (a study, a test)."""
    argv, seed = list(meta.get("command_line") or []), meta.get("seed")
    if not argv or argv[0] != "uibvs" or seed is None:
        return None
    kept, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg == "--seed":
            skip = True
        elif not arg.startswith("--seed="):
            kept.append(arg)
    return shlex.join(kept + ["--seed", str(seed)])


def summarize(run_dir: Path | str) -> str:
    """Human-readable report of a run folder (what `uibvs report RUN_DIR` prints)."""
    run = load_run(run_dir)
    res = run.result
    summ = res.get("summary") or {}
    lines = [f"run:      {run.run_dir}",
             f"status:   {res.get('status', 'unknown')}"]
    if res.get("reason"):
        lines.append(f"reason:   {res['reason']}")
    times = run.ticks.get("time_s")
    span = ""
    if times is not None and len(times):
        span = f" (run clock {times[0]:.6g} .. {times[-1]:.6g} s)"
    lines.append(f"duration: {_g(summ.get('duration_s'))} s wall{span}")
    lines.append(f"ticks:    {run.n_ticks}" + (f" ({run.skipped_rows} damaged rows skipped)"
                                               if run.skipped_rows else ""))
    lines.append(f"events:   {len(run.events)}")
    seed = run.meta.get("seed", res.get("seed"))
    if seed is not None:
        drawn = " (drawn: no --seed was given)" if run.meta.get("seed_source") == "drawn" else ""
        lines.append(f"seed:     {seed}{drawn}")
        again = reproduce_command(run.meta)
        if again:
            lines.append(f"again:    {again}")
    if summ.get("plot_error"):
        lines.append(f"plots:    FAILED: {summ['plot_error']}")

    stored = res.get("stored") or {}
    points = ((run.ground_truth or {}).get("points") or {}) if isinstance(run.ground_truth, dict) else {}
    if not stored:
        lines.append("stored:   (nothing)")
    else:
        lines.append("stored:")
    for label, entry in stored.items():
        values = entry.get("values") or {}
        units = entry.get("units") or {}
        vals = ", ".join(f"{k}={_g(v)} {units.get(k, '')}".rstrip() for k, v in values.items())
        when = f"  at t={_g(entry.get('time_s'))} s" if entry.get("time_s") is not None else ""
        lines.append(f"  {label}: {vals}{when}")
        found = _truth_for(label, points)
        if found is None:
            continue
        truth_label, truth = found
        t_vals = (truth or {}).get("values") or {}
        t_units = (truth or {}).get("units") or {}
        diffs, notes = [], []
        for k, v in values.items():
            if k not in t_vals:
                continue
            u, tu = units.get(k, ""), t_units.get(k, "")
            if u and tu and u != tu:
                notes.append(f"{k}: units differ ({u} vs {tu}), not compared")
                continue
            diffs.append((k, float(v) - float(t_vals[k]), u or tu))
        if diffs:
            norm = math.sqrt(sum(d * d for _, d, _ in diffs))
            dtxt = ", ".join(f"d{k}={d:+.6g} {u}".rstrip() for k, d, u in diffs)
            lines.append(f"    stored - truth[{truth_label}]: {dtxt}; |d|={norm:.6g}")
        for n in notes:
            lines.append(f"    {n}")
    return "\n".join(lines)
