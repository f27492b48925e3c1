"""The Python, task and rig examples of README.md and docs/*.md run and validate as written (a
README that lies is a bug), and docs/plugins.md's plugin reference is generated from the registry."""
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = ROOT / "docs"
PAGES = [README] + sorted(DOCS.glob("*.md"))


def test_readme_python_examples_run(capsys):
    ran = 0
    for page in PAGES:
        for code in re.findall(r"```python\n(.*?)```", page.read_text(), flags=re.S):
            exec(compile(code, str(page), "exec"), {})
            ran += 1
    assert ran, "README.md and docs/*.md have no python example"
    assert "Outcome.CONVERGED" in capsys.readouterr().out


def _yaml_block_after(page: pathlib.Path, heading: str) -> str:
    text = page.read_text()
    section = text[text.index(heading):]
    return re.search(r"```yaml\n(.*?)```", section, flags=re.S).group(1)


def test_readme_plugin_reference_is_generated_from_the_registry():
    from uibvs_bt.registry import default_registry
    from uibvs_bt.tree.schema import plugins_markdown
    text = (DOCS / "plugins.md").read_text()
    section = re.search(r"<!-- plugins:begin -->\n(.*?)<!-- plugins:end -->", text, flags=re.S).group(1)
    assert section == plugins_markdown(default_registry()), \
        "docs/plugins.md plugin reference is stale: regenerate it with `uibvs plugins --markdown`"


def test_readme_task_and_rig_examples_validate(tmp_path):
    from uibvs_bt.registry import default_registry
    from uibvs_bt.rig import load_rig
    from uibvs_bt.tree.spec import load_task
    reg = default_registry()
    rig_file = tmp_path / "rig.yaml"
    rig_file.write_text(_yaml_block_after(DOCS / "rigs.md", "## Rig file format"))
    rig = load_rig(rig_file, reg)
    task_file = tmp_path / "task.yaml"
    task_file.write_text(_yaml_block_after(DOCS / "tasks.md", "## Task file format"))
    full_rig = load_rig(ROOT / "rigs" / "projective_stage.yaml", reg)
    task = load_task(task_file, reg, full_rig.roles())
    assert task.name == "calibrate_points" and rig.name == "projective_stage"


def test_the_example_detector_plugin_finds_the_blade_in_the_shipped_scene():
    """docs/plugins.md's example plugin works as written: on the rendered dissector scene it finds
    the magenta blade plate in both cameras, straight below the blade_centre detector's point."""
    from uibvs_bt.registry import default_registry
    from uibvs_bt.rig import build_rig, load_rig
    text = (DOCS / "plugins.md").read_text()
    code = next(c for c in re.findall(r"```python\n(.*?)```", text, flags=re.S) if "acme_vision" in c)
    ns: dict = {}
    exec(compile(code, "docs/plugins.md", "exec"), ns)
    example = ns["MagentaPatch"](ns["MagentaPatch"].Params(min_pixels=30), None)
    reg = default_registry()
    rig, _ = build_rig(load_rig(ROOT / "rigs" / "dissector_rendered.yaml", reg), reg, seed=0)
    for name, camera in rig.cameras.items():
        frame = camera.grab()
        found, edge = example.detect(frame), rig.detectors["blade_centre"].detect(frame)
        assert found.found and edge.found, name
        (u, v), (eu, ev) = found.points[0], edge.points[0]
        assert abs(u - eu) < 3 and 0 < v - ev < 30, (name, found.points, edge.points)   # plate below its top edge
