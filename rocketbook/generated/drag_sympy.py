# Generated from book/09-drag-coast.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/09-drag-coast.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("drag")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'drag_force': (
        "Mul(Rational(1, 2), Symbol('A', positive=True), Symbol('C_D', positive=True), "
        "Pow(Symbol('V', real=True), Integer(2)), Symbol('rho_a', positive=True))"
    ),
    'fall_start_time': (
        "Mul(Pow(Symbol('g', positive=True), Integer(-1)), Symbol('v_t', positive=True), "
        "atanh(Mul(Pow(Symbol('v_t', positive=True), Integer(-1)), Symbol('w_b', "
        'positive=True))))'
    ),
    'fall_time': (
        "Mul(Pow(Symbol('g', positive=True), Integer(-1)), Symbol('v_t', positive=True), "
        "log1p(Add(expm1(Mul(Symbol('H', positive=True), Symbol('g', positive=True), "
        "Pow(Symbol('v_t', positive=True), Integer(-2)))), Pow(expm1(Mul(Integer(2), Symbol('H', "
        "positive=True), Symbol('g', positive=True), Pow(Symbol('v_t', positive=True), "
        'Integer(-2)))), Rational(1, 2)))))'
    ),
    'fallen_distance': (
        "Mul(Pow(Symbol('g', positive=True), Integer(-1)), Pow(Symbol('v_t', positive=True), "
        "Integer(2)), log1p(Mul(Integer(2), Pow(sinh(Mul(Rational(1, 2), Symbol('g', "
        "positive=True), Symbol('t', nonnegative=True), Pow(Symbol('v_t', positive=True), "
        'Integer(-1)))), Integer(2)))))'
    ),
    'falling_speed': (
        "Mul(Symbol('v_t', positive=True), tanh(Mul(Symbol('g', positive=True), Symbol('t', "
        "nonnegative=True), Pow(Symbol('v_t', positive=True), Integer(-1)))))"
    ),
    'horizontal_speed': (
        "Pow(Add(Mul(Pow(Symbol('v_t', positive=True), Integer(-2)), Add(Mul(Integer(-1), "
        "log(Add(tan(Symbol('theta', real=True)), sec(Symbol('theta', real=True))))), "
        "log(Add(tan(Symbol('theta_0', positive=True)), sec(Symbol('theta_0', positive=True)))), "
        "Mul(Integer(-1), tan(Symbol('theta', real=True)), sec(Symbol('theta', real=True))), "
        "Mul(tan(Symbol('theta_0', positive=True)), sec(Symbol('theta_0', positive=True))))), "
        "Pow(Symbol('u_0', positive=True), Integer(-2))), Rational(-1, 2))"
    ),
    'impact_speed': (
        "Mul(Symbol('v_t', positive=True), Pow(Mul(Integer(-1), expm1(Mul(Integer(-1), "
        "Integer(2), Symbol('H', positive=True), Symbol('g', positive=True), Pow(Symbol('v_t', "
        'positive=True), Integer(-2))))), Rational(1, 2)))'
    ),
    'rise_height': (
        "Mul(Rational(1, 2), Pow(Symbol('g', positive=True), Integer(-1)), Pow(Symbol('v_t', "
        "positive=True), Integer(2)), log1p(Mul(Pow(Symbol('V_b', positive=True), Integer(2)), "
        "Pow(Symbol('v_t', positive=True), Integer(-2)))))"
    ),
    'rising_height': (
        "Mul(Pow(Symbol('g', positive=True), Integer(-1)), Pow(Symbol('v_t', positive=True), "
        "Integer(2)), log(Mul(Pow(Add(Mul(Pow(Symbol('V_b', positive=True), Integer(2)), "
        "Pow(Symbol('v_t', positive=True), Integer(-2))), Integer(1)), Rational(1, 2)), "
        "cos(Add(Mul(Symbol('g', positive=True), Symbol('t', nonnegative=True), Pow(Symbol('v_t',"
        " positive=True), Integer(-1))), Mul(Integer(-1), atan(Mul(Symbol('V_b', positive=True), "
        "Pow(Symbol('v_t', positive=True), Integer(-1))))))))))"
    ),
    'rising_velocity': (
        "Mul(Integer(-1), Symbol('v_t', positive=True), tan(Add(Mul(Symbol('g', positive=True), "
        "Symbol('t', nonnegative=True), Pow(Symbol('v_t', positive=True), Integer(-1))), "
        "Mul(Integer(-1), atan(Mul(Symbol('V_b', positive=True), Pow(Symbol('v_t', "
        'positive=True), Integer(-1))))))))'
    ),
    'terminal_speed': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('A', positive=True), Rational(-1, 2)), "
        "Pow(Symbol('C_D', positive=True), Rational(-1, 2)), Pow(Symbol('M', positive=True), "
        "Rational(1, 2)), Pow(Symbol('g', positive=True), Rational(1, 2)), Pow(Symbol('rho_a', "
        'positive=True), Rational(-1, 2)))'
    ),
    'time_to_apex': (
        "Mul(Pow(Symbol('g', positive=True), Integer(-1)), Symbol('v_t', positive=True), "
        "atan(Mul(Symbol('V_b', positive=True), Pow(Symbol('v_t', positive=True), Integer(-1)))))"
    ),
}

EQUATIONS = {
    'drag_force': '(drag)',
    'fall_start_time': None,
    'fall_time': None,
    'fallen_distance': None,
    'falling_speed': None,
    'horizontal_speed': None,
    'impact_speed': None,
    'rise_height': None,
    'rising_height': None,
    'rising_velocity': None,
    'terminal_speed': None,
    'time_to_apex': None,
}

DESCRIPTIONS = {
    'drag_force': 'Drag of frontal area A at speed V in air of density rho_a [N].',
    'fall_start_time': 'Time a fall from rest takes to reach the downward speed w_b < v_t, with drag [s].',
    'fall_time': 'Time to fall a height H from rest, with drag [s].',
    'fallen_distance': 'Distance fallen a time t after a fall from rest began, with drag [m].',
    'falling_speed': 'Downward speed a time t after a fall from rest began, with drag [m/s].',
    'horizontal_speed': 'Horizontal speed at heading theta of a coast with drag that had horizontal speed u_0 at heading theta_0 (the hodograph) [m/s].',
    'impact_speed': 'Speed after falling a height H from rest, with drag [m/s].',
    'rise_height': 'Height gained from an upward speed V_b to the apex, with drag [m].',
    'rising_height': 'Height gained a time t after the coast began at V_b, with drag [m].',
    'rising_velocity': 'Upward speed a time t after the coast began at V_b, with drag [m/s].',
    'terminal_speed': 'Speed at which the drag equals the weight [m/s].',
    'time_to_apex': 'Time from an upward speed V_b to the apex, vertical coast with drag [s].',
}
