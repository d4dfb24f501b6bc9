"""The derivation's resource budget: term counts checked as they grow, and a memory ceiling.

A derivation can explode: a mechanism written as a long chain with loop closures (Tsai's 3-UPU
as a six-element generating leg) makes polynomials of millions of terms, and python-flint cannot
be interrupted once it multiplies. So the engine checks before each product of ring elements it
forms (:func:`product`) and after it (:func:`result`):

* :data:`TERM_LIMIT` — the terms of one polynomial;
* :data:`PRODUCT_LIMIT` — ``terms(a) × terms(b)`` of one product (its time and its temporary
  memory grow with it);
* :func:`memory_limit` — the process's resident memory, read from ``/proc/self/statm`` (or
  ``resource``) whenever a large polynomial is formed: by default three quarters of the
  physical memory, at most ``GASING_MEMORY_LIMIT`` bytes when that variable is set (``2G``,
  ``500M`` are understood); and, when the process's address space is capped (RLIMIT_AS), its
  size at most 85 % of the cap, so that an allocation inside python-flint never meets the cap
  (flint aborts the process when an allocation fails).

Beyond a limit a :class:`~gasing.errors.TooLargeError` is raised: one line naming where, the size
and the limit, and what to do — a free pose (translations and rotations with variables, every leg
anchored) keeps the polynomials small.
"""

from __future__ import annotations

import os
import resource
from typing import Any

from ..errors import TooLargeError

__all__ = ["TERM_LIMIT", "PRODUCT_LIMIT", "LARGE", "FACTOR_TERMS", "HALF_ANGLE_TERMS", "memory_limit", "address_limit",
           "resident", "product", "result", "factoring_affordable",
           "check_memory"]

#: Terms of one polynomial of the derivation.
TERM_LIMIT = 2_000_000
#: ``terms(a) × terms(b)`` of one product.
PRODUCT_LIMIT = 400_000_000
#: A polynomial at least this large makes the budget look at the process's memory.
LARGE = 5_000

_ADVICE = "use a free pose (translations and rotations with variables, every leg anchored)"
_PAGE = os.sysconf("SC_PAGE_SIZE") if hasattr(os, "sysconf") else 4096


def _parse_bytes(text: str) -> int | None:
    """``"2G"``, ``"500M"``, ``"123456"`` as bytes (None when it does not parse)."""
    text = text.strip().upper().removesuffix("B")
    scale = {"K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}.get(text[-1:], 1)
    digits = text[:-1] if scale > 1 else text
    return int(digits) * scale if digits.isascii() and digits.isdigit() else None


def memory_limit() -> int:
    """The resident memory, in bytes, beyond which a derivation stops (see the module's text)."""
    physical = os.sysconf("SC_PHYS_PAGES") * _PAGE if hasattr(os, "sysconf") else 1 << 33
    limit = int(0.75 * physical)
    given = _parse_bytes(os.environ.get("GASING_MEMORY_LIMIT", ""))
    return min(limit, given) if given else limit


def address_limit() -> int | None:
    """The address-space size, in bytes, beyond which a derivation stops: 85 % of RLIMIT_AS,
    None when the address space is not capped."""
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    return None if soft == resource.RLIM_INFINITY else int(0.85 * soft)


def _statm() -> tuple[int, int] | None:
    """(address-space size, resident size) of the process in bytes, None where unknown."""
    try:
        with open("/proc/self/statm", "rb") as f:
            size, rss = f.read().split()[:2]
        return int(size) * _PAGE, int(rss) * _PAGE
    except (OSError, ValueError):
        return None


def resident() -> int:
    """The process's resident memory in bytes (its peak where the current size cannot be read)."""
    sizes = _statm()
    return sizes[1] if sizes else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def _terms(p: Any) -> int:
    """The number of terms of a ring element (1 for a number)."""
    try:
        return len(p)
    except TypeError:
        return 1


def check_memory(where: str) -> None:
    """Raise when the process's resident memory is beyond :func:`memory_limit`, or its address
    space beyond :func:`address_limit`."""
    used, limit = resident(), memory_limit()
    if used > limit:
        raise TooLargeError(
            f"too large: {where}: the derivation uses {used / 2**20:.0f} MiB of memory, over the limit of "
            f"{limit / 2**20:.0f} MiB (GASING_MEMORY_LIMIT); {_ADVICE}"
        )
    cap, sizes = address_limit(), _statm()
    if cap is not None and sizes is not None and sizes[0] > cap:
        raise TooLargeError(
            f"too large: {where}: the derivation's address space is {sizes[0] / 2**20:.0f} MiB, over "
            f"{cap / 2**20:.0f} MiB (85 % of the process's limit, ulimit -v); {_ADVICE}"
        )


def product(a: Any, b: Any, where: str) -> None:
    """Before ``a * b``: raise when the product is beyond :data:`PRODUCT_LIMIT`."""
    na, nb = _terms(a), _terms(b)
    if na * nb > PRODUCT_LIMIT:
        raise TooLargeError(
            f"too large: {where}: a product of polynomials of {na} and {nb} terms ({na * nb:.3g} term "
            f"products, the limit is {PRODUCT_LIMIT:.3g}); {_ADVICE}"
        )
    if max(na, nb) >= LARGE:
        check_memory(where)


def result(p: Any, where: str) -> Any:
    """After forming ``p``: raise when it has more than :data:`TERM_LIMIT` terms; ``p`` otherwise."""
    n = _terms(p)
    if n > TERM_LIMIT:
        raise TooLargeError(f"too large: {where}: a polynomial of {n} terms (the limit is {TERM_LIMIT}); {_ADVICE}")
    if n >= LARGE:
        check_memory(where)
    return p


#: Terms of the largest polynomial factored in the quotient ring (its half-angle form factored
#: by FLINT, which cannot be interrupted). Measured on this project's 2-core machine under load
#: (benchmarks/bench_factor.py's cases; products of the 120° 3-UPU wrist's factors, three angles
#: of degree 10-14): 1,598 terms 0.25 s CPU, 2,370 terms 0.43 s, 5,159 terms (a 20,819-term
#: half-angle form) 1.8-5.1 s. Beyond this a factor keeps its polynomial-ring factorisation.
FACTOR_TERMS = 6_000
#: Terms of the largest half-angle form (a polynomial in tan(θ/2)) factored or divided.
HALF_ANGLE_TERMS = 60_000


def factoring_affordable(terms: int, what: str = "a factorisation", half_angle_terms: int | None = None) -> bool:
    """Whether factoring (or dividing, or taking the square root of) a polynomial of ``terms``
    terms in the quotient ring is within the budget: :data:`FACTOR_TERMS` terms, a half-angle
    form of at most :data:`HALF_ANGLE_TERMS` terms when it is known, and the process's memory
    below :func:`memory_limit` (checked for large polynomials). Beyond it the caller keeps the
    polynomial-ring factorisation (complete there; the quotient ring's may be finer), it does
    not fail: ``what`` names the step for the memory check's message."""
    if terms > FACTOR_TERMS or (half_angle_terms is not None and half_angle_terms > HALF_ANGLE_TERMS):
        return False
    if terms >= LARGE:
        try:
            check_memory(f"factoring: {what} of {terms} terms")
        except TooLargeError:
            return False
    return True
