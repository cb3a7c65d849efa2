# Generated from book/05-gas-flight.ipynb by `make codegen`. Do not edit.
"""The gas rocket's motion (paper §6): mass, thrust, acceleration, and the blowdown P(rho) in closed form.

Every function here was derived and verified in book/05-gas-flight.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['acceleration', 'blowdown_pressure_choked', 'blowdown_pressure_choked_consistent', 'blowdown_pressure_subsonic', 'burnout_density', 'choke_end_density', 'choke_end_density_consistent', 'exit_velocity_near_burnout', 'initial_density', 'momentum_thrust', 'pressure_thrust', 'rocket_mass', 'vacuum_density', 'vacuum_density_consistent', 'vacuum_impulse', 'vacuum_impulse_consistent']


def acceleration(*, F, M_0, V_0, g, rho):
    r"""Upward acceleration of the rocket for thrust F.

    Paper eq. (6-1′).

    .. math::

        \frac{dV}{dt} = \frac{F}{M_{0} + V_{0} \rho} - g

    Arguments (SI units, keyword-only): F, M_0, V_0, g, rho.
    """
    return F/(M_0 + V_0*rho) - g


def blowdown_pressure_choked(*, P_0, P_A, gamma, rho, rho_0):
    r"""Vessel pressure at density rho while the exit is choked (paper's energy balance).

    Paper eq. (5-3′), (5-5′), (6-2)-(6-4).

    .. math::

        P = - \frac{P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{1}{\gamma - 1}} \left(\gamma - 1\right) \left(\gamma + 1\right)}{\gamma^{2} - \gamma + 2} + \left(\frac{\rho}{\rho_{0}}\right)^{\frac{\gamma^{2} - \gamma + 2}{\gamma + 1}} \left(P_{0} + \frac{P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{1}{\gamma - 1}} \left(\gamma - 1\right) \left(\gamma + 1\right)}{\gamma^{2} - \gamma + 2}\right)

    Arguments (SI units, keyword-only): P_0, P_A, gamma, rho, rho_0.
    """
    _c0 = gamma - 1
    _c1 = gamma + 1
    _c2 = gamma**2 - gamma + 2
    _c3 = _c1**(-1.0)
    _c4 = P_A*_c0*_c1*(2*_c3)**(-1/_c0)/_c2
    return -_c4 + (rho/rho_0)**(_c2*_c3)*(P_0 + _c4)


def blowdown_pressure_choked_consistent(*, P_0, gamma, rho, rho_0):
    r"""Vessel pressure at density rho while choked, exit work at P* (isentropic).

    Paper eq. (5-3′), (5-5′), (6-2)-(6-4).

    .. math::

        P = P_{0} \left(\frac{\rho}{\rho_{0}}\right)^{\gamma}

    Arguments (SI units, keyword-only): P_0, gamma, rho, rho_0.
    """
    return P_0*(rho/rho_0)**gamma


def blowdown_pressure_subsonic(*, P_c, gamma, rho, rho_c):
    r"""Vessel pressure at density rho once the exit is subsonic, from (P_c, rho_c).

    Paper eq. (5-3′), (5-5′).

    .. math::

        P = P_{c} \left(\frac{\rho}{\rho_{c}}\right)^{\gamma}

    Arguments (SI units, keyword-only): P_c, gamma, rho, rho_c.
    """
    return P_c*(rho/rho_c)**gamma


def burnout_density(*, P_A, P_c, gamma, rho_c):
    r"""Vessel density where the pressure is back at P_A and the thrust ends.

    .. math::

        \rho_b = \rho_{c} \left(\frac{P_{A}}{P_{c}}\right)^{\frac{1}{\gamma}}

    Arguments (SI units, keyword-only): P_A, P_c, gamma, rho_c.
    """
    return rho_c*(P_A/P_c)**(gamma**(-1.0))


def choke_end_density(*, P_0, P_A, gamma, rho_0):
    r"""Vessel density where the choked exit ends (paper's energy balance).

    .. math::

        \rho_c = \rho_{0} \left(\frac{\frac{P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{1}{\gamma - 1}} \left(\gamma - 1\right) \left(\gamma + 1\right)}{\gamma^{2} - \gamma + 2} + P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{\gamma}{\gamma - 1}}}{P_{0} + \frac{P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{1}{\gamma - 1}} \left(\gamma - 1\right) \left(\gamma + 1\right)}{\gamma^{2} - \gamma + 2}}\right)^{\frac{\gamma + 1}{\gamma^{2} - \gamma + 2}}

    Arguments (SI units, keyword-only): P_0, P_A, gamma, rho_0.
    """
    _c0 = gamma + 1
    _c1 = 2/_c0
    _c2 = gamma - 1
    _c3 = _c2**(-1.0)
    _c4 = _c0/(gamma**2 - gamma + 2)
    _c5 = P_A*_c1**(-_c3)*_c2*_c4
    return rho_0*((P_A*_c1**(-_c3*gamma) + _c5)/(P_0 + _c5))**_c4


def choke_end_density_consistent(*, P_0, P_A, gamma, rho_0):
    r"""Vessel density where the choked exit ends (exit work at P*).

    .. math::

        \rho_c = \rho_{0} \left(\frac{P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{\gamma}{\gamma - 1}}}{P_{0}}\right)^{\frac{1}{\gamma}}

    Arguments (SI units, keyword-only): P_0, P_A, gamma, rho_0.
    """
    return rho_0*(P_A*(2/(gamma + 1))**(-gamma/(gamma - 1))/P_0)**(gamma**(-1.0))


def exit_velocity_near_burnout(*, P, gamma, rho, rho_b, d_b):
    r"""Subsonic jet speed written with d_b = rho - rho_b (on the isentrope that ends at rho_b), free of rounding as the thrust dies.

    Paper eq. (5-1′).

    .. math::

        v = \frac{\sqrt{2} \sqrt{P} \sqrt{\gamma} \sqrt{- \frac{\operatorname{expm}_{1}{\left(\left(1 - \gamma\right) \operatorname{log1p}{\left(\frac{d_{b}}{\rho_{b}} \right)} \right)}}{\gamma - 1}}}{\sqrt{\rho}}

    Arguments (SI units, keyword-only): P, gamma, rho, rho_b, d_b.
    """
    _c0 = gamma - 1
    return numpy.sqrt(2)*numpy.sqrt(P)*numpy.sqrt(gamma)*numpy.sqrt(-numpy.expm1(-_c0*numpy.log1p(d_b/rho_b))/_c0)/numpy.sqrt(rho)


def initial_density(*, P_0, R, T_0, m_0):
    r"""Initial density of the vessel gas.

    Paper eq. (5-4).

    .. math::

        \rho_0 = \frac{P_{0} m_{0}}{R T_{0}}

    Arguments (SI units, keyword-only): P_0, R, T_0, m_0.
    """
    return P_0*m_0/(R*T_0)


def momentum_thrust(*, S, rho_e, v):
    r"""Momentum flux of the jet (the paper's thrust).

    Paper eq. (6-1).

    .. math::

        \rho' S v^2 = S \rho_{e} v^{2}

    Arguments (SI units, keyword-only): S, rho_e, v.
    """
    return S*rho_e*v**2


def pressure_thrust(*, P_A, P_e, S):
    r"""Pressure thrust of an exit at pressure P_e (zero for a subsonic exit).

    .. math::

        (P' - P_A) S = S \left(- P_{A} + P_{e}\right)

    Arguments (SI units, keyword-only): P_A, P_e, S.
    """
    return S*(-P_A + P_e)


def rocket_mass(*, M_0, V_0, rho):
    r"""Mass of the bottle plus the gas in it.

    Paper eq. (6-1).

    .. math::

        M = M_{0} + V_{0} \rho

    Arguments (SI units, keyword-only): M_0, V_0, rho.
    """
    return M_0 + V_0*rho


def vacuum_density(*, P_0, S, V_0, gamma, rho_0, t):
    r"""Vessel density at time t for a jet into vacuum (paper's balance).

    .. math::

        \rho(t) = \left(\frac{\sqrt{P_{0}} S \sqrt{\gamma} \rho_{0}^{- \frac{\gamma^{2} - \gamma + 2}{2 \left(\gamma + 1\right)}} t \left(\frac{2}{\gamma + 1}\right)^{\frac{1}{2} + \frac{1}{\gamma - 1}} \left(- \frac{1}{2} + \frac{\gamma^{2} - \gamma + 2}{2 \left(\gamma + 1\right)}\right)}{V_{0}} + \rho_{0}^{\frac{1}{2} - \frac{\gamma^{2} - \gamma + 2}{2 \left(\gamma + 1\right)}}\right)^{- \frac{1}{- \frac{1}{2} + \frac{\gamma^{2} - \gamma + 2}{2 \left(\gamma + 1\right)}}}

    Arguments (SI units, keyword-only): P_0, S, V_0, gamma, rho_0, t.
    """
    _c0 = (gamma + 1)**(-1.0)
    _c1 = (1/2)*_c0*(gamma**2 - gamma + 2)
    _c2 = 1/2 - _c1
    _c3 = -_c2
    return (numpy.sqrt(P_0)*S*_c3*numpy.sqrt(gamma)*rho_0**(-_c1)*t*(2*_c0)**(1/2 + (gamma - 1)**(-1.0))/V_0 + rho_0**_c2)**(-1/_c3)


def vacuum_density_consistent(*, P_0, S, V_0, gamma, rho_0, t):
    r"""Vessel density at time t for a jet into vacuum (exit work at P*).

    .. math::

        \rho(t) = \left(\frac{\sqrt{P_{0}} S \sqrt{\gamma} \rho_{0}^{- \frac{\gamma}{2}} t \left(\frac{2}{\gamma + 1}\right)^{\frac{1}{2} + \frac{1}{\gamma - 1}} \left(\frac{\gamma}{2} - \frac{1}{2}\right)}{V_{0}} + \rho_{0}^{\frac{1}{2} - \frac{\gamma}{2}}\right)^{- \frac{1}{\frac{\gamma}{2} - \frac{1}{2}}}

    Arguments (SI units, keyword-only): P_0, S, V_0, gamma, rho_0, t.
    """
    _c0 = (1/2)*gamma
    _c1 = _c0 - 1/2
    return (numpy.sqrt(P_0)*S*_c1*numpy.sqrt(gamma)*rho_0**(-_c0)*t*(2/(gamma + 1))**(1/2 + (gamma - 1)**(-1.0))/V_0 + rho_0**(-_c1))**(-1/_c1)


def vacuum_impulse(*, P_0, V_0, gamma, rho_0):
    r"""Total momentum impulse of a blowdown into vacuum (paper's balance).

    .. math::

        \int F\,dt = \frac{\sqrt{2} \sqrt{P_{0}} V_{0} \sqrt{\gamma} \sqrt{\rho_{0}}}{\left(\frac{1}{2} + \frac{\gamma^{2} - \gamma + 2}{2 \left(\gamma + 1\right)}\right) \sqrt{\gamma + 1}}

    Arguments (SI units, keyword-only): P_0, V_0, gamma, rho_0.
    """
    _c0 = gamma + 1
    return numpy.sqrt(2)*numpy.sqrt(P_0)*V_0*numpy.sqrt(gamma)*numpy.sqrt(rho_0)/(numpy.sqrt(_c0)*(1/2 + (1/2)*(gamma**2 - gamma + 2)/_c0))


def vacuum_impulse_consistent(*, P_0, V_0, gamma, rho_0):
    r"""Total momentum impulse of a blowdown into vacuum (exit work at P*).

    .. math::

        \int F\,dt = \frac{\sqrt{2} \sqrt{P_{0}} V_{0} \sqrt{\gamma} \sqrt{\rho_{0}}}{\left(\frac{\gamma}{2} + \frac{1}{2}\right) \sqrt{\gamma + 1}}

    Arguments (SI units, keyword-only): P_0, V_0, gamma, rho_0.
    """
    return numpy.sqrt(2)*numpy.sqrt(P_0)*V_0*numpy.sqrt(gamma)*numpy.sqrt(rho_0)/(((1/2)*gamma + 1/2)*numpy.sqrt(gamma + 1))
