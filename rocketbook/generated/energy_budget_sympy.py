# Generated from book/12-loss-budget.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/12-loss-budget.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("energy_budget")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'ejecta_power': (
        "Mul(Integer(-1), Rational(1, 2), Symbol('Mdot', real=True), Add(Pow(Symbol('V', "
        "real=True), Integer(2)), Mul(Integer(2), Symbol('g', positive=True), Symbol('h', "
        'real=True))))'
    ),
    'mechanical_energy': (
        "Add(Mul(Rational(1, 2), Symbol('M', positive=True), Pow(Symbol('V', real=True), "
        "Integer(2))), Mul(Symbol('M', positive=True), Symbol('g', positive=True), Symbol('h', "
        'real=True)))'
    ),
}

EQUATIONS = {
    'ejecta_power': None,
    'mechanical_energy': None,
}

DESCRIPTIONS = {
    'ejecta_power': "Power carried away by mass leaving at the rate -Mdot with the rocket's speed V and height h [W].",
    'mechanical_energy': 'Kinetic and potential energy of a rocket of mass M at speed V and height h [J].',
}
