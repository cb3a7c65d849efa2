# Generated from book/01-water-jet.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/01-water-jet.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("water_jet")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'air_internal_energy': (
        "Mul(Symbol('P', positive=True), Symbol('S_1', positive=True), Symbol('x', "
        "positive=True), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))"
    ),
    'air_pressure': (
        "Mul(Symbol('P_0', positive=True), Pow(Mul(Pow(Symbol('x', positive=True), Integer(-1)), "
        "Symbol('x_0', positive=True)), Symbol('gamma', positive=True)))"
    ),
    'air_temperature': (
        "Mul(Symbol('T_0', positive=True), Pow(Mul(Pow(Symbol('x', positive=True), Integer(-1)), "
        "Symbol('x_0', positive=True)), Add(Symbol('gamma', positive=True), Integer(-1))))"
    ),
    'atmosphere_work_power': (
        "Mul(Symbol('P_A', nonnegative=True), Symbol('S', positive=True), Symbol('v', "
        'positive=True))'
    ),
    'exhaust_velocity': (
        "Mul(Pow(Symbol('rho', positive=True), Rational(-1, 2)), Pow(Add(Mul(Integer(2), "
        "Symbol('P', positive=True)), Mul(Integer(-1), Integer(2), Symbol('P_A', "
        'nonnegative=True))), Rational(1, 2)))'
    ),
    'jet_stop_position': (
        "Pow(Mul(Symbol('P_0', positive=True), Pow(Symbol('P_A', nonnegative=True), Integer(-1)),"
        " Pow(Symbol('x_0', positive=True), Symbol('gamma', positive=True))), Pow(Symbol('gamma',"
        ' positive=True), Integer(-1)))'
    ),
    'kinetic_power': (
        "Mul(Rational(1, 2), Symbol('S', positive=True), Symbol('rho', positive=True), "
        "Pow(Symbol('v', positive=True), Integer(3)))"
    ),
    'surface_speed': (
        "Mul(Symbol('S', positive=True), Pow(Symbol('S_1', positive=True), Integer(-1)), "
        "Pow(Symbol('rho', positive=True), Rational(-1, 2)), Pow(Add(Mul(Integer(2), "
        "Symbol('P_0', positive=True), Pow(Mul(Pow(Symbol('x', positive=True), Integer(-1)), "
        "Symbol('x_0', positive=True)), Symbol('gamma', positive=True))), Mul(Integer(-1), "
        "Integer(2), Symbol('P_A', nonnegative=True))), Rational(1, 2)))"
    ),
    'surface_speed_near_stop': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P_A', nonnegative=True), Rational(1, "
        "2)), Symbol('S', positive=True), Pow(Symbol('S_1', positive=True), Integer(-1)), "
        "Pow(Symbol('rho', positive=True), Rational(-1, 2)), Pow(expm1(Mul(Symbol('gamma', "
        "positive=True), log1p(Mul(Symbol('d_e', positive=True), Pow(Symbol('x', positive=True), "
        'Integer(-1)))))), Rational(1, 2)))'
    ),
    'surface_speed_of_jet': (
        "Mul(Symbol('S', positive=True), Pow(Symbol('S_1', positive=True), Integer(-1)), "
        "Symbol('v', positive=True))"
    ),
    'vacuum_burn_time': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P_0', positive=True), Rational(-1, 2)),"
        " Pow(Symbol('S', positive=True), Integer(-1)), Symbol('S_1', positive=True), "
        "Pow(Symbol('rho', positive=True), Rational(1, 2)), Pow(Symbol('x_0', positive=True), "
        "Mul(Integer(-1), Rational(1, 2), Symbol('gamma', positive=True))), Add(Pow(Symbol('L', "
        "positive=True), Add(Mul(Rational(1, 2), Symbol('gamma', positive=True)), Integer(1))), "
        "Mul(Integer(-1), Pow(Symbol('x_0', positive=True), Add(Mul(Rational(1, 2), "
        "Symbol('gamma', positive=True)), Integer(1))))), Pow(Add(Symbol('gamma', positive=True),"
        ' Integer(2)), Integer(-1)))'
    ),
    'vacuum_surface_position': (
        "Pow(Add(Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P_0', positive=True), "
        "Rational(1, 2)), Symbol('S', positive=True), Pow(Symbol('S_1', positive=True), "
        "Integer(-1)), Pow(Symbol('rho', positive=True), Rational(-1, 2)), Symbol('t', "
        "nonnegative=True), Pow(Symbol('x_0', positive=True), Mul(Rational(1, 2), Symbol('gamma',"
        " positive=True))), Add(Mul(Rational(1, 2), Symbol('gamma', positive=True)), "
        "Integer(1))), Pow(Symbol('x_0', positive=True), Add(Mul(Rational(1, 2), Symbol('gamma', "
        "positive=True)), Integer(1)))), Pow(Add(Mul(Rational(1, 2), Symbol('gamma', "
        'positive=True)), Integer(1)), Integer(-1)))'
    ),
}

EQUATIONS = {
    'air_internal_energy': None,
    'air_pressure': '(2-3)',
    'air_temperature': '(§2, T V^(γ-1) = const)',
    'atmosphere_work_power': '(§2 energy balance)',
    'exhaust_velocity': '(2-1)',
    'jet_stop_position': None,
    'kinetic_power': '(§2 energy balance)',
    'surface_speed': '(2-2′)',
    'surface_speed_near_stop': '(2-2′)',
    'surface_speed_of_jet': '(2-2)',
    'vacuum_burn_time': None,
    'vacuum_surface_position': None,
}

DESCRIPTIONS = {
    'air_internal_energy': 'Internal energy n C_V T = P V/(γ-1) of the air column [J].',
    'air_pressure': 'Pressure of the air column of length x after adiabatic expansion from x0.',
    'air_temperature': 'Temperature of the air column of length x (first law, adiabatic).',
    'atmosphere_work_power': 'Rate W of work done by the jet pushing the atmosphere away [J/s].',
    'exhaust_velocity': 'Jet speed relative to the bottle for air pressure P (quasi-steady Bernoulli).',
    'jet_stop_position': 'Air-column length at which the air is back at P_A and the jet stops.',
    'kinetic_power': 'Rate K at which the jet carries away kinetic energy [J/s].',
    'surface_speed': 'Speed of the water surface, dx/dt, at air-column length x.',
    'surface_speed_near_stop': 'dx/dt written with d_e = x_e - x, free of rounding as x approaches x_e.',
    'surface_speed_of_jet': 'dx/dt = S v / S1 for a jet of speed v (mass conservation).',
    'vacuum_burn_time': 'Closed-form time for the surface to reach L when P_A = 0.',
    'vacuum_surface_position': 'Closed-form x(t) for a jet into vacuum (P_A = 0).',
}
