# Generated from book/11-distance.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/11-distance.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("distance")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'ballistic_range': (
        "Mul(Symbol('V', real=True), Pow(Symbol('g', positive=True), Integer(-1)), "
        "Add(Mul(Symbol('V', real=True), sin(Symbol('theta', real=True))), "
        "Pow(Add(Mul(Pow(Symbol('V', real=True), Integer(2)), Pow(sin(Symbol('theta', "
        "real=True)), Integer(2))), Mul(Integer(2), Symbol('g', positive=True), Symbol('h', "
        "nonnegative=True))), Rational(1, 2))), cos(Symbol('theta', real=True)))"
    ),
    'best_ballistic_angle': (
        "atan(Mul(Symbol('V', real=True), Pow(Add(Pow(Symbol('V', real=True), Integer(2)), "
        "Mul(Integer(2), Symbol('g', positive=True), Symbol('h', nonnegative=True))), "
        'Rational(-1, 2))))'
    ),
    'max_ballistic_range': (
        "Mul(Symbol('V', real=True), Pow(Symbol('g', positive=True), Integer(-1)), "
        "Pow(Add(Pow(Symbol('V', real=True), Integer(2)), Mul(Integer(2), Symbol('g', "
        "positive=True), Symbol('h', nonnegative=True))), Rational(1, 2)))"
    ),
}

EQUATIONS = {
    'ballistic_range': None,
    'best_ballistic_angle': None,
    'max_ballistic_range': None,
}

DESCRIPTIONS = {
    'ballistic_range': 'Drag-free range of a projectile launched at speed V and angle theta from a height h above the landing level [m].',
    'best_ballistic_angle': 'Launch angle of the longest drag-free range from a height h [rad].',
    'max_ballistic_range': 'The longest drag-free range from a height h, at the best angle [m].',
}
