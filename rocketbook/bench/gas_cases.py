"""``make bench``, the gas rocket's cases (called by ``rocketbook.bench``).

Same rules as the water cases: the book's method and the baseline are timed in the same run,
the baseline is SciPy's ``solve_ivp`` (DOP853) over the rockets one by one, at the loosest
tolerance that still gives the book's 1e-6 relative accuracy in apex height (calibrated here
against a tight run), and the ratio is reported.
"""
from __future__ import annotations

import numpy as np

from rocketbook.bench.timing import ACCURACY, best_time, calibrate_rtol


def gas_cases(report):
    import rocketbook as rb
    from rocketbook.reference.ivp import gas_solve_ivp

    rocket = rb.GasRocket()
    fly = best_time(rocket.fly, number=5)
    report("gas: one fly() of the paper's case", fly, None)

    pressures = np.linspace(2e5, 8e5, 50)
    sweep = best_time(lambda: rb.sweep(rocket, p0=pressures), number=5)
    heights = rb.sweep(rocket, p0=pressures)

    rockets = [rocket.replace(p0=float(p)) for p in pressures]
    probe = rockets[::5]
    tight = np.array([gas_solve_ivp(r, rtol=1e-12, atol=1e-14)["apex_height"] for r in probe])
    book_err = float(np.max(np.abs(heights[::5] - tight) / tight))
    rtol, err = calibrate_rtol(gas_solve_ivp, probe, tight)
    loop = best_time(lambda: [gas_solve_ivp(r, rtol=rtol, atol=rtol * 1e-3) for r in rockets],
                     repeat=3)
    report("gas: Fig. 17 sweep, 50 pressures 2-8 atm (rb.sweep)", sweep,
           f"max rel. error vs solve_ivp(rtol=1e-12): {book_err:.1e} (target {ACCURACY:g})")
    report(f"gas: same sweep, solve_ivp loop (DOP853, rtol={rtol:g}, error {err:.1e})", loop,
           f"rb.sweep is {loop / sweep:.0f}x faster")
    from rocketbook.reference import basic
    port = best_time(basic.grocket, repeat=3)
    port_sweep = best_time(lambda: [basic.grocket(p0=float(p)) for p in pressures], repeat=1)
    report("gas: faithful port of GROCKET.BAS, one flight", port,
           f"one fly() is {port / fly:.0f}x faster")
    report("gas: Fig. 17 sweep with the port, one run per pressure", port_sweep,
           f"rb.sweep is {port_sweep / sweep:.0f}x faster")
