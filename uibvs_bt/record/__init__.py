"""Run records: the folder each behavior-tree run leaves behind (layout in layout.py).

writer.py writes it, reader.py reads it back, report.py and plots.py turn it into text and
figures, html.py into one self-contained page, frames.py draws detections on camera frames;
recording.py writes and reads `recording/` (--record: the frames and robot states a replay uses).
`make_plots` and `write_html` are loaded on first use so importing the recorder does not pay for
matplotlib.
"""
from .layout import EVENTS_FILE, FINAL_STATUSES, GROUND_TRUTH_FILE, RESULT_FILE, TICKS_FILE
from .reader import RunData, load_run
from .report import reproduce_command, runs_table, summarize
from .writer import RunRecorder, new_run_dir

__all__ = ["new_run_dir", "RunRecorder", "RunData", "load_run", "summarize", "reproduce_command", "runs_table", "make_plots", "write_html",
           "RESULT_FILE", "TICKS_FILE", "EVENTS_FILE", "GROUND_TRUTH_FILE", "FINAL_STATUSES"]


def __getattr__(name):
    if name == "make_plots":
        from .plots import make_plots
        return make_plots
    if name == "write_html":
        from .html import write_html
        return write_html
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
