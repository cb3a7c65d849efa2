# Generated from book/04-gas-jet.ipynb by `make codegen`. Do not edit.
"""SymPy expressions derived and verified in book/04-gas-jet.ipynb.

Load them with ``rocketbook.symbolic.codegen.load("gas_jet")``; each entry is the
``sympy.srepr`` text of one expression, with its equation number and description."""

EXPRESSIONS = {
    'choking_pressure': (
        "Mul(Symbol('P_A', nonnegative=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1))), Mul(Integer(-1), Symbol('gamma', "
        "positive=True), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))))"
    ),
    'critical_density_ratio': (
        "Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))"
    ),
    'critical_pressure_ratio': (
        "Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1))), "
        "Mul(Symbol('gamma', positive=True), Pow(Add(Symbol('gamma', positive=True), "
        'Integer(-1)), Integer(-1))))'
    ),
    'critical_speed_ratio': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Add(Symbol('gamma', positive=True), "
        'Integer(1)), Rational(-1, 2)))'
    ),
    'critical_temperature_ratio': (
        "Mul(Integer(2), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1)))"
    ),
    'density_rate': (
        "Mul(Integer(-1), Symbol('S', positive=True), Pow(Symbol('V_0', positive=True), "
        "Integer(-1)), Symbol('rho_e', positive=True), Symbol('v', positive=True))"
    ),
    'density_rate_choked': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), "
        "Rational(1, 2)), Symbol('S', positive=True), Pow(Symbol('V_0', positive=True), "
        "Integer(-1)), Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', "
        "positive=True), Rational(1, 2)), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1))), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Integer(-1))), Pow(Add(Symbol('gamma', positive=True), Integer(1)), "
        'Rational(-1, 2)))'
    ),
    'density_rate_subsonic': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), "
        "Rational(1, 2)), Symbol('S', positive=True), Pow(Symbol('V_0', positive=True), "
        "Integer(-1)), Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', "
        "positive=True), Rational(1, 2)), Pow(Mul(Pow(Symbol('P', positive=True), Integer(-1)), "
        "Symbol('P_A', nonnegative=True)), Pow(Symbol('gamma', positive=True), Integer(-1))), "
        "Pow(Mul(Add(Integer(1), Mul(Integer(-1), Pow(Mul(Pow(Symbol('P', positive=True), "
        "Integer(-1)), Symbol('P_A', nonnegative=True)), Mul(Pow(Symbol('gamma', positive=True), "
        "Integer(-1)), Add(Symbol('gamma', positive=True), Integer(-1)))))), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1))), Rational(1, 2)))"
    ),
    'density_rate_subsonic_excess': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Symbol('S', positive=True), "
        "Pow(Symbol('V_0', positive=True), Integer(-1)), Pow(Symbol('gamma', positive=True), "
        "Rational(1, 2)), Pow(Symbol('rho', positive=True), Rational(1, 2)), "
        "Pow(Mul(Symbol('P_A', nonnegative=True), Pow(Add(Symbol('P_A', nonnegative=True), "
        "Symbol('e_A', positive=True)), Integer(-1))), Pow(Symbol('gamma', positive=True), "
        "Integer(-1))), Pow(Mul(Integer(-1), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Integer(-1)), expm1(Mul(Pow(Symbol('gamma', positive=True), Integer(-1)), "
        "Add(Integer(1), Mul(Integer(-1), Symbol('gamma', positive=True))), "
        "log1p(Mul(Pow(Symbol('P_A', nonnegative=True), Integer(-1)), Symbol('e_A', "
        "positive=True)))))), Rational(1, 2)), Pow(Add(Symbol('P_A', nonnegative=True), "
        "Symbol('e_A', positive=True)), Rational(1, 2)))"
    ),
    'exit_density_choked': (
        "Mul(Symbol('rho', positive=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1))), Pow(Add(Symbol('gamma', positive=True), "
        'Integer(-1)), Integer(-1))))'
    ),
    'exit_density_subsonic': (
        "Mul(Symbol('rho', positive=True), Pow(Mul(Pow(Symbol('P', positive=True), Integer(-1)), "
        "Symbol('P_A', nonnegative=True)), Pow(Symbol('gamma', positive=True), Integer(-1))))"
    ),
    'exit_pressure_choked': (
        "Mul(Symbol('P', positive=True), Pow(Mul(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Integer(-1))), Mul(Symbol('gamma', positive=True), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))))"
    ),
    'exit_temperature_choked': (
        "Mul(Integer(2), Symbol('P', positive=True), Pow(Symbol('R', positive=True), "
        "Integer(-1)), Symbol('m_0', positive=True), Pow(Symbol('rho', positive=True), "
        "Integer(-1)), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Integer(-1)))"
    ),
    'exit_temperature_subsonic': (
        "Mul(Symbol('P', positive=True), Pow(Symbol('R', positive=True), Integer(-1)), "
        "Symbol('m_0', positive=True), Pow(Symbol('rho', positive=True), Integer(-1)), "
        "Pow(Mul(Pow(Symbol('P', positive=True), Integer(-1)), Symbol('P_A', nonnegative=True)), "
        "Mul(Pow(Symbol('gamma', positive=True), Integer(-1)), Add(Symbol('gamma', "
        'positive=True), Integer(-1)))))'
    ),
    'exit_velocity_choked': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), Rational(1, 2)), "
        "Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', positive=True), "
        "Rational(-1, 2)), Pow(Add(Symbol('gamma', positive=True), Integer(1)), Rational(-1, 2)))"
    ),
    'exit_velocity_subsonic': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), Rational(1, 2)), "
        "Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', positive=True), "
        "Rational(-1, 2)), Pow(Mul(Add(Integer(1), Mul(Integer(-1), Pow(Mul(Pow(Symbol('P', "
        "positive=True), Integer(-1)), Symbol('P_A', nonnegative=True)), Mul(Pow(Symbol('gamma', "
        "positive=True), Integer(-1)), Add(Symbol('gamma', positive=True), Integer(-1)))))), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1))), Rational(1, 2)))"
    ),
    'exit_velocity_subsonic_excess': (
        "Mul(Pow(Integer(2), Rational(1, 2)), Pow(Symbol('gamma', positive=True), Rational(1, "
        "2)), Pow(Symbol('rho', positive=True), Rational(-1, 2)), Pow(Mul(Integer(-1), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)), "
        "expm1(Mul(Pow(Symbol('gamma', positive=True), Integer(-1)), Add(Integer(1), "
        "Mul(Integer(-1), Symbol('gamma', positive=True))), log1p(Mul(Pow(Symbol('P_A', "
        "nonnegative=True), Integer(-1)), Symbol('e_A', positive=True)))))), Rational(1, 2)), "
        "Pow(Add(Symbol('P_A', nonnegative=True), Symbol('e_A', positive=True)), Rational(1, 2)))"
    ),
    'internal_energy_power': (
        "Mul(Symbol('R', positive=True), Symbol('S', positive=True), Symbol('T_e', "
        "positive=True), Pow(Symbol('m_0', positive=True), Integer(-1)), Symbol('rho_e', "
        "positive=True), Symbol('v', positive=True), Pow(Add(Symbol('gamma', positive=True), "
        'Integer(-1)), Integer(-1)))'
    ),
    'kinetic_power': (
        "Mul(Rational(1, 2), Symbol('S', positive=True), Symbol('rho_e', positive=True), "
        "Pow(Symbol('v', positive=True), Integer(3)))"
    ),
    'pressure_rate': (
        "Mul(Integer(-1), Rational(1, 2), Symbol('S', positive=True), Pow(Symbol('V_0', "
        "positive=True), Integer(-1)), Pow(Symbol('m_0', positive=True), Integer(-1)), "
        "Symbol('v', positive=True), Add(Mul(Integer(2), Symbol('R', positive=True), "
        "Symbol('T_e', positive=True), Symbol('rho_e', positive=True)), Mul(Symbol('m_0', "
        "positive=True), Add(Mul(Integer(2), Symbol('P_w', nonnegative=True)), "
        "Mul(Symbol('rho_e', positive=True), Pow(Symbol('v', positive=True), Integer(2)))), "
        "Add(Symbol('gamma', positive=True), Integer(-1)))))"
    ),
    'pressure_rate_choked': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), "
        "Rational(1, 2)), Symbol('S', positive=True), Pow(Symbol('V_0', positive=True), "
        "Integer(-1)), Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', "
        "positive=True), Rational(-1, 2)), Pow(Add(Symbol('gamma', positive=True), Integer(1)), "
        "Mul(Integer(-1), Rational(1, 2), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), "
        "Integer(-1)), Add(Mul(Integer(3), Symbol('gamma', positive=True)), Integer(-1)))), "
        "Add(Mul(Pow(Integer(2), Add(Integer(1), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Integer(-1)))), Symbol('P', positive=True)), Mul(Add(Symbol('gamma', "
        "positive=True), Integer(-1)), Add(Mul(Pow(Integer(2), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(-1)), Integer(-1))), Symbol('P', positive=True), Symbol('gamma',"
        " positive=True)), Mul(Symbol('P_A', nonnegative=True), Pow(Add(Symbol('gamma', "
        "positive=True), Integer(1)), Mul(Symbol('gamma', positive=True), Pow(Add(Symbol('gamma',"
        ' positive=True), Integer(-1)), Integer(-1)))))))))'
    ),
    'pressure_rate_choked_consistent': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Pow(Symbol('P', positive=True), "
        "Rational(3, 2)), Symbol('S', positive=True), Pow(Symbol('V_0', positive=True), "
        "Integer(-1)), Pow(Symbol('gamma', positive=True), Rational(1, 2)), Pow(Symbol('rho', "
        'positive=True), Rational(-1, 2)), Add(Pow(Integer(2), Add(Integer(1), '
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)))), "
        "Mul(Add(Pow(Integer(2), Mul(Symbol('gamma', positive=True), Pow(Add(Symbol('gamma', "
        'positive=True), Integer(-1)), Integer(-1)))), Mul(Pow(Integer(2), '
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1))), Symbol('gamma', "
        "positive=True))), Add(Symbol('gamma', positive=True), Integer(-1)))), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(1)), Mul(Integer(-1), Rational(1, 2), "
        "Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1)), Add(Mul(Integer(3), "
        "Symbol('gamma', positive=True)), Integer(-1)))))"
    ),
    'pressure_rate_subsonic': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Symbol('P', positive=True), "
        "Pow(Symbol('P', positive=True), Mul(Integer(-1), Pow(Symbol('gamma', positive=True), "
        "Integer(-1)))), Pow(Symbol('P_A', nonnegative=True), Pow(Symbol('gamma', positive=True),"
        " Integer(-1))), Symbol('S', positive=True), Pow(Symbol('V_0', positive=True), "
        "Integer(-1)), Pow(Symbol('gamma', positive=True), Rational(3, 2)), Pow(Symbol('rho', "
        "positive=True), Rational(-1, 2)), Pow(Mul(Add(Symbol('P', positive=True), "
        "Mul(Integer(-1), Pow(Symbol('P', positive=True), Pow(Symbol('gamma', positive=True), "
        "Integer(-1))), Pow(Symbol('P_A', nonnegative=True), Add(Integer(1), Mul(Integer(-1), "
        "Pow(Symbol('gamma', positive=True), Integer(-1))))))), Pow(Add(Symbol('gamma', "
        'positive=True), Integer(-1)), Integer(-1))), Rational(1, 2)))'
    ),
    'pressure_rate_subsonic_excess': (
        "Mul(Integer(-1), Pow(Integer(2), Rational(1, 2)), Symbol('S', positive=True), "
        "Pow(Symbol('V_0', positive=True), Integer(-1)), Pow(Symbol('gamma', positive=True), "
        "Rational(3, 2)), Pow(Symbol('rho', positive=True), Rational(-1, 2)), "
        "Pow(Mul(Symbol('P_A', nonnegative=True), Pow(Add(Symbol('P_A', nonnegative=True), "
        "Symbol('e_A', positive=True)), Integer(-1))), Pow(Symbol('gamma', positive=True), "
        "Integer(-1))), Pow(Mul(Integer(-1), Pow(Add(Symbol('gamma', positive=True), "
        "Integer(-1)), Integer(-1)), expm1(Mul(Pow(Symbol('gamma', positive=True), Integer(-1)), "
        "Add(Integer(1), Mul(Integer(-1), Symbol('gamma', positive=True))), "
        "log1p(Mul(Pow(Symbol('P_A', nonnegative=True), Integer(-1)), Symbol('e_A', "
        "positive=True)))))), Rational(1, 2)), Pow(Add(Symbol('P_A', nonnegative=True), "
        "Symbol('e_A', positive=True)), Rational(3, 2)))"
    ),
    'stream_mass_flux': (
        "Mul(Symbol('rho', positive=True), Symbol('v', positive=True), Pow(Add(Integer(1), "
        "Mul(Integer(-1), Pow(Symbol('P', positive=True), Integer(-1)), Pow(Symbol('gamma', "
        "positive=True), Integer(-1)), Symbol('rho', positive=True), Pow(Symbol('v', "
        "positive=True), Integer(2)), Add(Mul(Rational(1, 2), Symbol('gamma', positive=True)), "
        "Rational(-1, 2)))), Pow(Add(Symbol('gamma', positive=True), Integer(-1)), Integer(-1))))"
    ),
    'work_power': (
        "Mul(Symbol('P_w', nonnegative=True), Symbol('S', positive=True), Symbol('v', "
        'positive=True))'
    ),
}

EQUATIONS = {
    'choking_pressure': '(§6)',
    'critical_density_ratio': '(§6)',
    'critical_pressure_ratio': '(§6)',
    'critical_speed_ratio': '(§6)',
    'critical_temperature_ratio': '(§6)',
    'density_rate': '(5-3)',
    'density_rate_choked': '(5-3), (6-2), (6-3)',
    'density_rate_subsonic': '(5-3′)',
    'density_rate_subsonic_excess': '(5-3′)',
    'exit_density_choked': '(6-3)',
    'exit_density_subsonic': '(5-2)',
    'exit_pressure_choked': '(§6)',
    'exit_temperature_choked': '(6-4)',
    'exit_temperature_subsonic': '(5-6)',
    'exit_velocity_choked': '(6-2)',
    'exit_velocity_subsonic': '(5-1′)',
    'exit_velocity_subsonic_excess': '(5-1′)',
    'internal_energy_power': '(5-5)',
    'kinetic_power': '(5-5)',
    'pressure_rate': '(5-5)',
    'pressure_rate_choked': '(5-5), (6-2)-(6-4)',
    'pressure_rate_choked_consistent': '(5-5), (6-2)-(6-4)',
    'pressure_rate_subsonic': '(5-5′)',
    'pressure_rate_subsonic_excess': '(5-5′)',
    'stream_mass_flux': '(§6)',
    'work_power': '(5-5)',
}

DESCRIPTIONS = {
    'choking_pressure': 'Vessel pressure above which the exit is choked (P* = P_A).',
    'critical_density_ratio': 'Critical density over the vessel density.',
    'critical_pressure_ratio': 'Critical pressure over the vessel pressure.',
    'critical_speed_ratio': "Local sound speed at the sonic point over the vessel's.",
    'critical_temperature_ratio': 'Critical temperature over the vessel temperature.',
    'density_rate': 'Rate of change of the vessel density for a given exit state.',
    'density_rate_choked': 'd rho/dt with the choked exit.',
    'density_rate_subsonic': 'd rho/dt with the subsonic exit.',
    'density_rate_subsonic_excess': 'd rho/dt with the subsonic exit, in terms of e_A = P - P_A.',
    'exit_density_choked': 'Jet density of the choked exit: the critical density.',
    'exit_density_subsonic': 'Jet density with the exit at P_A.',
    'exit_pressure_choked': 'Exit pressure of the choked jet: the critical pressure P*.',
    'exit_temperature_choked': 'Jet temperature of the choked exit: the critical temperature.',
    'exit_temperature_subsonic': 'Jet temperature with the exit at P_A.',
    'exit_velocity_choked': 'Jet speed of the choked exit: the local sound speed c*.',
    'exit_velocity_subsonic': 'Jet speed with the exit at P_A (subsonic exit).',
    'exit_velocity_subsonic_excess': 'Jet speed with the exit at P_A, written with the excess pressure e_A = P - P_A, free of rounding as P approaches P_A.',
    'internal_energy_power': 'Rate at which the jet carries internal energy out of the vessel [J/s].',
    'kinetic_power': 'Rate at which the jet carries kinetic energy [J/s].',
    'pressure_rate': 'Rate of change of the vessel pressure for a given exit state; P_w is the pressure charged with the exit work (the paper: P_A).',
    'pressure_rate_choked': "dP/dt with the choked exit and the paper's exit work P_A S v.",
    'pressure_rate_choked_consistent': 'dP/dt with the choked exit and the exit work charged at the exit pressure P*.',
    'pressure_rate_subsonic': 'dP/dt with the subsonic exit (exit at P_A).',
    'pressure_rate_subsonic_excess': 'dP/dt with the subsonic exit, in terms of e_A = P - P_A.',
    'stream_mass_flux': 'Mass flux per unit area at the point of the stream where the speed is v.',
    'work_power': 'Rate of work done at the exit against the pressure P_w [J/s].',
}
