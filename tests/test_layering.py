"""The package's layering, from the source: imports (function-level ones too) form no circle, and the plugin core
imports none of the wings built on it (profiling, running, evaluation, cli)."""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = {"saf3r_adapters": ROOT / "saf3r_adapters", "saf3r_kernels": ROOT / "saf3r_kernels",
            "saf3r_vggt": ROOT / "adapters" / "vggt", "saf3r_pi3": ROOT / "adapters" / "pi3",
            "saf3r_da3": ROOT / "adapters" / "da3", "saf3r_mapanything": ROOT / "adapters" / "mapanything"}


def module_name(package: str, folder: Path, path: Path) -> str:
    parts = [package, *path.relative_to(folder).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def project_imports() -> dict[str, set[str]]:
    """Module → the project modules it imports anywhere (module level or inside functions; not under
    TYPE_CHECKING, which never runs)."""
    modules = {module_name(p, f, path): path for p, f in PACKAGES.items() for path in f.rglob("*.py")}
    graph = {}
    for name, path in modules.items():
        is_package = path.name == "__init__.py"
        found = set()
        tree = ast.parse(path.read_text())
        skipped = {id(n) for node in ast.walk(tree) if isinstance(node, ast.If)
                   and "TYPE_CHECKING" in ast.unparse(node.test) for n in ast.walk(node)}
        for node in [tree]:
            for sub in (n for n in ast.walk(node) if id(n) not in skipped):
                if isinstance(sub, ast.Import):
                    targets = [a.name for a in sub.names]
                elif isinstance(sub, ast.ImportFrom):
                    base = sub.module or ""
                    if sub.level:
                        anchor = name.split(".") if is_package else name.split(".")[:-1]
                        anchor = anchor[:len(anchor) - (sub.level - 1)]
                        base = ".".join(anchor + ([base] if base else []))
                    targets = [f"{base}.{a.name}" for a in sub.names] + [base]
                else:
                    continue
                for target in targets:
                    while target and target not in modules:
                        target = target.rpartition(".")[0]
                    if target and target != name:
                        found.add(target)
        graph[name] = found
    return graph


def test_no_import_circles():
    graph = project_imports()
    # Importing a submodule imports its parent packages first: those edges are implied, not circles.
    state, stack, circles = {}, [], []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph[node]):
            if node.startswith(nxt + "."):
                continue
            if state.get(nxt) == "open":
                circles.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node)
    assert not circles, "import circles: " + "; ".join(" -> ".join(c) for c in circles)


@pytest.mark.parametrize("wing", ["profiling", "running", "evaluation", "cli"])
def test_the_core_imports_no_wing_built_on_it(wing):
    graph = project_imports()
    core = {m: deps for m, deps in graph.items() if m.startswith("saf3r_adapters.core")}
    offending = {m: sorted(d for d in deps if d.startswith(f"saf3r_adapters.{wing}")) for m, deps in core.items()}
    assert not any(offending.values()), {m: d for m, d in offending.items() if d}


def test_profiling_reads_no_evaluation_module():
    """Calibration scenes share the scene-layout rules with evaluation through the kit, not through its readers."""
    graph = project_imports()
    offending = {m: sorted(d for d in deps if d.startswith("saf3r_adapters.evaluation"))
                 for m, deps in graph.items() if m.startswith("saf3r_adapters.profiling")}
    assert not any(offending.values()), {m: d for m, d in offending.items() if d}
