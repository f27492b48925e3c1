"""Writing the run folder: everything one behavior-tree run leaves behind (layout: layout.py).

Every file is readable at any moment of the run, so a run that is interrupted or crashes
half-way still documents what it did and keeps every result stored so far.
"""
from __future__ import annotations

import copy
import csv
import datetime as _dt
import io
import json
import os
import platform
import re
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import yaml

from .layout import (DETECTIONS_FILE, EVENTS_FILE, FINAL_STATUSES, GROUND_TRUTH_FILE, RESULT_FILE,
                     TICKS_FILE, column_name)

__all__ = ["new_run_dir", "RunRecorder",
           "RESULT_FILE", "TICKS_FILE", "EVENTS_FILE", "GROUND_TRUTH_FILE", "FINAL_STATUSES"]

# Keys of a stored entry that `extra` may not replace (they carry the result itself).
_RESERVED_STORE_KEYS = ("values", "units", "time_s")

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
        self._det_buffer: list[str] = []
        self._n_ticks = 0
        self._n_events = 0
        self._first_time_s: float | None = None
        self._last_time_s: float | None = None
        self._wall_start = time.time()
        self._perf_start = time.perf_counter()
        self._finished = False

        coord_cols = [column_name(n, u) for n, u in zip(names, units)]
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
        self._detections_file = open(run_dir / DETECTIONS_FILE, "w", encoding="utf-8")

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
        with self._lock:            # result.yaml alone says how to repeat the run, or what it replays
            for key in ("seed", "replay_of"):
                if meta.get(key) is not None:
                    self._result[key] = meta[key]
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

    def detections(self, time_s: float, tick: int, found: dict[str, dict[str, dict]]) -> None:
        """Buffer one detections.jsonl line: camera → detector role → {"points": [[u, v], …],
        "angle": rad} for what was found this tick, {"missed": reason} for what was not. Written
        with the ticks."""
        if self._finished:
            raise RuntimeError(f"recorder for {self._dir} is finished; detections() after finish()")
        if not found:
            return
        self._det_buffer.append(json.dumps({"time_s": float(time_s), "tick": int(tick),
                                            "cameras": _plain(found)}))
        if len(self._det_buffer) >= self._flush_every:
            self.flush()

    def flush(self) -> None:
        """Write buffered tick rows in one write call, so an interrupt rarely splits a row."""
        with self._lock:
            if self._buffer and not self._ticks_file.closed:
                out = io.StringIO()
                csv.writer(out).writerows(self._buffer)
                self._ticks_file.write(out.getvalue())
                self._ticks_file.flush()
                self._buffer.clear()
            if self._det_buffer and not self._detections_file.closed:
                self._detections_file.write("\n".join(self._det_buffer) + "\n")
                self._detections_file.flush()
                self._det_buffer.clear()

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

    def servo_outcome(self, entry: dict) -> None:
        """A servo leaf's outcome (leaf, status, error, tolerance, unit, passed, start_s, end_s),
        appended to result.yaml's `servos` list right away."""
        if self._finished:
            raise RuntimeError(f"recorder for {self._dir} is finished; servo_outcome() after finish()")
        with self._lock:
            self._result.setdefault("servos", []).append(_plain(entry))
            self._write_result_locked()

    def set_ground_truth(self, truth: dict) -> None:
        """Simulation only: true positions to compare stored results against."""
        _atomic_write_text(self._dir / GROUND_TRUTH_FILE, _dump_yaml(truth))

    # ------------------------------------------------------------------ end of run
    def finish(self, status: str, reason: str = "", summary: dict | None = None,
               plots: bool = True) -> None:
        """Flush, write the final result.yaml, then the plots and report.html (`plots=False`: neither).
        Only the first call has an effect."""
        if status not in FINAL_STATUSES:
            raise ValueError(f"status must be one of {FINAL_STATUSES}, got {status!r}")
        with self._lock:
            if self._finished:
                return
            self._finished = True
        self.flush()
        with self._lock:
            for f in (self._ticks_file, self._events_file, self._detections_file):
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
        try:
            from .html import write_html
            write_html(self._dir)
        except Exception as exc:  # likewise the HTML page
            with self._lock:
                self._result["summary"]["html_error"] = f"{type(exc).__name__}: {exc}"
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
