"""What `uibvs run --record` costs on the rendered dissector rig (rigs/dissector_rendered.yaml).

    python benchmarks/record_cost.py [--ticks 300] [--repeats 2] [--seed 0]

Runs tasks/dissector_calibration.yaml for `--ticks` ticks without and with the recording, and
prints the CPU time (thread time, so other processes on the machine do not count) that the tick
loop's thread spends recording per tick — the robot's state read before and after the tick, the
frames handed to the writer thread, the robot.csv row — and that the writer thread spends per
frame (FFV1 encoding, the frames sidecar, the projections line), the recording's size per frame
and the process CPU per tick with and without it. Best of `--repeats` runs each.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uibvs_bt import runner  # noqa: E402
from uibvs_bt.record import recording  # noqa: E402
from uibvs_bt.registry import default_registry  # noqa: E402
from uibvs_bt.rig import load_rig  # noqa: E402
from uibvs_bt.tree.spec import load_task  # noqa: E402


class Timed:
    """Thread CPU time spent in the recorder's calls, by the thread that made them."""

    def __init__(self):
        self.loop = self.writer = 0.0
        tick, state, write = recording.RecordingWriter.tick, recording.robot_state, recording._CameraTrack.write

        def timed(fn, where):
            def call(*args, **kw):
                t = time.thread_time()
                try:
                    return fn(*args, **kw)
                finally:
                    setattr(self, where, getattr(self, where) + time.thread_time() - t)
            return call
        recording.RecordingWriter.tick = timed(tick, "loop")
        runner.robot_state = timed(state, "loop")
        recording._CameraTrack.write = timed(write, "writer")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ticks", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    reg = default_registry()
    rig = load_rig(ROOT / "rigs/dissector_rendered.yaml", reg)
    task = load_task(ROOT / "tasks/dissector_calibration.yaml", reg, rig.roles())
    cpu: dict[bool, list[float]] = {False: [], True: []}
    loop, writer, ticks, frames, size = [], [], 0, 0, 0
    timed = Timed()
    for _ in range(args.repeats):
        for record in (False, True):
            timed.loop = timed.writer = 0.0
            with tempfile.TemporaryDirectory() as out:
                t = time.process_time()
                res = runner.run_task(task, rig, reg, out=out, seed=args.seed, progress=None,
                                      max_ticks=args.ticks, record=record, plots=False)
                cpu[record].append(time.process_time() - t)
                if record:
                    folder = Path(res.run_dir) / "recording"
                    ticks = res.ticks
                    frames = sum(len(c) for c in recording.load_recording(folder).cameras.values())
                    size = sum(p.stat().st_size for p in folder.iterdir())
                    loop.append(timed.loop)
                    writer.append(timed.writer)
    print(f"rigs/dissector_rendered.yaml, seed {args.seed}: {ticks} ticks, {frames} frames recorded "
          f"({size / 1024:.0f} KB, {size / max(frames, 1) / 1024:.1f} KB a frame)")
    print(f"tick loop's thread: {min(loop) / ticks * 1e3:.2f} ms a tick recording")
    print(f"writer thread:      {min(writer) / max(frames, 1) * 1e3:.2f} ms a frame")
    print(f"process CPU:        {min(cpu[False]) / ticks * 1e3:.1f} ms a tick without --record, "
          f"{min(cpu[True]) / ticks * 1e3:.1f} ms with")
    return 0


if __name__ == "__main__":
    sys.exit(main())
