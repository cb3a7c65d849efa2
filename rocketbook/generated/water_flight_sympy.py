# Generated from book/02-water-flight.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/02-water-flight.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("water_flight")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'acceleration': (
        "Add(Mul(Integer(2), Symbol('S', positive=True), Pow(Add(Symbol('M_0', positive=True), "
        "Mul(Symbol('S_1', positive=True), Symbol('rho', positive=True), Add(Symbol('L', "
        "positive=True), Mul(Integer(-1), Symbol('x', positive=True))))), Integer(-1)), "
        "Add(Symbol('P', positive=True), Mul(Integer(-1), Symbol('P_A', nonnegative=True)))), "
        "Mul(Integer(-1), Symbol('g', positive=True)))"
    ),
    'acceleration_of_surface_speed': (
        "Add(Mul(Integer(-1), Symbol('g', positive=True)), Mul(Pow(Symbol('S', positive=True), "
        "Integer(-1)), Pow(Symbol('S_1', positive=True), Integer(2)), Symbol('rho', "
        "positive=True), Pow(Symbol('xdot', real=True), Integer(2)), Pow(Add(Symbol('M_0', "
        "positive=True), Mul(Symbol('S_1', positive=True), Symbol('rho', positive=True), "
        "Add(Symbol('L', positive=True), Mul(Integer(-1), Symbol('x', positive=True))))), "
        'Integer(-1))))'
    ),
    'rocket_mass': (
        "Add(Symbol('M_0', positive=True), Mul(Symbol('S_1', positive=True), Symbol('rho', "
        "positive=True), Add(Symbol('L', positive=True), Mul(Integer(-1), Symbol('x', "
        'positive=True)))))'
    ),
    'thrust': (
        "Mul(Integer(2), Symbol('S', positive=True), Add(Symbol('P', positive=True), "
        "Mul(Integer(-1), Symbol('P_A', nonnegative=True))))"
    ),
}

EQUATIONS = {
    'acceleration': '(3-1′)',
    'acceleration_of_surface_speed': '(3-1′) with (2-2)',
    'rocket_mass': '(3-2)',
    'thrust': '(3-1)',
}

DESCRIPTIONS = {
    'acceleration': 'Upward acceleration of the rocket while the jet runs.',
    'acceleration_of_surface_speed': 'The same acceleration from the surface speed dx/dt instead of P.',
    'rocket_mass': 'Mass of bottle plus the water still in it, at air-column length x.',
    'thrust': 'Thrust: momentum flux rho S v^2 of the jet, with v from (2-1).',
}
