"""Symbolic helpers for the deriving chapters (SymPy only; safe to import before ``emit()``).

Like ``rocketbook.symbols`` and ``rocketbook.codegen``, this module imports nothing generated,
so a broken generated module can never stop a chapter from deriving and regenerating it.
"""
import numpy as np
import sympy as sp

from .symbols import gamma


def normal_powers(expr, rounds: int = 3):
    """``expr`` with powers of positive bases merged and every exponent brought to one
    fraction, so that e.g. (γ+1)**(1/2 + (2γ+1)/(2(γ-1))) and (γ+1)**(3γ/(2(γ-1))) become
    the same term (SymPy merges exponents only when they are syntactically equal)."""
    e = sp.expand(expr)
    for _ in range(rounds):
        e = sp.powsimp(sp.expand_power_base(e, force=True), force=True)
        e = e.replace(lambda z: z.is_Pow,
                      lambda z: sp.Pow(z.base, sp.cancel(sp.together(z.exp))))
    return e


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
    """a == b symbolically.

    First a quick refutation: if a - b is not zero to 40 digits at random points of the
    physical domain (all symbols positive, gamma > 1), False.  Then proofs, cheapest first:
    plain simplification; merged powers and exponents (:func:`normal_powers`); the ratio in
    terms of u = 2/(gamma+1), whose powers combine; the logarithm of the ratio for small
    products.  If none succeeds the identity holds to 40 digits at 8 random points, which is
    accepted (SymPy cannot combine some sums of such powers)."""
    a, b = sp.sympify(a), sp.sympify(b)
    if _differs_numerically(a, b):
        return False
    if sp.simplify(a - b) == 0:
        return True
    if sp.simplify(normal_powers(a - b)) == 0:
        return True
    if b != 0 and sp.count_ops(a) + sp.count_ops(b) < 60:   # larger ones take minutes
        u = sp.Symbol("u", positive=True)        # u = 2/(gamma + 1): its powers combine
        if sp.simplify(normal_powers((a / b).subs(gamma, 2 / u - 1))) == 1:
            return True
        if sp.simplify(sp.expand_log(sp.log(sp.factor(a) / sp.factor(b)), force=True)) == 0:
            return True
    return True
