# Generated from book/08-air-pulse.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/08-air-pulse.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("air_pulse")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'isentrope': (
        "Mul(Symbol('P_0', positive=True), Pow(Mul(Pow(Symbol('L', positive=True), Integer(-1)), "
        "Symbol('x_0', positive=True)), Symbol('gamma', positive=True)), Pow(Mul(Symbol('L', "
        "positive=True), Pow(Symbol('P_0', positive=True), Integer(-1)), Symbol('R', "
        "positive=True), Symbol('T_0', positive=True), Pow(Symbol('m_0', positive=True), "
        "Integer(-1)), Symbol('rho', positive=True), Pow(Symbol('x_0', positive=True), "
        "Integer(-1))), Symbol('gamma', positive=True)))"
    ),
    'pulse_start_density': (
        "Mul(Pow(Symbol('L', positive=True), Integer(-1)), Symbol('P_0', positive=True), "
        "Pow(Symbol('R', positive=True), Integer(-1)), Pow(Symbol('T_0', positive=True), "
        "Integer(-1)), Symbol('m_0', positive=True), Symbol('x_0', positive=True))"
    ),
    'pulse_start_pressure': (
        "Mul(Symbol('P_0', positive=True), Pow(Mul(Pow(Symbol('L', positive=True), Integer(-1)), "
        "Symbol('x_0', positive=True)), Symbol('gamma', positive=True)))"
    ),
    'pulse_start_temperature': (
        "Mul(Symbol('T_0', positive=True), Pow(Mul(Pow(Symbol('L', positive=True), Integer(-1)), "
        "Symbol('x_0', positive=True)), Add(Symbol('gamma', positive=True), Integer(-1))))"
    ),
    'thrust_choked': (
        "Mul(Symbol('S', positive=True), Add(Mul(Symbol('P', positive=True), Pow(Mul(Integer(2), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), Mul(Symbol('gamma', "
        "positive=True), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))), "
        "Add(Symbol('gamma', positive=True), Integer(1))), Mul(Integer(-1), Symbol('P_A', "
        'nonnegative=True))))'
    ),
    'thrust_subsonic': (
        "Mul(Integer(2), Symbol('P', positive=True), Symbol('S', positive=True), Symbol('gamma', "
        "positive=True), Pow(Mul(Pow(Symbol('P', positive=True), Integer(-1)), Symbol('P_A', "
        "nonnegative=True)), Pow(Symbol('gamma', positive=True), Integer(-1))), Add(Integer(1), "
        "Mul(Integer(-1), Pow(Mul(Pow(Symbol('P', positive=True), Integer(-1)), Symbol('P_A', "
        "nonnegative=True)), Mul(Pow(Symbol('gamma', positive=True), Integer(-1)), "
        "Add(Symbol('gamma', positive=True), Integer(-1)))))), Pow(Add(Symbol('gamma', "
        'positive=True), Integer(-1)), Integer(-1)))'
    ),
}

EQUATIONS = {
    'isentrope': None,
    'pulse_start_density': None,
    'pulse_start_pressure': '(2-3)',
    'pulse_start_temperature': None,
    'thrust_choked': None,
    'thrust_subsonic': None,
}

DESCRIPTIONS = {
    'isentrope': 'Bottle pressure at density rho along the air pulse.',
    'pulse_start_density': 'Air density when the water is gone [kg/m³].',
    'pulse_start_pressure': 'Air pressure when the water is gone (x = L) [Pa].',
    'pulse_start_temperature': 'Air temperature when the water is gone [K].',
    'thrust_choked': 'Thrust of the choked air jet, momentum and pressure thrust, at bottle pressure P [N].',
    'thrust_subsonic': 'Thrust of the subsonic air jet at bottle pressure P [N].',
}
