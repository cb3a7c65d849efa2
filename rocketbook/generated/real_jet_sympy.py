# Generated from book/10-real-nozzle-launch.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/10-real-nozzle-launch.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("real_jet")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'air_mass': (
        "Mul(Symbol('P', positive=True), Pow(Symbol('R', positive=True), Integer(-1)), "
        "Pow(Symbol('T', positive=True), Integer(-1)), Symbol('V_0', positive=True), "
        "Symbol('m_0', positive=True))"
    ),
    'exhaust_velocity_real': (
        "Mul(Symbol('C_v', positive=True), Pow(Symbol('rho', positive=True), Rational(-1, 2)), "
        "Pow(Add(Mul(Integer(2), Symbol('P', positive=True)), Mul(Integer(-1), Integer(2), "
        "Symbol('P_A', nonnegative=True))), Rational(1, 2)))"
    ),
    'jet_speed_squared_at_rest': (
        "Mul(Integer(2), Pow(Symbol('C_v', positive=True), Integer(2)), Pow(Symbol('rho', "
        "positive=True), Integer(-1)), Add(Symbol('P', positive=True), Mul(Integer(-1), "
        "Symbol('P_A', nonnegative=True)), Mul(Symbol('f', real=True), Symbol('rho', "
        "positive=True), Add(Symbol('L', positive=True), Mul(Integer(-1), Symbol('x', "
        'positive=True))))))'
    ),
    'jet_speed_squared_in_flight': (
        "Mul(Integer(2), Pow(Symbol('C_v', positive=True), Integer(2)), Pow(Symbol('rho', "
        "positive=True), Integer(-1)), Pow(Add(Mul(Integer(-1), Integer(2), Pow(Symbol('C_v', "
        "positive=True), Integer(2)), Symbol('L', positive=True), Symbol('S', positive=True), "
        "Symbol('rho', positive=True)), Mul(Integer(2), Pow(Symbol('C_v', positive=True), "
        "Integer(2)), Symbol('S', positive=True), Symbol('rho', positive=True), Symbol('x', "
        "positive=True)), Symbol('M', positive=True)), Integer(-1)), Add(Mul(Integer(-1), "
        "Symbol('D', nonnegative=True), Symbol('L', positive=True), Symbol('rho', "
        "positive=True)), Mul(Symbol('D', nonnegative=True), Symbol('rho', positive=True), "
        "Symbol('x', positive=True)), Mul(Symbol('M', positive=True), Symbol('P', "
        "positive=True)), Mul(Integer(-1), Symbol('M', positive=True), Symbol('P_A', "
        'nonnegative=True))))'
    ),
    'rocket_mass_with_air': (
        "Add(Symbol('M_0', positive=True), Mul(Symbol('S_1', positive=True), Symbol('rho', "
        "positive=True), Add(Symbol('L', positive=True), Mul(Integer(-1), Symbol('x', "
        "positive=True)))), Symbol('m_a', nonnegative=True))"
    ),
    'tube_exit_pressure': (
        "Mul(Symbol('P_0', positive=True), Pow(Add(Mul(Integer(-1), Symbol('A_t', positive=True),"
        " Symbol('L_t', positive=True), Pow(Symbol('S_1', positive=True), Integer(-1)), "
        "Pow(Symbol('x_0', positive=True), Integer(-1))), Integer(1)), Symbol('gamma', "
        'positive=True)))'
    ),
    'tube_exit_temperature': (
        "Mul(Symbol('T_0', positive=True), Pow(Mul(Pow(Symbol('S_1', positive=True), "
        "Integer(-1)), Pow(Symbol('x_0', positive=True), Integer(-1)), Add(Mul(Integer(-1), "
        "Symbol('A_t', positive=True), Symbol('L_t', positive=True)), Mul(Symbol('S_1', "
        "positive=True), Symbol('x_0', positive=True)))), Add(Symbol('gamma', positive=True), "
        'Integer(-1))))'
    ),
    'tube_force': (
        "Mul(Symbol('A_t', positive=True), Add(Symbol('P', positive=True), Mul(Integer(-1), "
        "Symbol('P_A', nonnegative=True))))"
    ),
    'tube_pressure': (
        "Mul(Symbol('P_0', positive=True), Pow(Mul(Add(Mul(Integer(-1), Symbol('A_t', "
        "positive=True), Symbol('L_t', positive=True)), Mul(Symbol('S_1', positive=True), "
        "Symbol('x_0', positive=True))), Pow(Add(Mul(Integer(-1), Symbol('A_t', positive=True), "
        "Symbol('L_t', positive=True)), Mul(Symbol('A_t', positive=True), Symbol('s', "
        "nonnegative=True)), Mul(Symbol('S_1', positive=True), Symbol('x_0', positive=True))), "
        "Integer(-1))), Symbol('gamma', positive=True)))"
    ),
    'tube_work': (
        "Add(Mul(Integer(-1), Symbol('A_t', positive=True), Symbol('L_t', positive=True), "
        "Symbol('P_A', nonnegative=True)), Mul(Integer(-1), Symbol('P_0', positive=True), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)), Add(Mul(Integer(-1),"
        " Symbol('A_t', positive=True), Symbol('L_t', positive=True)), Mul(Symbol('S_1', "
        "positive=True), Symbol('x_0', positive=True))), expm1(Mul(Add(Symbol('gamma', "
        "positive=True), Integer(-1)), log1p(Mul(Integer(-1), Symbol('A_t', positive=True), "
        "Symbol('L_t', positive=True), Pow(Symbol('S_1', positive=True), Integer(-1)), "
        "Pow(Symbol('x_0', positive=True), Integer(-1))))))))"
    ),
}

EQUATIONS = {
    'air_mass': None,
    'exhaust_velocity_real': None,
    'jet_speed_squared_at_rest': None,
    'jet_speed_squared_in_flight': None,
    'rocket_mass_with_air': '(3-2)',
    'tube_exit_pressure': None,
    'tube_exit_temperature': None,
    'tube_force': None,
    'tube_pressure': None,
    'tube_work': None,
}

DESCRIPTIONS = {
    'air_mass': 'Mass of the air of volume V_0 at pressure P and temperature T [kg].',
    'exhaust_velocity_real': "Jet speed with the neck's losses, C_v times (2-1) [m/s].",
    'jet_speed_squared_at_rest': 'Squared jet speed with the inertial head of the column L - x under a given specific force f (f = g on the pad) [m²/s²].',
    'jet_speed_squared_in_flight': 'Squared jet speed with the inertial head in flight, where the specific force is (rho S u² - D)/M [m²/s²].',
    'rocket_mass_with_air': 'Bottle, the water still in it and the air on board [kg].',
    'tube_exit_pressure': 'Air pressure when the bottle leaves the launch tube [Pa].',
    'tube_exit_temperature': 'Air temperature when the bottle leaves the launch tube [K].',
    'tube_force': "Push of the air on the launch tube's cross-section [N].",
    'tube_pressure': 'Air pressure after the bottle slid a distance s up the launch tube [Pa].',
    'tube_work': 'Work of the air on the launch tube over its length, net of the outside air [J].',
}
