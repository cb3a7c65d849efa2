"""The water phase by nested adaptive quadrature over x: a third, independent method.

t, V and X are integrals over x of functions of x (``rocketbook.models.water``).  Here they are
evaluated with SciPy's adaptive ``quad`` (QUADPACK), with the right-hand sides written out
from (2-2′) and (3-1′) again rather than taken from the generated code, and with the
square-root singularity at the jet-stop point x_e handled by quad's algebraic weight
(QAWS) instead of a change of variable.  It shares neither numerics nor code with the model;
it is slow (seconds), and accurate to about 1e-10.
"""
from __future__ import annotations

import math
import warnings

from scipy.integrate import IntegrationWarning, quad


def water_quadrature(rocket, epsrel: float = 1e-10) -> dict:
    """Burnout time, velocity and height of a ``WaterRocket`` that lifts off at once
    (initial thrust above the weight), by nested quadrature over x."""
    r = rocket
    x0 = r.x0
    x_e = math.inf if r.p_atm == 0 else x0 * (r.p0 / r.p_atm) ** (1 / r.gamma)
    stops = x_e < r.length
    x_end = min(x_e, r.length)
    k = r.nozzle_area / r.bottle_area * math.sqrt(2 / r.rho)

    def excess(x):            # P - P_A, free of cancellation near x_e: P_A((x_e/x)^γ - 1)
        if r.p_atm == 0:
            return r.p0 * (x0 / x) ** r.gamma
        return r.p_atm * math.expm1(r.gamma * math.log1p((x_e - x) / x))

    def excess_per_d(x):      # (P - P_A)/(x_e - x), finite at x_e
        d = x_e - x
        return r.p_atm * r.gamma / x if d == 0 else excess(x) / d

    def inv_f(x):             # dt/dx = 1/f, f = dx/dt from (2-2′)
        return 1 / (k * math.sqrt(excess(x)))

    def inv_f_w(x):           # sqrt(x_e - x)/f(x), smooth up to x_e
        return 1 / (k * math.sqrt(excess_per_d(x)))

    def a(x):                 # dV/dt from (3-1′)
        mass = r.dry_mass + r.rho * (r.length - x) * r.bottle_area
        return 2 * r.nozzle_area * excess(x) / mass - r.g

    if a(x0) <= 0:
        raise ValueError("water_quadrature needs a rocket that lifts off at once")
    opts = dict(epsabs=0, epsrel=epsrel, limit=200)
    worst = [0.0]             # largest error estimate QUADPACK reports, relative

    def q(fun, lo, hi, **kw):
        # QUADPACK warns when rounding stops it short of epsrel; keep its own error estimate
        # instead, and report the worst one.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", IntegrationWarning)
            value, err = quad(fun, lo, hi, **opts, **kw)
        worst[0] = max(worst[0], err / abs(value) if value else 0.0)
        return value

    def to_stop(h, lo):       # ∫_lo^x_e h/f dx, the (x_e - x)^(-1/2) weighted exactly
        return q(lambda x: h(x) * inv_f_w(x), lo, x_e, weight="alg", wvar=(0, -0.5))

    def integral(h, lo, hi):  # ∫_lo^hi h/f dx
        if stops:             # near-singular even for hi < x_e: take [lo, x_e] - [hi, x_e]
            return to_stop(h, lo) - (to_stop(h, hi) if hi < x_e else 0.0)
        return q(lambda x: h(x) * inv_f(x), lo, hi)

    V_b = integral(a, x0, x_end)

    def V(x):
        return V_b - to_stop(a, x) if stops else integral(a, x0, x)

    out = dict(burnout_t=integral(lambda x: 1.0, x0, x_end), burnout_velocity=V_b,
               burnout_height=integral(V, x0, x_end))
    out["error_estimate"] = worst[0]
    return out
