"""Sphinx extension: the generated pages of gasing's documentation, and a directive that
runs a ``gasing`` command and shows what it printed.

On ``builder-inited`` it writes ``docs/_generated/`` (not committed: it is in ``.gitignore``,
and every build writes it afresh; ``GASING_DOCS_REUSE=1`` keeps one already there):

* ``spec-keys.md`` — the spec format's keys, from the reader's own key tables
  (:func:`gasing.mechanism.schema.key_tables`) and what each holds
  (:data:`gasing.mechanism.schema.VALUES`): nothing is copied by hand;
* ``catalogue/<name>.md`` — one page per bundled mechanism (``gasing.models.BUNDLED``,
  whatever is bundled): variables, parameters, the factors of the reduced condition, the
  sizes of the conditions, the time the derivation took in this build, and a drawing;
* ``notebooks/`` — the committed notebooks and their figures, rendered from their
  committed outputs (not executed again);
* ``cli-commands.md`` (included by cli.md), ``citation.md``, and ``planar_3rpr_path.csv``
  (the waypoints of the CLI page's ``path`` example).

``.. gasing-command:: derive four_bar`` runs ``gasing derive four_bar`` in-process when the
page is built and shows the command and its output: a documented command that fails
fails the build.
"""

from __future__ import annotations

import contextlib
import html
import io
import os
import shlex
import shutil
import sys
import time
from pathlib import Path

import sympy as sp
from docutils import nodes
from sphinx.transforms.post_transforms import SphinxPostTransform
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


# -- the citation page -------------------------------------------------------------------------


def _bibtex_names(people):
    return " and ".join(
        f"{p['family-names']}, {p['given-names']}" if "family-names" in p else "{" + p["name"] + "}" for p in people)


def citation_page():
    """How to cite gasing and the paper, from ``CITATION.cff`` (nothing copied by hand)."""
    import yaml

    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    paper = cff["preferred-citation"]
    software = [
        "@software{gasing,",
        f"  title   = {{{{{cff['title']}}}}},",
        f"  author  = {{{_bibtex_names(cff['authors'])}}},",
        f"  version = {{{cff['version']}}},",
        f"  license = {{{cff['license']}}},",
        "}",
    ]
    article = [
        "@inproceedings{tanev2008,",
        f"  author    = {{{_bibtex_names(paper['authors'])}}},",
        f"  title     = {{{{{paper['title']}}}}},",
        f"  booktitle = {{{{{paper['collection-title']}}}}},",
        f"  editor    = {{{_bibtex_names(paper['editors'])}}},",
        f"  publisher = {{{paper['publisher']['name']}}},",
        f"  year      = {{{paper['year']}}},",
        f"  pages     = {{{paper['start']}--{paper['end']}}},",
        "}",
    ]
    who = ", ".join(f"{p.get('given-names', '')} {p.get('family-names', '')}".strip() for p in paper["authors"])
    return "\n".join([
        "# Citing gasing",
        "",
        cff["message"],
        "",
        "## The method",
        "",
        f"{who}, *{paper['title']}*, in {', '.join(_plain(e) for e in paper['editors'])} (eds.), "
        f"*{paper['collection-title']}*, {paper['publisher']['name']}, {paper['year']}, "
        f"pp. {paper['start']}–{paper['end']}.",
        "",
        "```bibtex", *article, "```",
        "",
        "## The software",
        "",
        f"{cff['title']}, version {cff['version']} ({cff['license']} licence).",
        "",
        "```bibtex", *software, "```",
        "",
        "Generated from the repository's `CITATION.cff`, which GitHub and reference managers read too.",
        "",
    ])


def _plain(person):
    return f"{person.get('given-names', '')} {person.get('family-names', '')}".strip()


# -- the catalogue -------------------------------------------------------------------------------


#: Polynomials of more terms than this are folded away (a <details> the reader opens).
COLLAPSE_TERMS = 6
#: Polynomials of more terms than this are not printed on a page (the page says how to get them).
PAGE_TERMS = 400
#: Width of a displayed line on the page, in points of 10 pt Computer Modern (the body is ~ 46 em).
PAGE_WIDTH = 400.0


def _display(latex_text):
    """Display math of a long formula, broken into lines (each line flush left, continued)."""
    from gasing.export import linebreak

    lines = linebreak.break_lines(latex_text, width=PAGE_WIDTH)
    if len(lines) == 1:
        return ["$$", lines[0], "$$"]
    body = " \\\\\n".join(("&" if i == 0 else "&\\qquad ") + line for i, line in enumerate(lines))
    return ["$$", "\\begin{aligned}", body, "\\end{aligned}", "$$"]


def _polynomial_block(title, expr, terms, what, plain=None):
    """A titled polynomial, in full; folded away in a <details> beyond COLLAPSE_TERMS terms
    (whose summary is raw HTML: ``plain``, the title without math)."""
    from gasing.export import factored

    if terms > PAGE_TERMS:
        return [f"{title} ({terms} terms, not printed here: `gasing derive {what} --format json` gives it as text, "
                "`--format latex` typeset.)", ""]
    body = _display(factored.expr_latex(expr))
    if terms <= COLLAPSE_TERMS:
        return [f"{title}:", "", *body, ""]
    summary = html.escape(plain or title)
    return ["<details>", f"<summary>{summary} ({terms} terms; click to show)</summary>", "", *body, "", "</details>", ""]


def _md_meaning(meaning):
    """A meaning in Markdown: joint names as ¹S₂ and "where x = 0" in math."""
    from gasing.export import factored

    return factored.meaning_latex(meaning, lambda t: t.replace("|", "\\|").replace("*", "\\*"))


def factor_section(an, name):
    """The reduced condition as a product of named factors, then each factor in full, once."""
    from gasing.export import factored

    shown = factored.shown_factors(an.factors)
    lines = ["## The singularity condition", "",
             "The reduced condition (passive joints only, the paper's Eqs. 21, 27), factored: the "
             "mechanism is singular where a factor vanishes.", ""]
    lines += _display(factored.product_latex(shown) + " = 0") + [""]
    lines += ["| factor | power | kind | meaning |", "|---|---|---|---|"]
    for f in shown:
        if f.kind == "constant":
            continue
        what = "; ".join(_md_meaning(m) for m in f.meanings)
        cell = f"${f.name_latex}$" if f.inline else f"${f.name_latex}$ (below, {f.terms} terms)"
        lines.append(f"| {cell} | {f.power} | {', '.join(f.kinds)} | {what} |")
    lines.append("")
    named = [f for f in shown if not f.inline]
    if named:
        lines += ["where", ""]
    for f in named:
        lines += _polynomial_block(f"${f.name_latex}$, {f.kinds[0]}", f.expr, f.terms, name,
                                   plain=f"{factored.subscript_name(f.name)}, {f.kinds[0]}")
    return lines


def redundant_section(an, name):
    """Redundant actuation: no single condition; every polynomial that vanishes there."""
    from gasing.export import factored

    lines = ["## The singularity condition", "",
             f"Redundantly actuated ({an.redundancy}): there is no single condition. The mechanism is "
             f"singular where all {len(an.conditions)} of these polynomials vanish together (the maximal "
             "minors of its wrench matrix):", ""]
    for i, c in enumerate(an.conditions, 1):
        terms = len(sp.Add.make_args(c))
        lines += _polynomial_block(f"$P_{{{i}}}$", factored.fold_trig(c) if terms <= 60 else c, terms, name,
                                   plain=f"P{str(i).translate(str.maketrans('0123456789', '₀₁₂₃₄₅₆₇₈₉'))}")
    return lines


def catalogue_page(name, out_dir):
    import gasing
    from gasing.export import display

    mechanism = gasing.models.bundled(name)
    start = time.perf_counter()
    an = gasing.analyze(mechanism)
    _ = an.factors, an.constraint_summary  # the constraint conditions (Eq. 22) are derived lazily: timed too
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
        f"- **derived in** {derive_time:.2f} s (symbolic parameters, the constraint conditions included, "
        "in this documentation build)",
        "",
    ]
    config = display.mechanism_configuration(an)
    try:
        png = display.drawing_png(an, config, size=(6.0, 4.6), dpi=90)
    except Exception as e:  # noqa: BLE001 - a mechanism the drawing does not handle yet: say so on the page
        print(f"gasing_docs: no drawing of {name}: {type(e).__name__}: {e}", file=sys.stderr)
        png = None
        lines += [f"*(No drawing: {type(e).__name__} in `gasing.export.plot`.)*", ""]
    if png is not None:
        (out_dir / f"{name}.png").write_bytes(png)
        where = ", ".join(f"{k} = {v:.3g}" for k, v in config.items()) if config else ""
        lines += [f"```{{figure}} {name}.png", f":alt: {name} at {where}", "", f"{name} at {where}.", "```", ""]
    elif config is None:
        lines += ["*(No drawing: no assembled configuration was found near the starting angles.)*", ""]
    lines += factor_section(an, name) if an.factors else redundant_section(an, name)
    lines += ["## Derive it yourself", "", "```bash", f"gasing derive {name}",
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
        thumb = f"[![{name}]({name}.png){{width=150px}}]({name}.md)" if (out_dir / f"{name}.png").exists() else ""
        rows.append(f"| {thumb} | [{name}]({name}.md) | {gasing.models.bundled(name).description.replace('|', '&#124;')} "
                    f"| {terms} | {seconds:.2f} s |")
    index = [
        "# Catalogue",
        "",
        "Every mechanism bundled with gasing (`gasing list`), derived when this documentation was",
        "built: the time is this build's.",
        "",
        "| | mechanism | | essential terms | derived in |",
        "|---|---|---|---|---|",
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


#: Each command's own examples on the CLI page: (arguments, what it shows). Each is run when the
#: page is built (``gasing-command``), so a documented example that fails fails the build.
CLI_EXAMPLES = {
    "list": [("list", "the bundled mechanisms", True)],
    "derive": [
        ("derive four_bar", "the condition, factored, each factor named and explained", True),
        ("derive four_bar --param a=1 --param b=2 --param d=2", "with the design parameters substituted", True),
        ("derive rrprr_3sps --format python -o rrprr_3sps.py", "a numpy module of the condition (also "
         "`--format c`, `octave`, `latex`, `json`)", False),
    ],
    "check": [
        ("check four_bar --at theta1=pi/2 theta2=-pi/2 c=sqrt(5)", "a configuration off the singularity "
         "(`c` is the coupler length, chosen so that this configuration assembles)", True),
        ("check four_bar --at theta1=pi/2 theta2=-pi/2 c=sqrt(5) --json", "the same as JSON", True),
    ],
    "certify": [("certify tsai_3upu --box x=-0.3:0.3 y=-0.3:0.3 z=0.5:1.5 --depth 6",
                 "a box of configurations, cut until every piece is certified free or singular", True)],
    "path": [("path planar_3rpr --waypoints docs/_generated/planar_3rpr_path.csv",
              "a straight-line path through the waypoints of a CSV file (here x, y, phi from (0.2, 0.3, 0) "
              "to (1.2, 0.8, 0.5)): it crosses the singularity, exit status 3", True)],
    "scan": [("scan tsai_3upu --param a=1.5:3:4 --box x=-0.3:0.3 y=-0.3:0.3 z=0.5:1.5 --samples 2000",
              "the distance to the singularity over a grid of designs (a CSV table)", True)],
}


def cli_page():
    """The global ``--help`` once, then each command's usage and options (argparse's text at
    100 columns, without the global examples every command repeats as its epilog) and
    examples of that command, run when the page is built."""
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
                    epilog, sub.epilog = sub.epilog, None
                    try:
                        text = sub.format_help().rstrip()
                    finally:
                        sub.epilog = epilog
                    lines += [f"## gasing {name}", "", "```text", text, "```", ""]
                    examples = CLI_EXAMPLES.get(name, [])
                    if examples:
                        lines += ["**Examples**", ""]
                    for args, what, run in examples:
                        block = ["```{gasing-command} " + args, "```"] if run else ["```console", f"$ gasing {args}", "```"]
                        lines += [f"{what[0].upper()}{what[1:]}:", "", *block, ""]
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
    (OUT / "planar_3rpr_path.csv").write_text("x,y,phi\n0.2,0.3,0\n1.2,0.8,0.5\n", encoding="utf-8")  # the CLI page's path example
    (OUT / "citation.md").write_text(citation_page(), encoding="utf-8")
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
        if status not in (0, 3, 4):  # 3 and 4 are verdicts (singular, undecided), not failures
            raise self.error(f"gasing {self.arguments[0]} exited {status}: {err.getvalue().strip()}")
        text = f"$ gasing {self.arguments[0]}\n{out.getvalue().rstrip()}"
        if status:
            text += f"\n$ echo $?\n{status}"
        block = nodes.literal_block(text, text)
        block["language"] = "console"
        return [block]


class TaggedDisplays(SphinxPostTransform):
    """A display of several lines with its own ``\\tag`` (the paper's Eq. (20) of a notebook
    output) is written out as it is: Sphinx would wrap it in a ``split`` environment, inside
    which MathJax (and LaTeX) allow no ``\\tag``."""

    default_priority = 100

    def run(self, **kwargs):
        for node in self.document.findall(nodes.math_block):
            text = node.astext()
            if r"\tag" in text and r"\\" in text and not node.get("nowrap"):
                node["nowrap"] = True
                node.children = [nodes.Text(r"\[" + text + r"\]")]


def copy_mathjax(app, exception):
    """MathJax into the site's ``_static/mathjax/`` (``mathjax_path`` points there)."""
    if exception is None and app.builder.format == "html" and app.config.gasing_mathjax_dir:
        shutil.copytree(app.config.gasing_mathjax_dir, Path(app.outdir) / "_static" / "mathjax", dirs_exist_ok=True)


def _napoleon_properties():
    """napoleon reads a property's docstring as an attribute's, ``TYPE: description``, so
    "Provably no constraint singularity: no dummy joints, ..." came out as a type named
    "Provably no constraint singularity". A property's type is its annotation (shown by
    autodoc): its docstring is prose, kept whole."""
    from sphinx.ext.napoleon.docstring import GoogleDocstring

    original = GoogleDocstring._parse_attribute_docstring
    if getattr(original, "gasing", False):
        return

    def parse(self):
        if self._what == "property":
            return list(self._consume_to_end())
        return original(self)

    parse.gasing = True
    GoogleDocstring._parse_attribute_docstring = parse


def _display_html(key):
    """The HTML a notebook shows for one of the jupyter page's examples (a fixed table of
    them: nothing from the page is evaluated)."""
    import gasing

    if key == "four_bar":
        return gasing.analyze(gasing.models.four_bar())._repr_html_()
    if key == "schoenflies":
        return gasing.analyze(gasing.models.bundled("schoenflies_rrrp_3ups"))._repr_html_()
    if key == "twist":
        an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
        return an.uncontrollable_twist({"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0})._repr_html_()
    if key == "certification":
        an = gasing.analyze(gasing.models.bundled("tsai_3upu"), numeric=True)
        return an.certify({"x": (-0.3, 0.3), "y": (-0.3, 0.3), "z": (-0.2, 0.6)}, depth=6)._repr_html_()
    raise KeyError(key)


class GasingDisplay(SphinxDirective):
    """``.. gasing-display:: four_bar``: what Jupyter shows for that example (its HTML)."""

    required_arguments = 1

    def run(self):
        try:
            text = _display_html(self.arguments[0])
        except KeyError:
            raise self.error(f"gasing-display: no example {self.arguments[0]!r}") from None
        return [nodes.raw("", f"<div class='gasing-display'>{text}</div>", format="html")]


def setup(app):
    _napoleon_properties()
    app.add_directive("gasing-display", GasingDisplay)
    app.add_config_value("gasing_mathjax_dir", "", "html")
    app.set_html_assets_policy("always")  # MathJax on every page: notebook outputs and docstrings have math too
    app.connect("builder-inited", generate)
    app.connect("build-finished", copy_mathjax)
    app.add_post_transform(TaggedDisplays)
    app.add_directive("gasing-command", GasingCommand)
    return {"parallel_read_safe": True, "version": "1"}
