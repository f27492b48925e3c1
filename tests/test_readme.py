"""The README's Python examples run as written (a README that lies is a bug)."""
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_examples_run(capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "README has no python example"
    for code in blocks:
        exec(compile(code, str(README), "exec"), {})
    assert "Outcome.CONVERGED" in capsys.readouterr().out


def _yaml_block_after(heading: str) -> str:
    text = README.read_text()
    section = text[text.index(heading):]
    return re.search(r"```yaml\n(.*?)```", section, flags=re.S).group(1)


def test_readme_plugin_reference_is_generated_from_the_registry():
    from uibvs_bt.registry import default_registry
    from uibvs_bt.tree.schema import plugins_markdown
    text = README.read_text()
    section = re.search(r"<!-- plugins:begin -->\n(.*?)<!-- plugins:end -->", text, flags=re.S).group(1)
    assert section == plugins_markdown(default_registry()), \
        "README plugin reference is stale: regenerate it with `uibvs plugins --markdown`"


def test_readme_task_and_rig_examples_validate(tmp_path):
    from uibvs_bt.registry import default_registry
    from uibvs_bt.rig import load_rig
    from uibvs_bt.tree.spec import load_task
    reg = default_registry()
    rig_file = tmp_path / "rig.yaml"
    rig_file.write_text(_yaml_block_after("### Rig file"))
    rig = load_rig(rig_file, reg)
    task_file = tmp_path / "task.yaml"
    task_file.write_text(_yaml_block_after("### Task file"))
    full_rig = load_rig(README.parent / "rigs" / "projective_stage.yaml", reg)
    task = load_task(task_file, reg, full_rig.roles())
    assert task.name == "calibrate_points" and rig.name == "projective_stage"
