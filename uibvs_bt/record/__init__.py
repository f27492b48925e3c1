"""Run records: the folder each behavior-tree run leaves behind (see recorder.py for the layout).

`make_plots` is loaded on first use so importing the recorder does not pay for matplotlib.
"""
from .recorder import (EVENTS_FILE, FINAL_STATUSES, GROUND_TRUTH_FILE, RESULT_FILE, TICKS_FILE,
                       RunData, RunRecorder, load_run, new_run_dir, reproduce_command, summarize)

__all__ = ["new_run_dir", "RunRecorder", "RunData", "load_run", "summarize", "reproduce_command", "make_plots",
           "RESULT_FILE", "TICKS_FILE", "EVENTS_FILE", "GROUND_TRUTH_FILE", "FINAL_STATUSES"]


def __getattr__(name):
    if name == "make_plots":
        from .plots import make_plots
        return make_plots
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
