# Generated from book/13-thrust-stand.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/13-thrust-stand.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("stand_response")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'high_pass_decay': (
        "exp(Mul(Integer(-1), Symbol('Delta_t', positive=True), Pow(Symbol('tau', positive=True),"
        ' Integer(-1))))'
    ),
    'high_pass_gain': (
        "Mul(Integer(-1), Pow(Symbol('Delta_t', positive=True), Integer(-1)), Symbol('tau', "
        "positive=True), expm1(Mul(Integer(-1), Symbol('Delta_t', positive=True), "
        "Pow(Symbol('tau', positive=True), Integer(-1)))))"
    ),
}

EQUATIONS = {
    'high_pass_decay': '(stand)',
    'high_pass_gain': '(stand)',
}

DESCRIPTIONS = {
    'high_pass_decay': 'Factor by which the reading relaxes over one sample step.',
    'high_pass_gain': 'Reading gained per newton of force change over one step, the force linear within the step.',
}
