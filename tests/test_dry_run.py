"""`uibvs run --dry-run` (the robot reports its real state and is sent no motion) and the question
before a hardware robot's first motion, on the projective stage and on the emulated Galil
controller of `tests/galil_emulator.py` (a test double, through the real `galil_dmc` plugin)."""
from __future__ import annotations

import io
import json
import pathlib
import re
import signal

import numpy as np
import pytest
import yaml

from galil_emulator import GalilEmulator
from test_galil_dmc import HOME_TASK, emulated_stage_view, registry_with_galil, rig_doc
from uibvs_bt import cli
from uibvs_bt.dryrun import dry_run_robot, moves_real_hardware
from uibvs_bt.interfaces import Spinner, UnitConversions
from uibvs_bt.registry import default_registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task
from uibvs_sim.worlds.projective import stage_world

ROOT = pathlib.Path(__file__).resolve().parents[1]


def events(run_dir) -> list[dict]:
    return [json.loads(line) for line in (run_dir / "events.jsonl").read_text().splitlines()]


# -- a dry run on a simulated rig ------------------------------------------------------------------
def test_a_dry_run_moves_nothing_and_logs_each_command_with_its_target(tmp_path):
    reg = default_registry()
    rig = load_rig(ROOT / "rigs/projective_stage.yaml", reg)
    task = load_task(ROOT / "tasks/calibrate_points.yaml", reg, rig.roles(), rig_params=rig.task_params)
    seen = {}

    def keep_the_world_robot(built):
        seen["robot"] = built.robot
        seen["start"] = np.array(built.robot.coordinates(), float)
    result = run_task(task, rig, reg, out=tmp_path, seed=0, progress=None, max_ticks=60, plots=False,
                      on_rig=keep_the_world_robot, dry_run=True)
    np.testing.assert_array_equal(seen["robot"].coordinates(), seen["start"])     # nothing moved
    dry = [e for e in events(result.run_dir) if e["status"] == "DRY-RUN"]
    assert len(dry) >= 2                                    # the probe's first poses, at least
    x, y, z = seen["start"]
    first = dry[0]["message"]
    assert dry[0]["node"] == "dry-run"
    assert first.startswith("would command x=") and "counts (Δ from now" in first, first
    target = [float(v) for v in re.findall(r"[xyz]=([-+\d.e]+)", first.split("(")[0])]
    delta = [float(v) for v in re.findall(r"[xyz]=([-+\d.e]+)", first.split("(")[1])]
    np.testing.assert_allclose(np.array(target) - delta, [x, y, z], atol=1)        # Δ is from where it is
    assert np.count_nonzero(delta) == 1                     # a probe moves one axis
    saved = yaml.safe_load((result.run_dir / "result.yaml").read_text())
    assert saved["summary"]["dry_run"]["commands"] == len(dry)
    assert result.reason.startswith(f"dry run: no motion sent ({len(dry)} motion commands logged")
    assert saved["reason"] == result.reason
    assert yaml.safe_load((result.run_dir / "meta.yaml").read_text())["dry_run"] is True


def test_uibvs_run_dry_run_says_so_and_its_ticks_show_the_robot_still(tmp_path, capsys):
    code = cli.main(["run", str(ROOT / "tasks/calibrate_points.yaml"), "--dry-run", "--max-ticks", "30",
                     "--seed", "0", "--quiet", "--out", str(tmp_path)])
    out, err = capsys.readouterr()
    assert code == 1                                        # the probe sees nothing move and fails
    assert "reason:   dry run: no motion sent" in out and "dry run:" in err
    (run_dir,) = [p for p in tmp_path.iterdir() if p.is_dir()]
    lines = (run_dir / "ticks.csv").read_text().splitlines()
    header = lines[0].split(",")
    cols = [header.index(c) for c in header if c.startswith(("x", "y", "z")) and "counts" in c][:3]
    rows = {tuple(line.split(",")[i] for i in cols) for line in lines[1:]}
    assert len(rows) == 1, rows                             # the same coordinates every tick


class FakeArm:
    """A robot with both optional capabilities, counting what reaches it."""

    coordinate_names, coordinate_units = ("x", "y"), ("mm", "mm")

    def __init__(self):
        self.sent = []

    def coordinates(self):
        return np.array([1.0, 2.0])

    def command(self, target):
        self.sent.append(("command", list(target)))

    def stop(self):
        self.sent.append(("stop",))

    def is_settled(self):
        return True

    def speed_limits(self):
        return np.array([5.0, 5.0])

    def spin(self, rate_deg_s):
        self.sent.append(("spin", rate_deg_s))

    def spin_angle_deg(self):
        return 12.5

    def spin_refusal(self):
        return ""

    def unit_conversions(self):
        return {"x": ("m", 0.001)}


def test_the_dry_run_robot_keeps_capabilities_sends_only_stop_and_refuses_bad_targets():
    arm, logged = FakeArm(), []
    dry = dry_run_robot(arm, lambda status, message: logged.append((status, message)))
    assert isinstance(dry, Spinner) and isinstance(dry, UnitConversions)
    assert not isinstance(dry_run_robot(stage_world(seed=0).stage), Spinner)
    dry.command([3.0, 2.0])
    dry.spin(20.0)
    dry.stop()
    assert arm.sent == [("stop",)]                          # stopping is always safe: forwarded
    assert logged == [("DRY-RUN", "would command x=3, y=2 mm (Δ from now x=+2, y=+0 mm)"),
                      ("DRY-RUN", "would spin the tool at 20 deg/s")]
    assert dry.counts == {"commands": 1, "spins": 1, "stops": 1}
    assert dry.spin_angle_deg() == 12.5 and dry.unit_conversions() == {"x": ("m", 0.001)}
    with pytest.raises(ValueError):
        dry.command([np.nan, 0.0])


# -- the first motion on hardware (the emulated Galil controller) ------------------------------------
@pytest.fixture(autouse=True)
def _bounded():
    """No test here runs longer than 30 s, whatever a socket does (SIGALRM)."""
    def expired(signum, frame):
        raise TimeoutError("ran longer than 30 s")
    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(30)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.fixture
def galil_rig(tmp_path, monkeypatch):
    """(task file, rig file, emulator): the home step of calibrate_points on a rig whose robot is
    the galil_dmc plugin talking to the emulator; `uibvs` sees the test registry."""
    world = stage_world(seed=0)
    with GalilEmulator(start=np.rint(world.stage.coordinates())) as emu:
        reg = registry_with_galil()
        reg.add("cameras", "emulated_stage_view", emulated_stage_view(world, emu), "tests")
        monkeypatch.setattr(cli, "default_registry", lambda: reg)
        rig_file = tmp_path / "galil_rig.yaml"
        rig_file.write_text(yaml.safe_dump(rig_doc(emu.host, emu.port, "emulated_stage_view", speed_counts_s=20000,
                                                   accel_counts_s2=2048000, reply_timeout_s=0.5,
                                                   stop_timeout_s=1.0)))
        task_file = tmp_path / "galil_home.yaml"
        task_file.write_text(HOME_TASK)
        assert moves_real_hardware(load_rig(rig_file, reg), reg)
        yield task_file, rig_file, emu


def run_on(galil_rig, tmp_path, *options: str) -> int:
    task_file, rig_file, _ = galil_rig
    return cli.main(["run", str(task_file), "--rig", str(rig_file), "--quiet", "--out", str(tmp_path / "runs"),
                     *options])


def motion_sent(emu) -> list[str]:
    return [c for c in emu.log if c[:2] in ("PA", "BG")]


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def answer(monkeypatch, reply: str) -> list[str]:
    """stdin is a terminal, and the person at it answers `reply`; returns the prompts shown."""
    prompts = []
    monkeypatch.setattr("sys.stdin", Terminal())
    monkeypatch.setattr("builtins.input", lambda prompt="": prompts.append(prompt) or reply)
    return prompts


def test_without_a_terminal_and_without_yes_a_hardware_run_is_refused_before_anything_is_sent(
        galil_rig, tmp_path, capsys):
    code = run_on(galil_rig, tmp_path, "--max-ticks", "40")
    err = capsys.readouterr().err
    assert code == 2
    assert "moves real hardware" in err and "stdin is not a terminal" in err and "--yes" in err
    assert motion_sent(galil_rig[2]) == [] and galil_rig[2].log == []      # not even connected
    assert not (tmp_path / "runs").exists()


def test_the_prompt_shows_the_envelope_and_the_first_target_and_no_sends_nothing(
        galil_rig, tmp_path, monkeypatch, capsys):
    prompts = answer(monkeypatch, "n")
    code = run_on(galil_rig, tmp_path, "--max-ticks", "40")
    assert code == 2 and "not confirmed" in capsys.readouterr().err
    (prompt,) = prompts
    assert "moves real hardware" in prompt and "safety envelope" in prompt
    assert "x: workspace [0, 100000] counts, max_step 2000 counts a tick" in prompt
    assert re.search(r"first planned motion, as the envelope passes it on .*leaf 'init_jacobian'", prompt), prompt
    assert prompt.rstrip().endswith("[y/N]")
    emu = galil_rig[2]
    assert motion_sent(emu) == []                           # the dry run sent no PA or BG
    assert "ST ABC" in emu.log                              # its stop was forwarded


def test_yes_at_the_prompt_runs_and_the_first_command_is_the_one_shown(galil_rig, tmp_path, monkeypatch):
    prompts = answer(monkeypatch, "y")
    run_on(galil_rig, tmp_path, "--max-ticks", "40")
    emu = galil_rig[2]
    (prompt,) = prompts
    shown = re.search(r"command x=(\S+), y=(\S+), z=(\S+) counts", prompt).groups()
    first_pa = next(c for c in emu.log if c.startswith("PA "))
    sent = first_pa[3:].split(",")                         # only the axes that change are given
    assert any(sent) and "BG" in " ".join(emu.log)
    for value, shown_value in zip(sent, shown):
        if value:
            assert abs(float(value) - float(shown_value)) <= 0.5, (first_pa, shown)


def test_yes_on_the_command_line_starts_without_asking(galil_rig, tmp_path, monkeypatch):
    monkeypatch.setattr("builtins.input", lambda prompt="": pytest.fail("asked despite --yes"))
    run_on(galil_rig, tmp_path, "--max-ticks", "40", "--yes")
    assert motion_sent(galil_rig[2])                        # it moved


def test_a_dry_run_on_hardware_asks_nothing_and_sends_no_motion(galil_rig, tmp_path, monkeypatch):
    monkeypatch.setattr("builtins.input", lambda prompt="": pytest.fail("a dry run asked"))
    code = run_on(galil_rig, tmp_path, "--max-ticks", "40", "--dry-run")
    assert code == 1
    assert motion_sent(galil_rig[2]) == []
    (run_dir,) = (tmp_path / "runs").iterdir()
    assert any(e["status"] == "DRY-RUN" for e in events(run_dir))
