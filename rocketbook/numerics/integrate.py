"""Integrators shared by the models: nested spectral quadrature with an error estimate.

The paper's powered phases are *one-dimensional*: for the water rocket the surface speed
dx/dt = f(x) (2-2′) and the acceleration a(x) (3-1′) depend on the water position x alone; for
the gas rocket the pressure is a closed-form function of the vessel density ρ (chapter 5), so
dρ/dt and dV/dt depend on ρ alone.  Time, velocity and height are therefore nested integrals
over one variable q,

    t(q) = ∫ dq/q̇,   V(q) = ∫ a dq/q̇,   X(q) = ∫ V dq/q̇,

and no step-by-step time integration is needed.

How the integrals are evaluated
-------------------------------
A powered phase is a sequence of :class:`Phase` objects in time order (pad, flight; choked,
subsonic), each with a *base map* σ ∈ [-1, 1] → q chosen to remove the singularity it is known
to meet (e.g. x = x_e - w², which cancels the square-root zero of the jet speed).  Each phase
is cut into *panels*, graded geometrically towards any end near which the model says the
integrands have a singular point (a pole of 1/M just beyond the end of the water, the branch
point x = 0, ...), so that on every panel the integrands are analytic well beyond the panel
(Bernstein-ellipse parameter ≥ 3 + √8 for a real singular point).  On each panel the
integrands are sampled at n Gauss-Legendre nodes; a fixed n×n matrix gives the running
integral at every node (exact for polynomials of degree < n), and the panels are chained.  A
whole batch of rockets is a handful of array operations.

The error estimate (:func:`converge`): every quantity is computed twice, with :data:`NODES`
and with :data:`COARSE_NODES` nodes on the same panels; the difference estimates the error
of the coarser result, and so bounds that of the finer one, which is returned.  Rockets whose
estimate exceeds :data:`TOLERANCE` are recomputed with every panel halved, and compared with
their previous result, again and again up to :data:`MAX_LEVEL` halvings; if that is not
enough, :class:`ConvergenceError` names the rocket.  No result leaves without an estimate.

``first_crossing`` locates where a sampled function first changes sign, by bisection.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import numpy as np
from numpy.polynomial import legendre as _leg

NODES = 16
"""Gauss-Legendre nodes per panel."""

COARSE_NODES = 12
"""Nodes per panel of the result the first error estimate compares with (:func:`converge`):
the same panels, fewer nodes, so that the estimate costs three quarters of a result, not
two results."""

TOLERANCE = 1e-11
"""Largest accepted error estimate, relative to each quantity's scale (see :func:`converge`).
The estimate is the difference between a result and a coarser one (fewer nodes, or panels
twice as large), so it bounds the error of the returned (finer) result with a wide margin;
the models promise :data:`CONTRACT`."""

MAX_LEVEL = 10
"""Most halvings of every panel before :class:`ConvergenceError` is raised."""

CONTRACT = 1e-9
"""What the models promise: the relative error of every burnout and apex value, each against
its scale (see :func:`scales`), over :data:`DOMAIN`.  tests/test_properties.py checks it
against independent time-stepping solutions; chapter 6 states it and shows the hardest cases."""

DOMAIN = dict(p0_bar=20, fill_lo=0.01, fill_hi=0.99, ratio=1e4, nozzle=0.5, gamma_lo=1.05,
              gamma_hi=1.67)
"""Where :data:`CONTRACT` holds: initial pressures up to 20 bar and any outside pressure down
to vacuum; water fractions 0.01-0.99; mass ratios (start over dry) up to 10⁴; nozzles up to
half the bottle's cross-section (for the gas rocket: half of V0^(2/3)); γ from 1.05 to 1.67."""

QUANTITIES = ("burnout_t", "burnout_velocity", "burnout_height", "apex_t", "apex_height")
"""The results every model reports and :func:`converge` estimates."""


class ConvergenceError(RuntimeError):
    """The quadrature could not meet its accuracy target for some rocket."""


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
        self.cumulative = _leg.legvander(self.nodes, n) @ basis_int   # (n, n)
        self.cumulative_t = np.ascontiguousarray(self.cumulative.T)   # values @ cumulative_t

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


# --- panels ----------------------------------------------------------------------------------

GRADING = 2.0
"""How much longer than its distance to the nearest singular point the last panel towards it
may be (Bernstein-ellipse parameter 2 + √3 ≈ 3.7 for a real singular point at 2.0); the error
estimate catches what that leaves, panel halving mends it."""


def graded_edges(left, right, pieces: int = 1, most: int = 48) -> np.ndarray:
    """Panel edges in σ ∈ [-1, 1], one row per rocket, graded towards singular ends.

    ``left``/``right`` (rows,) are the distances of the nearest singular point of the
    integrands beyond the σ = -1 / σ = +1 end, in units of the phase's span in its base
    variable (``inf``: none).  Towards an end at relative distance d the panels halve in
    length until the last is no longer than :data:`GRADING` times d, so every panel sees its
    nearest singular point at least 1/GRADING of its own length away.  ``pieces`` first cuts the phase into that many equal
    panels.  Every row gets the same number of edges (repeated edges make empty panels, which
    contribute nothing), so a batch stays one array.
    """
    n_l, n_r = _halvings(left, most), _halvings(right, most)
    rows = n_l.shape[0]
    u = [np.zeros(rows), np.ones(rows)]
    u += [np.full(rows, k / pieces) for k in range(1, pieces)]
    for k in range(1, int(n_l.max(initial=0)) + 1):
        u.append(np.where(k <= n_l, 0.5**k, 0.0))
    for k in range(1, int(n_r.max(initial=0)) + 1):
        u.append(np.where(k <= n_r, 1 - 0.5**k, 1.0))
    return 2 * np.sort(np.stack(u, axis=1), axis=1) - 1


def _halvings(distance, most: int) -> np.ndarray:
    """How many times a panel ending at relative ``distance`` from a singular point halves
    (0 with none nearby, at most ``most``; a NaN distance counts as none)."""
    # "no singular point" may be huge: (its 1/d is 0, log2 -inf, and unused)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        d = np.asarray(distance, dtype=float) * GRADING
        n = np.ceil(np.log2(1 / np.maximum(d, 2.0**-most)))
    return np.where(d < 1, np.minimum(n, most), 0).astype(int)


def refine(edges: np.ndarray, level: int) -> np.ndarray:
    """Each panel between ``edges`` (rows, E) cut into 2**level equal panels."""
    if level == 0:
        return edges
    k = 2**level
    lo, hi = edges[:, :-1], edges[:, 1:]
    frac = np.arange(k) / k
    inner = lo[..., None] + (hi - lo)[..., None] * frac          # (rows, E-1, k)
    return np.concatenate([inner.reshape(len(edges), -1), edges[:, -1:]], axis=1)


@dataclass
class Phase:
    """One stretch of a powered phase, in one base variable.

    ``base(σ)`` maps σ ∈ [-1, 1] (array (rows, m)) to the model's variable q and dq/dσ;
    ``state(q, σ)`` returns (dq/dt, dV/dt) there (σ too, so that a model can compute small
    differences such as x_e - x exactly from the map; the acceleration is ignored while
    ``pad``: the rocket rests on its pad); ``left``/``right`` are the relative distances of singular points
    beyond its ends (see :func:`graded_edges`); ``pieces`` a number of equal first cuts;
    ``tag`` whatever the model wants back in the dense output (e.g. "choked"); ``cuts`` the
    σ of its :func:`turning_points` when the model already knows them (they do not depend on
    the level of refinement), else they are found.
    """

    base: Callable
    state: Callable
    pad: bool
    left: np.ndarray
    right: np.ndarray
    pieces: int = 1
    tag: object = None
    cuts: np.ndarray | None = None


def turning_points(phase: Phase, samples: int = 65, most: int = 3,
                   iterations: int = 40, subset=None) -> np.ndarray:
    """σ (rows, most) where the acceleration of a flight phase changes sign, padded with 1.

    The velocity has its extrema there; used as panel edges, they give a short rise (a rocket
    that barely lifts off and falls back) panels of its own instead of a sliver of one that
    its nodes never see.  Sign changes between ``samples`` evenly spaced σ are located by the
    Illinois variant of regula falsi (superlinear, and safe: the bracket always holds the
    sign change), all of a batch at once; the first ``most`` are kept.  ``subset(rows)``, if
    given, builds the same phase for some rows only, so that the iterations evaluate just
    the rockets that have a sign change.
    """
    s = np.linspace(-1.0, 1.0, samples)
    rows = len(phase.left)
    a = _rows_accel((phase.base, phase.state), np.arange(rows), rows,
                    np.broadcast_to(s, (rows, samples)))
    change = np.sign(a[:, :-1]) * np.sign(a[:, 1:]) < 0
    out = np.ones((rows, most))
    if not change.any():
        return out
    # the first `most` sign changes of each row: their brackets, as (r, most) arrays
    order = np.argsort(~change, axis=1, kind="stable")[:, :most]
    has = np.take_along_axis(change, order, 1)
    lo, hi = s[order], s[order + 1]
    f_lo = np.take_along_axis(a, order, 1)
    f_hi = np.take_along_axis(a, order + 1, 1)
    sub = has.any(axis=1)                              # only rows with a sign change
    lo, hi, f_lo, f_hi, has = lo[sub], hi[sub], f_lo[sub], f_hi[sub], has[sub]
    side = np.zeros(lo.shape)
    rows_sub = np.nonzero(sub)[0]
    if subset is not None:
        part = subset(rows_sub)
        base_rows, rows_sub, rows = (part.base, part.state), np.arange(len(rows_sub)), \
            len(rows_sub)
    else:
        base_rows = phase.base, phase.state
    for _ in range(iterations):
        with np.errstate(divide="ignore", invalid="ignore"):
            m = np.where(has, (lo * f_hi - hi * f_lo) / (f_hi - f_lo), lo)
        m = np.where(np.isfinite(m) & (m > lo) & (m < hi), m, 0.5 * (lo + hi))
        f_m = _rows_accel(base_rows, rows_sub, rows, m)
        left = np.sign(f_m) == np.sign(f_lo)             # the change is in [m, hi]
        # Illinois: halve the stale end's value when the same end moves twice
        f_hi = np.where(left & (side == 1), f_hi / 2, f_hi)
        f_lo = np.where(~left & (side == -1), f_lo / 2, f_lo)
        lo, f_lo = np.where(left, m, lo), np.where(left, f_m, f_lo)
        hi, f_hi = np.where(left, hi, m), np.where(left, f_hi, f_m)
        side = np.where(left, 1, -1)
        # an edge needs no exactness, only to be close on the scale of the rise it cuts off,
        # i.e. of its distance to the nearer end of the phase
        if np.all(~has | (hi - lo <= np.maximum(1e-3 * np.minimum(1 + lo, 1 - hi), 1e-15))):
            break
    out[sub] = np.where(has, 0.5 * (lo + hi), 1.0)
    return out


def _rows_accel(base_state, rows_sub, rows, sig):
    """The acceleration of the rows ``rows_sub`` of a batch of ``rows`` at σ (len, k)."""
    base, state = base_state
    if len(rows_sub) == rows:
        full = np.array(sig, dtype=float)
    else:
        full = np.ones((rows, sig.shape[1]))
        full[rows_sub] = sig
    with np.errstate(divide="ignore", invalid="ignore"):
        q, _ = base(full)
        return np.nan_to_num(state(q, full)[1])[rows_sub]


class Powered:
    """The nested integrals t, V, X of a powered phase over its panels (see module docstring).

    Arrays are (rows, P, n) at the nodes of the P panels in time order, or (rows, P) per
    panel: ``dtds``, ``dVds``, ``dXds`` (densities in the panel's σ), ``V_nodes``;
    ``t_start``, ``V_start``, ``X_start`` at each panel's start; totals ``t_b``, ``V_b``,
    ``X_b``.
    """

    def __init__(self, phases, grid: GaussGrid, level: int = 0):
        self.phases, self.grid = phases, grid
        parts = {key: [] for key in ("dtds", "dVds", "lo", "hi")}
        pad, owner = [], []
        for k, ph in enumerate(phases):
            edges = graded_edges(ph.left, ph.right, ph.pieces)
            if not ph.pad:                   # the extrema of V are panel edges too
                cuts = turning_points(ph) if ph.cuts is None else ph.cuts
                edges = np.sort(np.concatenate([edges, cuts], axis=1), axis=1)
            # a panel empty for every rocket of the batch (a repeated edge) costs without
            # contributing: drop it (the edges stay consecutive, since it was empty)
            keep = np.any(np.diff(edges, axis=1) > 0, axis=0)
            keep[0] |= not keep.any()
            edges = np.concatenate([edges[:, :1], edges[:, 1:][:, keep]], axis=1)
            edges = refine(edges, level)
            lo, hi = edges[:, :-1], edges[:, 1:]
            s = lo[..., None] + (hi - lo)[..., None] * (grid.nodes + 1) / 2   # (rows, P, n)
            rows, panels, n = s.shape
            sig = s.reshape(rows, panels * n)
            q, dq = ph.base(sig)
            jac = dq.reshape(s.shape) * ((hi - lo) / 2)[..., None]
            with np.errstate(divide="ignore", invalid="ignore"):
                rate, accel = ph.state(q, sig)
                dtds = np.where(jac == 0, 0.0, jac / rate.reshape(s.shape))
            if ph.pad:
                dVds = np.zeros_like(dtds)
            else:
                dVds = np.where(dtds == 0, 0.0, accel.reshape(s.shape) * dtds)
            for key, value in (("dtds", dtds), ("dVds", dVds), ("lo", lo), ("hi", hi)):
                parts[key].append(value)
            pad += [ph.pad] * panels
            owner += [k] * panels
        self.dtds, self.dVds = (np.concatenate(parts[key], axis=1) for key in ("dtds", "dVds"))
        self.lo, self.hi = (np.concatenate(parts[key], axis=1) for key in ("lo", "hi"))
        self.pad = np.array(pad, dtype=bool)
        self.owner = np.array(owner)
        w = grid.weights
        dt = self.dtds @ w
        dV = self.dVds @ w
        self.t_start = np.cumsum(dt, axis=1) - dt
        self.V_start = np.cumsum(dV, axis=1) - dV
        self.V_nodes = self.V_start[..., None] + self.dVds @ grid.cumulative_t
        self.dXds = self.V_nodes * self.dtds
        dX = self.dXds @ w
        self.X_start = np.cumsum(dX, axis=1) - dX
        self.t_b, self.V_b, self.X_b = dt.sum(axis=1), dV.sum(axis=1), dX.sum(axis=1)
        self.t_pad = (dt * self.pad).sum(axis=1)
        # natural scales of the quantities, for relative error estimates
        self.V_scale = np.abs(dV).sum(axis=1)
        self.X_scale = np.abs(dX).sum(axis=1)

    def duration(self, phase: int) -> np.ndarray:
        """Time spent in phase number ``phase`` (rows,)."""
        return ((self.dtds @ self.grid.weights) * (self.owner == phase)).sum(axis=1)

    def apex(self, g, lifts):
        """(apex_t, apex_height, panel, s) per row: the highest point of the flight.

        After burnout the rocket coasts up for V_b/g; a highest point within the burn is
        where V falls through zero in a panel (the interpolant of V located by Newton's
        method), and the highest of these and the coast's apex is the apex.  ``panel`` is -1
        where the apex comes after burnout, else the panel holding it and ``s`` its σ there.
        """
        grid = self.grid
        up = np.maximum(self.V_b, 0.0)
        apex_t = self.t_b + up / g
        apex_h = np.where(self.V_b > 0, self.X_b + up**2 / (2 * g), -np.inf)
        panel = np.full(len(apex_t), -1)
        s_at = np.ones(len(apex_t))
        V_end = self.V_start + self.dVds @ grid.weights
        rising = (self.V_start > 0) | (self.V_nodes.max(axis=-1) > 0)
        cross = lifts[:, None] & ~self.pad[None, :] & rising & (V_end <= 0)
        rows, panels = np.nonzero(cross)
        if rows.size:
            s = falling_zero(self.V_nodes[rows, panels], self.dVds[rows, panels], grid)
            h = self.X_start[rows, panels] + running_integral_at(
                self.dXds[rows, panels], s, grid)
            t = self.t_start[rows, panels] + running_integral_at(
                self.dtds[rows, panels], s, grid)
            for i in np.argsort(h, kind="stable"):            # the highest one wins
                r = rows[i]
                if h[i] > apex_h[r]:
                    apex_h[r], apex_t[r], panel[r], s_at[r] = h[i], t[i], panels[i], s[i]
        apex_h = np.where(np.isfinite(apex_h), apex_h, np.where(lifts, self.X_b, 0.0))
        return apex_t, apex_h, panel, s_at

    def dense(self, n: int, until=None) -> dict:
        """The first row's series at about ``n`` samples (every phase boundary is one).

        Samples are spread over the phases in proportion to their durations, evenly in each
        phase's base σ.  ``until`` = (panel, s) stops at that point (an apex in the burn).
        Returns arrays t, V, X, q (the model's variable), phase (index of the phase).
        """
        grid = self.grid
        stop_panel, stop_s = until if until is not None else (-1, 1.0)
        stop_phase = self.owner[stop_panel] if stop_panel >= 0 else len(self.phases)
        stop_sigma = 1.0
        if stop_panel >= 0:
            lo, hi = self.lo[0, stop_panel], self.hi[0, stop_panel]
            stop_sigma = lo + (hi - lo) * (stop_s + 1) / 2
        spans = []
        for k in range(len(self.phases)):
            if k > stop_phase:
                break
            dur = float(self.duration(k)[0])
            top = stop_sigma if k == stop_phase else 1.0
            if k == stop_phase and stop_panel >= 0:
                dur = float(self._at(stop_sigma, k, "dtds")[0]) - float(self._start(k))
            spans.append((k, dur, top))
        used = [sp for sp in spans if sp[1] > 0] or spans[:1]
        total = sum(d for _, d, _ in used) or 1.0
        n = max(n, len(used) + 1)
        free = n - 1 - len(used)
        share = [free * d / total for _, d, _ in used]
        counts = [1 + int(np.floor(x)) for x in share]
        for j in np.argsort([-(x % 1) for x in share], kind="stable")[: n - 1 - sum(counts)]:
            counts[j] += 1
        cols = {key: [] for key in ("t", "V", "X", "q", "phase")}
        for (k, _, top), m in zip(used, counts):
            sig = np.linspace(-1.0, top, m + 1)
            if cols["t"]:
                sig = sig[1:]
            cols["t"].append(self._at(sig, k, "dtds"))
            cols["V"].append(self._at(sig, k, "dVds"))
            cols["X"].append(self._at(sig, k, "dXds"))
            cols["q"].append(self.phases[k].base(sig[None, :])[0][0])
            cols["phase"].append(np.full(len(sig), k))
        out = {key: np.concatenate(value) for key, value in cols.items()}
        out["t"][0] = out["V"][0] = out["X"][0] = 0.0
        return out

    def _start(self, phase):
        first = int(np.argmax(self.owner == phase))
        return self.t_start[0, first]

    def _at(self, sigma, phase, density):
        """Running t, V or X (by its density's name) of the first row at base σ of a phase."""
        sigma = np.atleast_1d(np.asarray(sigma, dtype=float))
        idx = np.nonzero(self.owner == phase)[0]
        lo, hi = self.lo[0, idx], self.hi[0, idx]
        # the panel holding each σ: the last non-empty one starting at or before it
        j = np.clip(np.searchsorted(lo, sigma, side="right") - 1, 0, len(idx) - 1)
        while True:                                   # skip empty panels
            empty = hi[j] <= lo[j]
            if not np.any(empty & (j > 0)):
                break
            j = np.where(empty & (j > 0), j - 1, j)
        p = idx[j]
        width = np.where(hi[j] > lo[j], hi[j] - lo[j], 1.0)
        s = np.clip(2 * (sigma - lo[j]) / width - 1, -1.0, 1.0)
        start = {"dtds": self.t_start, "dVds": self.V_start, "dXds": self.X_start}[density]
        dens = getattr(self, density)[0, p]
        return start[0, p] + running_integral_at(dens, s, self.grid)


# --- the error estimate ----------------------------------------------------------------------

def scales(result: dict) -> dict:
    """The scale against which each quantity's error is measured: its own size, or the size
    of what it integrates where it passes near zero (a velocity that ends near 0, say).  The
    models' ``V_scale`` and ``X_scale`` are at least g·t_b and g·t_b²/2, what gravity alone
    gives over the burn, so that a rocket that barely moves is not judged on digits that
    mean nothing."""
    t_scale = np.maximum(np.abs(result["burnout_t"]), np.abs(result["apex_t"]))
    X_scale = np.maximum.reduce([np.abs(result["burnout_height"]), np.abs(result["apex_height"]),
                                 result["X_scale"]])
    return dict(burnout_t=t_scale, apex_t=t_scale, burnout_height=X_scale, apex_height=X_scale,
                burnout_velocity=np.maximum(np.abs(result["burnout_velocity"]),
                                            result["V_scale"]))


def estimate(coarse: dict, fine: dict) -> np.ndarray:
    """Largest relative difference of the :data:`QUANTITIES` between two results (rows,);
    NaN anywhere makes it NaN (never accepted)."""
    sc = scales(fine)
    worst = np.zeros(len(fine["burnout_t"]))
    for key in QUANTITIES:
        diff = np.abs(np.asarray(fine[key], float) - np.asarray(coarse[key], float))
        with np.errstate(divide="ignore", invalid="ignore"):
            rel = np.where(diff == 0, 0.0, diff / sc[key])
        worst = np.fmax(worst, rel)
        worst = np.where(np.isnan(fine[key]) | np.isnan(coarse[key]), np.nan, worst)
    return worst


def converge(solve, rows: int, describe=None, tol: float | None = None,
             max_level: int | None = None, coarse=None) -> dict:
    """Results of ``solve`` with an error estimate that meets ``tol`` for every row.

    ``solve(level, idx)`` returns a dict of (len(idx),) arrays, the :data:`QUANTITIES` and
    ``V_scale``/``X_scale`` among them, computed with every panel halved ``level`` times.
    The first estimate compares ``solve(0)`` with ``coarse(0)`` (the same panels with fewer
    nodes) if ``coarse`` is given, else ``solve(1)`` with ``solve(0)``; rows whose estimate
    exceeds ``tol`` are recomputed one level finer and compared with their previous result,
    and so on.  Either way the difference overestimates the error of the finer result, which
    is returned, with ``error_estimate`` and ``level``.  ``tol`` and ``max_level`` default to
    :data:`TOLERANCE` and :data:`MAX_LEVEL` (read at call time).  ``describe(i)`` names row i
    in the :class:`ConvergenceError` raised when ``max_level`` is not enough.
    """
    tol = TOLERANCE if tol is None else tol
    max_level = MAX_LEVEL if max_level is None else max_level
    idx = np.arange(rows)
    if coarse is None:
        first, out, lev = solve(0, idx), solve(1, idx), 1
    else:
        first, out, lev = coarse(0, idx), solve(0, idx), 0
    est = estimate(first, out)
    out = {key: np.array(value, copy=True) for key, value in out.items()}
    level = np.full(rows, lev, dtype=int)
    bad = ~(est <= tol)
    while bad.any():
        if lev >= max_level:
            i = int(np.argmax(bad))
            who = describe(i) if describe else f"row {i}"
            raise ConvergenceError(
                f"the quadrature could not reach the relative accuracy {tol:g} for {who} "
                f"(estimate {est[i]:.1e} after halving every panel {lev} times); this rocket "
                "lies outside the domain the solver is built for")
        sub = np.nonzero(bad)[0]
        finer = solve(lev + 1, sub)
        prev = {key: value[sub] for key, value in out.items()}
        e = estimate(prev, finer)
        for key, value in finer.items():
            out[key][sub] = value
        est[sub] = e
        level[sub] = lev + 1
        bad = np.zeros(rows, dtype=bool)
        bad[sub] = ~(e <= tol)
        lev += 1
    out["error_estimate"] = est
    out["level"] = level
    return out


def flight_notes(sol: dict, heights, apex_in_burn: bool = True) -> list:
    """The notes both models give a single rocket (``sol``: its results, first row): a pad it
    never left or waited on, an apex within the burn, and heights below the pad (beyond the
    integration's own rounding, 1e-9 of the height scale)."""
    lifts, liftoff_t = bool(sol["lifts"][0]), float(sol["liftoff_t"][0])
    notes = []
    if not lifts:
        notes.append("the thrust never exceeded the weight: the rocket stayed on the pad")
    elif liftoff_t > 0:
        notes.append(f"the rocket waited on the pad until t = {liftoff_t:.4g} s")
    if lifts and apex_in_burn and sol["burnout_velocity"][0] < 0:
        notes.append("the rocket reached its apex before the thrust ended")
    X_scale = max(float(sol["X_scale"][0]), abs(float(sol["apex_height"][0])))
    if lifts and np.min(heights) < -1e-9 * X_scale:
        notes.append("the rocket sank back below the pad while the jet still ran; the model "
                     "has no ground, so its heights below 0 are not physical")
    return notes


def method_text(variable: str, powered: "Powered", estimate: float):
    """(``Flight.method``, ``Flight.error_estimate``) of a single flight: how it was
    integrated, and the estimate (``None`` for a fixed rule, whose estimate is NaN)."""
    text = (f"Gauss-Legendre quadrature over {variable} on {powered.dtds.shape[1]} panels of "
            f"{powered.grid.n} nodes")
    if np.isnan(estimate):
        return text, None
    return text + f", estimated relative error {estimate:.1e}", estimate


def levels(phases_for, g, lifts, nodes: int, extra=None):
    """``at_level(level, idx)`` for :func:`converge`: the results of the rockets ``idx``
    with every panel halved ``level`` times, from a model's ``phases_for(idx)`` (its powered
    phase as :class:`Phase` objects), its gravity ``g`` and lift-off flags ``lifts`` (arrays
    over the batch).  ``extra(powered)`` adds model-specific results.  The turning points of
    each flight phase are found once, for the whole batch, and reused at every level."""
    grid = gauss_grid(nodes)
    cuts = {}
    everyone = np.arange(len(g))

    def at_level(level, idx):
        phases = phases_for(idx)
        for k, ph in enumerate(phases):
            if not ph.pad:
                if k not in cuts:
                    cuts[k] = turning_points(phases_for(everyone)[k],
                                             subset=lambda ii, k=k: phases_for(ii)[k])
                ph.cuts = cuts[k][idx]
        pw = Powered(phases, grid, level)
        gg = g[idx]
        apex_t, apex_h, _, _ = pw.apex(gg, lifts[idx])
        out = dict(burnout_t=pw.t_b, burnout_velocity=pw.V_b, burnout_height=pw.X_b,
                   apex_t=apex_t, apex_height=apex_h, liftoff_t=pw.t_pad,
                   V_scale=np.maximum(pw.V_scale, gg * pw.t_b),
                   X_scale=np.maximum(pw.X_scale, gg * pw.t_b**2 / 2))
        if extra is not None:
            out.update(extra(pw))
        return out
    return at_level


def solve(level_for, rows: int, describe=None, nodes: int | None = None,
          tol: float | None = None) -> dict:
    """The models' entry point: :func:`converge` on ``level_for(NODES)`` (a function
    ``level_for(n)`` returning ``solve(level, idx)`` for n-node panels) to the error target
    ``tol`` (default :data:`TOLERANCE`), or, with ``nodes``, one fixed rule of that many
    nodes per panel at level 0, for convergence studies (``error_estimate`` NaN, ``level``
    0)."""
    if nodes is None:
        return converge(level_for(NODES), rows, describe, tol=tol,
                        coarse=level_for(COARSE_NODES))
    out = level_for(int(nodes))(0, np.arange(rows))
    out["error_estimate"] = np.full(rows, np.nan)
    out["level"] = np.zeros(rows, dtype=int)
    return out
