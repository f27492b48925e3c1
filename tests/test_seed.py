"""Every run records the seed it used: an unseeded run draws one, writes it to meta.yaml and
result.yaml and prints the command that reproduces it; that command stores the same points."""
from pathlib import Path

import pytest
import yaml

from uibvs_bt.cli import main
from uibvs_bt.record import reproduce_command

ROOT = Path(__file__).resolve().parents[1]
TASK = ROOT / "tasks" / "calibrate_points.yaml"


def run_cli(capsys, *args) -> tuple[int, Path, str]:
    code = main(["run", str(TASK), "--quiet", *args])
    out = capsys.readouterr().out
    run_dir = Path(next(line for line in out.splitlines() if line.startswith("run folder: "))[12:])
    return code, run_dir, out


def read(run_dir: Path, name: str) -> dict:
    return yaml.safe_load((run_dir / name).read_text())


def test_an_unseeded_run_draws_records_and_prints_its_seed_and_the_seed_reproduces_it(capsys, tmp_path):
    code, first, out = run_cli(capsys, "--out", str(tmp_path / "a"))
    assert code == 0
    meta = read(first, "meta.yaml")
    seed = meta["seed"]
    assert isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0
    assert meta["seed_source"] == "drawn"
    assert read(first, "result.yaml")["seed"] == seed
    assert f"seed:     {seed} (drawn: no --seed was given)" in out
    assert f"--seed {seed}" in next(line for line in out.splitlines() if line.startswith("again:    uibvs run"))

    code, again, _ = run_cli(capsys, "--out", str(tmp_path / "b"), "--seed", str(seed))
    assert code == 0 and read(again, "meta.yaml")["seed_source"] == "given"
    # the same code on the same machine with the same seed: bit-identical by construction
    assert read(again, "result.yaml")["stored"] == read(first, "result.yaml")["stored"]


def test_the_seed_changes_the_run_so_recording_it_matters(capsys, tmp_path):
    _, a, _ = run_cli(capsys, "--out", str(tmp_path), "--seed", "1")
    _, b, _ = run_cli(capsys, "--out", str(tmp_path), "--seed", "2")
    home = [read(d, "result.yaml")["stored"]["home"]["values"] for d in (a, b)]
    assert home[0] != home[1]       # another seed draws another start, so another end point


def test_reproduce_command_replaces_a_given_seed_and_keeps_the_rest():
    meta = {"seed": 7, "command_line": ["uibvs", "run", "my task.yaml", "--seed", "3", "--set", "speed=100",
                                        "--seed=4"]}
    assert reproduce_command(meta) == "uibvs run 'my task.yaml' --set speed=100 --seed 7"
    assert reproduce_command({"seed": 7, "command_line": ["pytest"]}) is None


@pytest.mark.parametrize("bad", ["-5", "x", "1.5"])
def test_a_bad_seed_is_refused_up_front(capsys, bad):
    with pytest.raises(SystemExit) as exc:
        main(["run", str(TASK), "--seed", bad])
    assert exc.value.code == 2
    assert "--seed: expected a whole number >= 0" in capsys.readouterr().err


@pytest.mark.real_seed_draw
def test_drawn_seeds_are_fresh_each_run_and_short_enough_to_type():
    from uibvs_bt import runner
    seeds = [runner.draw_seed() for _ in range(20)]
    assert all(0 <= s < runner.SEED_RANGE for s in seeds)
    assert len(set(seeds)) > 1      # all 20 alike would have probability 1e-114


def test_in_the_suite_an_unseeded_run_draws_the_fixed_test_seed(capsys, tmp_path):
    from conftest import DRAWN_IN_TESTS
    _, run_dir, _ = run_cli(capsys, "--out", str(tmp_path))
    assert read(run_dir, "meta.yaml")["seed"] == DRAWN_IN_TESTS     # tests/conftest.py: no flaky tests
