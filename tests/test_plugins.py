"""Third-party plugins register through entry points (a throw-away distribution on sys.path) and
trees use them; broken and duplicate plugins are reported by name."""
import textwrap
from pathlib import Path

import pytest

from uibvs_bt import cli
from uibvs_bt.registry import PluginError, Registry
from uibvs_bt.rig import load_rig
from uibvs_bt.runner import run_task
from uibvs_bt.tree.spec import load_task

ROOT = Path(__file__).resolve().parents[1]

PLUGIN_CODE = '''
"""A third-party plugin package, as a user would write it."""
import numpy as np
from py_trees.common import Status
from pydantic import BaseModel, ConfigDict, Field

from uibvs_bt.interfaces import Detection
from uibvs_bt.tree.leaves import Leaf
from uibvs_bt.tree.ports import LeafParams


class ShiftedPoint:
    """Projected world point shifted by a fixed pixel offset (a stand-in for a real detector)."""

    class Params(BaseModel):
        model_config = ConfigDict(extra="forbid")
        point: str = Field(description="world point name")
        shift_px: float = Field(0.0, description="offset added to u")

    def __init__(self, params, context):
        self.params = params

    def detect(self, frame):
        p = frame.projections.get(self.params.point)
        if p is None or not np.all(np.isfinite(p)):
            return Detection.not_found(f"{self.params.point} not visible")
        return Detection(True, np.array([[p[0] + self.params.shift_px, p[1]]]))


class HoldStill(Leaf):
    """Do nothing for a number of ticks (counts how often it was ticked)."""

    class Params(LeafParams):
        ticks: int = Field(3, ge=1, description="ticks to wait")

    def initialise(self):
        self.count = 0

    def update(self):
        self.count += 1
        return Status.SUCCESS if self.count >= self.params.ticks else Status.RUNNING
'''


def make_distribution(site: Path, name: str, code: str, entry_points: str) -> None:
    pkg = site / name
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text(code)
    info = site / f"{name}-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(textwrap.dedent(entry_points))


@pytest.fixture
def third_party(tmp_path, monkeypatch):
    site = tmp_path / "site"
    make_distribution(site, "acme_vision", PLUGIN_CODE, """
        [uibvs_bt.detectors]
        shifted_point = acme_vision:ShiftedPoint
        [uibvs_bt.leaves]
        hold_still = acme_vision:HoldStill
    """)
    monkeypatch.syspath_prepend(str(site))
    return site


def test_third_party_plugins_are_discovered_and_used_by_a_tree(third_party, tmp_path):
    reg = Registry.discover()
    assert "shifted_point" in reg.names("detectors") and "hold_still" in reg.names("leaves")
    assert "acme_vision" in reg.get("detectors", "shifted_point").source
    rig = tmp_path / "rig.yaml"
    rig.write_text((ROOT / "rigs" / "projective_stage.yaml").read_text().replace(
        "cone_vertex: {plugin: projected_point, params: {points: [cone_vertex]}}",
        "cone_vertex: {plugin: shifted_point, params: {point: cone_vertex, shift_px: 0.0}}"))
    task = tmp_path / "task.yaml"
    task.write_text(textwrap.dedent("""
        task: third_party
        tree:
          sequence:
            children:
              - hold_still: {ticks: 4}
              - detect: {detector: cone_vertex, output: "{goal}"}
              - point_servo: {tool: forceps_tip, goal: "{goal}"}
              - store_joints: {label: home}
    """))
    rig_spec = load_rig(rig, reg)
    assert rig_spec.detectors["cone_vertex"].plugin == "shifted_point"
    result = run_task(load_task(task, reg, rig_spec.roles()), rig_spec, reg, out=tmp_path / "runs",
                      progress=None, seed=0)
    assert result.status == "succeeded", result.reason
    assert "home" in result.stored


def test_plugin_that_fails_to_import_is_reported_and_others_load(tmp_path, monkeypatch, capsys):
    site = tmp_path / "site"
    make_distribution(site, "broken_cam", "raise ImportError('libcamera.so not found')\n", """
        [uibvs_bt.cameras]
        broken = broken_cam:Camera
    """)
    monkeypatch.syspath_prepend(str(site))
    reg = Registry.discover()
    assert "projective" in reg.names("cameras") and "point_servo" in reg.names("leaves")
    problems = "\n".join(reg.problems())
    assert "'broken'" in problems and "broken_cam" in problems and "libcamera.so not found" in problems
    with pytest.raises(PluginError, match="failed to load.*libcamera"):
        reg.get("cameras", "broken")


def test_duplicate_plugin_names_are_an_error_naming_both(tmp_path, monkeypatch):
    site = tmp_path / "site"
    for dist in ("vendor_a", "vendor_b"):
        make_distribution(site, dist, PLUGIN_CODE, """
            [uibvs_bt.detectors]
            tip = {dist}:ShiftedPoint
        """.replace("{dist}", dist))
    monkeypatch.syspath_prepend(str(site))
    reg = Registry.discover()
    with pytest.raises(PluginError, match="registered twice.*vendor_a.*vendor_b|registered twice.*vendor_b.*vendor_a"):
        reg.get("detectors", "tip")
    assert any("tip" in p and "vendor_a" in p and "vendor_b" in p for p in reg.problems())


def test_unknown_plugin_suggests_the_closest(tmp_path):
    reg = Registry.discover()
    with pytest.raises(PluginError, match="did you mean 'projected_point'"):
        reg.get("detectors", "projected_pont")


def test_cli_plugins_lists_everything_with_parameters(capsys):
    assert cli.main(["plugins", "--json"]) == 0
    import json
    data = json.loads(capsys.readouterr().out)
    names = {k: [p["name"] for p in v] for k, v in data.items() if k != "problems"}
    for leaf in ("detect", "init_jacobian", "point_servo", "orientation_servo", "shadow_servo",
                 "store_joints", "move_to", "move_relative", "turn_screw", "wait"):
        assert leaf in names["leaves"]
    assert "projective_stage" in names["robots"] and "projected_point" in names["detectors"]
    servo = next(p for p in data["leaves"] if p["name"] == "point_servo")
    assert servo["description"] and any(r["name"] == "tolerance_px" for r in servo["parameters"])


def test_studies_are_registered_and_run_by_name_with_their_arguments(capsys, monkeypatch):
    reg = Registry.discover()
    assert {"exp1", "exp2", "render_timing"} <= set(reg.names("studies"))
    assert cli.main(["study", "--list"]) == 0
    listing = capsys.readouterr().out
    assert all(name in listing for name in ("exp1", "exp2", "render_timing"))
    assert cli.main(["study", "exp9"]) == 2
    assert "unknown study plugin 'exp9'" in capsys.readouterr().err
    calls = []
    fake = Registry()
    fake.add("studies", "echo", lambda argv: calls.append(argv) or 0)
    monkeypatch.setattr(cli, "default_registry", lambda: fake)
    assert cli.main(["study", "echo", "--runs", "2", "--set", "rig.robot.params.seed=3", "x"]) == 0
    assert calls == [["--runs", "2", "--set", "rig.robot.params.seed=3", "x"]]


def test_set_overrides_split_into_task_and_rig_values():
    from uibvs_bt.rig import parse_overrides
    from uibvs_bt.tree.source import InvalidFile
    assert parse_overrides(["speed=2", "rig.robot.params.image_size=[640, 480]", "name="]) == (
        {"speed": 2, "name": ""}, {"robot.params.image_size": [640, 480]})
    with pytest.raises(InvalidFile, match="expected KEY=VALUE"):
        parse_overrides(["speed"])
