"""Spectral collocation for the whole flight's motion over a phase's natural variable.

A phase of the whole flight (``rocketbook.models.whole``) runs over a variable σ ∈ [-1, 1] that maps
onto its natural variable (the air-column length x, the air's density, the distance up the
launch tube): the gas state is a known function of it, and so is everything that does not
depend on the motion.  What does depend on the motion (the speed V and the heading θ, through
the drag and the turning of the velocity) solves an ODE in σ.  On panels of Gauss-Legendre
nodes the ODE becomes the fixed point

    Y(σ_i) = Y(start of panel) + ∫ G(Y) dσ      (the integral of the node values' interpolant),

solved by Picard iteration over the whole phase at once and vectorised over a batch of rockets.
Picard iteration converges for any Lipschitz right-hand side and any span (its error after k
sweeps is bounded by (L·τ)^k/k!, τ the phase's duration), and for a water rocket's phase
L·τ is well below 1: a handful of sweeps.  Collocation at n Gauss nodes per panel is the
n-stage Gauss-Legendre Runge-Kutta method, of order 2n, with the panel as the step.

Quantities that nothing else depends on (time, position, the energy integrals) are passive:
once the active ones have converged they are integrated once with the same matrices.

A batch may hold two rules (``PairedRule``: the fine and the coarse rule of the error
estimate, the coarse one laid out on the fine one's slots by ``PaddedRule``); every function
here applies each row's own rule.
"""
from __future__ import annotations

import numpy as np
from numpy.polynomial import legendre as _leg


PICARD_TOL = 1e-14
"""A Picard sweep has converged when no active value changes by more than this, relative to
its scale (the largest magnitude it takes over the phase), or when the sweeps contract fast
enough that what the last change leaves to go is below it."""

PICARD_MAX = 400


# --- two rules in one batch ------------------------------------------------------------------
# The error estimate compares every rocket's flight under two rules on the same panels (n and
# fewer nodes).  Run apart, the two flights pay the whole flight's Python and NumPy overhead
# twice, and for a sweep of a few dozen rockets that overhead is nearly all the cost; so both
# run as one batch of twice the rows, the coarse rule laid out on the fine rule's n slots.

class PaddedRule:
    """The m-node Gauss-Legendre rule laid out on n > m slots: the last node repeated, with
    zero weight and no say in the interpolant, so that arrays keep the fine rule's shape.
    The repeated slots carry the same value as the last node (``accumulate`` copies it
    there), so a search along the nodes (``first_root``) sees nothing new; a flight under it
    is the m-node flight to rounding."""

    def __init__(self, m: int, n: int):
        from rocketbook.numerics.gauss import gauss_grid
        if not 2 <= m < n:
            raise ValueError(f"a padded rule needs 2 <= m < n, got m={m}, n={n}")
        base = gauss_grid(m)
        self.n, self.m = n, m
        self.nodes = np.concatenate([base.nodes, np.full(n - m, base.nodes[-1])])
        self.weights = np.concatenate([base.weights, np.zeros(n - m)])
        self.coefficients = np.zeros((n, n))
        self.coefficients[:m, :m] = base.coefficients
        self.cumulative = np.zeros((n, n))
        self.cumulative[:m, :m] = base.cumulative
        self.cumulative[m:, :m] = base.cumulative[-1]
        self.cumulative_t = np.ascontiguousarray(self.cumulative.T)

    def interpolation(self, points) -> np.ndarray:
        """As ``GaussGrid.interpolation``: zero on the repeated slots."""
        points = np.asarray(points, dtype=float)
        vander = _leg.legvander(points.ravel(), self.n - 1).reshape(points.shape + (self.n,))
        return vander @ self.coefficients


class PairedRule:
    """Two rules with the same number of slots over one batch: rows below ``split`` use
    ``first``, the others ``second``.  Row subsets must keep the rows in order
    (:func:`subgrid`), so that each rule's rows stay one contiguous block."""

    def __init__(self, first, second, split: int):
        if first.n != second.n:
            raise ValueError("paired rules need the same number of slots")
        self.first, self.second, self.split, self.n = first, second, int(split), first.n


def subgrid(grid, idx):
    """The rule(s) of the rows ``idx`` (increasing) of a batch under ``grid``."""
    if not isinstance(grid, PairedRule):
        return grid
    idx = np.asarray(idx)
    if idx.size > 1 and np.any(np.diff(idx) <= 0):
        raise ValueError("subgrid needs the rows in increasing order")
    c = int(np.searchsorted(idx, grid.split))
    if c == len(idx):
        return grid.first
    if c == 0:
        return grid.second
    return PairedRule(grid.first, grid.second, c)


def first_rule(grid):
    """The rule of a batch's first row."""
    return grid.first if isinstance(grid, PairedRule) else grid


def _by_rule(grid, fn, *arrays):
    """``fn(rule, *arrays)`` for the rows of each rule of the batch, joined again by rows
    (``fn`` returns one array or a tuple of them)."""
    if not isinstance(grid, PairedRule):
        return fn(grid, *arrays)
    c = grid.split
    one = fn(grid.first, *(a[:c] for a in arrays))
    two = fn(grid.second, *(a[c:] for a in arrays))
    if isinstance(one, tuple):
        return tuple(np.concatenate(pair) for pair in zip(one, two))
    return np.concatenate([one, two])


def nodes(edges: np.ndarray, grid) -> tuple[np.ndarray, np.ndarray]:
    """σ at the Gauss nodes of every panel, (rows, panels, n), and the panels' half-widths
    (rows, panels)."""
    half = (edges[:, 1:] - edges[:, :-1]) / 2
    mid = (edges[:, 1:] + edges[:, :-1]) / 2
    if not isinstance(grid, PairedRule):
        return mid[..., None] + half[..., None] * grid.nodes, half
    sig = np.empty(half.shape + (grid.n,))          # each rule's rows in place, not joined
    c = grid.split
    for rule, sl in ((grid.first, slice(0, c)), (grid.second, slice(c, None))):
        np.multiply(half[sl, :, None], rule.nodes, out=sig[sl])
        sig[sl] += mid[sl, :, None]
    return sig, half


def quadrature(F: np.ndarray, half: np.ndarray, grid) -> np.ndarray:
    """The integral over the whole phase of values F (rows, panels, n, ...) given at the
    nodes: (rows, ...)."""
    def one(rule, F, half):
        w = (half[..., None] * rule.weights).reshape(F.shape[:3] + (1,) * (F.ndim - 3))
        return (F * w).sum(axis=(1, 2))

    return _by_rule(grid, one, F, half)


def accumulate(G: np.ndarray, y0: np.ndarray, half: np.ndarray, grid):
    """Running integrals of the node derivatives G (rows, panels, n, k) from y0 (rows, k):
    the values at the nodes (rows, panels, n, k), at the panel starts (rows, panels, k) and at
    the end of the phase (rows, k).  ``half`` None: G holds the panels' half-widths already
    (dY/dσ times each panel's half-width, as picard's ``scaled`` derivatives give it)."""
    rows, panels, n, k = G.shape
    if half is not None:
        G = G * half[..., None, None]
    # nodes last in memory, each component one block: one matrix product for every row,
    # panel and component, written in place for each rule's rows (no joining copies)
    blocks = np.empty((rows, panels, k, n))
    totals = np.empty((rows, panels, k))
    flat = np.ascontiguousarray(G.swapaxes(2, 3))       # no copy if laid out so already
    if isinstance(grid, PairedRule):
        c = grid.split
        parts = ((grid.first, slice(0, c)), (grid.second, slice(c, rows)))
    else:
        parts = ((grid, slice(0, rows)),)
    for rule, sl in parts:
        _panel_integrals(rule, flat[sl], blocks[sl], totals[sl])
    local = blocks.swapaxes(2, 3)
    ends = y0[:, None, :] + np.cumsum(totals, axis=1)
    starts = ends - totals
    local += starts[:, :, None, :]
    return local, starts, ends[:, -1, :]


def _panel_integrals(grid, flat, blocks, totals):
    """Into ``blocks`` (rows, panels, k, n) and ``totals`` (rows, panels, k): the integrals of
    ``flat`` (rows, panels, k, n: the derivatives, nodes last, the panels' half-widths
    included) from each panel's start to its nodes, and over each whole panel."""
    n = flat.shape[-1]
    if not flat.size:
        return
    np.matmul(flat.reshape(-1, n), grid.cumulative_t, out=blocks.reshape(-1, n))
    np.matmul(flat.reshape(-1, n), grid.weights, out=totals.reshape(-1))
    if isinstance(grid, PaddedRule):
        # The repeated slots hold the last node's integral by construction: copied, since
        # the product computes each slot's row of equal coefficients in an order the BLAS
        # kernel chooses (on some CPUs an ulp apart), and first_root must see no new value.
        blocks[..., grid.m:] = blocks[..., grid.m - 1:grid.m]


GLOBAL_SWEEPS = 80
"""At most this many Picard sweeps over the whole phase at once (while each shrinks the
change by at least 30 %) before falling back to panel by panel."""


def picard(derivative, y0: np.ndarray, half: np.ndarray, grid, floor: np.ndarray,
           describe=None, sequential: bool = False, tol: float | None = None,
           scaled: bool = False):
    """Solve Y' = derivative(Y, p) (d/dσ, at the nodes) from y0 (rows, k) by Picard
    iteration: over the whole phase at once (p is None: Y holds every panel), which needs
    the fewest array operations and converges whenever the phase is short against the
    motion's own time scales (the powered phases); else, or with ``sequential``, panel after
    panel (p the panel, Y its nodes), the Gauss-Legendre Runge-Kutta step solved by fixed
    point, which converges whenever each panel is.

    ``scaled``: ``derivative`` returns dY/dσ times each panel's half-width (the product a
    caller can fold into factors it computes once, instead of one more pass per sweep).
    ``tol``: the fixed point's relative tolerance (default ``PICARD_TOL``; a caller that
    needs fewer digits asks for fewer sweeps).
    ``floor`` (rows, k): the smallest scale each component is judged against.  Returns the
    node values (rows, panels, n, k), the panel starts (rows, panels, k) and the end values
    (rows, k); rows whose fixed point does not settle on some panel get NaN from there on
    (their panels are too long: the caller's error estimate then asks for shorter ones).
    """
    rows, panels = half.shape
    k = y0.shape[1]
    tol = PICARD_TOL if tol is None else tol
    if not sequential:
        Y = np.broadcast_to(y0[:, None, None, :], (rows, panels, grid.n, k))
        scale, last = None, np.inf
        with np.errstate(all="ignore"):
            for sweep in range(GLOBAL_SWEEPS):
                new, starts, end = accumulate(derivative(Y, None), y0,
                                              None if scaled else half, grid)
                if scale is None:
                    scale = np.maximum(np.abs(new).max(axis=(1, 2)), floor)[:, None, None, :]
                # (each row's largest change, then over its scale: the same number, as
                # division by a positive scale keeps the order, with one pass less)
                worst = float(np.max(np.abs(new - Y).max(axis=(1, 2), keepdims=True) / scale))
                Y = new
                if worst <= tol:
                    return Y, starts, end
                # diverging, or contracting too slowly to finish: panel by panel instead
                if not np.isfinite(worst) or (sweep > 4 and worst > 0.7 * last):
                    break
                # a contraction by ρ leaves at most ρ/(1 - ρ) of the last change to go;
                # ρ from the last two sweeps (not the first: it builds the solution up)
                rho = worst / last
                if sweep >= 2 and rho < 0.5 and worst * rho / (1 - rho) <= tol:
                    return Y, starts, end
                last = worst
    Y = np.empty((rows, panels, grid.n, k))
    starts = np.empty((rows, panels, k))
    y = y0
    settle = np.errstate(all="ignore")        # a row that does not settle becomes NaN
    settle.__enter__()
    for p in range(panels):
        h = half[:, p:p + 1]
        Yp = np.broadcast_to(y[:, None, None, :], (rows, 1, grid.n, k))
        scale = None
        for _ in range(PICARD_MAX):
            new, _, end = accumulate(derivative(Yp, p), y, None if scaled else h, grid)
            if scale is None:
                scale = np.maximum(np.abs(new).max(axis=(1, 2)), floor)[:, None, None, :]
            ok = np.abs(new - Yp) <= tol * scale
            Yp = new
            if ok.all():
                break
        if not ok.all():
            # those rows' panels are too long for the fixed point: NaN, so that their
            # error estimate is infinite and the caller halves the panels
            Yp = np.where(ok.all(axis=(1, 2, 3))[:, None, None, None], Yp, np.nan)
            end = np.where(ok.all(axis=(1, 2, 3))[:, None], end, np.nan)
        Y[:, p] = Yp[:, 0]
        starts[:, p] = y
        y = end
    settle.__exit__(None, None, None)
    return Y, starts, y


def interpolate(values: np.ndarray, edges: np.ndarray, sigma: np.ndarray, grid):
    """Values (rows, panels, n, k) at one σ per row (rows,): the panel's polynomial
    interpolant, evaluated there (rows, k)."""
    panel = np.clip(np.sum(edges[:, 1:-1] <= sigma[:, None], axis=1), 0, edges.shape[1] - 2)
    a = np.take_along_axis(edges, panel[:, None], 1)[:, 0]
    b = np.take_along_axis(edges, panel[:, None] + 1, 1)[:, 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        xi = np.where(b > a, 2 * (sigma - a) / (b - a) - 1, 0.0)
    rows = np.arange(values.shape[0])
    basis = _by_rule(grid, lambda rule, x: rule.interpolation(x), xi)     # (rows, n)
    return np.einsum("rn,rnk->rk", basis, values[rows, panel])


def first_root(values: np.ndarray, start: np.ndarray, end: np.ndarray, edges: np.ndarray,
               grid, target: np.ndarray, rising: bool):
    """Where a component first crosses ``target`` (rows,) over a phase, going up (``rising``)
    or down: σ of the crossing (NaN where none) from the node values (rows, panels, n), the
    value at the start (rows,) and at the end (rows,) of the phase.

    The crossing is bracketed between consecutive known values (start, nodes, end), then
    located on the panel's interpolating polynomial: bisection, then Newton steps kept inside
    the bracket, so it is as accurate as the solution itself.
    """
    rows, panels, n = values.shape
    sig, _ = nodes(edges, grid)
    seq_v = np.concatenate([start[:, None], values.reshape(rows, -1), end[:, None]], axis=1)
    seq_s = np.concatenate([edges[:, :1], sig.reshape(rows, -1), edges[:, -1:]], axis=1)
    sign = 1.0 if rising else -1.0
    d = (seq_v - target[:, None]) * sign
    cross = (d[:, :-1] < 0) & (d[:, 1:] >= 0)
    found = cross.any(axis=1)
    k = np.argmax(cross, axis=1)
    lo = np.take_along_axis(seq_s, k[:, None], 1)[:, 0]
    hi = np.take_along_axis(seq_s, k[:, None] + 1, 1)[:, 0]
    # the panel holding the bracket, and its interpolant's Legendre coefficients
    mid = 0.5 * (lo + hi)
    panel = np.clip(np.sum(edges[:, 1:-1] <= mid[:, None], axis=1), 0, panels - 1)
    a = np.take_along_axis(edges, panel[:, None], 1)[:, 0]
    b = np.take_along_axis(edges, panel[:, None] + 1, 1)[:, 0]
    width = np.where(b > a, b - a, 1.0)
    coef = _by_rule(grid, lambda rule, v: v @ rule.coefficients.T,
                    values[np.arange(rows), panel])
    dcoef = _leg.legder(coef.T).T
    t0 = np.nan_to_num(target)

    def f(s):
        xi = 2 * (s - a) / width - 1
        return (_leg.legval(xi, coef.T, tensor=False) - t0) * sign

    for _ in range(8):
        m = 0.5 * (lo + hi)
        up = f(m) >= 0
        hi, lo = np.where(up, m, hi), np.where(up, lo, m)
    s = 0.5 * (lo + hi)
    for _ in range(6):
        xi = 2 * (s - a) / width - 1
        slope = _leg.legval(xi, dcoef.T, tensor=False) * 2 / width * sign
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.nan_to_num(np.where(slope != 0, f(s) / slope, 0.0))
        s = np.clip(s - step, lo, hi)
        if np.all(np.abs(step) <= 1e-15 * width):
            break                          # converged to rounding in every row
    return np.where(found, s, np.nan)
