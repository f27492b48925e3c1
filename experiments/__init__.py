"""Studies on the simulation: EXP-1 (dissector self-calibration, `exp1`), EXP-2 (UR10
screwdriving, `exp2`), render timing (`render_timing`), and the servo driver and recipes the tests
and benchmarks measure the servo core with. Run a study as ``uibvs study NAME ...`` or
``python -m uibvs_experiments.NAME ...``.

Studies may import any layer of the project; nothing in the core, the simulation or the plugins
imports them.
"""

from pathlib import Path as _Path

from uibvs_bt.rig import parse_overrides as _parse_overrides
from uibvs_bt.tree.source import InvalidFile as _InvalidFile

REPO_ROOT = _Path(__file__).resolve().parents[1]


def repo_relative(path) -> str:
    """`path` relative to the repository when it is inside it, so experiment results name their
    task and rig files in a way that stays valid in another clone (else absolute)."""
    try:
        return str(_Path(path).resolve().relative_to(REPO_ROOT))
    except ValueError:
        return str(_Path(path).resolve())


def repo_path(text) -> _Path:
    """A path a study stored with `repo_relative`: inside this clone when relative, so a worker on
    another machine finds the task and rig files in its own copy of the repository."""
    path = _Path(text)
    return path if path.is_absolute() else REPO_ROOT / path


def parsed_overrides(parser, items: list[str]) -> tuple[dict, dict]:
    """A study's --set items as (task parameters, rig overrides); a malformed item is the
    parser's usage error (exit 2), as for every other bad option."""
    try:
        return _parse_overrides(items)
    except _InvalidFile as exc:
        parser.error(exc.diagnostics[0].message)
