"""Turn a validated `TaskSpec` into a py_trees tree bound to a rig.

Task-file node types map onto py_trees' own composites and decorators. The timeout is ours because
it must run on the rig's clock (simulated time in simulation), not the wall clock; force_failure
is py_trees' SuccessIsFailure with the run records' messages kept as they were.
"""
from __future__ import annotations

import py_trees
from py_trees.common import ParallelPolicy, Status

from ..registry import Registry
from .context import RunContext
from .leaves import LeafError
from .source import Diagnostic, InvalidFile
from .spec import NodeSpec, TaskSpec


class ClockTimeout(py_trees.decorators.Decorator):
    """Timeout on the rig's clock (simulated time in simulation, wall time on hardware)."""

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, seconds: float, ctx: RunContext):
        super().__init__(name=name, child=child)
        self.seconds, self.ctx = seconds, ctx
        self._t0 = 0.0

    def initialise(self) -> None:
        self._t0 = self.ctx.rig.clock.now()

    def update(self) -> Status:
        if self.decorated.status == Status.RUNNING and self.ctx.rig.clock.now() - self._t0 > self.seconds:
            self.feedback_message = f"timed out after {self.seconds} s"
            self.decorated.stop(Status.INVALID)      # halts the child: leaves stop the robot
            return Status.FAILURE
        return self.decorated.status


class ForceFailure(py_trees.decorators.SuccessIsFailure):
    """py_trees' SuccessIsFailure, except that the decorator keeps its own feedback message.

    py_trees copies the child's message into the decorator's; run records (events.jsonl) have
    always shown force_failure with its own (empty) message, so they stay as they were."""

    def update(self) -> Status:
        message = self.feedback_message
        status = super().update()
        self.feedback_message = message
        return status


def build_tree(task: TaskSpec, registry: Registry, ctx: RunContext) -> py_trees.behaviour.Behaviour:
    """Build the behaviours; raises InvalidFile for leaves that do not fit the rig."""
    diags: list[Diagnostic] = []

    def build(node: NodeSpec):
        if node.kind == "leaf":
            cls = registry.get("leaves", node.type).factory
            leaf = cls(node.name, node.params, ctx, spec=node)
            try:
                leaf.check_rig()          # rig mismatches (e.g. axis names) before anything moves
            except LeafError as exc:
                diags.append(Diagnostic(node.mark, str(exc)))
            return leaf
        children = [build(c) for c in node.children]
        p = node.params
        if node.type == "sequence":
            return py_trees.composites.Sequence(node.name, memory=p.memory, children=children)
        if node.type == "selector":
            return py_trees.composites.Selector(node.name, memory=p.memory, children=children)
        if node.type == "parallel":
            policy = ParallelPolicy.SuccessOnAll() if p.policy == "success_on_all" else ParallelPolicy.SuccessOnOne()
            return py_trees.composites.Parallel(node.name, policy=policy, children=children)
        child = children[0]
        if node.type == "retry":
            return py_trees.decorators.Retry(node.name, child, num_failures=p.attempts)
        if node.type == "timeout":
            return ClockTimeout(node.name, child, p.seconds, ctx)
        if node.type == "repeat":
            return py_trees.decorators.Repeat(node.name, child, num_success=p.count)
        if node.type == "invert":
            return py_trees.decorators.Inverter(node.name, child)
        if node.type == "force_success":
            return py_trees.decorators.FailureIsSuccess(node.name, child)
        if node.type == "force_failure":
            return ForceFailure(node.name, child)
        raise AssertionError(f"unhandled node type {node.type}")   # the validator prevents this

    root = build(task.root)
    if diags:
        raise InvalidFile(diags)
    return root


def render_text(node: NodeSpec, indent: int = 0, defaults: bool = False) -> str:
    """The tree as indented text (for `uibvs show`): every node with its parameters — leaves,
    composites and decorators alike — those at their default values only with `defaults`."""
    label = node.type if node.name == node.type else f"{node.type} \"{node.name}\""
    extra = ""
    if node.params is not None:
        fields = node.params.model_dump(exclude_defaults=not defaults, mode="json")
        fields = {k: v for k, v in fields.items() if k not in ("name", "child", "children")}
        extra = "  " + ", ".join(f"{k}={v}" for k, v in fields.items()) if fields else ""
    lines = ["  " * indent + ("- " if indent else "") + label + extra]
    for c in node.children:
        lines.append(render_text(c, indent + 1, defaults))
    return "\n".join(lines)


def _dot_quote(text: str) -> str:
    """Text for inside a dot "..." label: names are free text, a quote or backslash must not end it."""
    return text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")


def render_dot(node: NodeSpec) -> str:
    """The tree in Graphviz dot (for `uibvs show --dot`)."""
    lines = ["digraph task {", '  node [fontname="Helvetica", fontsize=10];']
    counter = [0]
    shapes = {"composite": "box", "decorator": "diamond", "leaf": "ellipse"}

    def visit(n: NodeSpec) -> str:
        counter[0] += 1
        ident = f"n{counter[0]}"
        label = _dot_quote(n.type) if n.name == n.type else f"{_dot_quote(n.type)}\\n{_dot_quote(n.name)}"
        lines.append(f'  {ident} [label="{label}", shape={shapes[n.kind]}];')
        for c in n.children:
            lines.append(f"  {ident} -> {visit(c)};")
        return ident

    visit(node)
    lines.append("}")
    return "\n".join(lines)
