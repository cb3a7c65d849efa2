"""Many rockets in one vectorized call: the curves of Figs 8 and 17."""
from __future__ import annotations

import numpy as np

QUANTITIES = ("apex_height", "apex_t", "burnout_t", "burnout_velocity", "burnout_height",
              "error_estimate")


def sweep(rocket, quantity: str = "apex_height", **arrays) -> np.ndarray:
    """Evaluate ``quantity`` for ``rocket`` with some parameters replaced by arrays.

    The keyword arrays broadcast by NumPy's rules, e.g.
    ``sweep(WaterRocket(), fill=np.linspace(0.05, 0.6, 100), p0=[[2e5], [3e5], [4e5]])``
    returns the apex heights as a (3, 100) array.  ``quantity`` is one of
    ``apex_height`` (default), ``apex_t``, ``burnout_t``, ``burnout_velocity``,
    ``burnout_height``, or ``error_estimate`` (the solver's estimate of the relative error of
    those five, which every element meets: see the accuracy contract in rocketbook.water).
    Every element is validated before anything is integrated: a bad value raises ValueError
    naming the parameter; an element the solver cannot resolve raises
    ``rocketbook.integrate.ConvergenceError``.
    """
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")
    params = rocket.params()
    unknown = set(arrays) - set(params)
    if unknown:
        raise TypeError(f"{type(rocket).__name__} has no parameter(s) {sorted(unknown)}; "
                        f"its parameters are {sorted(params)}")
    params.update(arrays)
    values = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in params.values()))
    shape = values[0].shape
    flat = {k: v.ravel() for k, v in zip(params, values)}
    result = type(rocket)._batch(flat)
    return np.asarray(result[quantity], dtype=float).reshape(shape)
