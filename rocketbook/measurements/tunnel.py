"""Drag coefficients from the wind-tunnel runs (``measured/cu-windtunnel-drag``).

The sting balance reads the axial force ``A`` of the rocket at each speed step, offset by an
unknown tare ``A0`` (the balance's zero, the sting's own load):

    A = A0 + C_D S_ref q,

with ``q`` the measured Pitot dynamic pressure [Pa] and ``S_ref`` the frontal area [m²].  Only
one run (the 2017 baseline) has a zero-speed step that measures ``A0``; for every run the tare
is therefore fitted: a least-squares line of the step-mean axial force against the step-mean
``q`` over the steps with air moving gives ``C_D`` (slope / ``S_ref``) and ``A0`` (intercept).

The naive coefficient of one step, ``A / (q S_ref)``, includes the tare:
``C_D + A0 / (q S_ref)``, so it drifts down with speed even when ``C_D`` is constant.

Everything here is SI: forces [N], pressures [Pa], speeds [m/s].
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy import stats

from rocketbook import paper

MIN_Q = 1.0
"""Steps with a mean Pitot dynamic pressure at or below this [Pa] count as zero speed (the
2017 baseline's zero-speed step reads q of a few hundredths of a pascal, not exactly 0)."""


@dataclass(frozen=True)
class DragFit:
    """The straight line A = tare + cd * reference_area * q through one run's speed steps.

    ``q``, ``axial``, ``axial_sd`` and ``airspeed`` are the step means (and the axial force's
    standard deviation within each step) of the steps used; ``cd_se`` and ``tare_se`` are
    standard errors, from the line's own residuals (``dof`` degrees of freedom) or from a
    step-mean error ``sigma`` given to :func:`drag_fit`.
    """

    name: str
    cd: float
    cd_se: float
    tare: float                 # [N]
    tare_se: float              # [N]
    q: np.ndarray               # [Pa]
    axial: np.ndarray           # [N]
    axial_sd: np.ndarray        # [N], scatter of the samples within each step
    airspeed: np.ndarray        # [m/s]
    samples: int                # samples per step
    reference_area: float       # [m²]
    dof: int                    # steps used minus 2
    sigma: float                # [N], the step-mean error the standard errors rest on

    @property
    def fitted(self) -> np.ndarray:
        """The line's axial force at each step [N]."""
        return self.tare + self.cd * self.reference_area * self.q

    @property
    def residuals(self) -> np.ndarray:
        """Measured minus fitted axial force at each step [N]."""
        return self.axial - self.fitted

    @property
    def residual_rms(self) -> float:
        """Root mean square of the residuals [N]."""
        return float(np.sqrt(np.mean(self.residuals**2)))

    @property
    def step_se(self) -> np.ndarray:
        """Standard error of each step's mean from the scatter within the step [N]
        (it treats the samples as independent, so it is a lower bound)."""
        return self.axial_sd / np.sqrt(self.samples)

    @property
    def naive_cd(self) -> np.ndarray:
        """Per-step A / (q S_ref), tare included: C_D + tare / (q S_ref)."""
        return naive_cd(self.axial, self.q, self.reference_area)


def naive_cd(axial, q, reference_area) -> np.ndarray:
    """The drag coefficient of each step without a tare, A / (q S_ref)."""
    return np.asarray(axial, dtype=float) / (np.asarray(q, dtype=float) * reference_area)


def moving_steps(run, min_q: float = MIN_Q) -> dict:
    """The step means of ``run`` (``TunnelRun.step_means``) restricted to the steps with
    air moving (mean q above ``min_q`` [Pa])."""
    m = run.step_means()
    keep = m["dynamic_pressure"] > min_q
    return {k: v[keep] for k, v in m.items()}


def zero_speed_reading(run, min_q: float = MIN_Q):
    """(mean, standard error) [N] of the axial force over the run's zero-speed steps, or
    None when the run has none.  The standard error treats the samples as independent."""
    m = run.step_means()
    zero = m["dynamic_pressure"] <= min_q
    if not zero.any():
        return None
    values = np.concatenate([run.axial_force[s] for s, z in zip(run.steps(), zero) if z])
    return float(values.mean()), float(values.std(ddof=1) / np.sqrt(values.size))


def _line(q, a):
    """Least-squares intercept and slope of a against q, and (X^T X)^-1."""
    X = np.column_stack([np.ones_like(q), q])
    coef, *_ = np.linalg.lstsq(X, a, rcond=None)
    return coef, np.linalg.inv(X.T @ X)


def drag_fit(run, min_q: float = MIN_Q, sigma: float | None = None) -> DragFit:
    """Fit A = A0 + C_D S_ref q to the moving steps of one ``TunnelRun``.

    With ``sigma`` [N] (the error of one step mean, e.g. :func:`pooled_sigma` of several
    runs) the standard errors rest on it; otherwise on the run's own residual variance,
    which needs at least three steps and is itself uncertain with so few.
    """
    m = moving_steps(run, min_q)
    q, a = m["dynamic_pressure"], m["axial_force"]
    if q.size < 2 or (sigma is None and q.size < 3):
        raise ValueError(f"{run.name}: {q.size} moving steps are too few for a line"
                         + ("" if sigma is not None else " with its own error"))
    (tare, slope), inv = _line(q, a)
    dof = q.size - 2
    if sigma is None:
        res = a - tare - slope * q
        sigma = float(np.sqrt(res @ res / dof))
    se = sigma * np.sqrt(np.diag(inv))
    S = run.reference_area
    return DragFit(name=run.name, cd=float(slope / S), cd_se=float(se[1] / S),
                   tare=float(tare), tare_se=float(se[0]), q=q, axial=a,
                   axial_sd=m["axial_force_sd"], airspeed=m["airspeed"],
                   samples=len(run.axial_force[run.steps()[0]]), reference_area=S,
                   dof=dof, sigma=float(sigma))


def pooled_sigma(fits) -> float:
    """Step-mean error [N] pooled over the fits (same balance): the square root of the sum
    of squared residuals over the sum of their degrees of freedom."""
    ss = sum(float(f.residuals @ f.residuals) for f in fits)
    dof = sum(f.dof for f in fits)
    if dof <= 0:
        raise ValueError("no residual degrees of freedom to pool")
    return float(np.sqrt(ss / dof))


def drag_band(fits) -> tuple[float, float]:
    """(lowest, highest) C_D over the fits: the spread of the rockets tested."""
    cds = [f.cd for f in fits]
    return float(min(cds)), float(max(cds))


def range_coverage(n: int) -> float:
    """The share of a population the range (lowest to highest) of ``n`` independent draws
    holds on average, whatever the distribution: (n - 1)/(n + 1) (the expected mass between
    the extreme order statistics)."""
    if n < 2:
        raise ValueError(f"n must be at least 2, got {n}")
    return (n - 1) / (n + 1)


def prediction_band(fits, probability: float = 0.90) -> tuple[float, float]:
    """The C_D interval in which one more rocket like the fitted ones falls with
    ``probability``, if C_D is normal across them: mean ± t·sd·√(1 + 1/n), t the
    (1 + probability)/2 quantile of Student's t with n - 1 degrees of freedom (the
    spread of the rockets plus the uncertainty of their mean)."""
    if not 0 < probability < 1:
        raise ValueError(f"probability must be in (0, 1), got {probability!r}")
    cds = np.array([f.cd for f in fits])
    n = cds.size
    if n < 2:
        raise ValueError(f"a prediction band needs at least 2 runs, got {n}")
    half = stats.t.ppf((1 + probability) / 2, n - 1) * cds.std(ddof=1) * np.sqrt(1 + 1 / n)
    return float(cds.mean() - half), float(cds.mean() + half)


def tolerance_factor(n: int, coverage: float = 0.90, confidence: float = 0.90) -> float:
    """k of the two-sided normal tolerance interval mean ± k·sd of ``n`` draws that holds
    ``coverage`` of the population with ``confidence`` (Howe's approximation, W. G. Howe,
    J. Am. Stat. Assoc. 64, 610 (1969): k² = (n-1)(1 + 1/n) z²/χ², z the (1 + coverage)/2
    quantile of the normal, χ² the (1 - confidence) quantile with n - 1 degrees of
    freedom)."""
    if n < 2:
        raise ValueError(f"n must be at least 2, got {n}")
    for name, value in (("coverage", coverage), ("confidence", confidence)):
        if not 0 < value < 1:
            raise ValueError(f"{name} must be in (0, 1), got {value!r}")
    z = stats.norm.ppf((1 + coverage) / 2)
    chi2 = stats.chi2.ppf(1 - confidence, n - 1)
    return float(np.sqrt((n - 1) * (1 + 1 / n) * z**2 / chi2))


def tolerance_band(fits, coverage: float = 0.90,
                   confidence: float = 0.90) -> tuple[float, float]:
    """The C_D interval that holds ``coverage`` of the rockets the fits were drawn from,
    with ``confidence``, if C_D is normal across them: mean ± k·sd
    (:func:`tolerance_factor`)."""
    cds = np.array([f.cd for f in fits])
    k = tolerance_factor(cds.size, coverage, confidence)
    mean, sd = cds.mean(), cds.std(ddof=1)
    return float(mean - k * sd), float(mean + k * sd)


# -- which channel the tunnel measured ---------------------------------------------------------

def step_samples(run, column: str, min_q: float = MIN_Q) -> list:
    """The samples of ``column`` (a ``TunnelRun`` field, or ``"velocity_pressure"`` for
    ½ρV² from the file's own density and airspeed) in each step with air moving."""
    if column == "velocity_pressure":
        values = 0.5 * run.density * run.airspeed**2
    else:
        values = getattr(run, column)
    return [values[s] for s in run.steps() if run.dynamic_pressure[s].mean() > min_q]


def count_grid(steps, resolution: float = 1e-3, count: float | None = None):
    """Does a channel read whole counts of a converter?  ``steps``: its samples, one array
    per speed step, printed to ``resolution``.  Within a step the differences between its
    distinct values are whole numbers of counts; the count is their least-squares step
    (from the smallest differences) unless ``count`` is given.  Returns (count, the share
    of the differences within 1.5·``resolution`` of a whole number of counts, how many
    differences there are): two printed values are each off by up to resolution/2, their
    difference by up to resolution, and the count's own error adds a little to a
    difference of many counts.  A channel computed from another (a speed from a pressure)
    lands on no such grid: about 3·resolution/count of its differences do, by chance."""
    diffs = np.concatenate([np.unique(v)[1:] - np.unique(v)[0] for v in steps])
    diffs = diffs[diffs > resolution / 2]
    if count is None:
        one = diffs[diffs < 1.5 * diffs.min()]
        count = float(np.median(one))
        for _ in range(3):
            k = np.round(diffs / count)
            count = float(k @ diffs / (k @ k))
    k = np.round(diffs / count)
    share = float(np.mean(np.abs(diffs - k * count) <= 1.5 * resolution))
    return count, share, int(diffs.size)


def air_density(pressure, temperature, molar_mass: float = paper.GAS["molar_mass"],
                R: float = paper.GAS["R"]):
    """The density of air [kg/m³] at ``pressure`` [Pa] and ``temperature`` [K], the ideal
    gas of the book (the paper's R and molar mass)."""
    return np.asarray(pressure, dtype=float) * molar_mass / (R * np.asarray(temperature,
                                                                              dtype=float))


def with_airspeed_from_pitot(fit: DragFit, density: float) -> DragFit:
    """The fit with each step's airspeed worked out from its measured Pitot pressure in
    air of ``density`` [kg/m³]: V = √(2q/ρ) (C_D, from q, unchanged)."""
    if not density > 0:
        raise ValueError(f"density must be positive, got {density!r}")
    return replace(fit, airspeed=np.sqrt(2 * fit.q / density))


@dataclass(frozen=True)
class TrendTest:
    """A test for C_D changing linearly with airspeed, C_D(V) = C_D + slope (V - v_ref).

    ``slope`` [1/(m/s)] with its standard error, t statistic, two-sided p value and the
    residual degrees of freedom; ``v_ref`` [m/s]."""

    slope: float
    slope_se: float
    t: float
    p: float
    dof: int
    v_ref: float


def speed_trend(fits, v_ref: float = 15.0) -> TrendTest:
    """Fit A = A0_i + C_D,i S q + k S q (V - v_ref) to the steps of all ``fits`` at once:
    each run keeps its own tare and C_D, the trend k of C_D with airspeed is common.  A
    single fit tests one run (it needs four steps or more).  The residuals give the error
    (no use of the within-step scatter, which misses the balance's step-to-step error)."""
    fits = list(fits)
    n = sum(f.q.size for f in fits)
    cols, rows = 2 * len(fits) + 1, []
    a = np.concatenate([f.axial for f in fits])
    X = np.zeros((n, cols))
    i = 0
    for j, f in enumerate(fits):
        k = slice(i, i + f.q.size)
        X[k, 2 * j] = 1.0
        X[k, 2 * j + 1] = f.reference_area * f.q
        X[k, -1] = f.reference_area * f.q * (f.airspeed - v_ref)
        i += f.q.size
    dof = n - cols
    if dof <= 0:
        raise ValueError(f"{n} steps leave no degree of freedom for {cols} parameters")
    coef, *_ = np.linalg.lstsq(X, a, rcond=None)
    res = a - X @ coef
    s2 = float(res @ res) / dof
    se = float(np.sqrt(s2 * np.linalg.inv(X.T @ X)[-1, -1]))
    t = float(coef[-1] / se)
    return TrendTest(slope=float(coef[-1]), slope_se=se, t=t,
                     p=float(2 * stats.t.sf(abs(t), dof)), dof=dof, v_ref=v_ref)
