"""Sphinx extension: the generated pages of gasing's documentation, and a directive that
runs a ``gasing`` command and shows what it printed.

On ``builder-inited`` it writes ``docs/_generated/``:

* ``spec-keys.md`` — the spec format's keys, from the reader's own key tables
  (:func:`gasing.mechanism.schema.key_tables`) and what each holds
  (:data:`gasing.mechanism.schema.VALUES`): nothing is copied by hand;
* ``catalogue/<name>.md`` — one page per bundled mechanism (``gasing.models.BUNDLED``,
  whatever is bundled): variables, parameters, the factors of the reduced condition, the
  sizes of the conditions, the time the derivation took in this build, and a drawing;
* ``notebooks/`` — the committed notebooks and their figures, rendered from their
  committed outputs (not executed again).

``.. gasing-command:: derive four_bar`` runs ``gasing derive four_bar`` in-process when the
page is built and shows the command and its output: a documented command that fails
fails the build.
"""

from __future__ import annotations

import contextlib
import io
import os
import shlex
import shutil
import sys
import time
from pathlib import Path

import sympy as sp
from docutils import nodes
from sphinx.util.docutils import SphinxDirective

DOCS = Path(__file__).resolve().parent.parent
ROOT = DOCS.parent
OUT = DOCS / "_generated"


# -- the spec format reference ------------------------------------------------------------------


def _type(fragment):
    ref = fragment.get("$ref", "")
    if ref.endswith("/value"):
        return "number or expression"
    if ref.endswith("/vector"):
        return "3 numbers or expressions"
    if ref.endswith("/axis"):
        return 'axis: 3 values, `"LEG"` or `{cross = [a, b]}`'
    if "enum" in fragment:
        return " \\| ".join(f'`"{v}"`' for v in fragment["enum"])
    if "const" in fragment:
        return f'`"{fragment["const"]}"`'
    kind = fragment.get("type")
    if kind == "array":
        items = fragment.get("items", {}).get("$ref", "")
        if items:
            return f"array of {items.rsplit('/', 1)[-1].replace('_', ' ')} tables"
        inner = fragment.get("items", {})
        return f"array of {_type(inner)}"
    if kind == "object":
        return "table"
    if isinstance(kind, list):
        return " or ".join(kind)
    return kind or "string"


_TITLES = {
    ("top", None): ("The top level", "The keys of the file itself."),
    ("chain", "R"): ("`[[chain]]` kind R", "A revolute joint of the generating leg."),
    ("chain", "P"): ("`[[chain]]` kind P", "A prismatic joint of the generating leg."),
    ("chain", "translate"): ("`[[chain]]` kind translate", "A fixed translation of the pose chain."),
    ("chain", "rotate"): ("`[[chain]]` kind rotate", "A fixed rotation of the pose chain."),
    ("chain", "translate free"): ("`[[chain]]` kind translate, free", "A translation along an axis by a variable: a coordinate of a free platform pose."),
    ("chain", "rotate free"): ("`[[chain]]` kind rotate, free", "A rotation about an axis by a variable: a coordinate of a free platform pose."),
    ("leg", None): ("`[[legs]]`", "An anchored leg."),
    ("closure", "expression"): ("`[[closures]]`: an expression", "An expression in the variables equal to zero."),
    ("closure", "distance"): ("`[[closures]]`: a distance", "A platform point at a given distance from a base point."),
    ("closure", "plane"): ("`[[closures]]`: a plane", "A platform point in a plane through a base point."),
}


def spec_keys_page():
    from gasing.mechanism import schema

    lines = [
        "# Spec keys",
        "",
        "Generated from the reader's key tables (`gasing/mechanism/spec.py`) and the schema's",
        "description of each key (`gasing/mechanism/schema.py`): this page, the reader and the",
        "shipped JSON Schema `gasing/spec.schema.json` cannot disagree. **Required** keys must be",
        "given; the others take the default shown. Any other key is an error naming it.",
        "",
    ]
    for (table, variant), keys in schema.key_tables().items():
        if table == "joint":
            title = (f"`[[legs.joints]]` kind {variant}", "A joint of an anchored leg (also `[[chain_dummies]]`, role dummy).")
        else:
            title = _TITLES.get((table, variant), (f"{table} {variant}", ""))
        required = schema.required_keys(table, variant)
        lines += [f"## {title[0]}", "", title[1], "", "| key | holds | default | |", "|---|---|---|---|"]
        for key in keys:
            fragment = schema.VALUES[table][key]
            default = fragment.get("default")
            default = f'`"{default}"`' if isinstance(default, str) else ("" if default is None else f"`{default}`")
            need = "**required**" if key in required else default
            desc = fragment.get("description", "").replace("|", "\\|")
            holds = f'`"{variant}"`' if key == "kind" else _type(fragment)
            lines.append(f"| `{key}` | {holds} | {need} | {desc} |")
        lines.append("")
    return "\n".join(lines)


# -- the catalogue -------------------------------------------------------------------------------


def _math(expr, limit=300):
    text = sp.latex(expr)
    if len(text) > limit:
        return f"*{len(sp.Add.make_args(sp.expand(expr)))} terms*"
    return f"${text}$".replace("|", "\\|")


def catalogue_page(name, out_dir):
    import gasing
    from gasing.export import display

    mechanism = gasing.models.bundled(name)
    start = time.perf_counter()
    an = gasing.analyze(mechanism)
    derive_time = time.perf_counter() - start
    if an.condition_element is not None:
        terms = an.terms()
        essential = f"{terms} terms"
    else:  # redundant actuation: no single condition
        terms = "—"
        essential = f"none single: {len(an.conditions)} polynomials vanish together"
    lines = [f"# {name}", "", mechanism.description + ("" if mechanism.description.endswith(".") else "."), ""]
    lines += [
        f"- **variables**: {', '.join(f'`{v.name}` ({v.kind})' for v in mechanism.variables)}",
        "- **parameters**: " + (", ".join(f"`{p.name}` = {sp.sstr(v)}" for p, v in mechanism.parameters.items()) or "none"),
        f"- **legs**: {1 + len(mechanism.legs)}; **loop closures**: {len(an.closures)}",
        f"- **essential condition**: {essential}; **constraint singularity** (Eq. 22): "
        + an.constraint_summary,
        f"- **derived in** {derive_time:.2f} s (symbolic parameters, in this documentation build)",
        "",
    ]
    try:
        png = display.drawing_png(an, size=(5.0, 4.0), dpi=90)
    except Exception as e:  # noqa: BLE001 - a mechanism the drawing does not handle yet: say so on the page
        print(f"gasing_docs: no drawing of {name}: {type(e).__name__}: {e}", file=sys.stderr)
        png = None
        lines += [f"*(No drawing: {type(e).__name__} in `gasing.export.plot`.)*", ""]
    if png is not None:
        (out_dir / f"{name}.png").write_bytes(png)
        lines += [f"```{{image}} {name}.png", f":alt: {name} at an assembled configuration", "```", ""]
    lines += ["## The reduced condition, factored", "", "| kind | factor | multiplicity | meaning |", "|---|---|---|---|"]
    for f in an.factors:
        meaning = f.meaning.replace("|", "\\|")
        lines.append(f"| {f.kind} | {_math(f.expr)} | {f.multiplicity} | {meaning} |")
    lines += ["", "## Derive it yourself", "", "```bash", f"gasing derive {name}",
              f"gasing derive {name} --format latex -o {name}.tex",
              f"gasing derive {name} --format octave -o {name}.m", "```", ""]
    if an.closures:
        lines += ["## Loop closures", ""] + [f"- {label.replace('|', '&#124;')}" for label, _ in an.closures] + [""]
    return "\n".join(lines), derive_time, terms


def catalogue(out_dir):
    import gasing

    out_dir.mkdir(parents=True, exist_ok=True)
    rows, names = [], list(gasing.models.BUNDLED)
    for name in names:
        text, seconds, terms = catalogue_page(name, out_dir)
        (out_dir / f"{name}.md").write_text(text, encoding="utf-8")
        rows.append(f"| [{name}]({name}.md) | {gasing.models.bundled(name).description.replace('|', '&#124;')} | {terms} | {seconds:.2f} s |")
    index = [
        "# Catalogue",
        "",
        "Every mechanism bundled with gasing (`gasing list`), derived when this documentation was",
        "built: the time is this build's.",
        "",
        "| mechanism | | essential terms | derived in |",
        "|---|---|---|---|",
        *rows,
        "",
        "```{toctree}",
        ":hidden:",
        "",
        *names,
        "```",
        "",
    ]
    (out_dir / "index.md").write_text("\n".join(index), encoding="utf-8")


def notebooks(out_dir):
    out_dir.mkdir(parents=True, exist_ok=True)
    names = []
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        shutil.copyfile(nb, out_dir / nb.name)
        names.append(nb.stem)
    index = [
        "# Notebooks",
        "",
        "The paper's two examples, through the public API, rendered from the notebooks' committed",
        "outputs (`notebooks/` in the repository; `python notebooks/build.py` re-executes them).",
        "",
        "```{toctree}",
        ":maxdepth: 1",
        "",
        *names,
        "```",
        "",
    ]
    (out_dir / "index.md").write_text("\n".join(index), encoding="utf-8")


def cli_page():
    """Every command's ``--help``, as argparse prints it (at 100 columns), one section each."""
    import argparse

    from gasing import cli

    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = "100"
    try:
        parser = cli.build_parser()
        lines = ["## gasing", "", "```text", parser.format_help().rstrip(), "```", ""]
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    lines += [f"## gasing {name}", "", "```text", sub.format_help().rstrip(), "```", ""]
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old
    return "\n".join(lines)


def generate(app=None):
    """Write ``_generated/``; with ``GASING_DOCS_REUSE=1`` keep one already there (a
    second builder in the same run)."""
    if os.environ.get("GASING_DOCS_REUSE") == "1" and (OUT / "catalogue" / "index.md").exists():
        return
    if OUT.exists():
        shutil.rmtree(OUT)
    OUT.mkdir(parents=True)
    (OUT / "spec-keys.md").write_text(spec_keys_page(), encoding="utf-8")
    (OUT / "cli-commands.md").write_text(cli_page(), encoding="utf-8")
    catalogue(OUT / "catalogue")
    notebooks(OUT / "notebooks")


# -- running commands ---------------------------------------------------------------------------


class GasingCommand(SphinxDirective):
    """Run ``gasing ARGS`` and show the command and its standard output."""

    required_arguments = 1
    final_argument_whitespace = True
    has_content = False

    def run(self):
        from gasing import cli

        args = shlex.split(self.arguments[0])
        out, err = io.StringIO(), io.StringIO()
        with contextlib.chdir(ROOT):
            status = cli.main(args, stdout=out, stderr=err)
        if status != 0:
            raise self.error(f"gasing {self.arguments[0]} exited {status}: {err.getvalue().strip()}")
        text = f"$ gasing {self.arguments[0]}\n{out.getvalue().rstrip()}"
        block = nodes.literal_block(text, text)
        block["language"] = "console"
        return [block]


def setup(app):
    app.connect("builder-inited", generate)
    app.add_directive("gasing-command", GasingCommand)
    return {"parallel_read_safe": True, "version": "1"}
