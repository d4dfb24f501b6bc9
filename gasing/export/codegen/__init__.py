"""Generated code for the closed forms: a numpy module and a C99 header.

The conditions of an :class:`~gasing.singularity.analysis.Analysis` are polynomials in
the cosines and sines of the angle variables, the length variables and the free design
parameters (the engine's normal form, docs/design.md §3). Code generation works on exactly that:

1. the cosine and sine of each angle are computed once, at the top of each function —
   from a single ``tan(θ/2)`` when both are needed (one transcendental call instead of
   two, accurate to a few ulps everywhere);
2. each polynomial is put in a greedy multivariate Horner form (the generator occurring
   in most terms is factored out first; integer contents are pulled out), trying two
   tie-breaks and keeping the cheaper (one tie-break for functions of more than
   ``TIE_BREAK_TERMS`` terms);
3. the expression graph of all outputs of a function is hash-consed, so a common
   subexpression is computed once and named ``_x0, _x1, ...`` in order of evaluation.

Every step is deterministic — sorted polynomial terms, ordered tie-breaks, no set or hash
iteration — so the generated text is byte-identical on every run, whatever
``PYTHONHASHSEED``. Every free symbol of the expressions must be a declared argument
(:class:`CodegenError` names any other). Rendering returns a string; :func:`write` puts
it in a file.

The modules: :mod:`.graph` (the expression graph and the Horner form), :mod:`.plan` (the
:class:`Program`: generators, functions, scheduling), :mod:`.render` (the node renderer
and the header every format shares), :mod:`.python` (the numpy module), :mod:`.c` (the
C99 header), :mod:`.files` (writing a file). A new renderer (as :mod:`gasing.export.octave`)
uses :mod:`.render`'s helpers: ``program_of``, ``renamed``, ``doc_lines``, ``body``.

>>> import gasing
>>> from gasing.export import codegen
>>> program = codegen.plan(gasing.analyze(gasing.models.four_bar()))
>>> program.arguments
('theta1', 'theta2', 'a', 'b', 'c', 'd')
>>> program.operations("condition")
{'add': 1, 'sub': 1, 'mul': 4, 'neg': 0, 'tan': 2, 'sin': 0, 'cos': 0}
"""

from __future__ import annotations

from .c import C_RESERVED, c_definitions, c_source
from .files import write
from .plan import C99_KEYWORDS, FUNCTIONS, MAX_INLINE_DEPTH, TIE_BREAK_TERMS, CodegenError, Function, Program, plan
from .python import BLOCK, PYTHON_OWN, PYTHON_RESERVED, python_source
from .render import header_lines, number, render

__all__ = [
    "CodegenError", "Program", "Function", "plan", "python_source", "c_source", "c_definitions", "header_lines",
    "write", "BLOCK", "number", "render", "FUNCTIONS", "MAX_INLINE_DEPTH", "TIE_BREAK_TERMS", "C99_KEYWORDS",
    "C_RESERVED", "PYTHON_OWN", "PYTHON_RESERVED",
]
