"""Gauss-Legendre rules on [-1, 1]: nodes, weights, the running-integral matrix (exact for
polynomials of degree < n), interpolation; and where a sampled function first crosses zero.
A fixed n x n matrix gives the running integral at every node, so that on each panel the
nested integrals of a phase are a few matrix products."""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from numpy.polynomial import legendre as _leg


class GaussGrid:
    """Gauss-Legendre nodes on [-1, 1] with running-integral and interpolation matrices."""

    def __init__(self, n: int):
        if n < 2:
            raise ValueError("n must be at least 2")
        self.n = n
        self.nodes, self.weights = _leg.leggauss(n)
        # Legendre-series coefficients of the interpolant from its values at the nodes
        # (coefficients @ values); public because callers evaluate interpolants row by row.
        vander = _leg.legvander(self.nodes, n - 1)
        self.coefficients = np.linalg.inv(vander)
        # Running integral from -1: integrate each Lagrange basis polynomial.
        basis_int = _leg.legint(self.coefficients, lbnd=-1, axis=0)   # (n+1, n) coefficients
        self.basis_int = basis_int
        self.cumulative = _leg.legvander(self.nodes, n) @ basis_int   # (n, n)
        self.cumulative_t = np.ascontiguousarray(self.cumulative.T)   # values @ cumulative_t

    def running(self, points) -> np.ndarray:
        """Rows mapping values at the nodes to the running integral of their interpolant
        from -1 to each of ``points`` (a vector in [-1, 1]): shape (len(points), n)."""
        points = np.asarray(points, dtype=float)
        return _leg.legvander(points, self.n) @ self.basis_int

    def interpolation(self, points) -> np.ndarray:
        """Rows mapping values at the nodes to the interpolant at ``points`` (in [-1, 1]).

        The result has shape ``points.shape + (n,)``: for a vector of points it is a matrix;
        for one point per batch row, multiply elementwise with the row's values and sum.
        """
        points = np.asarray(points, dtype=float)
        vander = _leg.legvander(points.ravel(), self.n - 1).reshape(points.shape + (self.n,))
        return vander @ self.coefficients


def falling_zero(values, derivative, grid):
    """σ where the interpolant of ``values`` (rows at the nodes) first falls through 0.

    Newton's method on the interpolants of the values and of their derivative d/dσ (also
    given at the nodes), from the last node before the first non-positive one that follows
    the largest value (from the last node if none is non-positive: the zero lies between it
    and σ = 1); one σ per row.  Used for the highest point reached during a burn (V = 0).
    """
    values = np.atleast_2d(values)
    # the first non-positive node after the highest one (V may rise before it falls)
    top = np.argmax(values, axis=-1)
    after = (values <= 0) & (np.arange(values.shape[-1]) >= top[:, None])
    k = np.where(after.any(axis=-1), np.argmax(after, axis=-1), values.shape[-1])
    s = grid.nodes[np.clip(k - 1, 0, values.shape[-1] - 1)]
    c_val = grid.coefficients @ np.atleast_2d(values).T      # Legendre coefficients, (n, rows)
    c_der = grid.coefficients @ np.atleast_2d(derivative).T
    for _ in range(40):
        with np.errstate(divide="ignore", invalid="ignore"):
            step = _leg.legval(s, c_val, tensor=False) / _leg.legval(s, c_der, tensor=False)
        step = np.where(np.isfinite(step), step, 0.0)
        s = np.clip(s - step, -1.0, 1.0)
        if np.all(np.abs(step) < 1e-15):
            break
    return s


def running_integral_at(density, s, grid):
    """∫ density dσ from -1 to s, one s per row, from the density's values at the nodes."""
    coef = _leg.legint(grid.coefficients @ np.atleast_2d(density).T, lbnd=-1)
    return _leg.legval(s, coef, tensor=False)


@lru_cache(maxsize=None)
def gauss_grid(n: int) -> GaussGrid:
    """Cached :class:`GaussGrid` (building one costs a matrix inverse)."""
    return GaussGrid(n)


def first_crossing(fun, a, b, samples: int = 64, iterations: int = 60):
    """Where ``fun`` first becomes positive on [a, b], for a batch of intervals.

    ``fun(x)`` is vectorised over arrays shaped like ``a`` with a trailing sample axis.
    Returns (x_cross, found): ``x_cross`` is ``a`` where ``fun(a) > 0`` already, the located
    crossing (to ~1e-15 relative) where one exists, and ``b`` with ``found`` False where ``fun``
    stays <= 0 on every sample.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    s = np.linspace(0.0, 1.0, samples)
    xs = a[..., None] + (b - a)[..., None] * s
    positive = fun(xs) > 0
    found = positive.any(axis=-1)
    k = np.argmax(positive, axis=-1)
    lo = np.take_along_axis(xs, np.maximum(k - 1, 0)[..., None], -1)[..., 0]
    hi = np.take_along_axis(xs, k[..., None], -1)[..., 0]
    already = found & (k == 0)
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        up = fun(mid[..., None])[..., 0] > 0
        hi = np.where(up, mid, hi)
        lo = np.where(up, lo, mid)
    x = np.where(already, a, np.where(found, hi, b))
    return x, found
