"""Chapter 9's hodograph and the model's slanted coast, against a flight integrated in time
(chapters 11 and 15).

The model's slanted coast is built on the closed form u(θ) of chapter 9, so neither can be
checked against the other: both are compared with ``whole_flight_solve_ivp``, which steps
the speed and the heading in time, at the two points of a coast where the heading is known
without the model: the apex (θ = 0) and the landing.
"""
from __future__ import annotations

import numpy as np


def horizontal_speed_gaps(rocket, flight=None) -> tuple[float, float]:
    """(closed form, model): the largest relative difference, at the apex and the landing,
    between the reference's horizontal speed and chapter 9's hodograph started from the
    reference's own burnout, and between it and ``flight`` (the model's flight of
    ``rocket``; flown here if not given).  ``rocket`` has drag and a launch angle below 90°.
    """
    from rocketbook.generated import drag as dr
    from rocketbook.reference.whole_flight import whole_flight_solve_ivp

    ref = whole_flight_solve_ivp(rocket)
    f = rocket.fly() if flight is None else flight
    area = rocket.frontal_area if rocket.frontal_area is not None else rocket.bottle_area
    rho_a = (rocket.air_density if rocket.air_density is not None
             else rocket.p_atm * rocket.molar_mass / (rocket.R * rocket.T0))
    v_t = dr.terminal_speed(A=area, C_D=rocket.drag_coefficient, M=ref["mass_end"],
                            g=rocket.g, rho_a=rho_a)
    th0 = np.arcsin(ref["burnout_velocity"] / ref["burnout_speed"])
    u0 = ref["burnout_speed"] * np.cos(th0)
    th_land = np.arcsin(ref["landing_velocity"] / ref["landing_speed"])
    f_land = np.arcsin(f.landing.velocity / f.landing.speed)
    closed = model = 0.0
    for th, u_ref, u_model in ((0.0, ref["apex_speed"], f.apex.speed),
                               (th_land, ref["landing_speed"] * np.cos(th_land),
                                f.landing.speed * np.cos(f_land))):
        u_closed = dr.horizontal_speed(g=rocket.g, theta=th, theta_0=th0, u_0=u0, v_t=v_t)
        closed = max(closed, float(abs(u_closed / u_ref - 1)))
        model = max(model, float(abs(u_model / u_ref - 1)))
    return closed, model
