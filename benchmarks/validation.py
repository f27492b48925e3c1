"""How long `uibvs validate` takes on a large task: a sequence of N leaves, read and validated
(YAML parse with located nodes, parameters, blackboard data flow), best of --repeat runs.

    python benchmarks/validation.py [--leaves 10000] [--repeat 3]

Prints one line per size: leaves, file size, seconds (best), µs per leaf, and the whole
`uibvs validate FILE` command in a fresh process (best; it adds Python's start, the imports and
plugin discovery, ~1 s). The target is a 10 000-leaf task in under 2 s; validation should grow
linearly with the number of leaves.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from uibvs_bt.registry import default_registry
from uibvs_bt.tree.spec import load_task


def big_task(leaves: int) -> str:
    """A task of `leaves` leaves that write and read blackboard keys (so data flow is checked)."""
    lines = ["task: big", "tree:", "  sequence:", "    children:"]
    for i in range(leaves):
        if i % 2 == 0:
            lines.append(f"      - image_goal: {{output: \"{{g{i}}}\", points: {{eye: [[{i % 900}, 10]]}}, name: goal{i}}}")
        else:
            lines.append(f"      - wait: {{seconds: 0.01, name: w{i}}}")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--leaves", type=int, nargs="+", default=[1000, 10000], help="task sizes (leaves)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per size; the best is reported")
    args = ap.parse_args(argv)
    reg = default_registry()
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.leaves:
            path = Path(tmp) / f"big{n}.yaml"
            path.write_text(big_task(n))
            best = float("inf")
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                load_task(path, reg)
                best = min(best, time.perf_counter() - t0)
            whole = float("inf")
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                subprocess.run([sys.executable, "-m", "uibvs_bt.cli", "validate", str(path)], check=True,
                               capture_output=True)
                whole = min(whole, time.perf_counter() - t0)
            print(f"{n} leaves, {path.stat().st_size / 1e6:.2f} MB: {best:.2f} s ({1e6 * best / n:.0f} µs a leaf); "
                  f"the whole command {whole:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
