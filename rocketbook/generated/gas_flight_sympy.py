# Generated from book/05-gas-flight.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/05-gas-flight.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("gas_flight")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'acceleration': (
        "Add(Mul(Symbol('F', real=True), Pow(Add(Symbol('M_0', positive=True), Mul(Symbol('V_0', "
        "positive=True), Symbol('rho', positive=True))), Integer(-1))), Mul(Integer(-1), "
        "Symbol('g', positive=True)))"
    ),
    'blowdown_pressure_choked': (
        "Add(Mul(Integer(-1), Symbol('P_A', nonnegative=True), Pow(Mul(Integer(2), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), Mul(Integer(-1), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))), "
        "Add(Symbol('gamma', positive=True), Integer(-1)), Add(Symbol('gamma', positive=True), "
        "Integer(1)), Pow(Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), "
        "Symbol('gamma', positive=True)), Integer(2)), Integer(-1))), Mul(Pow(Mul(Symbol('rho', "
        "positive=True), Pow(Symbol('rho_0', positive=True), Integer(-1))), "
        "Mul(Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1)), "
        "Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), Symbol('gamma', "
        "positive=True)), Integer(2)))), Add(Symbol('P_0', positive=True), Mul(Symbol('P_A', "
        "nonnegative=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(1)), Integer(-1))), Mul(Integer(-1), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Integer(-1)))), Add(Symbol('gamma', positive=True), Integer(-1)), "
        "Add(Symbol('gamma', positive=True), Integer(1)), Pow(Add(Pow(Symbol('gamma', "
        "positive=True), Integer(2)), Mul(Integer(-1), Symbol('gamma', positive=True)), "
        'Integer(2)), Integer(-1))))))'
    ),
    'blowdown_pressure_choked_consistent': (
        "Mul(Symbol('P_0', positive=True), Pow(Mul(Symbol('rho', positive=True), "
        "Pow(Symbol('rho_0', positive=True), Integer(-1))), Symbol('gamma', positive=True)))"
    ),
    'blowdown_pressure_subsonic': (
        "Mul(Symbol('P_c', positive=True), Pow(Mul(Symbol('rho', positive=True), "
        "Pow(Symbol('rho_c', positive=True), Integer(-1))), Symbol('gamma', positive=True)))"
    ),
    'burnout_density': (
        "Mul(Symbol('rho_c', positive=True), Pow(Mul(Symbol('P_A', nonnegative=True), "
        "Pow(Symbol('P_c', positive=True), Integer(-1))), Pow(Symbol('gamma', positive=True), "
        'Integer(-1))))'
    ),
    'choke_end_density': (
        "Mul(Symbol('rho_0', positive=True), Pow(Mul(Pow(Add(Symbol('P_0', positive=True), "
        "Mul(Symbol('P_A', nonnegative=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1))), Mul(Integer(-1), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(-1)), Integer(-1)))), Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Add(Symbol('gamma', positive=True), Integer(1)), "
        "Pow(Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), "
        "Symbol('gamma', positive=True)), Integer(2)), Integer(-1)))), Integer(-1)), "
        "Add(Mul(Symbol('P_A', nonnegative=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1))), Mul(Integer(-1), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(-1)), Integer(-1)))), Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Add(Symbol('gamma', positive=True), Integer(1)), "
        "Pow(Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), "
        "Symbol('gamma', positive=True)), Integer(2)), Integer(-1))), Mul(Symbol('P_A', "
        "nonnegative=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(1)), Integer(-1))), Mul(Integer(-1), Symbol('gamma', positive=True), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1))))))), "
        "Mul(Add(Symbol('gamma', positive=True), Integer(1)), Pow(Add(Pow(Symbol('gamma', "
        "positive=True), Integer(2)), Mul(Integer(-1), Symbol('gamma', positive=True)), "
        'Integer(2)), Integer(-1)))))'
    ),
    'choke_end_density_consistent': (
        "Mul(Symbol('rho_0', positive=True), Pow(Mul(Pow(Symbol('P_0', positive=True), "
        "Integer(-1)), Symbol('P_A', nonnegative=True), Pow(Mul(Integer(2), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), Mul(Integer(-1), "
        "Symbol('gamma', positive=True), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), "
        "Integer(-1))))), Pow(Symbol('gamma', positive=True), Integer(-1))))"
    ),
    'exit_velocity_near_burnout': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), Rational(1, 2)), "
        "Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', positive=True), "
        "Rational(-1, 2)), Pow(Mul(Integer(-1), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Integer(-1)), expm1(Mul(Add(Integer(1), Mul(Integer(-1), Symbol('gamma', "
        "positive=True))), log1p(Mul(Symbol('d_b', positive=True), Pow(Symbol('rho_b', "
        'positive=True), Integer(-1))))))), Rational(1, 2)))'
    ),
    'initial_density': (
        "Mul(Symbol('P_0', positive=True), Pow(Symbol('R', positive=True), Integer(-1)), "
        "Pow(Symbol('T_0', positive=True), Integer(-1)), Symbol('m_0', positive=True))"
    ),
    'momentum_thrust': (
        "Mul(Symbol('S', positive=True), Symbol('rho_e', positive=True), Pow(Symbol('v', "
        'positive=True), Integer(2)))'
    ),
    'pressure_thrust': (
        "Mul(Symbol('S', positive=True), Add(Mul(Integer(-1), Symbol('P_A', nonnegative=True)), "
        "Symbol('P_e', positive=True)))"
    ),
    'rocket_mass': (
        "Add(Symbol('M_0', positive=True), Mul(Symbol('V_0', positive=True), Symbol('rho', "
        'positive=True)))'
    ),
    'vacuum_density': (
        "Pow(Add(Mul(Pow(Symbol('P_0', positive=True), Rational(1, 2)), Symbol('S', "
        "positive=True), Pow(Symbol('V_0', positive=True), Integer(-1)), Pow(Symbol('gamma', "
        "positive=True), Rational(1, 2)), Pow(Symbol('rho_0', positive=True), Mul(Integer(-1), "
        "Rational(1, 2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1)), "
        "Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), Symbol('gamma', "
        "positive=True)), Integer(2)))), Symbol('t', nonnegative=True), Pow(Mul(Integer(2), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), Add(Rational(1, 2), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))), Add(Rational(-1, "
        "2), Mul(Rational(1, 2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), "
        "Integer(-1)), Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), "
        "Symbol('gamma', positive=True)), Integer(2))))), Pow(Symbol('rho_0', positive=True), "
        "Add(Rational(1, 2), Mul(Integer(-1), Rational(1, 2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1)), Add(Pow(Symbol('gamma', positive=True), "
        "Integer(2)), Mul(Integer(-1), Symbol('gamma', positive=True)), Integer(2)))))), "
        "Mul(Integer(-1), Pow(Add(Rational(-1, 2), Mul(Rational(1, 2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1)), Add(Pow(Symbol('gamma', positive=True), "
        "Integer(2)), Mul(Integer(-1), Symbol('gamma', positive=True)), Integer(2)))), "
        'Integer(-1))))'
    ),
    'vacuum_density_consistent': (
        "Pow(Add(Mul(Pow(Symbol('P_0', positive=True), Rational(1, 2)), Symbol('S', "
        "positive=True), Pow(Symbol('V_0', positive=True), Integer(-1)), Pow(Symbol('gamma', "
        "positive=True), Rational(1, 2)), Pow(Symbol('rho_0', positive=True), Mul(Integer(-1), "
        "Rational(1, 2), Symbol('gamma', positive=True))), Symbol('t', nonnegative=True), "
        "Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), "
        "Add(Rational(1, 2), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), "
        "Integer(-1)))), Add(Mul(Rational(1, 2), Symbol('gamma', positive=True)), Rational(-1, "
        "2))), Pow(Symbol('rho_0', positive=True), Add(Rational(1, 2), Mul(Integer(-1), "
        "Rational(1, 2), Symbol('gamma', positive=True))))), Mul(Integer(-1), "
        "Pow(Add(Mul(Rational(1, 2), Symbol('gamma', positive=True)), Rational(-1, 2)), "
        'Integer(-1))))'
    ),
    'vacuum_impulse': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P_0', positive=True), Rational(1, 2)), "
        "Symbol('V_0', positive=True), Pow(Symbol('gamma', positive=True), Rational(1, 2)), "
        "Pow(Symbol('rho_0', positive=True), Rational(1, 2)), Pow(Add(Rational(1, 2), "
        "Mul(Rational(1, 2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1)), "
        "Add(Pow(Symbol('gamma', positive=True), Integer(2)), Mul(Integer(-1), Symbol('gamma', "
        "positive=True)), Integer(2)))), Integer(-1)), Pow(Add(Symbol('gamma', positive=True), "
        'Integer(1)), Rational(-1, 2)))'
    ),
    'vacuum_impulse_consistent': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P_0', positive=True), Rational(1, 2)), "
        "Symbol('V_0', positive=True), Pow(Symbol('gamma', positive=True), Rational(1, 2)), "
        "Pow(Symbol('rho_0', positive=True), Rational(1, 2)), Pow(Add(Mul(Rational(1, 2), "
        "Symbol('gamma', positive=True)), Rational(1, 2)), Integer(-1)), Pow(Add(Symbol('gamma', "
        'positive=True), Integer(1)), Rational(-1, 2)))'
    ),
}

EQUATIONS = {
    'acceleration': '(6-1′)',
    'blowdown_pressure_choked': '(5-3′), (5-5′), (6-2)-(6-4)',
    'blowdown_pressure_choked_consistent': '(5-3′), (5-5′), (6-2)-(6-4)',
    'blowdown_pressure_subsonic': '(5-3′), (5-5′)',
    'burnout_density': None,
    'choke_end_density': None,
    'choke_end_density_consistent': None,
    'exit_velocity_near_burnout': '(5-1′)',
    'initial_density': '(5-4)',
    'momentum_thrust': '(6-1)',
    'pressure_thrust': None,
    'rocket_mass': '(6-1)',
    'vacuum_density': None,
    'vacuum_density_consistent': None,
    'vacuum_impulse': None,
    'vacuum_impulse_consistent': None,
}

DESCRIPTIONS = {
    'acceleration': 'Upward acceleration of the rocket for thrust F.',
    'blowdown_pressure_choked': "Vessel pressure at density rho while the exit is choked (paper's energy balance).",
    'blowdown_pressure_choked_consistent': 'Vessel pressure at density rho while choked, exit work at P* (isentropic).',
    'blowdown_pressure_subsonic': 'Vessel pressure at density rho once the exit is subsonic, from (P_c, rho_c).',
    'burnout_density': 'Vessel density where the pressure is back at P_A and the thrust ends.',
    'choke_end_density': "Vessel density where the choked exit ends (paper's energy balance).",
    'choke_end_density_consistent': 'Vessel density where the choked exit ends (exit work at P*).',
    'exit_velocity_near_burnout': 'Subsonic jet speed written with d_b = rho - rho_b (on the isentrope that ends at rho_b), free of rounding as the thrust dies.',
    'initial_density': 'Initial density of the vessel gas.',
    'momentum_thrust': "Momentum flux of the jet (the paper's thrust).",
    'pressure_thrust': 'Pressure thrust of an exit at pressure P_e (zero for a subsonic exit).',
    'rocket_mass': 'Mass of the bottle plus the gas in it.',
    'vacuum_density': "Vessel density at time t for a jet into vacuum (paper's balance).",
    'vacuum_density_consistent': 'Vessel density at time t for a jet into vacuum (exit work at P*).',
    'vacuum_impulse': "Total momentum impulse of a blowdown into vacuum (paper's balance).",
    'vacuum_impulse_consistent': 'Total momentum impulse of a blowdown into vacuum (exit work at P*).',
}
