# Generated from book/03-compressible-bernoulli.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/03-compressible-bernoulli.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("compressible_bernoulli")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'bernoulli_constant': (
        "Add(Mul(Symbol('P', positive=True), Symbol('gamma', positive=True), Pow(Symbol('rho', "
        "positive=True), Integer(-1)), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), "
        "Integer(-1))), Mul(Rational(1, 2), Pow(Symbol('v', positive=True), Integer(2))))"
    ),
    'enthalpy_per_mass': (
        "Mul(Symbol('P', positive=True), Symbol('gamma', positive=True), Pow(Symbol('rho', "
        "positive=True), Integer(-1)), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), "
        'Integer(-1)))'
    ),
    'gas_density': (
        "Mul(Symbol('P', positive=True), Pow(Symbol('R', positive=True), Integer(-1)), "
        "Pow(Symbol('T', positive=True), Integer(-1)), Symbol('m_0', positive=True))"
    ),
    'gas_temperature': (
        "Mul(Symbol('P', positive=True), Pow(Symbol('R', positive=True), Integer(-1)), "
        "Symbol('m_0', positive=True), Pow(Symbol('rho', positive=True), Integer(-1)))"
    ),
    'heat_capacity_p': (
        "Mul(Symbol('R', positive=True), Symbol('gamma', positive=True), Pow(Add(Symbol('gamma', "
        'positive=True), Integer(-1)), Integer(-1)))'
    ),
    'heat_capacity_v': (
        "Mul(Symbol('R', positive=True), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), "
        'Integer(-1)))'
    ),
    'internal_energy_per_mass': (
        "Mul(Symbol('P', positive=True), Pow(Symbol('rho', positive=True), Integer(-1)), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))"
    ),
    'sound_speed': (
        "Mul(Pow(Symbol('P', positive=True), Rational(1, 2)), Pow(Symbol('gamma', positive=True),"
        " Rational(1, 2)), Pow(Symbol('rho', positive=True), Rational(-1, 2)))"
    ),
}

EQUATIONS = {
    'bernoulli_constant': '(4-2)',
    'enthalpy_per_mass': '(4-2)',
    'gas_density': '(5-4)',
    'gas_temperature': '(5-4)',
    'heat_capacity_p': '(§4, Mayer)',
    'heat_capacity_v': '(§4, Mayer)',
    'internal_energy_per_mass': '(§4)',
    'sound_speed': '(4-2)',
}

DESCRIPTIONS = {
    'bernoulli_constant': 'The quantity constant along a steady stream tube of an ideal gas.',
    'enthalpy_per_mass': 'Enthalpy per unit mass, E + P/rho.',
    'gas_density': 'Density from the ideal-gas law m0 P = rho R T.',
    'gas_temperature': 'Temperature from the ideal-gas law m0 P = rho R T.',
    'heat_capacity_p': 'Molar heat capacity at constant pressure.',
    'heat_capacity_v': 'Molar heat capacity at constant volume, from C_P - C_V = R and gamma = C_P/C_V.',
    'internal_energy_per_mass': 'Internal energy per unit mass of an ideal gas, P/(rho (gamma - 1)).',
    'sound_speed': 'Speed of sound sqrt(gamma P / rho).',
}
