"""A tiny study for the study runner's tests: each run writes a marker per call (so a test can
count what ran), and can die, raise or be interrupted on demand. Importable by Ray workers when
tests/ is on their PYTHONPATH."""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

from uibvs_experiments.study import Run, Study, add_runner_options, run_from_args

COLUMNS = ["seed", "status", "reason", "value"]


def execute(settings: dict, params: dict, run_dir: Path) -> dict:
    calls = Path(settings["calls"])
    n = len(list(calls.glob(f"{params['seed']}-*")))
    (calls / f"{params['seed']}-{n}").touch()
    behaviour = json.loads((calls / "behaviour.json").read_text()).get(str(params["seed"]), "")
    if behaviour == "die" or (behaviour == "die_once" and n == 0):
        os._exit(3)                                 # the worker process dies
    if behaviour == "interrupt":
        raise KeyboardInterrupt
    if behaviour == "slow":
        time.sleep(2.0)
    if behaviour == "raise":
        raise ValueError("a bug in the study")
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "result.yaml").write_text(f"seed: {params['seed']}\n")
    scale = float((params.get("grid") or {}).get("scale", 1.0))
    ok = behaviour != "fail"
    return {"status": "succeeded" if ok else "failed", "reason": "" if ok else "goal not seen by side",
            "value": params["seed"] * 0.1 * scale}


def tables(rows: list[dict], settings: dict) -> str:
    lines = ["| seed | status | value |", "|---|---|---|"]
    lines += [f"| {r['seed']} | {r['status'] or r['runner']} | {r['value'] if r['value'] is not None else '–'} |"
              for r in rows]
    return "\n".join(lines) + "\n"


def make(calls: Path, seeds, behaviour: dict | None = None, name: str = "double") -> Study:
    """The study of `seeds`; `behaviour` (seed → die, die_once, interrupt, slow, raise, fail) is how the
    runs misbehave this time: kept beside the call markers, not in the settings (a resume with
    other behaviour is the same study)."""
    calls.mkdir(parents=True, exist_ok=True)
    (calls / "behaviour.json").write_text(json.dumps({str(k): v for k, v in (behaviour or {}).items()}))
    settings = {"calls": str(calls)}
    return Study(name, settings, [Run(f"seed{s:03d}", {"seed": s}) for s in seeds], execute, COLUMNS, tables)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="study_doubles")
    ap.add_argument("--calls", type=Path, required=True)
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--behaviour", nargs="*", default=[], metavar="SEED=WHAT")
    ap.add_argument("--out", type=Path, required=True)
    add_runner_options(ap)
    args = ap.parse_args(argv)
    behaviour = dict(item.split("=") for item in args.behaviour)
    return run_from_args(ap, args, make(args.calls, range(args.seeds), behaviour), args.out)


if __name__ == "__main__":
    sys.exit(main())
