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
    ap.add_argument("--local-cluster", type=int, default=0, metavar="NODES",
                    help="run on a Ray cluster of this many 1-CPU nodes on this machine (ray.cluster_utils)")
    ap.add_argument("--lose-node-after", type=int, default=None, metavar="ROWS",
                    help="with --local-cluster: remove the last node once results.csv has this many rows")
    add_runner_options(ap)
    args = ap.parse_args(argv)
    behaviour = dict(item.split("=") for item in args.behaviour)
    study = make(args.calls, range(args.seeds), behaviour)
    if not args.local_cluster:
        return run_from_args(ap, args, study, args.out)
    return _on_local_cluster(ap, args, study)


def _on_local_cluster(ap, args, study) -> int:
    """A cluster of separate Ray nodes (own raylets and node ids) on this machine: the head has
    no CPU, so every run goes to a worker node and comes back packed, as from another machine."""
    import threading
    from ray.cluster_utils import Cluster
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 0})
    nodes = [cluster.add_node(num_cpus=1) for _ in range(args.local_cluster)]
    cluster.wait_for_nodes()
    args.address = cluster.address
    stop = threading.Event()

    def lose_node():
        while not stop.wait(0.1):
            path = args.out / "results.csv"
            if path.is_file() and len(path.read_text().splitlines()) - 1 >= args.lose_node_after:
                print("study_doubles: removing a node", file=sys.stderr, flush=True)
                cluster.remove_node(nodes[-1], allow_graceful=False)
                return
    if args.lose_node_after is not None:
        threading.Thread(target=lose_node, daemon=True).start()
    try:
        return run_from_args(ap, args, study, args.out)
    finally:
        stop.set()
        cluster.shutdown()


if __name__ == "__main__":
    sys.exit(main())
