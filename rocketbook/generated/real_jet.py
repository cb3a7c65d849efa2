# Generated from book/10-real-nozzle-launch.ipynb by `make codegen`. Do not edit.
"""The real nozzle and the launch (beyond the paper): velocity coefficient, inertial head, air mass, launch tube.

Every function here was derived and verified in book/10-real-nozzle-launch.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['air_mass', 'exhaust_velocity_real', 'jet_speed_squared_at_rest', 'jet_speed_squared_in_flight', 'rocket_mass_with_air', 'tube_exit_pressure', 'tube_exit_temperature', 'tube_force', 'tube_pressure', 'tube_work']


def air_mass(*, P, R, T, V_0, m_0):
    r"""Mass of the air of volume V_0 at pressure P and temperature T [kg].

    .. math::

        m_a = \frac{P V_{0} m_{0}}{R T}

    Arguments (SI units, keyword-only): P, R, T, V_0, m_0.
    """
    return P*V_0*m_0/(R*T)


def exhaust_velocity_real(*, C_v, P, P_A, rho):
    r"""Jet speed with the neck's losses, C_v times (2-1) [m/s].

    .. math::

        u = \frac{C_{v} \sqrt{2 P - 2 P_{A}}}{\sqrt{\rho}}

    Arguments (SI units, keyword-only): C_v, P, P_A, rho.
    """
    return C_v*numpy.sqrt(2*P - 2*P_A)/numpy.sqrt(rho)


def jet_speed_squared_at_rest(*, C_v, L, P, P_A, f, rho, x):
    r"""Squared jet speed with the inertial head of the column L - x under a given specific force f (f = g on the pad) [m²/s²].

    .. math::

        u^2 = \frac{2 C_{v}^{2} \left(P - P_{A} + f \rho \left(L - x\right)\right)}{\rho}

    Arguments (SI units, keyword-only): C_v, L, P, P_A, f, rho, x.
    """
    return 2*C_v**2*(P - P_A + f*rho*(L - x))/rho


def jet_speed_squared_in_flight(*, C_v, D, L, M, P, P_A, S, rho, x):
    r"""Squared jet speed with the inertial head in flight, where the specific force is (rho S u² - D)/M [m²/s²].

    .. math::

        u^2 = \frac{2 C_{v}^{2} \left(- D L \rho + D \rho x + M P - M P_{A}\right)}{\rho \left(- 2 C_{v}^{2} L S \rho + 2 C_{v}^{2} S \rho x + M\right)}

    Arguments (SI units, keyword-only): C_v, D, L, M, P, P_A, S, rho, x.
    """
    _c0 = 2*C_v**2
    _c1 = S*_c0*rho
    return _c0*(-D*L*rho + D*rho*x + M*P - M*P_A)/(rho*(-L*_c1 + M + _c1*x))


def rocket_mass_with_air(*, L, M_0, S_1, m_a, rho, x):
    r"""Bottle, the water still in it and the air on board [kg].

    Paper eq. (3-2).

    .. math::

        M = M_{0} + S_{1} \rho \left(L - x\right) + m_{a}

    Arguments (SI units, keyword-only): L, M_0, S_1, m_a, rho, x.
    """
    return M_0 + S_1*rho*(L - x) + m_a


def tube_exit_pressure(*, A_t, L_t, P_0, S_1, gamma, x_0):
    r"""Air pressure when the bottle leaves the launch tube [Pa].

    .. math::

        P_t = P_{0} \left(- \frac{A_{t} L_{t}}{S_{1} x_{0}} + 1\right)^{\gamma}

    Arguments (SI units, keyword-only): A_t, L_t, P_0, S_1, gamma, x_0.
    """
    return P_0*(-A_t*L_t/(S_1*x_0) + 1)**gamma


def tube_exit_temperature(*, A_t, L_t, S_1, T_0, gamma, x_0):
    r"""Air temperature when the bottle leaves the launch tube [K].

    .. math::

        T_t = T_{0} \left(\frac{- A_{t} L_{t} + S_{1} x_{0}}{S_{1} x_{0}}\right)^{\gamma - 1}

    Arguments (SI units, keyword-only): A_t, L_t, S_1, T_0, gamma, x_0.
    """
    return T_0*((-A_t*L_t + S_1*x_0)/(S_1*x_0))**(gamma - 1)


def tube_force(*, A_t, P, P_A):
    r"""Push of the air on the launch tube's cross-section [N].

    .. math::

        F = A_{t} \left(P - P_{A}\right)

    Arguments (SI units, keyword-only): A_t, P, P_A.
    """
    return A_t*(P - P_A)


def tube_pressure(*, A_t, L_t, P_0, S_1, gamma, s, x_0):
    r"""Air pressure after the bottle slid a distance s up the launch tube [Pa].

    .. math::

        P = P_{0} \left(\frac{- A_{t} L_{t} + S_{1} x_{0}}{- A_{t} L_{t} + A_{t} s + S_{1} x_{0}}\right)^{\gamma}

    Arguments (SI units, keyword-only): A_t, L_t, P_0, S_1, gamma, s, x_0.
    """
    _c0 = A_t*L_t
    return P_0*((S_1*x_0 - _c0)/(A_t*s + S_1*x_0 - _c0))**gamma


def tube_work(*, A_t, L_t, P_0, P_A, S_1, gamma, x_0):
    r"""Work of the air on the launch tube over its length, net of the outside air [J].

    .. math::

        W_t = - A_{t} L_{t} P_{A} - \frac{P_{0} \left(- A_{t} L_{t} + S_{1} x_{0}\right) \operatorname{expm}_{1}{\left(\left(\gamma - 1\right) \operatorname{log1p}{\left(- \frac{A_{t} L_{t}}{S_{1} x_{0}} \right)} \right)}}{\gamma - 1}

    Arguments (SI units, keyword-only): A_t, L_t, P_0, P_A, S_1, gamma, x_0.
    """
    _c0 = A_t*L_t
    _c1 = gamma - 1
    return -P_0*(S_1*x_0 - _c0)*numpy.expm1(_c1*numpy.log1p(-_c0/(S_1*x_0)))/_c1 - P_A*_c0
