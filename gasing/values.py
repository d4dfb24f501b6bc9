"""Values given to gasing from outside — the API and the command line — checked once.

A configuration or parameter value is a number (``int``, ``float``, a numpy or sympy
real) or a string in the safe expression language of :mod:`gasing.mechanism.expr`
(``"pi/4"``, ``"sqrt(2)/2"``; never evaluated as Python). It must be finite and at most
:data:`VALUE_LIMIT` in magnitude: the numeric tests (SVD in double precision against a
relative tolerance) cannot tell a singular configuration from a regular one beyond that.

>>> number("pi/4", "theta1")
0.7853981633974483
>>> number(float("nan"), "theta1")
Traceback (most recent call last):
...
gasing.errors.ConfigurationError: theta1: expected a finite number, got nan
>>> number(1e200, "d3")
Traceback (most recent call last):
...
gasing.errors.ConfigurationError: d3: 1e+200 is out of range; values are finite with magnitude at most 1e+06
"""

from __future__ import annotations

import contextlib
import functools
import math
import numbers
import os
import stat
import sys
from collections.abc import Iterator
from typing import IO, TYPE_CHECKING, Any

from .errors import ArgumentTypeError, ConfigurationError, MechanismError
from .text import describe, printable, shorten

if TYPE_CHECKING:
    import sympy as sp

    from .mechanism.model import Mechanism

__all__ = ["VALUE_LIMIT", "GEOMETRY_LIMIT", "exact", "number", "tolerance", "check_mechanism", "check_magnitudes", "check_closures", "check_axes",
           "input_path", "open_input", "read_input",
           "check_arrays", "as_float"]

#: Largest magnitude of a configuration value given from outside.
VALUE_LIMIT = 1e6
#: Largest magnitude of a design parameter or of a number in a mechanism's geometry: the
#: derivation tests screws for independence in double precision, and a screw's moment grows
#: with the distances (express a mechanism in metres, not micrometres).
GEOMETRY_LIMIT = 1e4


def exact(value: object, what: str, limit: float = VALUE_LIMIT) -> sp.Expr:
    """A value as an exact sympy number (a string is parsed by the safe expression
    language); raises :class:`ConfigurationError` for a value that is not a finite real
    number within ``limit`` (:data:`VALUE_LIMIT`), :class:`ArgumentTypeError` for another type."""
    import numpy as np  # here, not at import: the command line imports this module
    import sympy as sp

    from .mechanism import expr

    if isinstance(value, (bool, np.bool_)):
        raise ArgumentTypeError(f"{what}: expected a number or an expression such as pi/4, got {value!r}")
    if isinstance(value, str):
        try:
            parsed = expr.parse(value.strip())
        except expr.ExpressionError as e:
            raise ConfigurationError(f"{what}={shorten(value)}: {e}") from None
        if not (parsed.is_number and parsed.is_real):
            raise ConfigurationError(f"{what}={shorten(value)}: not a real number")
        _check_range(float(parsed), what, limit)
        return parsed
    if isinstance(value, sp.Basic):
        if not (value.is_number and value.is_real):
            raise ConfigurationError(f"{what}: expected a real number, got {shorten(value)}")
        _check_range(float(value), what, limit)
        return value
    if isinstance(value, np.ndarray) and value.shape == ():
        value = value.item()
    if isinstance(value, numbers.Integral):
        i = int(value)
        _check_range(float(i) if abs(i) < 2**1024 else math.inf, what, limit)
        return sp.Integer(i)
    if isinstance(value, numbers.Real):
        x = float(value)
        _check_range(x, what, limit)
        return sp.Rational(repr(x))
    raise ArgumentTypeError(
        f"{what}: expected a number or an expression such as pi/4, got {shorten(type(value).__name__)}"
    )


def as_float(value: Any) -> float:
    """``float(value)``, with a real beyond double precision (an int of 400 digits, a huge
    Fraction) as ±inf instead of an OverflowError: range checks then name it."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def number(value: object, what: str, limit: float = VALUE_LIMIT) -> float:
    """A value as a float (see :func:`exact`)."""
    if isinstance(value, (float, int)) and not isinstance(value, bool):
        x = float(value) if not isinstance(value, int) or abs(value) < 2**1024 else math.inf
        _check_range(x, what, limit)
        return x
    return float(exact(value, what, limit))


def _check_range(x: float, what: str, limit: float = VALUE_LIMIT) -> None:
    if not math.isfinite(x):
        raise ConfigurationError(f"{what}: expected a finite number, got {x}")
    if abs(x) > limit:
        raise ConfigurationError(
            f"{what}: {x:g} is out of range; values are finite with magnitude at most {limit:g}"
        )


#: Smallest relative singular-value tolerance accepted: the rank test's floating-point
#: noise is ~1e-16 relative, so below 1e-14 even an exactly singular configuration (a zero
#: condition) would be reported regular.
MIN_TOLERANCE = 1e-14


def tolerance(value: object, what: str = "tol") -> float:
    """A relative singular-value tolerance: a number in [MIN_TOLERANCE, 1)."""
    if isinstance(value, bool) or type(value).__name__ == "bool_" or not isinstance(value, numbers.Real):
        raise ArgumentTypeError(f"{what}: expected a number between {MIN_TOLERANCE:g} and 1, got {shorten(repr(value))}")
    x = as_float(value)
    if not (MIN_TOLERANCE <= x < 1.0):
        raise ConfigurationError(
            f"{what}: expected a number between {MIN_TOLERANCE:g} and 1 (1 excluded; below {MIN_TOLERANCE:g} "
            f"floating-point noise hides every singularity), got {x:g}"
        )
    return x


def check_mechanism(mechanism: object, numeric: object) -> None:
    """What :func:`gasing.analyze` accepts: a Mechanism whose names are identifiers and whose
    numbers are in range (:func:`check_magnitudes`), and ``numeric`` a bool."""
    import numpy as np  # here, not at import: the command line imports this module

    from .mechanism.model import Mechanism

    if not isinstance(mechanism, Mechanism):
        if isinstance(mechanism, str):
            name = repr(mechanism) if len(mechanism) <= 40 else "name"
            hint = f"; for a bundled mechanism use gasing.models.bundled({name}), for a spec file gasing.read_spec(path).mechanism"
        elif hasattr(mechanism, "mechanism") and isinstance(mechanism.mechanism, Mechanism):
            hint = "; a spec's mechanism is spec.mechanism"
        else:
            hint = "; see gasing.models.bundled(name) or gasing.read_spec(path)"
        raise ArgumentTypeError(f"analyze: expected a gasing.Mechanism, got {describe(mechanism)}{hint}")
    if not isinstance(numeric, (bool, np.bool_)):
        raise ArgumentTypeError(f"analyze: numeric must be True or False, got {describe(numeric)}")
    for what, names in (("variable", [v.name for v in mechanism.variables]),
                        ("parameter", [p.name for p in mechanism.parameters])):
        for n in names:
            if not n.isidentifier():
                raise MechanismError(
                    f"mechanism {shorten(repr(mechanism.name))}: {what} name {shorten(repr(n))} is not a name "
                    "(letters, digits and _, not starting with a digit)"
                )
    check_magnitudes(mechanism)
    check_axes(mechanism)
    check_closures(mechanism)


#: Shortest axis accepted: an axis gives a direction, and one shorter than the reciprocal
#: of :data:`GEOMETRY_LIMIT` would reach the double-precision screening of the screws as a
#: zero (reported as dependent joints instead of what it is).
MIN_AXIS = 1 / GEOMETRY_LIMIT


def check_axes(mechanism: Mechanism) -> None:
    """Every numeric axis (a joint's, a chain element's) at least :data:`MIN_AXIS` long at
    the parameters' values, else a :class:`MechanismError` naming it: "axis too short"."""
    import sympy as sp

    defaults = {p: sp.sympify(v) for p, v in mechanism.parameters.items()}
    where = f"mechanism {shorten(repr(mechanism.name))}"
    owners: list[tuple[str, object]] = [(f"chain element {k + 1}", el) for k, el in enumerate(mechanism.chain)]
    owners += [(f"joint {j.name}", j) for j in mechanism.chain_dummies]
    owners += [(f"leg {leg.name} joint {j.name}", j) for leg in mechanism.legs for j in leg.joints]
    for what, owner in owners:
        axes = [getattr(owner, "axis", None)] + list(getattr(owner, "axes", None) or ())
        for axis in axes:
            if not isinstance(axis, tuple) or len(axis) != 3:
                continue  # none, LEG or a cross product
            try:
                xs = [abs(complex(sp.sympify(c).xreplace(defaults))) for c in axis]
            except (TypeError, ValueError, OverflowError):
                continue  # symbolic (a variable in it): the derivation checks it
            top = max(xs)
            length = top * math.sqrt(sum((x / top) ** 2 for x in xs)) if top > 0 else 0.0
            if length < MIN_AXIS:
                raise MechanismError(
                    f"{where}: {printable(shorten(what))}: axis too short (length {length:.3g}); an axis is a "
                    f"direction of length at least {MIN_AXIS:g}, such as [0, 0, 1]"
                )


def check_closures(mechanism: Mechanism) -> None:
    """A closure given as an expression must involve a configuration variable: a constant
    one (``expression = "1"``) holds nowhere, or (zero) everywhere, and is a mistake."""
    variables = {v.symbol for v in mechanism.variables}
    for closure in mechanism.closures:
        if isinstance(closure, tuple):
            label, expr = closure
            if not (getattr(expr, "free_symbols", set()) & variables):
                raise MechanismError(
                    f"mechanism {shorten(repr(mechanism.name))}: closure {shorten(repr(label))}: the expression "
                    f"{shorten(str(expr), 60)} involves no configuration variable, so it holds "
                    f"{'everywhere' if expr == 0 else 'nowhere' if expr.is_number else 'everywhere or nowhere'}; "
                    "a closure relates the variables"
                )


def check_magnitudes(mechanism: Mechanism) -> None:
    """Parameter defaults and the numbers in the geometry within :data:`GEOMETRY_LIMIT`:
    beyond it the double-precision checks of the derivation (independent screws) and of a
    configuration cannot be trusted, and would give a wrong diagnosis instead of an error."""
    import sympy as sp

    where = f"mechanism {shorten(repr(mechanism.name))}"
    for p, v in mechanism.parameters.items():
        try:
            number(sp.sympify(v), f"parameter {p.name}", GEOMETRY_LIMIT)
        except (ConfigurationError, ArgumentTypeError) as e:
            raise MechanismError(f"{where}: {e}") from None
    items = tuple((p, sp.sympify(v)) for p, v in mechanism.parameters.items())
    for expr in mechanism.expressions():
        problem = _magnitude_problem(sp.sympify(expr), items)
        if problem is not None:
            raise MechanismError(f"{where}: {problem}")


@functools.lru_cache(maxsize=4096)
def _magnitude_problem(expr: Any, items: tuple[tuple[Any, Any], ...]) -> str | None:
    """What is out of range in one geometry expression at the parameter values ``items``, or
    None (a pure function of sympy values: kept, so that a mechanism checked again is quick)."""
    import sympy as sp

    for n in expr.atoms(sp.Number):
        if not n.is_finite or abs(n) > GEOMETRY_LIMIT:
            return (f"the number {shorten(sp.sstr(n), 40)} in the geometry is out of range; numbers are "
                    f"finite with magnitude at most {GEOMETRY_LIMIT:g} (scale the mechanism)")
    value = expr.xreplace(dict(items)) if expr.free_symbols else expr
    if value.is_number and not expr.is_Number:  # an expression of the parameters, evaluated
        try:
            x = abs(complex(value))
        except (OverflowError, TypeError, ValueError):
            x = math.inf
        if not x <= GEOMETRY_LIMIT:
            return (f"the geometry value {shorten(sp.sstr(expr), 60)} is {x:.3g} at the parameters' values, "
                    f"out of range; geometry values are at most {GEOMETRY_LIMIT:g} in magnitude (scale the mechanism)")
    return None


# -- input files -------------------------------------------------------------------------


def input_path(path: object, what: str, error: type[Exception] = ArgumentTypeError) -> str:
    """A file name given from outside as a string: a ``str`` or ``os.PathLike`` of one
    (``"-"`` is stdin); anything else (None, a number, bytes) raises :class:`ArgumentTypeError`."""
    if isinstance(path, os.PathLike):
        path = os.fspath(path)
    if not isinstance(path, str):
        raise ArgumentTypeError(f"{what}: expected a file name (str or os.PathLike), got {describe(path)}")
    if not path:
        raise error(f"{what}: empty file name")
    return path


@contextlib.contextmanager
def open_input(path: str, limit: int, what: str, error: type[Exception]) -> Iterator[_Capped]:
    """A binary stream of the input file ``path`` (``"-"``: stdin). Only a regular file (or
    stdin) is read: a FIFO, a device or a folder raises ``error`` before anything is read (a
    FIFO would block, ``/dev/zero`` never ends); a file larger than ``limit`` bytes raises
    ``error`` naming the size and the limit. ``OSError`` propagates for a file that cannot
    be opened."""
    name = printable(shorten(path))
    if path == "-":
        yield _Capped(sys.stdin.buffer, limit, f"{what} from stdin", error)
        return
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))  # a FIFO: no wait
    except ValueError:  # a NUL character in the name
        raise error(f"{name}: not a valid file name") from None
    except OSError as e:
        raise OSError(e.errno, e.strerror, name) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            kind = ("a FIFO" if stat.S_ISFIFO(info.st_mode) else "a device" if stat.S_ISCHR(info.st_mode)
                    or stat.S_ISBLK(info.st_mode) else "a folder" if stat.S_ISDIR(info.st_mode) else "not a regular file")
            raise error(f"{name}: {kind}; a {what} must be a regular file (or - for stdin)")
        if info.st_size > limit:
            raise error(f"{name}: {info.st_size} bytes, larger than the limit of {limit} bytes for a {what}")
        os.set_blocking(fd, True)
        stream = os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise
    with stream:
        yield _Capped(stream, limit, f"{what} {name}", error)


def read_input(path: str, limit: int, what: str, error: type[Exception]) -> bytes:
    """The whole of the input file ``path`` (see :func:`open_input`), at most ``limit`` bytes."""
    with open_input(path, limit, what, error) as f:
        return f.read()


class _Capped:
    """A binary stream that raises ``error`` once more than ``limit`` bytes are read (a
    file that grew after it was checked, or stdin)."""

    def __init__(self, stream: IO[bytes], limit: int, what: str, error: type[Exception]) -> None:
        self.stream, self.limit, self.what, self.error, self.count = stream, limit, what, error, 0

    def _counted(self, data: bytes) -> bytes:
        self.count += len(data)
        if self.count > self.limit:
            raise self.error(f"{self.what}: larger than the limit of {self.limit} bytes")
        return data

    def read(self, size: int = -1) -> bytes:
        """Up to ``size`` bytes (all, at most ``limit`` + 1 read, when -1)."""
        room = self.limit + 1 - self.count
        return self._counted(self.stream.read(room if size < 0 else min(size, room)))

    def readline(self, size: int = -1) -> bytes:
        """One line, read no further than ``limit`` + 1 bytes in all."""
        room = self.limit + 1 - self.count
        return self._counted(self.stream.readline(room if size < 0 else min(size, room)))

    def readable(self) -> bool:
        return True


def check_arrays(args: object, what: str) -> None:
    """The arguments of a numeric function (:meth:`gasing.Analysis.lambdify`'s): numbers or
    arrays of numbers. A string, bytes, None, a mapping, an object that is no number or an
    array of strings or objects raises :class:`ArgumentTypeError` naming the argument, an
    integer beyond double precision a :class:`ConfigurationError`; other array types (dask,
    anything with ``__array__``) pass unread."""
    import numpy as np

    for k, a in enumerate(args if isinstance(args, (list, tuple)) else [args]):
        bad = a is None or isinstance(a, (str, bytes, dict, set, frozenset)) or not (
            isinstance(a, (numbers.Number, list, tuple, np.ndarray, np.generic)) or hasattr(a, "__array__"))
        if isinstance(a, numbers.Integral) and not isinstance(a, (bool, np.bool_)) and abs(int(a)) >= 2**1024:
            raise ConfigurationError(f"{what}: argument {k + 1} is beyond double precision, got {describe(a)}")
        if not bad and isinstance(a, (list, tuple)):
            a = np.asarray(a)
        if not bad and isinstance(a, np.ndarray):
            bad = a.dtype.kind not in "biufc"
        if bad:
            raise ArgumentTypeError(f"{what}: argument {k + 1} must be a number or an array of numbers, got {describe(a)}")
