"""The run folder's layout: file names and ticks.csv column naming, shared by writer and reader.

Kept apart from both so that the writer (which plots at the end of a run) and the reader (which
the plots use) depend on this module and never on each other.

Layout of a run folder::

    task.yaml rig.yaml meta.yaml   inputs, written once (RunRecorder.write_inputs)
    ticks.csv                      one row per servo tick (buffered)
    events.jsonl                   tree status changes, one JSON object per line (unbuffered)
    result.yaml                    status, stored results, summary (rewritten atomically)
    ground_truth.yaml              simulation only: true positions of the stored points
    detections.jsonl               per tick: what every detector found in every camera (buffered)
    keyframes/*.jpg, index.jsonl   first and last frame of each servo leaf, annotated (frames.py)
    plots/*.png                    made by RunRecorder.finish()
    report.html                    one self-contained page of all of it (html.py)
    frames/*.png                   with --save-frames only (frames.py)
    recording/                     with --record only: every frame grabbed, the robot per tick (recording.py)
"""
from __future__ import annotations

__all__ = ["RESULT_FILE", "TICKS_FILE", "EVENTS_FILE", "GROUND_TRUTH_FILE", "DETECTIONS_FILE",
           "KEYFRAMES_DIR", "HTML_FILE", "RECORDING_DIR", "FINAL_STATUSES", "TEXT_COLUMNS", "column_name"]

RESULT_FILE = "result.yaml"
TICKS_FILE = "ticks.csv"
EVENTS_FILE = "events.jsonl"
GROUND_TRUTH_FILE = "ground_truth.yaml"
DETECTIONS_FILE = "detections.jsonl"
KEYFRAMES_DIR = "keyframes"
HTML_FILE = "report.html"
RECORDING_DIR = "recording"
FINAL_STATUSES = ("succeeded", "failed", "interrupted", "error")

# Columns that are text in ticks.csv; every other column is numeric.
TEXT_COLUMNS = ("leaf", "features", "goal")


def column_name(name: str, unit: str) -> str:
    """Column name with its unit, so a CSV read on its own still says what the numbers mean."""
    return f"{name}_{unit}" if unit else name
