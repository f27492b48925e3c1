"""Reading a run folder back (complete or not) for reports, plots and experiment scripts."""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .layout import (DETECTIONS_FILE, EVENTS_FILE, GROUND_TRUTH_FILE, KEYFRAMES_DIR, RESULT_FILE,
                     TEXT_COLUMNS, TICKS_FILE, column_name)

__all__ = ["RunData", "load_run", "load_detections", "load_key_frames", "leaf_segments"]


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
        return [column_name(n, u) for n, u in self.coordinates.items()]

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
    text_idx = [i for i, c in enumerate(header) if c in TEXT_COLUMNS]
    num_idx = [i for i, c in enumerate(header) if c not in TEXT_COLUMNS]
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


def _read_jsonl(path: Path) -> list[dict]:
    """One JSON object per line; a line cut short by a killed process is skipped."""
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


def load_detections(run_dir: Path | str) -> list[dict]:
    """detections.jsonl: per tick, camera → detector role → found points (and angle)."""
    return _read_jsonl(Path(run_dir) / DETECTIONS_FILE)


def load_key_frames(run_dir: Path | str) -> list[dict]:
    """keyframes/index.jsonl, in the order they were saved; each entry's `path` is its image."""
    folder = Path(run_dir) / KEYFRAMES_DIR
    entries = _read_jsonl(folder / "index.jsonl")
    for e in entries:
        e["path"] = folder / str(e.get("file", ""))
    return [e for e in entries if e["path"].is_file()]


def _read_mapping(path: Path) -> dict:
    """A YAML mapping, or {} when the file is missing, damaged or not a mapping."""
    try:
        data = _read_yaml(path)
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return {}
    return data if isinstance(data, dict) else {}


def load_run(run_dir: Path | str, ticks: bool = True) -> RunData:
    """Read a run folder, complete or not; missing or damaged files give empty values, not
    errors. `ticks=False` skips ticks.csv and events.jsonl (e.g. to list many runs)."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise FileNotFoundError(f"no run folder at {run_dir}")
    result = _read_mapping(run_dir / RESULT_FILE)
    header, ticks_data, skipped = _read_ticks(run_dir / TICKS_FILE) if ticks else ([], {}, 0)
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
        ticks=ticks_data,
        events=_read_jsonl(run_dir / EVENTS_FILE) if ticks else [],
        meta=_read_mapping(run_dir / "meta.yaml"),
        ground_truth=_read_yaml(run_dir / GROUND_TRUTH_FILE),
        task=_read_yaml(run_dir / "task.yaml"),
        rig=_read_yaml(run_dir / "rig.yaml"),
        coordinates=coordinates,
        columns=header,
        skipped_rows=skipped,
    )


def leaf_segments(leaves: list[str]) -> list[tuple[int, int, str]]:
    """Contiguous runs of the same leaf as (first index, last index, leaf)."""
    segs = []
    start = 0
    for i in range(1, len(leaves) + 1):
        if i == len(leaves) or leaves[i] != leaves[start]:
            segs.append((start, i - 1, leaves[start]))
            start = i
    return segs

