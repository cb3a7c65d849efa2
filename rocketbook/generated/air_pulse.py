# Generated from book/08-air-pulse.ipynb by `make codegen`. Do not edit.
"""The air pulse (beyond the paper): the gas rocket of §5-6 started from the end of the water phase.

Every function here was derived and verified in book/08-air-pulse.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['pulse_start_density', 'pulse_start_pressure', 'pulse_start_temperature', 'thrust_choked', 'thrust_subsonic']


def pulse_start_density(*, L, P_0, R, T_0, m_0, x_0):
    r"""Air density when the water is gone [kg/m³].

    .. math::

        \rho_1 = \frac{P_{0} m_{0} x_{0}}{L R T_{0}}

    Arguments (SI units, keyword-only): L, P_0, R, T_0, m_0, x_0.
    """
    return P_0*m_0*x_0/(L*R*T_0)


def pulse_start_pressure(*, L, P_0, gamma, x_0):
    r"""Air pressure when the water is gone (x = L) [Pa].

    Paper eq. (2-3).

    .. math::

        P_1 = P_{0} \left(\frac{x_{0}}{L}\right)^{\gamma}

    Arguments (SI units, keyword-only): L, P_0, gamma, x_0.
    """
    return P_0*(x_0/L)**gamma


def pulse_start_temperature(*, L, T_0, gamma, x_0):
    r"""Air temperature when the water is gone [K].

    .. math::

        T_1 = T_{0} \left(\frac{x_{0}}{L}\right)^{\gamma - 1}

    Arguments (SI units, keyword-only): L, T_0, gamma, x_0.
    """
    return T_0*(x_0/L)**(gamma - 1)


def thrust_choked(*, P, P_A, S, gamma):
    r"""Thrust of the choked air jet, momentum and pressure thrust, at bottle pressure P [N].

    .. math::

        F = S \left(P \left(\frac{2}{\gamma + 1}\right)^{\frac{\gamma}{\gamma - 1}} \left(\gamma + 1\right) - P_{A}\right)

    Arguments (SI units, keyword-only): P, P_A, S, gamma.
    """
    _c0 = gamma + 1
    return S*(P*_c0*(2/_c0)**(gamma/(gamma - 1)) - P_A)


def thrust_subsonic(*, P, P_A, S, gamma):
    r"""Thrust of the subsonic air jet at bottle pressure P [N].

    .. math::

        F = \frac{2 P S \gamma \left(\frac{P_{A}}{P}\right)^{\frac{1}{\gamma}} \left(1 - \left(\frac{P_{A}}{P}\right)^{\frac{\gamma - 1}{\gamma}}\right)}{\gamma - 1}

    Arguments (SI units, keyword-only): P, P_A, S, gamma.
    """
    _c0 = gamma - 1
    _c1 = P_A/P
    _c2 = gamma**(-1.0)
    return 2*P*S*_c1**_c2*gamma*(1 - _c1**(_c0*_c2))/_c0
