"""Enforce the layer rules of DESIGN.md: the core never imports plugins, simulation, learned or
experiment code; the simulation, the plugins and the learned detectors use only the core's
`interfaces` and `servo`; only the experiments import every layer; the servo math imports nothing
beyond numpy/scipy; and no project modules import each other in a cycle."""
import ast
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
FORBIDDEN_IN_CORE = {"uibvs_sim", "uibvs_plugins", "uibvs_learned", "uibvs_experiments", "sim", "plugins",
                     "learned", "experiments"}
# import name -> folder of every project package
PACKAGES = {"uibvs_bt": "uibvs_bt", "uibvs_sim": "sim", "uibvs_plugins": "plugins", "uibvs_learned": "learned",
            "uibvs_experiments": "experiments"}
# what sim/plugins/learned may use of the core (capture: the grabber thread live camera plugins use)
CORE_FOR_EXTENSIONS = {"uibvs_bt.interfaces", "uibvs_bt.servo", "uibvs_bt.capture"}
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
            "{'uibvs_sim', 'uibvs_plugins', 'uibvs_learned', 'uibvs_experiments'}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


# -- the module graph (every import, lazy ones inside functions included) ------------------------------
def project_modules() -> dict[str, pathlib.Path]:
    """Import name -> file of every module of the project packages."""
    out = {}
    for name, folder in PACKAGES.items():
        for path in (ROOT / folder).rglob("*.py"):
            parts = list(path.relative_to(ROOT / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join([name, *parts])] = path
    return out


def imported_modules(module: str, path: pathlib.Path, known: set[str]) -> set[str]:
    """Project modules `module` imports (relative imports resolved; `from P import m` is module P.m
    when that is a module, else P)."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                base = ".".join(base + ([node.module] if node.module else []))
            else:
                base = node.module
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
        else:
            continue
        for target in targets:
            while target and target not in known:     # a name inside a module -> that module
                target = target.rpartition(".")[0]
            if target and target != module:
                found.add(target)
    return found


def module_graph() -> dict[str, set[str]]:
    mods = project_modules()
    return {m: imported_modules(m, p, set(mods)) for m, p in mods.items()}


def test_the_module_graph_sees_relative_and_lazy_imports():
    g = module_graph()
    assert "uibvs_sim.models.camera" in g["uibvs_sim.worlds.projective"]          # from ..models.camera import
    assert "uibvs_sim.worlds.dissector" in g["uibvs_sim.plugins"]                 # inside a method
    assert "uibvs_bt.interfaces" in g["uibvs_sim.plugins"]


def test_sim_plugins_and_learned_use_only_the_core_interfaces_and_servo():
    offenders = {}
    for m, deps in module_graph().items():
        if m.split(".")[0] not in {"uibvs_sim", "uibvs_plugins", "uibvs_learned"}:
            continue
        bad = sorted(d for d in deps if d.split(".")[0] == "uibvs_bt"
                     and not any(d == ok or d.startswith(ok + ".") for ok in CORE_FOR_EXTENSIONS))
        if bad:
            offenders[m] = bad
    assert not offenders


def test_only_experiments_import_experiments():
    offenders = {m: sorted(d for d in deps if d.split(".")[0] == "uibvs_experiments")
                 for m, deps in module_graph().items() if m.split(".")[0] != "uibvs_experiments"}
    assert not {k: v for k, v in offenders.items() if v}


def test_no_import_cycles():
    """Tarjan's strongly connected components of the module graph: each must be a single module."""
    g = module_graph()
    index, low, on_stack, stack, cycles = {}, {}, set(), [], []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in g[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in sorted(g):
        if v not in index:
            visit(v)
    assert cycles == []


def test_no_module_imports_another_ones_private_names():
    """What another module needs is public in its owner (no `from m import _name`)."""
    offenders = []
    for folder in ("uibvs_bt", "sim", "plugins", "learned", "experiments"):
        for path in (ROOT / folder).rglob("*.py"):
            for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
                if isinstance(node, ast.ImportFrom):
                    offenders += [f"{path.relative_to(ROOT)}: {a.name}" for a in node.names
                                  if a.name.startswith("_") and not a.name.startswith("__")]
    assert not offenders
