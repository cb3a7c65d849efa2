"""``make bench``, the whole flight (rocketbook.models.whole): sweeps against a solve_ivp loop.

The baseline is ``rocketbook.reference.whole_flight.whole_flight_solve_ivp`` (solve_ivp, DOP853, with
events) looped over the rockets, at the loosest tolerance that still gives the apex height
(vertical) or the range (slanted) to the target accuracy, calibrated against a tight run; the
sweep runs with ``tolerance`` at that same target.  The errors of both against the tight run
are printed beside the times.
"""
from __future__ import annotations

import numpy as np

from rocketbook.bench.timing import best_time

ACCURACY = 1e-6
OPTIONS = dict(drag_coefficient=0.5, air_pulse=True, air_mass=True)


def _calibrate(rockets, key, exact):
    from rocketbook.reference.whole_flight import whole_flight_solve_ivp
    for rtol in (1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 1e-8, 1e-9, 1e-10):
        got = np.array([whole_flight_solve_ivp(r, rtol=rtol, atol=rtol * 1e-3)[key]
                        for r in rockets])
        err = float(np.max(np.abs(got - exact) / np.abs(exact)))
        if err <= ACCURACY:
            return rtol, err
    raise RuntimeError("no tolerance reached the target accuracy")


def _case(report, name, rocket, key, arrays, rockets):
    import rocketbook as rb
    from rocketbook.reference.whole_flight import whole_flight_solve_ivp
    quantity = "apex_height" if key == "apex_height" else "landing_downrange"
    sweep = best_time(lambda: rb.sweep(rocket, quantity=quantity, tolerance=ACCURACY / 10,
                                       **arrays), number=2)
    values = rb.sweep(rocket, quantity=quantity, tolerance=ACCURACY / 10, **arrays).ravel()
    probe = slice(None, None, max(1, len(rockets) // 12))
    exact = np.array([whole_flight_solve_ivp(r, rtol=1e-13)[key] for r in rockets[probe]])
    book_err = float(np.max(np.abs(values[probe] - exact) / np.abs(exact)))
    rtol, err = _calibrate(rockets[probe], key, exact)
    loop = best_time(lambda: [whole_flight_solve_ivp(r, rtol=rtol, atol=rtol * 1e-3)
                              for r in rockets], repeat=2)
    report(f"whole flight: {name} (rb.sweep, tolerance {ACCURACY / 10:g})", sweep,
           f"max rel. error vs solve_ivp(rtol=1e-13): {book_err:.1e}")
    report(f"whole flight: same, solve_ivp loop (DOP853, rtol={rtol:g}, error {err:.1e})",
           loop, f"rb.sweep is {loop / sweep:.0f}x faster")
    return loop / sweep, sweep


def whole_cases(report):
    import rocketbook as rb
    vertical = rb.WaterRocket(**OPTIONS)
    fills = np.linspace(0.05, 0.6, 100)
    pressures = np.array([[2e5], [3e5], [4e5]])
    rockets = [vertical.replace(p0=float(p), fill=float(f))
               for p in pressures[:, 0] for f in fills]
    _case(report, "vertical, drag + air pulse + air mass, 3 pressures x 100 fractions",
          vertical, "apex_height", dict(fill=fills, p0=pressures), rockets)
    slanted = rb.WaterRocket(p0=4e5, fill=1 / 3, rail_length=0.5, launch_angle=45.0,
                             **OPTIONS)
    angles = np.linspace(20, 80, 61)
    rockets = [slanted.replace(launch_angle=float(a)) for a in angles]
    _case(report, "range against launch angle, 61 angles", slanted, "landing_downrange",
          dict(launch_angle=angles), rockets)
    one = rb.WaterRocket(p0=4e5, fill=1 / 3, rail_length=0.5, launch_angle=45.0, **OPTIONS)
    report("whole flight: one fly() of a slanted 4-bar rocket, every series",
           best_time(one.fly, number=3), None)
