"""Symbolic helpers for the deriving chapters (SymPy only; safe to import before ``emit()``).

Like ``rocketbook.symbolic.symbols`` and ``rocketbook.symbolic.codegen``, this module imports nothing generated,
so a broken generated module can never stop a chapter from deriving and regenerating it.
"""
import numpy as np
import sympy as sp

from rocketbook.symbolic.symbols import gamma


def _differs_numerically(a, b, points: int = 8, digits: int = 40) -> bool:
    """True when a - b is not zero to ``digits`` digits at some random point of the physical
    domain (every symbol positive, gamma > 1), evaluated with mpmath at ``digits`` + 10
    digits (exact rational powers would make SymPy factor huge integers)."""
    import mpmath

    rng = np.random.default_rng(0)
    syms = sorted(a.free_symbols | b.free_symbols, key=str)
    modules = [{"expm1": mpmath.expm1, "log1p": mpmath.log1p}, "mpmath"]
    fa, fb = (sp.lambdify(syms, e, modules=modules) for e in (a, b))
    with mpmath.workdps(digits + 10):
        for _ in range(points):
            vals = [mpmath.mpf(int(rng.integers(1, 10**6))) / 10**5 for _ in syms]
            if gamma in syms:
                vals[syms.index(gamma)] = 1 + mpmath.mpf(int(rng.integers(1, 10**6))) / 10**6
            va, vb = fa(*vals), fb(*vals)
            if abs(va - vb) > mpmath.mpf(10)**-digits * max(abs(va), abs(vb), 1):
                return True
    return False


def equal(a, b):
    """a == b as an identity of the physical domain.

    SymPy cannot combine many sums of powers such as (2/(γ+1))**(1/(γ-1)) even when they are
    equal, so the chapters test an identity the way a careful hand check would, only far
    more strictly: a - b must vanish to 40 digits (computed at 50) at 8 random points of the
    domain (every symbol positive, γ > 1).  A wrong identity fails at once; one that is
    right to 40 digits at 8 independent points is not a coincidence.  (Chapters assert with
    ``sp.simplify(...) == 0`` where SymPy can prove an identity outright.)"""
    a, b = sp.sympify(a), sp.sympify(b)
    return not _differs_numerically(a, b)
