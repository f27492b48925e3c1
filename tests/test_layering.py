"""Enforce the layer rules of DESIGN.md: the core never imports plugins or simulation code,
and the servo math imports nothing beyond numpy/scipy."""
import ast
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
FORBIDDEN_IN_CORE = {"uibvs_sim", "uibvs_plugins", "sim", "plugins"}
SERVO_ALLOWED = {"numpy", "scipy", "__future__", "abc", "collections", "dataclasses", "enum",
                 "typing", "math"}


def imported_roots(path: pathlib.Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            roots.add(node.module.split(".")[0])
    return roots


def test_core_never_imports_plugins_or_sim():
    offenders = {str(p.relative_to(ROOT)): sorted(imported_roots(p) & FORBIDDEN_IN_CORE)
                 for p in (ROOT / "uibvs_bt").rglob("*.py")}
    assert not {k: v for k, v in offenders.items() if v}


def test_servo_is_pure_math():
    offenders = {str(p.relative_to(ROOT)): sorted(imported_roots(p) - SERVO_ALLOWED)
                 for p in (ROOT / "uibvs_bt" / "servo").rglob("*.py")}
    assert not {k: v for k, v in offenders.items() if v}


def test_importing_the_core_loads_no_plugin_or_sim_module():
    code = ("import pkgutil, sys, uibvs_bt\n"
            "for m in pkgutil.walk_packages(uibvs_bt.__path__, 'uibvs_bt.'): __import__(m.name)\n"
            "print(sorted(n for n in sys.modules if n.split('.')[0] in "
            "{'uibvs_sim', 'uibvs_plugins'}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
