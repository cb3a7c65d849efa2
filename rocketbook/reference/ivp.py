"""Independent solutions by step-by-step time integration (``scipy.integrate.solve_ivp``).

The models solve the water phase as quadratures over x (``rocketbook.models.water``).  These
functions integrate the same generated right-hand sides in *time*, with an adaptive
Runge-Kutta method and event location, so the two methods share the physics but nothing of
the numerics.  They serve as the accuracy reference in the tests and as the baseline of
``make bench``.  ``rocketbook.reference.whole_flight`` goes further: the whole flight (tube,
water, air pulse, coast, with drag, a rail and a launch angle), its physics typed from the
written specification instead of taken from the generated modules.
"""
from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp


def _last_stretch(V, X, push, g, dt):
    """V and X after the last stretch dt of a burn whose thrust per mass, ``push`` at its
    start, falls like the square of the time left (P - P_A ∝ (t_b - t)² there):
    ∫ push (τ/dt)² dt = push·dt/3, and twice integrated, push·dt²/4."""
    return V + (push / 3 - g) * dt, X + V * dt + (push / 4 - g / 2) * dt**2


def water_solve_ivp(rocket, rtol: float = 1e-12, atol: float = 1e-16, method: str = "DOP853",
                    dense: bool = False, end_margin: float = 1e-8):
    """Burnout and apex of a ``WaterRocket`` by integrating (2-2′) and (3-1′) in time.

    State (x, V, X, E): E is the energy the air has given away, integrated from the jet's
    rates K + W (chapter 1's energy balance) as a fourth unknown, so that the first law can
    be checked on a solution that shares no numerics with the model (``energy_out`` against
    ``internal_energy_drop``, the fall of U = PV/(γ-1) computed from the end state).  When
    the jet stops before the water is gone (at x = x_e < L) the first unknown is the travel
    left, d = x_e - x, instead of x, with chapter 1's speed in terms of d: the surface creeps
    up to x_e, and d keeps every digit there where x would not.

    The rocket rests on the pad while its acceleration is <= 0 and it has not lifted off yet;
    once off, it has no ground (as the model: a rocket that falls back while the jet still
    runs goes on below the pad).  The burn ends at x = L, or at x = x_e.  The latter is
    approached with dx/dt -> 0 like √(x_e - x) (a zero that is touched, not crossed), so the
    terminal event is placed at d = ``end_margin``·(x_e - x0) and the last stretch is added
    from that local behaviour: Δt = 2d/(dx/dt), with V and X advanced by a thrust that falls
    like (t_b - t)² there.  Lift-off is an event: the integration on the pad stops where the
    net force turns upward and restarts in flight from there.
    """
    from rocketbook.generated import water_flight as wf, water_jet as wj

    r = rocket
    x0 = r.x0
    x_e = np.inf if r.p_atm == 0 else float(wj.jet_stop_position(P_0=r.p0, P_A=r.p_atm,
                                                                 gamma=r.gamma, x_0=x0))
    x_end = min(x_e, r.length)
    stops = x_e <= r.length

    def pressure(x):
        return max(float(wj.air_pressure(P_0=r.p0, x_0=x0, x=x, gamma=r.gamma)), r.p_atm)

    def accel(x):
        return float(wf.acceleration(L=r.length, M_0=r.dry_mass, P=pressure(x), P_A=r.p_atm,
                                     S=r.nozzle_area, S_1=r.bottle_area, g=r.g, rho=r.rho, x=x))

    def speed(x, d=None):
        if d is not None:                     # near the stop: in terms of d = x_e - x
            return float(wj.surface_speed_near_stop(P_A=r.p_atm, S=r.nozzle_area,
                                                    S_1=r.bottle_area, gamma=r.gamma, rho=r.rho,
                                                    x=x, d_e=max(d, 0.0)))
        if not pressure(x) > r.p_atm:
            return 0.0
        return float(wj.surface_speed(P_0=r.p0, P_A=r.p_atm, S=r.nozzle_area, S_1=r.bottle_area,
                                      gamma=r.gamma, rho=r.rho, x=x, x_0=x0))

    def power(x):                             # K + W, the energy the air gives away per second
        v = float(wj.exhaust_velocity(P=pressure(x), P_A=r.p_atm, rho=r.rho))
        return float(wj.kinetic_power(S=r.nozzle_area, rho=r.rho, v=v)
                     + wj.atmosphere_work_power(P_A=r.p_atm, S=r.nozzle_area, v=v))

    # Runge-Kutta stages of the last step reach beyond x = L: there the equations are
    # continued as they are (smooth up to the pole of 1/M at x_pole), not frozen at L, which
    # would put a kink inside that step and spoil its error control
    x_pole = r.length + r.dry_mass / (r.rho * r.bottle_area)
    x_reach = min(x_e, r.length + 0.5 * (x_pole - r.length))

    def position(y):                          # (x, d) of a state; d is None unless it stops
        if stops:
            return x_e - y[0], y[0]
        return min(y[0], x_reach), None

    def rhs_for(flying):
        def rhs(t, y):
            x, d = position(y)
            rate = speed(x, d)
            return [-rate if stops else rate, accel(x) if flying else 0.0, y[1], power(x)]
        return rhs

    target = end_margin * (x_e - x0) if stops else x_end

    def done(t, y):
        return y[0] - target
    done.terminal, done.direction = True, (-1 if stops else 1)

    def top(t, y):                            # V = 0 from above: a highest point in the burn
        return y[1]
    top.terminal, top.direction = False, -1

    def lift(t, y):                           # the net force turns upward: lift-off
        return accel(position(y)[0])
    lift.terminal, lift.direction = True, 1

    # on the pad, then (once the force turns upward) in flight: two integrations, joined at
    # the located lift-off, so that no step's trial stage can lift the rocket early
    t, y = 0.0, np.array([x_e - x0 if stops else x0, 0.0, 0.0, 0.0])
    flying = accel(x0) > 0
    nfev, tops, sols = 0, [], []
    t_max = 1e7                               # the terminal events end it long before
    # a short first step, so that a rise shorter than solve_ivp's own first guess is seen
    # (the apex event needs V > 0 at some step before it turns negative)
    first = 1e-8 * (x_end - x0) / max(speed(*position(y)), 1e-300)
    while True:
        events = (done, top) if flying else (done, lift)
        sol = solve_ivp(rhs_for(flying), (t, t_max), y, method=method, rtol=rtol,
                        atol=atol, events=events, dense_output=dense, first_step=first)
        nfev += sol.nfev
        sols.append(sol)
        if flying:                            # V = 0 at lift-off itself is no apex
            tops += [(te, ye) for te, ye in zip(sol.t_events[1], sol.y_events[1]) if te > t]
        if sol.t_events[0].size:
            break
        if flying or not sol.t_events[1].size:
            raise RuntimeError(f"solve_ivp: the burn did not end ({sol.message})")
        t, y, flying = float(sol.t_events[1][0]), sol.y_events[1][0], True
    tb = float(sol.t_events[0][0])
    yb = sol.y_events[0][0]
    (xb, db), (Vb, Xb, Eb) = position(yb), yb[1:]
    if stops:
        # the last stretch to x_e: there d = x_e - x ∝ τ² (τ = t_b - t), so the thrust, ∝
        # P - P_A, falls like τ² and the jet speed, hence K + W, like τ
        dt = 2 * db / speed(xb, db)
        if flying:
            Vb, Xb = _last_stretch(Vb, Xb, accel(xb) + r.g, r.g, dt)
        tb, Eb, xb = tb + dt, Eb + power(xb) * dt / 2, x_e
    up = max(Vb, 0.0)
    apex_t, apex_h = tb + up / r.g, float(Xb) + up**2 / (2 * r.g)
    highest = max(tops, key=lambda e: e[1][2], default=None)
    if highest is not None and (Vb <= 0 or highest[1][2] > apex_h):   # an apex in the burn
        apex_t, apex_h = float(highest[0]), float(highest[1][2])
    U = [float(wj.air_internal_energy(P=pressure(xx), S_1=r.bottle_area, gamma=r.gamma, x=xx))
         for xx in (x0, xb)]
    out = dict(burnout_t=tb, burnout_velocity=float(Vb), burnout_height=float(Xb),
               apex_t=apex_t, apex_height=apex_h, nfev=sol.nfev, energy_out=float(Eb),
               internal_energy_drop=U[0] - U[1])
    if dense:
        out["solution"] = sol
        out["solutions"] = sols
    return out


def gas_solve_ivp(rocket, rtol: float = 1e-12, atol: float = 1e-16, method: str = "DOP853",
                  dense: bool = False, end_margin: float = 1e-8):
    """Burnout and apex of a ``GasRocket`` by integrating (5-3′), (5-5′) and (6-1′) in time.

    State (ln ρ, ln P, V, X) while P* > P_A, with chapter 4's generated choked right-hand
    sides, then (ρ, P - P_A, V, X) with the subsonic ones (``solutions`` of ``dense=True``
    hold these variables).  The switch is an event (terminal; the integration restarts in the other
    regime from the located state), never a step.  The end of thrust, P -> P_A, is approached
    with dP/dt -> 0 like √(P - P_A) (P - P_A ∝ (t_b - t)²), so the terminal event is placed at
    P = P_A + ``end_margin``·(P_s - P_A), P_s the pressure where the exit turns (or starts)
    subsonic, and the last stretch is added from that local behaviour:
    Δt = 2(P - P_A)/|dP/dt|, with V and X advanced by a thrust that falls like (t_b - t)²
    there.  The rocket rests on the pad while its acceleration is <= 0 and it has not lifted
    off; an apex within the burn is an event (V = 0 from above).  Vacuum (p_atm = 0) is
    integrated to the apex (and burnout is reported there).  This solution shares the physics
    with ``GasRocket`` (the same generated equations) but none of its numerics: no
    closed-form P(ρ), no quadrature.
    """
    from rocketbook.generated import gas_flight as gf, gas_jet as gj

    r = rocket
    PA, gam, S, V0 = r.p_atm, r.gamma, r.nozzle_area, r.volume
    kP = float(gj.critical_pressure_ratio(gamma=gam))
    rho0 = float(gf.initial_density(P_0=r.p0, R=r.R, T_0=r.T0, m_0=r.molar_mass))

    # subsonic: the rates in terms of the excess pressure e = P - P_A (chapter 4), which the
    # state carries, so that they keep every digit as P -> P_A
    def exit_state(rho, P, choked, e):
        if choked:
            v = float(gj.exit_velocity_choked(P=P, gamma=gam, rho=rho))
            return v, float(gj.exit_density_choked(gamma=gam, rho=rho)), kP * P
        e = max(e, 0.0)
        v = float(gj.exit_velocity_subsonic_excess(P_A=PA, gamma=gam, rho=rho, e_A=e))
        return v, float(gj.exit_density_subsonic(P=PA + e, P_A=PA, gamma=gam, rho=rho)), PA

    def accel(rho, P, choked, e=None):
        v, rho_e, P_e = exit_state(rho, P, choked, e)
        F = float(gf.momentum_thrust(S=S, rho_e=rho_e, v=v))
        if r.pressure_thrust:
            F += float(gf.pressure_thrust(P_A=PA, P_e=P_e, S=S))
        return float(gf.acceleration(F=F, M_0=r.dry_mass, V_0=V0, g=r.g, rho=rho))

    def rates(rho, P, choked, e=None):
        if choked:
            drho = float(gj.density_rate_choked(P=P, S=S, V_0=V0, gamma=gam, rho=rho))
            dP = float(gj.pressure_rate_choked_consistent(P=P, S=S, V_0=V0, gamma=gam,
                                                          rho=rho) if r.consistent_energy
                       else gj.pressure_rate_choked(P=P, P_A=PA, S=S, V_0=V0, gamma=gam, rho=rho))
        else:
            e = max(e, 0.0)
            drho = float(gj.density_rate_subsonic_excess(P_A=PA, S=S, V_0=V0, gamma=gam, rho=rho,
                                                         e_A=e))
            dP = float(gj.pressure_rate_subsonic_excess(P_A=PA, S=S, V_0=V0, gamma=gam, rho=rho,
                                                        e_A=e))
        return drho, dP

    # The state is (ln ρ, ln P, V, X) while choked: the blowdown decays like an exponential,
    # which the logarithms make smooth for the stepper (and keep positive) however far it
    # goes (vacuum).  Once subsonic it is (ρ, P - P_A, V, X): the excess pressure itself, so
    # that the end of thrust, P -> P_A, keeps every digit.
    def vessel(y, choked):
        """(ρ, P, e) of a state."""
        if choked:
            return np.exp(y[0]), np.exp(y[1]), None
        return y[0], PA + y[1], y[1]

    def rhs(choked, flying):
        def f(t, y):
            rho, P, e = vessel(y, choked)
            drho, dP = rates(rho, P, choked, e)
            a = accel(rho, P, choked, e) if flying else 0.0
            if choked:
                return [drho / rho, dP / P, a, y[2]]
            return [drho, dP, a, y[2]]
        return f

    def switch(t, y):                      # P* = P_A: the exit turns subsonic
        return kP * np.exp(y[1]) - PA
    switch.terminal, switch.direction = True, -1

    P_sub = min(r.p0, PA / kP)             # where the subsonic stretch starts

    def done(t, y):                        # subsonic state: y[1] = P - P_A
        return y[1] - end_margin * (P_sub - PA)
    done.terminal, done.direction = True, -1

    def top(t, y):                         # V = 0 from above: an apex within the burn
        return y[2]
    top.direction = -1
    top.terminal = PA == 0                 # in vacuum the apex ends the computation

    def lift_for(choked):                  # the net force turns upward: lift-off
        def lift(t, y):
            rho, P, e = vessel(y, choked)
            return accel(rho, P, choked, e)
        lift.terminal, lift.direction = True, 1
        return lift

    # in vacuum the jet never ends; past the point where the impulse it has left (the
    # closed-form impulse of a vacuum blowdown from the current state, chapter 5) would
    # change the velocity by less than 1e-15 of J/M_start, the rocket coasts
    vac_impulse = gf.vacuum_impulse_consistent if r.consistent_energy else gf.vacuum_impulse
    boost = 1 + 1 / gam if r.pressure_thrust else 1.0

    def impulse_left(ln_rho, ln_P):
        return boost * float(vac_impulse(P_0=np.exp(ln_P), V_0=V0, gamma=gam,
                                         rho_0=np.exp(ln_rho)))
    J_start = impulse_left(np.log(rho0), np.log(r.p0))
    M_start = r.dry_mass + rho0 * V0

    def spent(t, y):
        return impulse_left(y[0], y[1]) / r.dry_mass - 1e-15 * J_start / M_start
    spent.terminal, spent.direction = True, -1

    # stretches joined at located events: choked/subsonic, on the pad/in flight (so that no
    # trial stage of a step can lift the rocket off early)
    choked = kP * r.p0 > PA
    t = 0.0
    y = np.array([np.log(rho0), np.log(r.p0), 0.0, 0.0] if choked
                 else [rho0, r.p0 - PA, 0.0, 0.0])
    flying = accel(rho0, r.p0, choked, r.p0 - PA) > 0
    nfev, choke_t, tops, sols = 0, 0.0, [], []
    # a short first step (see water_solve_ivp): 1e-8 of the time the start's outflow would
    # take to empty the vessel
    rho_dot0 = rates(rho0, r.p0, choked, r.p0 - PA)[0]
    first = 1e-8 * rho0 / max(abs(rho_dot0), 1e-300)
    t_max = 1e7                            # the terminal events end it long before
    while True:
        named = {"end": switch if choked else done}
        if flying:
            named["top"] = top
        else:                              # on the pad V stays 0: no apex to find there
            named["lift"] = lift_for(choked)
        if PA == 0:
            named["spent"] = spent
        sol = solve_ivp(rhs(choked, flying), (t, t_max), y, method=method, rtol=rtol,
                        atol=atol, events=tuple(named.values()), dense_output=dense,
                        first_step=first)
        nfev += sol.nfev
        sols.append(sol)
        hits = dict(zip(named, zip(sol.t_events, sol.y_events)))
        if flying:                         # V = 0 at the start of a stretch is no apex
            late = hits["top"][0] > t
            hits["top"] = (hits["top"][0][late], hits["top"][1][late])
            tops += list(zip(*hits["top"]))
        fired = [k for k, (te, _) in hits.items() if te.size and named[k].terminal]
        if not fired:
            raise RuntimeError(f"solve_ivp: the burn did not end ({sol.message})")
        what = fired[0]
        t, y = float(hits[what][0][0]), hits[what][1][0]
        if what == "lift":
            flying = True
        elif what == "end" and choked:
            choked, choke_t = False, t
            y = np.array([np.exp(y[0]), np.exp(y[1]) - PA, y[2], y[3]])
        else:
            break
    if PA == 0:                            # vacuum: the apex, or a coast once spent
        if what == "top":
            ta, ha = t, float(y[3])
        else:
            up = max(float(y[2]), 0.0)
            ta, ha = t + up / r.g, float(y[3]) + up**2 / (2 * r.g)
            if not flying:
                ta, ha = 0.0, 0.0
        out = dict(burnout_t=ta, burnout_velocity=0.0, burnout_height=ha, apex_t=ta,
                   apex_height=ha, choke_t=np.inf, nfev=nfev)
        if dense:
            out["solutions"] = sols
        return out
    rho, P, e = vessel(y, False)
    V, X = y[2], y[3]
    # the last stretch to P = P_A: there P - P_A ∝ τ² (τ = t_b - t), and so is the thrust
    drho, dP = rates(rho, P, False, e)
    dt = 2 * e / abs(dP)
    tb, Vb, Xb = t + dt, V, X
    if flying:
        Vb, Xb = _last_stretch(V, X, accel(rho, P, False, e) + r.g, r.g, dt)
    up = max(Vb, 0.0)
    apex_t, apex_h = tb + up / r.g, Xb + up**2 / (2 * r.g)
    highest = max(tops, key=lambda e: e[1][3], default=None)
    if highest is not None and (Vb <= 0 or highest[1][3] > apex_h):   # an apex in the burn
        apex_t, apex_h = float(highest[0]), float(highest[1][3])
    out = dict(burnout_t=tb, burnout_velocity=float(Vb), burnout_height=float(Xb),
               apex_t=float(apex_t), apex_height=float(apex_h), choke_t=choke_t, nfev=nfev)
    if dense:
        out["solutions"] = sols
    return out
