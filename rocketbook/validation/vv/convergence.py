"""Convergence: the ports' first-order steps, the quadrature's nodes, the error estimates
against the accuracy contract, a sweep against single flights."""
from __future__ import annotations

import numpy as np

from rocketbook.validation.vv.readings_and_ports import paper_runs
from rocketbook.validation.vv.registry import (AGREES, CONVERGENCE, UNEXPLAINED, check, link,
                                              relative_error, row, within)


PORT_STEPS = (4e-4, 2e-4, 1e-4, 5e-5)
"""The port's steps here (chapter 6 goes on to 2.5e-5 s)."""


@check(CONVERGENCE, "convergence")
def port_first_order_bound():
    """Chapter 6: the port's error under its first-order bound at every step."""
    from rocketbook.reference import basic

    ref = paper_runs()["accurate_w"]
    a_b = ref.acceleration[-1]
    worst = 0.0
    for dt in PORT_STEPS:
        f = basic.wrocket(dt=dt, precision="double", dim=None)
        for got, exact, rate in ((f.burnout.t, ref.burnout.t, 1.0),
                                 (f.burnout.velocity, ref.burnout.velocity, a_b),
                                 (f.apex.height, ref.apex.height,
                                  ref.burnout.velocity * (1 + a_b / ref.g))):
            worst = max(worst, abs(got - exact) / (2 * dt * abs(rate)))
    return row(f"WROCKET port at Δt = {', '.join(f'{d:g}' for d in PORT_STEPS)} s vs the "
               "accurate solution", "error ≤ 1.05 × 2Δt × rate (first order, erratic)",
               f"largest error/bound {worst:.2f}", within(worst, 1.05),
               link("06-validation", "Order of convergence"),
               "4 steps here; chapter 6 adds 2.5e-5 s")


@check(CONVERGENCE, "convergence")
def quadrature_nodes():
    """Chapter 6: the fixed-rule quadrature converges exponentially in the node count."""
    import rocketbook as rb
    from rocketbook.numerics import integrate

    ref = paper_runs()["accurate_w"]
    first = None
    for n in (4, 6, 8, 10, 12, 16, 20, 24, 32):
        e = relative_error(rb.WaterRocket().fly(nodes=n).apex.height, ref.apex.height)
        if e < 1e-10:
            first = n
            break
    ok = first is not None and first <= integrate.NODES
    return row("Gauss–Legendre quadrature with n fixed nodes per panel: apex vs the "
               "adaptive solution", f"relative 1e-10 by n ≤ {integrate.NODES} (the "
               "default)", f"first n below: {first}", AGREES if ok else UNEXPLAINED,
               link("06-validation", "Order of convergence"))


@check(CONVERGENCE, "convergence")
def error_estimates_meet_the_contract():
    """Chapter 6's accuracy contract: the estimate reported with the paper's two cases."""
    from rocketbook.numerics import integrate

    runs = paper_runs()
    e = max(runs["accurate_w"].error_estimate, runs["accurate_g"].error_estimate)
    return row("error estimates of the paper's water and gas flights vs the accuracy "
               "contract", f"≤ {integrate.CONTRACT:.0e} (the promise)", f"{e:.0e}",
               within(e, integrate.CONTRACT), link("06-validation", "The accuracy contract"))


@check(CONVERGENCE, "convergence")
def sweep_is_fly():
    """tests/test_accuracy.py: the vectorised sweep gives what fly gives, on hard cases."""
    import rocketbook as rb

    masses = np.array([0.06, 1e-3, 1e-4, 1e-5])
    swept = rb.sweep(rb.WaterRocket(), dry_mass=masses)
    one = np.array([rb.WaterRocket(dry_mass=float(m)).fly().apex.height for m in masses])
    e = float(np.max(np.abs(swept - one) / one))
    return row("rb.sweep vs WaterRocket.fly one by one, dry mass 0.06 kg to 10 mg",
               "relative 1e-11", f"{e:.0e}", within(e, 1e-11),
               link("06-validation", "The accuracy contract"))


# == independent reference solvers and peer models ==========================================
