"""The MATLAB/Octave export: run in octave-cli against the generated numpy module (the
same plan), to 1e-12; deterministic; free text only ever in comments."""

import importlib.util
import subprocess
from pathlib import Path

import numpy as np
import pytest
from tools import require_tool

import gasing
from gasing.errors import GasingError
from gasing.export import codegen, octave
from gasing.export.escape import octave_comment
from gasing.mechanism.spec import parse_spec

DERIVATIONS = Path(__file__).resolve().parent.parent / "derivations"
REFERENCE = ["four_bar", "rrprr_3sps", "planar_3rrr"]


def load_module(path):
    spec = importlib.util.spec_from_file_location(f"ref_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_octave(directory, script):
    octave_cli = require_tool("octave-cli", "apt-get install octave")
    (directory / "run_test.m").write_text(script)
    done = subprocess.run(
        [octave_cli, "--norc", "--no-gui", "--no-window-system", "run_test.m"],
        cwd=directory, capture_output=True, text=True, timeout=120,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


_WRITE = """
function write_rows(fid, x)
  fprintf(fid, '%.17g ', x(:));
  fprintf(fid, '\\n');
end
"""


def _script(name, nargs, rows):
    args = ", ".join(f"X({k + 1}, :)" for k in range(nargs))
    return f"""1;
{_WRITE}
X = dlmread('in.txt');
[c, k, l] = {name}({args});
fid = fopen('out.txt', 'w');
write_rows(fid, c);
for i = 1:numel(k), write_rows(fid, k{{i}}); end
for i = 1:numel(l), write_rows(fid, l{{i}}); end
fclose(fid);
printf('%d %d %d\\n', numel(c), numel(k), numel(l));
"""


def _inputs(module, rng, n, scale=1.0):
    rows = []
    for v in module.VARIABLES:
        # the numpy module names its angles' generators cos_<v>; lengths are positive
        angle = f"cos_{v}" in Path(module.__file__).read_text()
        rows.append(rng.uniform(-np.pi, np.pi, n) if angle else rng.uniform(0.3, 3.0, n))
    rows += [np.full(n, value * scale) for value in module.PARAMETERS.values()]
    return np.array(rows)


@pytest.mark.parametrize("name", REFERENCE)
def test_octave_matches_numpy(name, tmp_path):
    module = load_module(DERIVATIONS / f"{name}.py")
    (tmp_path / f"{name}.m").write_bytes((DERIVATIONS / f"{name}.m").read_bytes())
    rng = np.random.default_rng(13)
    for scale in (1.0, 1.25):  # defaults, then every parameter changed
        X = _inputs(module, rng, 300, scale)
        np.savetxt(tmp_path / "in.txt", X, fmt="%.17g")
        counts = run_octave(tmp_path, _script(name, len(X), None)).split()
        out = [np.array([float(v) for v in line.split()]) for line in (tmp_path / "out.txt").read_text().splitlines()]
        nvar = len(module.VARIABLES)
        kwargs = dict(zip(module.PARAMETERS, X[nvar:, 0]))
        ref = [module.condition(*X[:nvar], **kwargs)]
        ref += list(module.constraint(*X[:nvar], **kwargs)) + list(module.closure(*X[:nvar], **kwargs))
        assert [int(c) for c in counts] == [300, len(module.constraint(*X[:nvar, :1], **kwargs)),
                                            len(module.CLOSURES)]
        assert len(out) == len(ref)
        for got, want in zip(out, ref):
            assert got.shape == want.shape
            assert np.max(np.abs(got - want)) <= 1e-12 * max(1.0, np.max(np.abs(want)))


def _row(values):
    return "[" + " ".join(f"{v:.17g}" for v in values) + "]"


def test_octave_broadcasts_and_defaults(tmp_path):
    module = load_module(DERIVATIONS / "four_bar.py")
    (tmp_path / "four_bar.m").write_bytes((DERIVATIONS / "four_bar.m").read_bytes())
    t1, t2 = np.linspace(-3, 3, 7), np.linspace(-1, 2, 5)
    script = f"""1;
{_WRITE}
c = four_bar({_row(t1)}, {_row(t2)}');
k = four_bar(0.3, 0.2, 2.0, 2.0, 2.0, 3.0);
[~, con] = four_bar(0.3, {_row(t2)}');
fid = fopen('out.txt', 'w');
write_rows(fid, c'); write_rows(fid, k); write_rows(fid, con{{3}}); write_rows(fid, size(c));
fclose(fid);
"""
    run_octave(tmp_path, script)
    lines = [np.array([float(v) for v in line.split()]) for line in (tmp_path / "out.txt").read_text().splitlines()]
    grid = module.condition(t1[None, :], t2[:, None])
    assert list(lines[3]) == [5, 7]
    assert np.max(np.abs(lines[0] - grid.reshape(-1))) <= 1e-12 * np.max(np.abs(grid))
    assert abs(lines[1][0] - module.condition(0.3, 0.2)) <= 1e-15
    assert np.max(np.abs(lines[2] - module.constraint(0.3, t2)[2])) <= 1e-12


FOUR_BAR = (DERIVATIONS / "four_bar.toml").read_text(encoding="utf-8")
HOSTILE = FOUR_BAR.replace(
    'description = "Four-bar linkage',
    'description = "evil %}\\nerror(\'pwned\') ... %{\\n%}\\nFour-bar linkage',
).replace('label = "|C - D| = c"', 'label = "line\\rbreak %}\\nexit(3)"')


def _hostile_program():
    spec = parse_spec(HOSTILE, "four_bar.toml")
    assert "pwned" in spec.mechanism.description
    return codegen.plan(gasing.analyze(spec.mechanism))


def test_free_text_stays_in_comments():
    try:
        program = _hostile_program()
    except GasingError as e:  # the mechanism itself must derive for this test
        pytest.fail(str(e))
    text = octave.octave_source(program, "four_bar.toml")
    for line in text.splitlines():
        if "pwned" in line or "exit(3)" in line or "evil" in line:
            assert line.lstrip().startswith("%"), line
        assert line.strip() not in ("%{", "%}")


def test_hostile_text_runs_in_octave(tmp_path):
    text = octave.octave_source(_hostile_program(), "four_bar.toml")
    (tmp_path / "four_bar.m").write_text(text)
    out = run_octave(tmp_path, "1;\n[c, k, l] = four_bar(0.3, 0.2);\nprintf('%.17g\\n', c);\n")
    assert "pwned" not in out
    assert float(out.split()[-1]) == pytest.approx(load_module(DERIVATIONS / "four_bar.py").condition(0.3, 0.2), abs=1e-14)


def test_octave_comment_escaping():
    line = octave_comment("a\nb\r%{ x %} #{")
    assert "\n" not in line and "\r" not in line
    assert "%{" not in line and "%}" not in line and "#{" not in line


@pytest.mark.parametrize("name", ["end", "g_z", "pi_", "condition"])
def test_reserved_names_are_renamed(name, tmp_path):
    text = FOUR_BAR.replace("\nd = 3", f"\n{name} = 3").replace('"d"', f'"{name}"')
    analysis = gasing.analyze(parse_spec(text, "four_bar.toml").mechanism)
    source = octave.octave_source(analysis)
    header = source.splitlines()[3]
    if name in octave.OCTAVE_RESERVED:
        assert f" {name}_)" in header and f"{name} -> {name}_" in source
    (tmp_path / "four_bar.m").write_text(source)
    out = run_octave(tmp_path, "1;\nc = four_bar(0.3, 0.2);\nprintf('%.17g\\n', c);\n")
    ref = load_module(DERIVATIONS / "four_bar.py").condition(0.3, 0.2)
    assert float(out.split()[-1]) == pytest.approx(ref, abs=1e-14)


def test_octave_output_is_deterministic():
    a = gasing.analyze(gasing.models.four_bar())
    assert octave.octave_source(a) == octave.octave_source(codegen.plan(a))
    text = octave.octave_source(a)
    assert ".*" in text and "*" not in text.replace(".*", "")
