"""The static thrust stand, modelled: what the load cells of ``rocketbook.measurements.data`` report for a
rocket that does not move (chapter 13).

A stand does not read the thrust.  It reads the force on the bottle, thrust plus the weight
of the water that has left (the bottle, nozzle down, gets lighter), through its own response.
Chapter 13 identifies that response from the records themselves: after the burn the force on
the bottle is constant, so whatever the reading does then is the instrument.  In the
2016–18 records it decays exponentially back to the pre-test zero (a first-order high-pass,
an AC-coupled amplifier or a creeping load path); in the 2020 ones it holds.

So a model is compared with a record like with like: the model's force on the bottle,
``static_firing``, is passed through the identified response, ``high_pass``, and both are
reduced by the same ``metrics``.  Nothing here is fitted to the thrust: the time constant
comes from the post-burn record only, where the thrust is zero.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from rocketbook.measurements.data import SAMPLE_RATE, moving_average, run_around
from rocketbook.units import PSI
from rocketbook.generated.stand_response import high_pass_decay, high_pass_gain

SMOOTHING = 0.010        # [s] moving average before finding the peak (the stand rings)
START_FRACTION = 0.10    # the burn starts where the rising reading passes 10 % of its peak
BURN_FRACTION = 0.20     # burn time: the reading above 20 % of its peak
WINDOW = (-0.02, 0.35)   # [s] from the start: the impulse window (every test's burn is in it)
THRESHOLD = 2.0          # [N] chapter 7's "burning" threshold, kept for its impulse metric
POST_BURN = 3.0          # [s] of record after the post-burn extreme used to fit the decay
FIT_DELAY = 0.03         # [s] after the undershoot's lowest point, where that fit starts
DRY_MASS = 1.0e5         # [kg] a bottle too heavy to lift: the whole flight stays on the pad


def high_pass(t, x, tau: float) -> np.ndarray:
    """The reading y of a first-order high-pass stand, y' = x' - y/τ, y(t0) = 0, for the
    force x(t) sampled at t; exact when x is linear between samples.

    τ = inf is the ideal stand (y = x - x(t0)).  Over a step dt the exact update is
    y1 = a·y0 + (x1 - x0)·τ(1 - a)/dt with a = exp(-dt/τ), derived in chapter 13 and
    generated into ``rocketbook.generated.stand_response``.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if not tau > 0:
        raise ValueError(f"tau must be > 0 (got {tau!r})")
    if np.isinf(tau):
        return x - x[0]
    dt = np.diff(t)
    a = high_pass_decay(Delta_t=dt, tau=tau)
    drive = np.diff(x) * high_pass_gain(Delta_t=dt, tau=tau)
    y = np.empty_like(x)
    y[0] = 0.0
    for i in range(len(dt)):          # a short recursion (a few thousand samples)
        y[i + 1] = a[i] * y[i] + drive[i]
    return y


def smoothed(y, window: float = SMOOTHING, rate: float = SAMPLE_RATE) -> np.ndarray:
    """y averaged over the stand's SMOOTHING window (the stand rings)."""
    return moving_average(y, window, rate)


@dataclass(frozen=True)
class Metrics:
    """What chapters 7 and 13 read off a record (or a model through the stand)."""

    start: float          # [s] the rising reading passes START_FRACTION of its peak
    peak: float           # [N] the largest SMOOTHING average
    burn_time: float      # [s] from start until the reading falls below BURN_FRACTION·peak
    impulse: float        # [N s] the reading integrated over WINDOW from the start
    impulse_above_threshold: float  # [N s] chapter 7's: over the run above THRESHOLD
    minimum_after: float  # [N] the lowest smoothed reading in the second after the peak


def metrics(t, y, rate: float = SAMPLE_RATE) -> Metrics:
    """Reduce a stand reading y(t) (uniformly sampled at ``rate``) to ``Metrics``; applied
    unchanged to records and to models, so the two are compared like with like."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    sm = smoothed(y, rate=rate)
    pk = int(np.argmax(sm))
    peak = float(sm[pk])
    below = np.flatnonzero(sm[:pk + 1] < START_FRACTION * peak)
    i0 = below[-1] + 1 if len(below) else 0
    after = sm[pk:] < BURN_FRACTION * peak
    i1 = pk + (int(np.argmax(after)) if after.any() else len(after) - 1)
    start = float(t[i0])
    w = (t >= start + WINDOW[0]) & (t <= start + WINDOW[1])
    run = run_around(sm > THRESHOLD, pk)
    second = slice(pk, min(len(sm), pk + int(rate)))
    return Metrics(start=start, peak=peak, burn_time=float(t[i1] - start),
                   impulse=float(np.trapezoid(y[w], t[w])),
                   impulse_above_threshold=float(np.trapezoid(y[run], t[run])),
                   minimum_after=float(sm[second].min()))


@dataclass(frozen=True)
class StandFit:
    """The stand's response identified from one record's post-burn part.

    The reading after the burn is fitted as baseline + A·exp(-rate·(t - t1)), the baseline
    being the record's own pre-test mean (not fitted).  ``tau`` = 1/rate where the decay is
    resolved (rate above three standard errors), else inf: a stand that holds its load.
    """

    name: str
    year: int | None
    baseline: float      # [N] mean reading before the test
    amplitude: float     # [N] A: the reading at the start of the fitted window, above baseline
    rate: float          # [1/s]
    rate_sd: float       # [1/s] standard error of the rate (least squares)
    tau: float           # [s] time constant, or inf
    window: tuple        # [s] fitted part of the record
    rms: float           # [N] residual of the fit
    tau_lower: float     # [s] the smallest τ consistent with the record: 1/(rate + 3 sd)


def fit_time_constant(test) -> StandFit:
    """Identify the stand's time constant from a ``data.StaticTest``'s post-burn record.

    The fitted window starts 30 ms after the post-burn extreme of the reading (the lowest
    point within a second of the peak if the reading undershoots, else the end of the
    burn) and lasts ``POST_BURN`` seconds (or to the end of the record).
    """
    from scipy.optimize import curve_fit

    t, y = test.t, test.thrust
    m = metrics(t, y)
    i_start = int(np.searchsorted(t, m.start))
    pre = y[:max(10, i_start - int(0.05 * SAMPLE_RATE))]
    baseline = float(pre.mean())
    sm = smoothed(y)
    pk = int(np.argmax(sm))
    second = slice(pk, min(len(sm), pk + int(SAMPLE_RATE)))
    lowest = pk + int(np.argmin(sm[second]))
    if sm[lowest] - baseline < -THRESHOLD:         # undershoot: fit from its bottom
        t1 = t[lowest] + FIT_DELAY
    else:                                           # no undershoot: after the burn window
        t1 = m.start + WINDOW[1] + 0.15
    w = (t >= t1) & (t <= t1 + POST_BURN)
    tt, yy = t[w] - t1, y[w] - baseline

    def decay(s, amplitude, rate):
        return amplitude * np.exp(-rate * s)

    p, cov = curve_fit(decay, tt, yy, p0=(float(yy[:20].mean()), 1.0))
    amplitude, rate = (float(v) for v in p)
    rate_sd = float(np.sqrt(cov[1, 1]))
    resolved = rate > 3 * rate_sd and rate > 0
    tau = 1.0 / rate if resolved else float("inf")
    hi = rate + 3 * rate_sd
    return StandFit(name=test.name, year=test.year, baseline=baseline, amplitude=amplitude,
                    rate=rate, rate_sd=rate_sd, tau=tau,
                    window=(float(t1), float(t1 + tt[-1])),
                    rms=float(np.std(yy - decay(tt, *p))),
                    tau_lower=1.0 / hi if hi > 0 else float("inf"))


HOLDS = 10.0   # [s] a stand whose every fitted τ is longer (or unresolved) holds its load


def stand_time_constant(fits) -> float:
    """One stand's τ from the ``StandFit``s of its records: inf if it holds its load (every
    τ unresolved or above ``HOLDS``), else their median."""
    taus = [f.tau for f in fits]
    if all(np.isinf(x) or x > HOLDS for x in taus):
        return float("inf")
    return float(np.median(taus))


@dataclass(frozen=True)
class StaticFiring:
    """A rocket held on the stand: the force on the bottle and its two parts."""

    t: np.ndarray             # [s] uniform at the stand's sample rate, from -lead
    thrust: np.ndarray        # [N] the jet's thrust
    weight_change: np.ndarray  # [N] weight of the water (and air) that has left
    flight: object            # the whole-flight solution the series come from

    @property
    def force(self) -> np.ndarray:
        """What an ideal stand reads: thrust plus the weight lost (nozzle down)."""
        return self.thrust + self.weight_change

    def reading(self, tau: float) -> np.ndarray:
        """What a first-order high-pass stand of time constant τ reads."""
        return high_pass(self.t, self.force, tau)


def static_firing(rocket, duration: float = 1.5, lead: float = 0.1,
                  rate: float = SAMPLE_RATE, samples: int = 4001) -> StaticFiring:
    """The rocket (a ``WaterRocket`` with any options) held on a stand that does not move.

    Solved by the whole-flight model with the bottle made too heavy to lift (``DRY_MASS``):
    it then stays on the pad for the whole burn, where the thrust (with the inertial head,
    the static head ρgh) does not depend on the mass.  Sampled like a record: at ``rate``,
    from ``-lead`` to ``duration`` seconds, zero force before the valve opens.
    """
    if rocket.dry_mass >= DRY_MASS:
        raise ValueError(f"dry_mass must be below {DRY_MASS:g} kg for a static firing")
    held = dataclasses.replace(rocket, dry_mass=DRY_MASS)
    f = held.fly(samples=samples)
    if f.liftoff is not None:   # pragma: no cover - a thrust above 1e6 N
        raise ValueError("the rocket lifts the stand's mass: not a static firing")
    t = np.arange(-lead, duration, 1.0 / rate)
    thrust = np.interp(t, f.t, f.thrust, left=0.0, right=0.0)
    lost = f.mass[0] - f.mass
    weight = held.g * np.interp(t, f.t, lost, left=0.0, right=lost[-1])
    return StaticFiring(t=t, thrust=thrust, weight_change=weight, flight=f)


def share_of_gap(firing, taus, true_impulse, measured_impulse) -> list[float]:
    """Chapters 7 and 13: the share of a measured impulse's gap to the model's true impulse
    that a first-order stand makes, for each time constant of ``taus``: the model's reading
    on that stand, reduced as the records are (the impulse above ``THRESHOLD``), gives
    (1 - I_read / I_true) / (1 - I_measured / I_true)."""
    gap = 1 - measured_impulse / true_impulse
    return [(1 - metrics(firing.t, firing.reading(tau)).impulse_above_threshold
             / true_impulse) / gap for tau in taus]


def lost_water_weight(test, fit, start: float, holds: bool) -> float:
    """The weight of the water that left [N], read from a record without its thrust
    (chapter 13): a stand that ``holds`` its load settles at it (the fit's amplitude); a
    first-order stand's record integrated from 0.05 s before the burn's ``start`` [s] to
    its end, above the baseline, is τ·W_l (the identity of chapter 13), so dividing by the
    test's own τ gives it."""
    if holds:
        return float(fit.amplitude)
    w = test.t >= start - 0.05
    return float(np.trapezoid(test.thrust[w] - fit.baseline, test.t[w]) / fit.tau)


def median_against(values, reference: float) -> tuple[float, float, float]:
    """(median, its standard error, (median - reference)/error) of ``values``, the error of a
    median from the values' own spread: √(π/2)·sd/√n (NaN error and z for fewer than 2)."""
    values = np.asarray(values, dtype=float)
    median = float(np.median(values))
    if values.size < 2:
        return median, float("nan"), float("nan")
    se = float(np.sqrt(np.pi / 2) * values.std(ddof=1) / np.sqrt(values.size))
    return median, se, (median - reference) / se


def share_of_gap_span(firing, taus, tau, true_impulse, measured_impulse,
                      steps: int = 5) -> list[float]:
    """:func:`share_of_gap` over what a year's own tests allow (chapter 13): ``steps`` time
    constants evenly from the smallest to the largest fitted one of ``taus``, and the
    stand's ``tau`` by chapter 13's rule."""
    return share_of_gap(firing, [*np.linspace(min(taus), max(taus), steps), tau],
                        true_impulse, measured_impulse)


STANDARD_TEST = dict(gauge_pressure=40 * PSI, water_mass=1.0, ambient_pressure=83.4e3,
                     bottle_volume=0.002, bottle_diameter=0.105, throat_diameter=0.021,
                     T0=284.0)
"""The CU course's standard static test (measured/cu-static-thrust*/README.md), SI units: every
header says 40 psi gauge and 1000 g of water; a 2 L bottle of 10.5 cm with a 2.1 cm throat;
Boulder's air, about 83.4 kPa; T0 about the tests' mean (their headers' values are not to be
trusted)."""
STAND_PHYSICS = dict(air_pulse=True, inertial_head=True, air_mass=True)
"""What is present on any stand: the air pulse after the water, the static head of the
water column, the air's mass (chapter 13)."""


def standard_rocket(gauge_pressure=None, water_mass=None, ambient_pressure=None,
                    bottle_volume=None, bottle_diameter=None, throat_diameter=None,
                    T0=None, **options):
    """The course's rocket as a ``WaterRocket`` (a cylinder of the bottle's volume, the
    throat as the nozzle), with ``STAND_PHYSICS`` on unless ``options`` say otherwise; any
    argument left None takes its ``STANDARD_TEST`` value.  The gauge reads the pressure
    above the ambient one: p0 = ambient + gauge."""
    from rocketbook.models.water import bottle_geometry
    from rocketbook.models.water_rocket import WaterRocket

    given = dict(gauge_pressure=gauge_pressure, water_mass=water_mass,
                 ambient_pressure=ambient_pressure, bottle_volume=bottle_volume,
                 bottle_diameter=bottle_diameter, throat_diameter=throat_diameter, T0=T0)
    c = {k: STANDARD_TEST[k] if v is None else v for k, v in given.items()}
    rocket = WaterRocket(p0=c["ambient_pressure"] + c["gauge_pressure"],
                         p_atm=c["ambient_pressure"], T0=c["T0"],
                         **bottle_geometry(c["bottle_volume"], c["bottle_diameter"],
                                           c["throat_diameter"]),
                         **{**STAND_PHYSICS, **options})
    # the fill from the water's mass at the rocket's own water density
    return dataclasses.replace(rocket, fill=c["water_mass"] / rocket.rho / c["bottle_volume"])


@dataclass(frozen=True)
class ScaleCause:
    """One cause that lowers a stand's reading, fitted to a measured window impulse
    (:func:`scale_causes`): ``value`` is the fitted C_v, the true gauge pressure as a
    fraction of the one read, or the stand's gain; ``peak`` the peak it then predicts."""

    name: str
    value: float
    peak: float


def scale_causes(target_impulse: float, tau: float, gauge_pressure=None,
                 **rocket) -> tuple[ScaleCause, ...]:
    """Chapter 13's three causes of a reading below the model's, each fitted so that the
    model's window impulse on a stand of time constant ``tau`` (inf: a stand that holds)
    equals ``target_impulse``, with the peak each then predicts: a velocity coefficient
    (the peak goes as C_v², the impulse as C_v), a gauge that reads the pressure high (the
    peak falls more than the impulse) and a gain of the stand (both alike).  ``rocket``
    are :func:`standard_rocket`'s arguments; C_v and the gauge's factor are sought in
    [0.5, 1]."""
    from scipy.optimize import brentq

    gauge = STANDARD_TEST["gauge_pressure"] if gauge_pressure is None else gauge_pressure

    def reading(**options):
        firing = static_firing(standard_rocket(**{"gauge_pressure": gauge, **rocket,
                                                  **options}))
        return metrics(firing.t, firing.reading(tau))

    cv = brentq(lambda c: reading(velocity_coefficient=c).impulse - target_impulse,
                0.5, 1.0, xtol=1e-4)
    k = brentq(lambda f: reading(gauge_pressure=gauge * f).impulse - target_impulse,
               0.5, 1.0, xtol=1e-4)
    nominal = reading()
    gain = target_impulse / nominal.impulse
    return (ScaleCause("a velocity coefficient", cv, reading(velocity_coefficient=cv).peak),
            ScaleCause("the gauge", k, reading(gauge_pressure=gauge * k).peak),
            ScaleCause("the stand's gain", gain, gain * nominal.peak))
