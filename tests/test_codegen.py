"""Generated numpy modules and C headers agree with the closed form, and are deterministic."""

import ast
import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import gasing
from gasing.errors import GasingError
from gasing.export import codegen
from gasing.mechanism.spec import parse_spec, read_spec

DERIVATIONS = Path(__file__).resolve().parent.parent / "derivations"


@pytest.fixture(scope="module")
def analyses():
    return {
        "four_bar": gasing.analyze(gasing.models.four_bar()),
        "rrprr_3sps": gasing.analyze(gasing.models.rrprr_3sps()),
        "rrprr_3sps_numeric": gasing.analyze(gasing.models.rrprr_3sps(), numeric=True),
        "planar_3rrr": gasing.analyze(read_spec(DERIVATIONS / "planar_3rrr.toml").mechanism),
    }


def load_module(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def modules(analyses, tmp_path_factory):
    out = {}
    d = tmp_path_factory.mktemp("generated")
    for key, a in analyses.items():
        path = d / f"gen_{key}.py"
        codegen.write(path, codegen.python_source(a))
        out[key] = load_module(path, f"gen_{key}")
    return out


def random_configuration(analysis, rng, n):
    return [
        rng.uniform(-np.pi, np.pi, n) if v.kind == "angle" else rng.uniform(0.3, 3.0, n)
        for v in analysis.mechanism.variables
    ]


KEYS = ["four_bar", "rrprr_3sps", "rrprr_3sps_numeric", "planar_3rrr"]


@pytest.mark.parametrize("key", KEYS)
def test_generated_functions_agree_with_lambdify(key, analyses, modules):
    a, m = analyses[key], modules[key]
    rng = np.random.default_rng(1)
    x = random_configuration(a, rng, 2000)
    assert m.VARIABLES == tuple(v.name for v in a.mechanism.variables)
    assert m.PARAMETERS == {p.name: float(a.parameters[p]) for p in a.free_parameters}
    for which in ("condition", "constraint", "closure"):
        got = getattr(m, which)(*x)
        if (which == "constraint" and not a.constraint) or (which == "closure" and not a.closures):
            assert got.shape == (0, 2000)
            continue
        ref = np.asarray(a.lambdify(which)(*x), dtype=float)
        assert got.shape == ref.shape
        assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))


@pytest.mark.parametrize("key", ["four_bar", "rrprr_3sps", "planar_3rrr"])
def test_parameters_by_keyword(key, analyses, modules):
    a, m = analyses[key], modules[key]
    rng = np.random.default_rng(2)
    x = random_configuration(a, rng, 500)
    new = {p: 1.3 + 0.1 * i for i, p in enumerate(m.PARAMETERS)}
    ref = np.asarray(a.lambdify()(*x, **new))
    assert np.allclose(m.condition(*x, **new), ref, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
    # a parameter may be an array too
    arr = {k: np.full(500, v) for k, v in new.items()}
    assert np.allclose(m.condition(*x, **arr), ref, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
    with pytest.raises(TypeError):
        m.condition(*x, not_a_parameter=1.0)


@pytest.mark.parametrize("key", KEYS)
def test_floats_and_arrays_give_the_same_bits(key, analyses, modules):
    a, m = analyses[key], modules[key]
    rng = np.random.default_rng(3)
    x = random_configuration(a, rng, 50)
    arrays = m.condition(*x)
    floats = [m.condition(*[float(v[i]) for v in x]) for i in range(50)]
    assert all(type(f) is float for f in floats)
    assert np.array_equal(np.array(floats), arrays)
    c_arrays = m.constraint(*x)
    c_floats = np.stack([m.constraint(*[float(v[i]) for v in x]) for i in range(50)], axis=-1)
    assert np.array_equal(c_floats.reshape(c_arrays.shape), c_arrays)


def test_broadcasting_and_blocks(analyses, modules):
    a, m = analyses["rrprr_3sps"], modules["rrprr_3sps"]
    rng = np.random.default_rng(4)
    t1 = rng.uniform(-3, 3, (7, 1))
    t2 = rng.uniform(-3, 3, (1, 5))
    out = m.condition(t1, t2, 1.5, 0.3, -0.2)
    assert out.shape == (7, 5)
    ref = a.lambdify()(t1, t2, 1.5, 0.3, -0.2)
    assert np.allclose(out, ref, rtol=0, atol=1e-12 * np.max(np.abs(ref)))
    assert m.constraint(t1, t2, 1.5, 0.3, -0.2).shape == (len(a.constraint), 7, 5)
    # more values than one block, not a multiple of it
    n = 2 * m.BLOCK + 17
    x = random_configuration(a, rng, n)
    big = m.condition(*x)
    assert big.shape == (n,)
    assert np.array_equal(big[-17:], m.condition(*[v[-17:] for v in x]))
    assert m.condition(*[v[:0] for v in x]).shape == (0,)
    assert isinstance(m.condition(*[np.float32(0.5)] * 5), float)


def test_cse_and_horner_save_operations(analyses):
    a = analyses["rrprr_3sps"]
    program = codegen.plan(a)
    # naive: every term evaluated on its own (sympy's count of the expanded form)
    naive = sp.count_ops(sp.expand(a.condition), visual=False)
    assert program.flops("condition", trig=False) < naive / 2
    ops = program.operations("condition")
    assert ops["tan"] == 4 and ops["sin"] == ops["cos"] == 0  # θ1, θ2, θ4, θ5; d3 is a length


def test_undeclared_symbol_is_named(analyses):
    a = gasing.analyze(gasing.models.four_bar())
    a.condition = a.condition + sp.Symbol("zeta", real=True)
    with pytest.raises(codegen.CodegenError, match="zeta"):
        codegen.plan(a)
    assert issubclass(codegen.CodegenError, GasingError)


def test_function_other_than_sin_cos_is_refused():
    a = gasing.analyze(gasing.models.four_bar())
    a.condition = a.condition + sp.tan(gasing.symbol("theta1"))
    with pytest.raises(codegen.CodegenError, match="tan"):
        codegen.plan(a)


def test_names_reserved_in_c_are_refused():
    text = (DERIVATIONS / "four_bar.toml").read_text()
    text = text.replace("d = 3 ", "double = 3 ").replace('"d"', '"double"')
    a = gasing.analyze(parse_spec(text, "x.toml").mechanism)
    with pytest.raises(codegen.CodegenError, match="double"):
        codegen.plan(a)


def test_generated_module_imports_only_numpy(analyses, tmp_path):
    path = tmp_path / "rr.py"
    codegen.write(path, codegen.python_source(analyses["rrprr_3sps"]))
    imports = [n for n in ast.walk(ast.parse(path.read_text())) if isinstance(n, (ast.Import, ast.ImportFrom))]
    assert [alias.name for n in imports for alias in n.names] == ["numpy"]
    blocker = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] in ('sympy', 'gasing', 'galgebra', 'mpmath', 'scipy'):\n"
        "            raise ImportError('blocked ' + name)\n"
        "sys.meta_path.insert(0, Block())\n"
        f"sys.path.insert(0, {str(tmp_path)!r})\n"
        "import rr\n"
        "print(rr.condition(0.1, 0.2, 1.5, 0.3, 0.4))\n"
    )
    run = subprocess.run([sys.executable, "-I", "-c", blocker], capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    expected = analyses["rrprr_3sps"].lambdify()(0.1, 0.2, 1.5, 0.3, 0.4)
    assert abs(float(run.stdout) - expected) <= 1e-12 * max(1.0, abs(expected))


_HASH_SCRIPT = """
import hashlib, gasing
from gasing.export import codegen
from gasing.mechanism.spec import read_spec
out = []
for m in (gasing.models.four_bar(), gasing.models.rrprr_3sps(), read_spec({path!r}).mechanism):
    p = codegen.plan(gasing.analyze(m))
    out.append(hashlib.sha256((codegen.python_source(p) + codegen.c_source(p)).encode()).hexdigest())
print(" ".join(out))
"""


@pytest.mark.slow
def test_byte_identical_whatever_the_hash_seed():
    script = _HASH_SCRIPT.format(path=str(DERIVATIONS / "planar_3rrr.toml"))
    digests = set()
    for seed in ("0", "1", "20080625"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, check=True)
        digests.add(run.stdout.strip())
    assert len(digests) == 1


# -- C ---------------------------------------------------------------------------

CC = shutil.which("cc")

_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include "{header}"
int main(void)
{{
    double v[{nargs}];
    double out[{nout}];
    while (1) {{
        for (int i = 0; i < {nargs}; i++)
            if (scanf("%lf", &v[i]) != 1)
                return 0;
        printf("%.17g", {ident}_condition({call}));
        {ident}_constraint(out, {call});
        for (int i = 0; i < {ncon}; i++)
            printf(" %.17g", out[i]);
        printf("\n");
    }}
}}
"""


@pytest.mark.skipif(CC is None, reason="no C compiler")
@pytest.mark.parametrize("key", KEYS)
def test_c_header_compiles_and_agrees_with_numpy(key, analyses, modules, tmp_path):
    a, m = analyses[key], modules[key]
    program = codegen.plan(a)
    header = tmp_path / f"{program.identifier}.h"
    codegen.write(header, codegen.c_source(program))
    ncon = len(program.functions["constraint"].outputs)
    driver = _DRIVER.format(
        header=header.name,
        nargs=len(program.arguments),
        nout=max(ncon, 1),
        ncon=ncon,
        ident=program.identifier,
        call=", ".join(f"v[{i}]" for i in range(len(program.arguments))),
    )
    (tmp_path / "driver.c").write_text(driver)
    exe = tmp_path / "driver"
    build = subprocess.run(
        [CC, "-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror", "driver.c", "-o", str(exe), "-lm"],
        capture_output=True, text=True, cwd=tmp_path,
    )
    assert build.returncode == 0, build.stderr
    rng = np.random.default_rng(5)
    x = random_configuration(a, rng, 300)
    params = [np.full(300, v) for v in m.PARAMETERS.values()]
    rows = np.column_stack(x + params)
    run = subprocess.run([str(exe)], input="\n".join(" ".join(repr(float(v)) for v in r) for r in rows) + "\n",
                         capture_output=True, text=True, check=True)
    got = np.array([[float(t) for t in line.split()] for line in run.stdout.splitlines()])
    cond = m.condition(*x)
    assert np.max(np.abs(got[:, 0] - cond)) <= 1e-13 * np.max(np.abs(cond))
    if ncon:
        con = m.constraint(*x).T
        assert np.max(np.abs(got[:, 1:] - con)) <= 1e-13 * np.max(np.abs(con))


def test_header_names_versions_and_source(analyses):
    p = codegen.plan(analyses["four_bar"])
    text = codegen.python_source(p, "somewhere/four_bar.toml", "gasing derive four_bar --format python")
    first = text.splitlines()[:2]
    assert gasing.__version__ in first[0] and "somewhere/four_bar.toml" in first[0]
    assert "gasing derive four_bar --format python" in first[1]
    c = codegen.c_source(p, "somewhere/four_bar.toml", "gasing derive four_bar --format c")
    assert gasing.__version__ in c.splitlines()[1]
    # the generator's version, not sympy's: the text is the same on every sympy pyproject allows
    assert "sympy" not in first[0] and "sympy" not in c.splitlines()[1]


@pytest.mark.slow
def test_other_array_types_stay_lazy(analyses, modules):
    """dask arrays go through the plain ufunc expressions: the result is a dask array,
    computed only when asked, equal to the numpy result."""
    if os.environ.get("CI") != "true":
        pytest.importorskip("dask.array")
    import dask.array as da

    a, m = analyses["rrprr_3sps"], modules["rrprr_3sps"]
    rng = np.random.default_rng(6)
    x = random_configuration(a, rng, 3000)
    lazy = [da.from_array(v, chunks=1000) for v in x]
    cond, cons = m.condition(*lazy), m.constraint(*lazy)
    assert isinstance(cond, da.Array) and isinstance(cons, da.Array)
    assert cons.shape == (len(a.constraint), 3000)
    ref = np.asarray(a.lambdify()(*x), dtype=float)
    assert np.max(np.abs(cond.compute() - ref)) <= 1e-12 * np.max(np.abs(ref))
    assert np.max(np.abs(cons.compute() - m.constraint(*x))) <= 1e-12 * np.max(np.abs(m.constraint(*x)))


def test_block_kernel_equals_expression_kernel_bit_for_bit(analyses, modules):
    """The buffered block evaluation (ndarrays) and the expression kernel (other arrays)
    compute the same operations in the same order."""
    a, m = analyses["rrprr_3sps"], modules["rrprr_3sps"]
    rng = np.random.default_rng(7)
    x = random_configuration(a, rng, m.BLOCK + 5)

    class Wrapped(np.lib.mixins.NDArrayOperatorsMixin):  # an array type that is not an ndarray
        def __init__(self, v):
            self.v = v

        def __array_ufunc__(self, ufunc, method, *inputs, **kw):
            inputs = [i.v if isinstance(i, Wrapped) else i for i in inputs]
            return Wrapped(getattr(ufunc, method)(*inputs, **kw))

    lazy = m.condition(*[Wrapped(v) for v in x])
    assert isinstance(lazy, Wrapped)
    assert np.array_equal(lazy.v, m.condition(*x))


_ARRAY_DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include "{header}"
int main(void)
{{
    size_t n = {n};
    static double x[{nvar}][{n}], cs[{ntrig}][{n}], out[2][{n}];
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < {nvar}; k++)
            if (scanf("%lf", &x[k][i]) != 1) return 1;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < {ntrig}; k++)
            if (scanf("%lf", &cs[k][i]) != 1) return 1;
    {ident}_condition_n(n, {xs}{params}, out[0]);
    {ident}_condition_trig_n(n, {css}{params}, out[1]);
    for (size_t i = 0; i < n; i++) printf("%.17g %.17g\n", out[0][i], out[1][i]);
    return 0;
}}
"""


@pytest.mark.skipif(CC is None, reason="no C compiler")
@pytest.mark.parametrize("flags", [["-std=c99", "-O2", "-Wall", "-Wextra", "-pedantic", "-Werror"],
                                   ["-O3", "-march=native", "-ffast-math"]])
def test_c_array_entries_agree_with_numpy(flags, analyses, modules, tmp_path):
    """<name>_condition_n and <name>_condition_trig_n against the generated numpy module,
    at -O2 (strict) and with the fast flags (vectorised, fast-math: a looser tolerance)."""
    a, m = analyses["rrprr_3sps"], modules["rrprr_3sps"]
    program = codegen.plan(a)
    fn = program.functions["condition"]
    header = tmp_path / f"{program.identifier}.h"
    codegen.write(header, codegen.c_source(program))
    trig = [g for g in fn.generators if g not in program.parameters]
    n = 257
    driver = _ARRAY_DRIVER.format(
        header=header.name, n=n, nvar=len(program.variables), ntrig=len(trig), ident=program.identifier,
        xs=", ".join(f"x[{k}]" for k in range(len(program.variables))),
        css=", ".join(f"cs[{k}]" for k in range(len(trig))),
        params="".join(f", {v!r}" for v in program.parameters.values()),
    )
    (tmp_path / "driver.c").write_text(driver)
    exe = tmp_path / "driver"
    build = subprocess.run([CC, *flags, "driver.c", "-o", str(exe), "-lm"], capture_output=True, text=True, cwd=tmp_path)
    assert build.returncode == 0, build.stderr
    rng = np.random.default_rng(8)
    x = random_configuration(a, rng, n)
    values = dict(zip(program.variables, x))
    columns = []
    for g in trig:  # cos_<angle>, sin_<angle>, lengths
        kind, _, angle = g.partition("_")
        columns.append(np.cos(values[angle]) if kind == "cos" and angle in values else
                       np.sin(values[angle]) if kind == "sin" and angle in values else values[g])
    text = "\n".join(" ".join(repr(float(v)) for v in row) for row in np.column_stack(x)) + "\n"
    text += "\n".join(" ".join(repr(float(v)) for v in row) for row in np.column_stack(columns)) + "\n"
    run = subprocess.run([str(exe)], input=text, capture_output=True, text=True, check=True)
    got = np.array([[float(t) for t in line.split()] for line in run.stdout.splitlines()])
    ref = m.condition(*x)
    tol = 1e-13 if "-O2" in flags else 1e-9
    assert np.max(np.abs(got[:, 0] - ref)) <= tol * np.max(np.abs(ref))
    assert np.max(np.abs(got[:, 1] - ref)) <= 1e-9 * np.max(np.abs(ref))
