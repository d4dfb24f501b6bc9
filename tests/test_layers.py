"""The layering: a module imports only from its own layer or lower ones — at module level and
inside functions alike — no module imports another's private names, and no modules import each
other in a circle (inside a package too; function-level and TYPE_CHECKING imports included).

The layers, lowest first (README, "Developing gasing"): the leaves (errors, tolerances,
_version, text), algebra, mechanism (with values and models, which read mechanisms),
singularity, paper and regions, export, the Analysis façade, the command line.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import gasing

ROOT = Path(gasing.__file__).parent

#: Top-level module or package of gasing -> its layer.
LAYER = {
    "gasing": 0, "errors": 0, "tolerances": 0, "_version": 0, "text": 0, "listing": 0,
    "algebra": 1,
    "mechanism": 2, "values": 2, "models": 2, "importers": 2,
    "singularity": 3,
    "paper": 4, "regions": 4,
    "export": 5,
    "analysis": 6, "batch": 6,
    "cli": 7, "__main__": 7,
}

#: Upward edges tolerated for now (none: add one only with the change that removes it).
PENDING: set[tuple[str, str]] = set()


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@functools.cache
def _tree(path: Path) -> ast.Module:
    """A file's syntax tree (parsed once for all the tests here)."""
    return ast.parse(path.read_text(encoding="utf-8"))


def _imports(path: Path):
    """``(target module, imported names, line)`` for every gasing import in a file, at any depth."""
    module = _module_name(path)
    package = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
    for node in ast.walk(_tree(path)):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] == "gasing":
                yield target, [a.name for a in node.names], node.lineno
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "gasing":
                    yield a.name, [], node.lineno


def _top(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "gasing"


def _is_module(dotted: str) -> bool:
    path = ROOT.parent.joinpath(*dotted.split("."))
    return path.with_suffix(".py").exists() or (path / "__init__.py").exists()


def _files():
    return sorted(ROOT.rglob("*.py"))


def test_every_module_has_a_layer():
    assert {_top(_module_name(p)) for p in _files()} <= set(LAYER)


def test_no_upward_import():
    upward = []
    for path in _files():
        module = _module_name(path)
        for target, names, line in _imports(path):
            targets = [target] if not names or not _is_module(f"{target}.{names[0]}") else [f"{target}.{n}" for n in names]
            for t in targets:
                if LAYER[_top(t)] > LAYER[_top(module)] and (module, t) not in PENDING:
                    upward.append(f"{module}:{line} imports {t}")
    assert not upward, upward


def test_no_private_name_across_modules():
    private = []
    for path in _files():
        module = _module_name(path)
        for target, names, line in _imports(path):
            for n in names:
                if n.startswith("_") and not n.startswith("__"):
                    same_package = target.rsplit(".", 1)[0] == module.rsplit(".", 1)[0] or target == module.rsplit(".", 1)[0]
                    if _is_module(f"{target}.{n}") and same_package:
                        continue  # a package's private module, from inside the package
                    private.append(f"{module}:{line} imports {n} from {target}")
    assert not private, private


def _module_graph() -> dict[str, set[str]]:
    """Module -> the gasing modules it imports, at any depth (``from pkg import mod`` is an edge
    to the module, ``from pkg import name`` one to the package)."""
    graph: dict[str, set[str]] = {}
    for path in _files():
        module = _module_name(path)
        edges = graph.setdefault(module, set())
        for target, names, _ in _imports(path):
            modules = [f"{target}.{n}" for n in names if _is_module(f"{target}.{n}")]
            if len(modules) < len(names) or not names:
                modules.append(target)
            edges.update(m for m in modules if m != module)
    return graph


def _circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan, iteratively)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.get(root, ()))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            for child in children:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = []
                    while True:
                        m = stack.pop()
                        on_stack.discard(m)
                        component.append(m)
                        if m == node:
                            break
                    if len(component) > 1:
                        out.append(sorted(component))
    return out


def test_the_circle_finder_finds_circles():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set(), "e": {"e", "d"}}
    assert _circles(graph) == [["a", "b", "c"]]
    assert _circles({"x": {"y"}, "y": {"x"}}) == [["x", "y"]]


def test_no_import_circle():
    """No modules of gasing import each other in a circle, however deep the import is written."""
    circles = _circles(_module_graph())
    assert not circles, circles
