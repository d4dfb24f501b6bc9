"""What a newcomer relies on without reading every file, read from the syntax trees (the
import rules themselves are tests/test_layers.py):

- **A typed public API.** Every public function and method (no leading underscore, not nested in
  a function, in a public class of a public module) annotates its parameters and its return
  value, and no data-class field is typed plain ``object``.
- **Private attributes stay home.** No module reads ``module._name`` of a gasing module it
  imported (the import form of the rule is in tests/test_layers.py).

A violation is reported with its file and line, so the failing assertion says what to fix.
"""

from __future__ import annotations

import ast
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "gasing"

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


def test_no_private_attribute_of_another_module_is_read():
    crossings = []
    for name, (path, tree) in MODULES.items():
        imported_modules = set()
        for _line, target, names in _imports(name, path, tree):
            for n in names:
                if f"{target}.{n}" in MODULES:
                    imported_modules.add(n)
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in imported_modules and node.attr.startswith("_")
                    and not node.attr.startswith("__")):
                crossings.append(f"{_where(path, node.lineno)} reads {node.value.id}.{node.attr}")
    assert not crossings, "private attributes read across modules:\n" + "\n".join(crossings)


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
    for _name, (path, tree) in MODULES.items():
        if any(part.startswith("_") and part != "__init__" for part in path.relative_to(ROOT).parts):
            continue  # private modules (generated tables, the version) are not API
        for fn in _public_functions(tree):
            missing = _missing_annotations(fn)
            if missing:
                untyped.append(f"{_where(path, fn.lineno)} {fn.name}: {', '.join(missing)}")
    assert not untyped, f"{len(untyped)} public functions without annotations:\n" + "\n".join(untyped)


def test_data_class_fields_have_real_types():
    loose = []
    for _name, (path, tree) in MODULES.items():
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

