"""Independent solutions by step-by-step time integration (``scipy.integrate.solve_ivp``).

The models solve the water phase as quadratures over x (``rocketbook.water``).  These
functions integrate the same generated right-hand sides in *time*, with an adaptive
Runge-Kutta method and event location, so the two methods share the physics but nothing of
the numerics.  They serve as the accuracy reference in the tests and as the baseline of
``make bench``.
"""
from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp


def water_solve_ivp(rocket, rtol: float = 1e-12, atol: float = 1e-14, method: str = "DOP853",
                    dense: bool = False, end_margin: float = 1e-8):
    """Burnout and apex of a ``WaterRocket`` by integrating (2-2′) and (3-1′) in time.

    State (x, V, X, E): E is the energy the air has given away, integrated from the jet's
    rates K + W (chapter 1's energy balance) as a fourth unknown, so that the first law can
    be checked on a solution that shares no numerics with the model (``energy_out`` against
    ``internal_energy_drop``, the fall of U = PV/(γ-1) computed from the end state).

    The rocket rests on the pad while its acceleration is <= 0 and it has not lifted off yet.
    The burn ends at x = L, or where the air is back at p_atm (x = x_e).  The latter is
    approached with dx/dt -> 0 like √(x_e - x) (a zero that is touched, not crossed), so the
    terminal event is placed at x = x_e(1 - ``end_margin``) and the last stretch is added from
    that local behaviour: Δt = 2(x_e - x)/(dx/dt), with V and X advanced at the acceleration
    there (an error of order ``end_margin`` times that stretch).
    """
    from .generated import water_flight as wf, water_jet as wj

    r = rocket
    x0 = r.x0
    x_e = np.inf if r.p_atm == 0 else float(wj.jet_stop_position(r.p0, r.p_atm, r.gamma, x0))
    x_end = min(x_e, r.length)
    stops = x_e <= r.length
    target = x_e * (1 - end_margin) if stops else x_end

    def pressure(x):
        return max(float(wj.air_pressure(r.p0, x0, x, r.gamma)), r.p_atm)

    def accel(x):
        return float(wf.acceleration(r.length, r.dry_mass, pressure(x), r.p_atm,
                                     r.nozzle_area, r.bottle_area, r.g, r.rho, x))

    def speed(x):
        if not pressure(x) > r.p_atm:
            return 0.0
        return float(wj.surface_speed(r.p0, r.p_atm, r.nozzle_area, r.bottle_area, r.gamma,
                                      r.rho, x, x0))

    def power(x):                             # K + W, the energy the air gives away per second
        v = float(wj.exhaust_velocity(pressure(x), r.p_atm, r.rho))
        return float(wj.kinetic_power(r.nozzle_area, r.rho, v)
                     + wj.atmosphere_work_power(r.p_atm, r.nozzle_area, v))

    def rhs(t, y):
        x, V, X, _ = y
        xc = min(x, x_end)
        a = accel(xc)
        if V <= 0 and X <= 0 and a <= 0:      # still resting on the pad
            a = 0.0
        return [speed(xc), a, V, power(xc)]

    def done(t, y):
        return y[0] - target
    done.terminal, done.direction = True, 1

    def top(t, y):                            # V = 0 from above: a highest point in the burn
        return y[1]
    top.terminal, top.direction = False, -1

    t_max = 1e7                            # the terminal events end it long before
    sol = solve_ivp(rhs, (0.0, t_max), [x0, 0.0, 0.0, 0.0], method=method, rtol=rtol,
                    atol=atol, events=(done, top), dense_output=dense)
    if not sol.t_events[0].size:
        raise RuntimeError("solve_ivp: burn did not end")
    tb = float(sol.t_events[0][0])
    xb, Vb, Xb, Eb = sol.y_events[0][0]
    if stops:
        # the last stretch to x_e: there x_e - x ∝ τ² (τ = t_b - t), so the thrust, ∝ P - P_A,
        # falls like τ² and the jet speed, hence K + W, like τ
        dt = 2 * (x_e - xb) / speed(xb)
        if Vb > 0 or Xb > 0:                  # in flight
            push = accel(xb) + r.g            # thrust / mass at the event
            Vb, Xb = (Vb + (push / 3 - r.g) * dt,
                      Xb + Vb * dt + (push / 4 - r.g / 2) * dt**2)
        tb, Eb, xb = tb + dt, Eb + power(xb) * dt / 2, x_e
    up = max(Vb, 0.0)
    apex_t, apex_h = tb + up / r.g, float(Xb) + up**2 / (2 * r.g)
    if Vb < 0 and sol.t_events[1].size:       # the apex came before burnout
        k = int(np.argmax(sol.y_events[1][:, 2]))
        apex_t, apex_h = float(sol.t_events[1][k]), float(sol.y_events[1][k, 2])
    U = [float(wj.air_internal_energy(pressure(xx), r.bottle_area, r.gamma, xx))
         for xx in (x0, xb)]
    out = dict(burnout_t=tb, burnout_velocity=float(Vb), burnout_height=float(Xb),
               apex_t=apex_t, apex_height=apex_h, nfev=sol.nfev, energy_out=float(Eb),
               internal_energy_drop=U[0] - U[1])
    if dense:
        out["solution"] = sol
    return out


def gas_solve_ivp(rocket, rtol: float = 1e-12, atol: float = 1e-14, method: str = "DOP853",
                  dense: bool = False, end_margin: float = 1e-8):
    """Burnout and apex of a ``GasRocket`` by integrating (5-3′), (5-5′) and (6-1′) in time.

    State (ln ρ, ln P, V, X), with the generated right-hand sides of chapter 4: the choked ones
    while P* > P_A, the subsonic ones after (``solutions`` of ``dense=True`` hold these
    logarithms).  The switch is an event (terminal; the integration restarts in the other
    regime from the located state), never a step.  The end of thrust, P -> P_A, is approached
    with dP/dt -> 0 like √(P - P_A) (P - P_A ∝ (t_b - t)²), so the terminal event is placed at
    P = P_A(1 + ``end_margin``) and the last stretch is added from that local behaviour:
    Δt = 2(P - P_A)/|dP/dt|, with V and X advanced by a thrust that falls like (t_b - t)²
    there.  The rocket rests on the pad while its acceleration is <= 0 and it has not lifted
    off; an apex within the burn is an event (V = 0 from above).  Vacuum (p_atm = 0) is
    integrated to the apex (and burnout is reported there).  This solution shares the physics
    with ``GasRocket`` (the same generated equations) but none of its numerics: no
    closed-form P(ρ), no quadrature.
    """
    from .generated import gas_flight as gf, gas_jet as gj

    r = rocket
    PA, gam, S, V0 = r.p_atm, r.gamma, r.nozzle_area, r.volume
    kP = float(gj.critical_pressure_ratio(gam))
    rho0 = float(gf.initial_density(r.p0, r.R, r.T0, r.molar_mass))

    def exit_state(rho, P, choked):
        if choked:
            v = float(gj.exit_velocity_choked(P, gam, rho))
            return v, float(gj.exit_density_choked(gam, rho)), kP * P
        Pc = max(P, PA)
        with np.errstate(invalid="ignore"):      # sqrt of a rounding-negative 0 at P = P_A
            v = float(np.nan_to_num(gj.exit_velocity_subsonic(Pc, PA, gam, rho)))
        return v, float(gj.exit_density_subsonic(Pc, PA, gam, rho)), PA

    def accel(rho, P, choked):
        v, rho_e, P_e = exit_state(rho, P, choked)
        F = float(gf.momentum_thrust(S, rho_e, v))
        if r.pressure_thrust:
            F += float(gf.pressure_thrust(PA, P_e, S))
        return float(gf.acceleration(F, r.dry_mass, V0, r.g, rho))

    def rates(rho, P, choked):
        if choked:
            drho = float(gj.density_rate_choked(P, S, V0, gam, rho))
            dP = float(gj.pressure_rate_choked_consistent(P, S, V0, gam, rho) if r.consistent_energy
                       else gj.pressure_rate_choked(P, PA, S, V0, gam, rho))
        else:
            Pc = max(P, PA)
            with np.errstate(invalid="ignore"):
                drho = float(np.nan_to_num(gj.density_rate_subsonic(Pc, PA, S, V0, gam, rho)))
                dP = float(np.nan_to_num(gj.pressure_rate_subsonic(Pc, PA, S, V0, gam, rho)))
        return drho, dP

    lifted = [False]

    # the state is (ln ρ, ln P, V, X): the blowdown decays like an exponential, which the
    # logarithms make smooth for the stepper (and keep positive) however far it goes
    def rhs(choked):
        def f(t, y):
            rho, P = np.exp(y[0]), np.exp(y[1])
            V, X = y[2], y[3]
            drho, dP = rates(rho, P, choked)
            a = accel(rho, P, choked)
            if not lifted[0]:
                if a > 0:
                    lifted[0] = True
                elif V <= 0 and X <= 0:
                    a = 0.0
            return [drho / rho, dP / P, a, V]
        return f

    def switch(t, y):                      # P* = P_A: the exit turns subsonic
        return kP * np.exp(y[1]) - PA
    switch.terminal, switch.direction = True, -1

    def done(t, y):
        return np.exp(y[1]) - PA * (1 + end_margin)
    done.terminal, done.direction = True, -1

    def top(t, y):                         # V = 0 from above: an apex within the burn
        return y[2]
    top.direction = -1
    top.terminal = PA == 0                 # in vacuum the apex ends the computation

    # in vacuum the jet never ends; past the point where the impulse it has left (the
    # closed-form impulse of a vacuum blowdown from the current state, chapter 5) would
    # change the velocity by less than 1e-15 of J/M_start, the rocket coasts
    vac_impulse = gf.vacuum_impulse_consistent if r.consistent_energy else gf.vacuum_impulse
    boost = 1 + 1 / gam if r.pressure_thrust else 1.0

    def impulse_left(ln_rho, ln_P):
        return boost * float(vac_impulse(np.exp(ln_P), V0, gam, np.exp(ln_rho)))
    J_start = impulse_left(np.log(rho0), np.log(r.p0))
    M_start = r.dry_mass + rho0 * V0

    def spent(t, y):
        return impulse_left(y[0], y[1]) / r.dry_mass - 1e-15 * J_start / M_start
    spent.terminal, spent.direction = True, -1

    y = np.array([np.log(rho0), np.log(r.p0), 0.0, 0.0])
    t = 0.0
    nfev = 0
    lifted[0] = accel(rho0, r.p0, kP * r.p0 > PA) > 0
    choke_t = 0.0
    tops = []
    sols = []
    t_max = 1e7                            # the terminal events end it long before
    if kP * r.p0 > PA:
        events = (switch, top) + ((spent,) if PA == 0 else ())
        sol = solve_ivp(rhs(True), (t, t_max), y, method=method, rtol=rtol, atol=atol,
                        events=events, dense_output=dense)
        nfev += sol.nfev
        sols.append(sol)
        tops += list(zip(sol.t_events[1], sol.y_events[1]))
        if PA == 0:
            if sol.t_events[1].size:
                ta, ya = float(sol.t_events[1][0]), sol.y_events[1][0]
            elif sol.t_events[2].size:     # coast from where the jet's impulse is spent
                te, ye = float(sol.t_events[2][0]), sol.y_events[2][0]
                up = max(float(ye[2]), 0.0)
                ta, ya = te + up / r.g, [0, 0, 0, float(ye[3]) + up**2 / (2 * r.g)]
            else:
                raise RuntimeError(f"solve_ivp: no apex in vacuum ({sol.message})")
            out = dict(burnout_t=ta, burnout_velocity=0.0, burnout_height=float(ya[3]),
                       apex_t=ta, apex_height=float(ya[3]), choke_t=np.inf, nfev=nfev)
            if dense:
                out["solutions"] = sols
            return out
        if not sol.t_events[0].size:
            raise RuntimeError("solve_ivp: the choked phase did not end")
        t, y = float(sol.t_events[0][0]), sol.y_events[0][0]
        choke_t = t
    sol = solve_ivp(rhs(False), (t, t_max), y, method=method, rtol=rtol, atol=atol,
                    events=(done, top), dense_output=dense)
    nfev += sol.nfev
    sols.append(sol)
    tops += list(zip(sol.t_events[1], sol.y_events[1]))
    if not sol.t_events[0].size:
        raise RuntimeError("solve_ivp: the thrust did not end")
    t, (ln_rho, ln_P, V, X) = float(sol.t_events[0][0]), sol.y_events[0][0]
    rho, P = np.exp(ln_rho), np.exp(ln_P)
    # the last stretch to P = P_A: there P - P_A ∝ τ² (τ = t_b - t), and so is the thrust
    drho, dP = rates(rho, P, False)
    dt = 2 * (P - PA) / abs(dP)
    tb, Vb, Xb = t + dt, V, X
    if lifted[0]:
        push = accel(rho, P, False) + r.g          # thrust / mass at the event
        Vb, Xb = V + (push / 3 - r.g) * dt, X + V * dt + (push / 4 - r.g / 2) * dt**2
    up = max(Vb, 0.0)
    apex_t, apex_h = tb + up / r.g, Xb + up**2 / (2 * r.g)
    if Vb < 0 and tops:                    # the apex came before the end of thrust
        ta, ya = max(tops, key=lambda e: e[1][3])
        apex_t, apex_h = float(ta), float(ya[3])
    out = dict(burnout_t=tb, burnout_velocity=float(Vb), burnout_height=float(Xb),
               apex_t=float(apex_t), apex_height=float(apex_h), choke_t=choke_t, nfev=nfev)
    if dense:
        out["solutions"] = sols
    return out
