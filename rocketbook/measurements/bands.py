"""Predictions as bands: input uncertainties propagated through ``rocketbook.models.sweep``.

An uncertainty is data: a name, a range ``low``..``high`` and a distribution over it
(:class:`Uncertain`).  A *mapping* turns values of the named inputs (NumPy arrays, all of one
shape) into keyword arrays of ``WaterRocket`` parameters; ``rb.sweep`` then flies every
rocket in one vectorised call.  Two propagations:

- :func:`monte_carlo`: ``n`` rockets with every input drawn at once (a fixed seed), the band
  between two percentiles of the results;
- :func:`one_at_a_time`: each input at its low and its high end with the others at their
  nominal values, the contribution of each input alone (a tornado chart).

For the CU Boulder course's rocket, :func:`course_rocket` builds the ``WaterRocket`` of
chapter 11's mapping of ``asen2012.verification_case`` and :func:`course_parameters` maps the
measured inputs (gauge pressure, water mass, C_D, ambient pressure) onto it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Uncertain:
    """An input known to lie in ``low``..``high`` (SI units), best value ``nominal``.

    ``distribution`` is ``"uniform"`` (flat over the range) or ``"normal"`` (mean
    ``nominal``, standard deviation a quarter of the range: the range is about ±2 sd)."""

    low: float
    high: float
    nominal: float | None = None
    distribution: str = "uniform"

    def __post_init__(self):
        if not self.low <= self.high:
            raise ValueError(f"low {self.low} above high {self.high}")
        if self.distribution not in ("uniform", "normal"):
            raise ValueError(f"unknown distribution {self.distribution!r}")
        if self.nominal is None:
            object.__setattr__(self, "nominal", 0.5 * (self.low + self.high))
        if not self.low <= self.nominal <= self.high:
            raise ValueError(f"nominal {self.nominal} outside {self.low}..{self.high}")

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` draws."""
        if self.distribution == "uniform":
            return rng.uniform(self.low, self.high, n)
        return rng.normal(self.nominal, (self.high - self.low) / 4, n)


@dataclass(frozen=True)
class Band:
    """A prediction as a band: ``low`` and ``high`` are the ``levels`` percentiles [%] of
    the Monte Carlo ``samples``; ``nominal`` is the prediction at every input's nominal
    value."""

    quantity: str
    nominal: float
    low: float
    high: float
    median: float
    levels: tuple
    samples: np.ndarray

    @property
    def width(self) -> float:
        return self.high - self.low


def nominal_values(uncertainties: dict) -> dict:
    """name -> nominal value of every input."""
    return {k: u.nominal for k, u in uncertainties.items()}


def predict(rocket, quantity: str, mapping, values: dict,
            tolerance: float = 1e-7) -> np.ndarray:
    """``quantity`` of ``rocket`` with the inputs ``values`` (name -> array or number)
    mapped by ``mapping(**values)`` onto its parameters: one ``rb.sweep``.

    Rockets with bit-identical parameters are flown once (one row of the sweep, in the
    order of their first appearance), so equal inputs give bit-identical predictions
    wherever they appear and however many rockets are flown with them: the same rocket at
    another row or in a batch of another size goes through matrix products of other
    shapes, which a BLAS kernel may round differently by an ulp."""
    from rocketbook.models.sweep import sweep

    params = mapping(**values)
    given = [k for k, v in params.items() if v is not None]
    if not given:
        return sweep(rocket, quantity=quantity, tolerance=tolerance, **params)
    arrays = np.broadcast_arrays(*(np.asarray(params[k], dtype=float) for k in given))
    shape = arrays[0].shape
    table = np.ascontiguousarray(np.stack([a.ravel() for a in arrays], axis=1))
    keys = table.view(np.dtype((np.void, table.dtype.itemsize * table.shape[1])))[:, 0]
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    order = np.argsort(first)                   # the distinct rows, first appearance first
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    distinct = dict(params, **{k: table[first[order], i] for i, k in enumerate(given)})
    out = sweep(rocket, quantity=quantity, tolerance=tolerance, **distinct)
    return out[rank[inverse.ravel()]].reshape(shape)


def monte_carlo(rocket, quantity: str, uncertainties: dict, mapping, n: int = 400,
                seed: int = 0, levels=(5.0, 95.0), tolerance: float = 1e-7) -> Band:
    """Draw ``n`` sets of inputs (``numpy.random.default_rng(seed)``, inputs drawn in the
    order of ``uncertainties``), fly them in one sweep, and return the band between the
    ``levels`` percentiles."""
    rng = np.random.default_rng(seed)
    draws = {k: u.sample(rng, n) for k, u in uncertainties.items()}
    out = predict(rocket, quantity, mapping, draws, tolerance)
    nominal = float(predict(rocket, quantity, mapping, nominal_values(uncertainties),
                            tolerance))
    lo, hi = np.percentile(out, levels)
    return Band(quantity=quantity, nominal=nominal, low=float(lo), high=float(hi),
                median=float(np.median(out)), levels=tuple(levels), samples=out)


def one_at_a_time(rocket, quantity: str, uncertainties: dict, mapping,
                  tolerance: float = 1e-7) -> dict:
    """name -> (prediction with that input at its low end, at its high end), every other
    input nominal; all 2 x (number of inputs) rockets in one sweep."""
    names = list(uncertainties)
    nominal = nominal_values(uncertainties)
    values = {k: np.full(2 * len(names), v, dtype=float) for k, v in nominal.items()}
    for i, k in enumerate(names):
        values[k][2 * i] = uncertainties[k].low
        values[k][2 * i + 1] = uncertainties[k].high
    out = predict(rocket, quantity, mapping, values, tolerance)
    return {k: (float(out[2 * i]), float(out[2 * i + 1])) for i, k in enumerate(names)}


def dominant(swings: dict) -> str:
    """The input of ``one_at_a_time``'s result whose range moves the prediction most."""
    return max(swings, key=lambda k: abs(swings[k][1] - swings[k][0]))


# --- the CU Boulder course's rocket -------------------------------------------------------

def course_rocket(**case_overrides):
    """The ``WaterRocket`` of ``asen2012.verification_case(**case_overrides)`` under chapter
    11's mapping (their discharge coefficient on the area, their R/M, fixed air density,
    their stand as our rail, air pulse and air mass on)."""
    from rocketbook.reference import asen2012
    from rocketbook.models.water_rocket import WaterRocket

    case = asen2012.verification_case(**case_overrides)
    return WaterRocket(**asen2012.water_rocket_options(case))


def course_parameters(rocket, gauge_pressure, water_mass, drag_coefficient,
                      ambient_pressure) -> dict:
    """``WaterRocket`` parameters of ``rocket`` (from :func:`course_rocket`) for measured
    inputs: gauge pressure [Pa], water mass [kg], C_D, ambient pressure [Pa].

    A gauge reads the bottle's pressure *relative to the ambient*, so the ambient pressure
    moves the absolute initial pressure with it: p0 = gauge + ambient, p_atm = ambient.  The
    air density scales with the ambient pressure at the rocket's fixed temperature (ideal
    gas).  The water fills ``water_mass / (rho V_bottle)`` of the bottle."""
    volume = rocket.bottle_area * rocket.length
    ambient = np.asarray(ambient_pressure, dtype=float)
    return dict(p0=np.asarray(gauge_pressure, dtype=float) + ambient, p_atm=ambient,
                fill=np.asarray(water_mass, dtype=float) / (rocket.rho * volume),
                drag_coefficient=np.asarray(drag_coefficient, dtype=float),
                air_density=rocket.air_density * ambient / rocket.p_atm)
