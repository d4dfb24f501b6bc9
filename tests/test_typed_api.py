"""The shape of the codebase, read from its syntax trees (no import of gasing).

Three rules a newcomer relies on without reading every file:

- **Layers.** A module imports only from its own layer or the layers below it, at module level
  and inside functions alike (``LAYERS``: the basic helpers, then the algebra, the mechanism
  descriptions, the derivation, the paper's equations and the regional answers, the exporters,
  the :class:`~gasing.analysis.Analysis` façade, the command line).
- **Private names stay home.** No module imports a ``_name`` from another module or reads
  ``module._name`` of an imported gasing module.
- **A typed public API.** Every public function and method (no leading underscore, not nested in
  a function, in a public class) annotates its parameters and its return value, and no data-class
  field is typed plain ``object``.

A violation is reported with its file and line, so the failing assertion says what to move.
"""

from __future__ import annotations

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent / "gasing"

#: the layers, lowest first; a module belongs to the longest prefix listed
LAYERS: list[tuple[str, ...]] = [
    ("gasing._version", "gasing.errors", "gasing.tolerances", "gasing.text", "gasing.listing"),
    ("gasing.algebra",),
    ("gasing.mechanism", "gasing.models", "gasing.values"),
    ("gasing.singularity",),
    ("gasing.paper", "gasing.regions"),
    ("gasing.export",),
    ("gasing.analysis",),
    ("gasing.cli", "gasing.__main__", "gasing"),
]


def _rank(module: str) -> int:
    best, rank = -1, None
    for r, names in enumerate(LAYERS):
        for name in names:
            if (module == name or module.startswith(name + ".")) and len(name) > best:
                best, rank = len(name), r
    assert rank is not None, f"{module} is in no layer: add it to LAYERS"
    return rank


def _modules() -> dict[str, tuple[pathlib.Path, ast.Module]]:
    out = {}
    for path in sorted(ROOT.rglob("*.py")):
        parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = (path, ast.parse(path.read_text(encoding="utf-8")))
    return out


MODULES = _modules()


def _imports(name: str, path: pathlib.Path, tree: ast.Module):
    """(line, imported module, imported names) for every gasing import, relative ones resolved."""
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target == "gasing" or target.startswith("gasing."):
                names = [a.name for a in node.names]
                if node.module is None:  # from . import x: x may be a module
                    for n in names:
                        yield node.lineno, f"{target}.{n}" if f"{target}.{n}" in MODULES else target, [n]
                else:
                    yield node.lineno, target, names
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("gasing"):
                    yield node.lineno, a.name, []


def _where(path: pathlib.Path, line: int) -> str:
    return f"{path.relative_to(ROOT.parent)}:{line}"


def test_every_import_goes_down_the_layers():
    upward = []
    for name, (path, tree) in MODULES.items():
        mine = _rank(name)
        for line, target, _ in _imports(name, path, tree):
            if _rank(target) > mine:
                upward.append(f"{_where(path, line)} {name} imports {target}")
    assert not upward, "imports from a higher layer:\n" + "\n".join(upward)


def test_no_private_name_crosses_a_module():
    crossings = []
    for name, (path, tree) in MODULES.items():
        aliases = {}
        for line, target, names in _imports(name, path, tree):
            if target == name:
                continue
            for n in names:
                if n.startswith("_") and not n.startswith("__") and f"{target}.{n}" not in MODULES:
                    crossings.append(f"{_where(path, line)} imports {target}.{n}")
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                for a in node.names:
                    aliases[a.asname or a.name] = a.name
            elif isinstance(node, ast.Import):
                for a in node.names:
                    if a.name.startswith("gasing"):
                        aliases[a.asname or a.name.split(".")[0]] = a.name
        imported_modules = set()
        for line, target, names in _imports(name, path, tree):
            for n in names:
                if f"{target}.{n}" in MODULES:
                    imported_modules.add(n)
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in imported_modules and node.attr.startswith("_")
                    and not node.attr.startswith("__")):
                crossings.append(f"{_where(path, node.lineno)} reads {node.value.id}.{node.attr}")
    assert not crossings, "private names used across modules:\n" + "\n".join(crossings)


def _public_functions(tree: ast.Module):
    """Public module functions and public methods of public classes (not nested in functions)."""
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
            yield node
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)) and (
                        not item.name.startswith("_") or item.name == "__init__"):
                    yield item


def _missing_annotations(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> list[str]:
    args = fn.args
    params = args.posonlyargs + args.args + args.kwonlyargs
    missing = [a.arg for a in params if a.annotation is None and a.arg not in ("self", "cls")]
    missing += [f"*{a.arg}" for a in (args.vararg, args.kwarg) if a is not None and a.annotation is None]
    if fn.returns is None and fn.name != "__init__":
        missing.append("return")
    return missing


def test_the_public_api_is_annotated():
    untyped = []
    for name, (path, tree) in MODULES.items():
        if any(part.startswith("_") and part != "__init__" for part in path.relative_to(ROOT).parts):
            continue  # private modules (generated tables, the version) are not API
        for fn in _public_functions(tree):
            missing = _missing_annotations(fn)
            if missing:
                untyped.append(f"{_where(path, fn.lineno)} {fn.name}: {', '.join(missing)}")
    assert not untyped, f"{len(untyped)} public functions without annotations:\n" + "\n".join(untyped)


def test_data_class_fields_have_real_types():
    loose = []
    for name, (path, tree) in MODULES.items():
        for node in ast.walk(tree):
            if not isinstance(node, ast.ClassDef):
                continue
            decorators = {ast.unparse(d).split("(")[0] for d in node.decorator_list}
            if not decorators & {"dataclass", "dataclasses.dataclass"}:
                continue
            for item in node.body:
                if isinstance(item, ast.AnnAssign) and ast.unparse(item.annotation) in ("object", "'object'"):
                    loose.append(f"{_where(path, item.lineno)} {node.name}.{ast.unparse(item.target)}")
    assert not loose, "data-class fields typed object:\n" + "\n".join(loose)


@pytest.mark.parametrize("bad, rank", [("gasing.export.latex", 5), ("gasing.singularity.derive", 3)])
def test_the_layer_table_places_modules_by_their_longest_prefix(bad, rank):
    # the rule's own sanity: a module is placed by its package, and unknown modules are refused
    assert _rank(bad) == rank
    with pytest.raises(AssertionError):
        _rank("elsewhere.module")
