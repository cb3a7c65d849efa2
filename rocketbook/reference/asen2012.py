"""A faithful port of a CU Boulder ASEN 2012 bottle-rocket model (Project 2, 2018).

Source: GitHub repository williamcwatkins/ASEN2012Project2 (W. Watkins, P. Stine), commit
bfdbff8aede211847fc976f99225e8bc4fc35a1b: ``Project_2_Code.m`` (constants, initial state,
the ``ode45`` call and the max height / distance it prints), ``Project2Equations.m`` (the
right-hand side, ported line by line in ``_rhs``) and ``PlotParameters.m`` (phase end times).
Its verification-case inputs (``VerificationCaseForProject2.pdf`` of the course, in the same
repository) are the defaults of ``verification_case``.

The model's assumptions, as the MATLAB has them:

- 2-D point mass with state [x, z, vx, vz, m_rocket, m_air, V_air], integrated by ``ode45``
  (default RelTol 1e-3, AbsTol 1e-6, MaxStep 0.1 * 5 s) on the output grid 0:0.001:5 s.
  The three phases switch inside the right-hand side (no events).
- Water phase (V_air < V_bottle): adiabatic air, P = P0 (V_air0/V_air)^gamma; Bernoulli jet
  speed u = sqrt(2 (P - Pa)/rho_w) with the discharge coefficient Cd on the *area*:
  water flow Cd A_t u, thrust 2 Cd A_t (P - Pa) (= flow * u, no pressure thrust); the air mass
  is constant and counted in the rocket mass.
- Air phase (V_air >= V_bottle and P > Pa): isentropic bottle, P = P_end (m_air/m_air0)^gamma
  with P_end = P0 (V_air0/V_bottle)^gamma, T = P/(rho R); choked exit (M = 1, P* and T* =
  2T/(gamma+1)) while P* > Pa, otherwise subsonic with exit pressure Pa; air flow
  Cd rho_e A_t v_e; thrust = flow * v_e + (P_e - Pa) A_t (pressure thrust on the *full*
  throat area A_t). Ends when P <= Pa.
- Ballistic phase: no thrust, constant mass.
- Forces: drag 0.5 rho_air v^2 C_D A_bottle with a fixed ambient density (0.961 kg/m^3),
  thrust and drag along the heading, gravity -g in z.  The heading is the initial one
  (45 deg) while the straight-line distance from the start point is below the stand length
  (0.5 m), the velocity direction after it.  The stand gives no normal force: on the stand
  gravity's component across it acts too (the path sags slightly below 45 deg).
- Start at rest at (x, z) = (0, 0.25 m); the ground is z = 0, 0.25 m *below* the launch point.
  Height and distance are post-processed from the 1 ms samples before the first z < 0:
  max height = max z (measured from the ground, launch point at 0.25 m), distance = max x,
  each floored to the cm (``matlab_max_height``, ``matlab_range`` here).  No other ground: the
  ODE runs to 5 s.
- Constants: g 9.81, Cd 0.8, rho_air 0.961, V_bottle 2 L, Pa 12.1 psi, gamma 1.4, rho_w 1000,
  throat 2.1 cm, bottle 10.5 cm diameter, R 287 J/(kg K), dry mass 0.15 kg, C_D 0.5, stand
  0.5 m; case: 50 psi gage, 1 L water, T 300 K, 45 deg.

``fly`` integrates it with ``scipy.integrate.solve_ivp`` (RK45, the Dormand-Prince pair of
``ode45``).  ``solve_ivp``'s error norm and first step differ from MATLAB's, so at the default
tolerances the numbers agree with the MATLAB run only to the tolerance (an emulation of
MATLAB's own ode45 stepping on this right-hand side prints the published 17.37 m and 60.45 m;
the exact solution is 17.41 m and 60.43 m); pass tight ``rtol`` and ``atol`` for the exact
solution of the model's equations.  Non-terminal events (which do
not change the steps) locate the phase ends, the apex and the landing.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

PSI = 6894.7572931783  # Pa per psi, as in Project_2_Code.m

# Published results of the course's verification case (VerificationCaseForProject2.pdf in
# williamcwatkins/ASEN2012Project2): max height 17.37 m, distance 60.45 m.  As quoted to us;
# the PDF has no machine-readable text here, so these two figures are not re-read from it.
PUBLISHED = {"max_height": 17.37, "range": 60.45}


def verification_case(**overrides) -> dict:
    """The constants and inputs of Project_2_Code.m (SI units), with ``overrides`` applied,
    plus the derived quantities the MATLAB computes from them."""
    c = dict(
        g=9.81,                      # g [m/s^2]
        Cd=0.8,                      # discharge coefficient
        rho_air_amb=0.961,           # rhoAirAmb, ambient air density [kg/m^3]
        vol_bottle=0.002,            # VolBottle [m^3]
        p_amb=12.1 * PSI,            # PAmb [Pa]
        gamma=1.4,
        rho_water=1000.0,            # rhoWater [kg/m^3]
        d_throat=0.021,              # dThroat [m]
        d_bottle=0.105,              # dBottle [m]
        R=287.0,                     # gas constant of air [J/(kg K)]
        m_bottle=0.15,               # mBottle, empty bottle with cones and fins [kg]
        CD=0.5,                      # drag coefficient
        stand_length=0.5,            # Ls [m]
        p_gage=50 * PSI,             # PGageInitial [Pa]
        vol_water=0.001,             # VolWaterInitial [m^3]
        T_air=300.0,                 # TAirInitial [K]
        theta0=45.0,                 # thetainitial [deg]
        x0=0.0,                      # [m]
        z0=0.25,                     # [m], the launch point above the ground
        t_end=5.0,                   # tSpan = 0:0.001:5 [s]
        dt_out=0.001,
    )
    unknown = set(overrides) - set(c)
    if unknown:
        raise ValueError(f"unknown parameters: {sorted(unknown)}")
    c.update(overrides)
    c["A_throat"] = math.pi * (c["d_throat"] / 2) ** 2
    c["A_bottle"] = math.pi * (c["d_bottle"] / 2) ** 2
    c["p_abs"] = c["p_gage"] + c["p_amb"]
    c["vol_air0"] = c["vol_bottle"] - c["vol_water"]
    c["m_air0"] = c["p_abs"] * c["vol_air0"] / (c["R"] * c["T_air"])
    c["m_rocket0"] = c["m_bottle"] + c["rho_water"] * c["vol_water"] + c["m_air0"]
    th = math.radians(c["theta0"])
    c["heading0"] = (math.cos(th), math.sin(th))
    return c


def water_rocket_options(case: dict) -> dict:
    """The options of ``rocketbook.WaterRocket`` that fly ``case`` (a
    ``verification_case()``) as this model does: chapter 11's mapping, one to one."""
    return dict(
        p0=case["p_abs"],                               # gauge + ambient [Pa]
        fill=case["vol_water"] / case["vol_bottle"],    # water volume / bottle volume
        p_atm=case["p_amb"],                            # Boulder: 12.1 psi [Pa]
        bottle_area=case["A_bottle"],                   # 10.5 cm across [m²]
        length=case["vol_bottle"] / case["A_bottle"],   # a cylinder of 2 L [m]
        nozzle_area=case["Cd"] * case["A_throat"],      # their C_d is on the area [m²]
        velocity_coefficient=1.0,                       # ... not on the jet speed
        dry_mass=case["m_bottle"], T0=case["T_air"], gamma=case["gamma"],
        rho=case["rho_water"], g=case["g"],
        R=8.31, molar_mass=8.31 / case["R"],            # R/M = 287 J/(kg K), theirs
        air_density=case["rho_air_amb"],                # fixed 0.961 kg/m³
        drag_coefficient=case["CD"], frontal_area=case["A_bottle"],
        air_pulse=True, air_mass=True, inertial_head=False,
        launch_angle=case["theta0"], rail_length=case["stand_length"])


def _air_pressure(c, m_air):
    """Equations 13-14: bottle pressure in the air phase (isentropic from the end of water).

    A trial stage can overshoot to m_air < 0; MATLAB then gets a complex pressure whose real
    part is negative, so its ``PAirThrust > PAmb`` test picks the ballistic phase.  Clamping
    at 0 picks the same branch without complex numbers.
    """
    p_end = c["p_abs"] * (c["vol_air0"] / c["vol_bottle"]) ** c["gamma"]
    return p_end * (max(m_air, 0.0) / c["m_air0"]) ** c["gamma"]


def _rhs(t, y, c):
    """Project2Equations.m: d/dt [x, z, vx, vz, m_rocket, m_air, V_air]."""
    x, z, vx, vz, m_rocket, m_air, vol_air = y
    g, Cd, gam, R, At, Pa = c["g"], c["Cd"], c["gamma"], c["R"], c["A_throat"], c["p_amb"]
    v = math.hypot(vx, vz)
    drag = c["rho_air_amb"] / 2 * v**2 * c["CD"] * c["A_bottle"]

    if vol_air < c["vol_bottle"]:                       # phase 1, water thrust
        p = c["p_abs"] * (c["vol_air0"] / vol_air) ** gam
        thrust = 2 * Cd * At * (p - Pa)
        d_vol = Cd * At * math.sqrt(2 / c["rho_water"] * (p - Pa))
        d_m_rocket = -Cd * c["rho_water"] * At * math.sqrt(2 * (p - Pa) / c["rho_water"])
        d_m_air = 0.0
    elif (p := _air_pressure(c, m_air)) > Pa:           # phase 2, air thrust
        rho = m_air / c["vol_bottle"]
        T = p / (rho * R)
        p_crit = p * (2 / (gam + 1)) ** (gam / (gam - 1))
        if p_crit > Pa:                                 # choked
            p_exit = p_crit
            T_exit = 2 / (gam + 1) * T
            v_exit = math.sqrt(gam * R * T_exit)
        else:                                           # subsonic, exit at ambient pressure
            p_exit = Pa
            mach = math.sqrt(2 / (gam - 1) * ((p / Pa) ** ((gam - 1) / gam) - 1))
            T_exit = T / (1 + (gam - 1) / 2 * mach**2)
            v_exit = mach * math.sqrt(gam * R * T_exit)
        rho_exit = p_exit / (R * T_exit)
        d_m_air = -Cd * rho_exit * At * v_exit
        thrust = -d_m_air * v_exit + (p_exit - Pa) * At
        d_m_rocket = d_m_air
        d_vol = 0.0
    else:                                               # phase 3, ballistic
        thrust = d_vol = d_m_rocket = d_m_air = 0.0

    if math.hypot(x - c["x0"], z - c["z0"]) < c["stand_length"]:
        hx, hz = c["heading0"]                          # on the stand
    else:
        hx, hz = vx / v, vz / v                         # along the velocity
    return [vx, vz, (thrust - drag) * hx / m_rocket, (thrust - drag) * hz / m_rocket - g,
            d_m_rocket, d_m_air, d_vol]


def fly(rtol=1e-3, atol=1e-6, **overrides) -> dict:
    """Integrate the case (``overrides`` go to ``verification_case``).

    Returns ``stand_exit_angle`` (the velocity's direction leaving the stand, degrees),
    ``max_height`` [m above the ground, the launch point being z0 = 0.25 m above it]
    and ``range`` [m, downrange x where z first returns to 0, the ground], both from the dense
    solution, with ``max_height_above_launch`` and ``range_at_launch_height`` (x where z comes
    back down to z0) for comparing with a model that starts on the ground; the MATLAB's own
    post-processing of the 1 ms samples (``matlab_max_height``, ``matlab_range``, floored to
    the cm); times ``t_stand`` (leaves the stand), ``t_water_out``, ``t_air_out``, ``t_apex``,
    ``t_landing``; and ``trajectory`` = {t, x, z} (1 ms samples up to the landing).
    """
    c = verification_case(**overrides)
    Pa = c["p_amb"]

    def water_out(t, y, c):
        return y[6] - c["vol_bottle"]

    def air_out(t, y, c):
        return _air_pressure(c, y[5]) - Pa if y[6] >= c["vol_bottle"] else 1.0

    def stand(t, y, c):
        return math.hypot(y[0] - c["x0"], y[1] - c["z0"]) - c["stand_length"]

    def apex(t, y, c):
        return y[3]

    def launch_height(t, y, c):
        return y[1] - c["z0"]

    def ground(t, y, c):
        return y[1]

    water_out.direction, air_out.direction, stand.direction = 1, -1, 1
    apex.direction, launch_height.direction, ground.direction = -1, -1, -1
    events = [water_out, air_out, stand, apex, launch_height, ground]

    y0 = [c["x0"], c["z0"], 0.0, 0.0, c["m_rocket0"], c["m_air0"], c["vol_air0"]]
    n_out = int(round(c["t_end"] / c["dt_out"]))
    t_eval = np.linspace(0.0, n_out * c["dt_out"], n_out + 1)
    sol = solve_ivp(_rhs, (0.0, c["t_end"]), y0, method="RK45", t_eval=t_eval, rtol=rtol,
                    atol=atol, max_step=0.1 * c["t_end"], events=events, dense_output=True,
                    args=(c,))
    if sol.status != 0:
        raise RuntimeError(sol.message)

    def first(k, after=0.0):
        ts = [t for t in sol.t_events[k] if t > after]
        return float(ts[0]) if ts else float("nan")

    t_apex = first(3, after=1e-9)
    t_launch_height = first(4, after=t_apex)
    t_landing = first(5, after=t_apex)

    # MATLAB: stop = find(z < 0); x, z up to the sample before it; floor to the cm.
    below = np.flatnonzero(sol.y[1] < 0)
    n = below[0] if below.size else len(sol.t)
    xs, zs = sol.y[0][:n], sol.y[1][:n]
    t_stand = first(2)
    at_stand = sol.sol(t_stand)
    return {
        "max_height": float(sol.sol(t_apex)[1]),
        "range": float(sol.sol(t_landing)[0]),
        "max_height_above_launch": float(sol.sol(t_apex)[1]) - c["z0"],
        "range_at_launch_height": float(sol.sol(t_launch_height)[0]),
        "matlab_max_height": math.floor(zs.max() * 100) / 100,
        "matlab_range": math.floor(xs.max() * 100) / 100,
        "t_stand": t_stand,
        # the direction of the velocity when the rocket leaves the stand [degrees]: below
        # the launch angle, because the stand does not hold the rocket against gravity
        "stand_exit_angle": math.degrees(math.atan2(at_stand[3], at_stand[2])),
        "t_water_out": first(0),
        "t_air_out": first(1),
        "t_apex": t_apex,
        "t_landing": t_landing,
        "trajectory": {"t": sol.t[:n], "x": xs, "z": zs},
        "rtol": rtol,
        "atol": atol,
        "nfev": sol.nfev,
    }
