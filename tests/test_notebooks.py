"""The notebooks: they run top to bottom, name and show every equation (16)-(27), and the
committed copies are the ones ``notebooks/build.py`` writes, executed, with their pictures."""

import base64
import importlib.util
import re
from pathlib import Path

import nbformat
import pytest

#: Executing the notebooks takes a kernel each: run in CI, not in the everyday loop.
pytestmark = pytest.mark.slow

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
EQUATIONS = {
    "01_four_bar.ipynb": [str(n) for n in range(16, 23)],
    "02_rrprr_3sps.ipynb": [str(n) for n in range(23, 28)],
    "03_regions.ipynb": [],  # regional answers: no paper equation
    "04_bring_your_robot.ipynb": [],  # a URDF imported: no paper equation
    "05_clearance.ipynb": [],  # clearance, planned paths, designs (issue 21): no paper equation
}


def _build():
    spec = importlib.util.spec_from_file_location("notebooks_build", NOTEBOOKS / "build.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


build = _build()


def markdown_text(nb):
    return "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")


def latex_outputs(nb):
    return "\n".join(
        o["data"]["text/latex"]
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
        if "text/latex" in o.get("data", {})
    )


def problems(nb):
    """Errors and stderr output of an executed notebook, and code cells that did not run."""
    out = []
    for c in nb.cells:
        if c.cell_type != "code":
            continue
        if c.execution_count is None:
            out.append(f"{c.id}: not executed")
        for o in c.outputs:
            if o.output_type == "error":
                out.append(f"{c.id}: {o.ename}: {o.evalue}")
            elif o.output_type == "stream" and o.name == "stderr":
                out.append(f"{c.id}: stderr: {o.text.strip()[:200]}")
    return out


def test_build_covers_both_notebooks():
    assert set(build.NOTEBOOKS) == set(EQUATIONS)


@pytest.mark.parametrize("name", sorted(EQUATIONS))
def test_every_equation_is_named_in_the_text(name):
    text = markdown_text(build.notebook(build.NOTEBOOKS[name]))
    named = set(re.findall(r"Eq\. \((\d+)\)", text))
    assert set(EQUATIONS[name]) <= named, f"not named: {sorted(set(EQUATIONS[name]) - named)}"


@pytest.mark.parametrize("name", sorted(EQUATIONS))
def test_committed_notebook_is_the_built_one_executed(name):
    committed = nbformat.read(NOTEBOOKS / name, as_version=4)
    assert build.sources(committed) == build.sources(build.notebook(build.NOTEBOOKS[name])), (
        "run python notebooks/build.py"
    )
    assert problems(committed) == []
    shown = set(re.findall(r"\\tag\{(\d+)\}", latex_outputs(committed)))
    assert set(EQUATIONS[name]) <= shown
    # the README pictures are the PNG outputs of the tagged cells (05 shows three)
    figures = build.figures(committed)
    assert figures
    for fig, data in figures.items():
        assert (NOTEBOOKS / "figures" / fig).read_bytes() == data


@pytest.fixture(scope="module")
def executed():
    return {name: build.execute(build.notebook(cells)) for name, cells in build.NOTEBOOKS.items()}


@pytest.mark.parametrize("name", sorted(EQUATIONS))
def test_notebook_runs_top_to_bottom(executed, name):
    nb = executed[name]
    assert problems(nb) == []
    # every equation appears as gasing output, with its number
    shown = set(re.findall(r"\\tag\{(\d+)\}", latex_outputs(nb)))
    assert set(EQUATIONS[name]) <= shown, f"not shown: {sorted(set(EQUATIONS[name]) - shown)}"
    pngs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if "image/png" in o.get("data", {})]
    assert len(pngs) >= 2
    assert all(base64.b64decode(o["data"]["image/png"])[:8] == b"\x89PNG\r\n\x1a\n" for o in pngs)


_FLOAT = re.compile(r"-?(?:\d+\.\d*|\.\d+)(?:[eE][-+]?\d+)?|-?\d+[eE][-+]?\d+")


def _rounded(text):
    """Text with every float rounded to 10 significant digits, and those below 1e-12 in
    magnitude (rounding noise) written 0: a stale result still differs, while the last
    digits of one LAPACK build and another (numpy 2.4 on Python 3.11, 2.5 on 3.13) do not."""
    def one(m):
        x = float(m.group(0))
        return "0" if abs(x) < 1e-12 else f"{x:.10g}"

    return _FLOAT.sub(one, text)


def text_outputs(nb, sized=True):
    """Every output of every code cell (plain, LaTeX, Markdown, HTML, stdout, and the pictures:
    PNG outputs and those inside HTML), in order — except cells
    whose outputs vary by run (``volatile``: timings, addresses) and, unless ``sized``, cells
    whose outputs depend on the smaller sizes of a CI=true run."""
    out = []
    for c in nb.cells:
        if c.cell_type != "code":
            continue
        meta = c.get("metadata", {}).get("gasing", {})
        if meta.get("volatile") or (meta.get("sized") and not sized):
            continue
        for o in c.outputs:
            if o.output_type == "stream":
                out.append(("stream", o.name, _rounded(o.text)))
            data = o.get("data", {})
            for key in ("text/plain", "text/latex", "text/markdown"):
                if key in data:
                    out.append((c.source[:40], key, _rounded(data[key])))
            if "text/html" in data:  # its pictures compared as pictures, below
                html = _mathml(_DATA_URI.sub("data:image/png;base64,…", data["text/html"]))
                out.append((c.source[:40], "text/html", _rounded(html)))
            pictures = ([data["image/png"]] if "image/png" in data else []) + _DATA_URI_PNG.findall(data.get("text/html", ""))
            for picture in pictures:
                out.append((c.source[:40], "image/png", _Picture(picture)))
    return out


_DATA_URI = re.compile(r"data:image/png;base64,[A-Za-z0-9+/=\n]+")


def _mathml(html):
    """sympy's MathML with its parentheses in one spelling: sympy 1.13 writes ``<mfenced>``, 1.14
    ``<mrow><mo>(</mo> … <mo>)</mo></mrow>`` (the same formula)."""
    return html.replace("<mfenced>", "<mrow><mo>(</mo>").replace("</mfenced>", "<mo>)</mo></mrow>")
_DATA_URI_PNG = re.compile(r"data:image/png;base64,([A-Za-z0-9+/=\n]+)")


class _Picture:
    """A PNG output compared as a picture: the same size, and the same 8 × 8 thumbnail of mean
    colours within 0.08 (an antialiasing or font difference between matplotlib builds passes; a
    different drawing does not)."""

    def __init__(self, b64):
        import io

        from matplotlib.image import imread

        image = imread(io.BytesIO(base64.b64decode(b64)), format="png")[..., :3]
        self.shape = image.shape[:2]
        h, w = (s // 8 * 8 for s in self.shape)
        self.thumb = image[:h, :w].reshape(8, h // 8, 8, w // 8, 3).mean(axis=(1, 3))

    def __eq__(self, other):
        return (isinstance(other, _Picture) and self.shape == other.shape
                and float(abs(self.thumb - other.thumb).max()) < 0.08)

    def __repr__(self):
        return f"<picture {self.shape[1]}x{self.shape[0]}>"


@pytest.mark.parametrize("name", sorted(EQUATIONS))
def test_committed_outputs_are_not_stale(executed, name):
    """The committed notebook shows what gasing computes now (regenerate: python notebooks/build.py)."""
    committed = nbformat.read(NOTEBOOKS / name, as_version=4)
    size = lambda nb: nb.metadata.get("gasing", {}).get("small", False)  # noqa: E731
    same = size(committed) == size(executed[name])
    assert text_outputs(committed, same) == text_outputs(executed[name], same), "stale outputs: run python notebooks/build.py"
