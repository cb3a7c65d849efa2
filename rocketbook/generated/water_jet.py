# Generated from book/01-water-jet.ipynb by `make codegen`. Do not edit.
"""The water jet (paper §2): jet speed, surface motion, air state, energy rates.

Every function here was derived and verified in book/01-water-jet.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['air_internal_energy', 'air_pressure', 'air_temperature', 'atmosphere_work_power', 'exhaust_velocity', 'jet_stop_position', 'kinetic_power', 'surface_speed', 'surface_speed_near_stop', 'vacuum_burn_time', 'vacuum_surface_position']


def air_internal_energy(*, P, S_1, gamma, x):
    r"""Internal energy n C_V T = P V/(γ-1) of the air column [J].

    .. math::

        U = \frac{P S_{1} x}{\gamma - 1}

    Arguments (SI units, keyword-only): P, S_1, gamma, x.
    """
    return P*S_1*x/(gamma - 1)


def air_pressure(*, P_0, x_0, x, gamma):
    r"""Pressure of the air column of length x after adiabatic expansion from x0.

    Paper eq. (2-3).

    .. math::

        P = P_{0} \left(\frac{x_{0}}{x}\right)^{\gamma}

    Arguments (SI units, keyword-only): P_0, x_0, x, gamma.
    """
    return P_0*(x_0/x)**gamma


def air_temperature(*, T_0, x_0, x, gamma):
    r"""Temperature of the air column of length x (first law, adiabatic).

    Paper eq. (§2, T V^(γ-1) = const).

    .. math::

        T = T_{0} \left(\frac{x_{0}}{x}\right)^{\gamma - 1}

    Arguments (SI units, keyword-only): T_0, x_0, x, gamma.
    """
    return T_0*(x_0/x)**(gamma - 1)


def atmosphere_work_power(*, P_A, S, v):
    r"""Rate W of work done by the jet pushing the atmosphere away [J/s].

    Paper eq. (§2 energy balance).

    .. math::

        W = P_{A} S v

    Arguments (SI units, keyword-only): P_A, S, v.
    """
    return P_A*S*v


def exhaust_velocity(*, P, P_A, rho):
    r"""Jet speed relative to the bottle for air pressure P (quasi-steady Bernoulli).

    Paper eq. (2-1).

    .. math::

        v = \frac{\sqrt{2 P - 2 P_{A}}}{\sqrt{\rho}}

    Arguments (SI units, keyword-only): P, P_A, rho.
    """
    return numpy.sqrt(2*P - 2*P_A)/numpy.sqrt(rho)


def jet_stop_position(*, P_0, P_A, gamma, x_0):
    r"""Air-column length at which the air is back at P_A and the jet stops.

    .. math::

        x_e = \left(\frac{P_{0} x_{0}^{\gamma}}{P_{A}}\right)^{\frac{1}{\gamma}}

    Arguments (SI units, keyword-only): P_0, P_A, gamma, x_0.
    """
    return (P_0*x_0**gamma/P_A)**(gamma**(-1.0))


def kinetic_power(*, S, rho, v):
    r"""Rate K at which the jet carries away kinetic energy [J/s].

    Paper eq. (§2 energy balance).

    .. math::

        K = \frac{S \rho v^{3}}{2}

    Arguments (SI units, keyword-only): S, rho, v.
    """
    return (1/2)*S*rho*v**3


def surface_speed(*, P_0, P_A, S, S_1, gamma, rho, x, x_0):
    r"""Speed of the water surface, dx/dt, at air-column length x.

    Paper eq. (2-2′).

    .. math::

        \frac{dx}{dt} = \frac{S \sqrt{2 P_{0} \left(\frac{x_{0}}{x}\right)^{\gamma} - 2 P_{A}}}{S_{1} \sqrt{\rho}}

    Arguments (SI units, keyword-only): P_0, P_A, S, S_1, gamma, rho, x, x_0.
    """
    return S*numpy.sqrt(2*P_0*(x_0/x)**gamma - 2*P_A)/(S_1*numpy.sqrt(rho))


def surface_speed_near_stop(*, P_A, S, S_1, gamma, rho, x, d_e):
    r"""dx/dt written with d_e = x_e - x, free of rounding as x approaches x_e.

    Paper eq. (2-2′).

    .. math::

        \frac{dx}{dt} = \frac{\sqrt{2} \sqrt{P_{A}} S \sqrt{\operatorname{expm}_{1}{\left(\gamma \operatorname{log1p}{\left(\frac{d_{e}}{x} \right)} \right)}}}{S_{1} \sqrt{\rho}}

    Arguments (SI units, keyword-only): P_A, S, S_1, gamma, rho, x, d_e.
    """
    return numpy.sqrt(2)*numpy.sqrt(P_A)*S*numpy.sqrt(numpy.expm1(gamma*numpy.log1p(d_e/x)))/(S_1*numpy.sqrt(rho))


def vacuum_burn_time(*, L, P_0, S, S_1, gamma, rho, x_0):
    r"""Closed-form time for the surface to reach L when P_A = 0.

    .. math::

        t_b = \frac{\sqrt{2} S_{1} \sqrt{\rho} x_{0}^{- \frac{\gamma}{2}} \left(L^{\frac{\gamma}{2} + 1} - x_{0}^{\frac{\gamma}{2} + 1}\right)}{\sqrt{P_{0}} S \left(\gamma + 2\right)}

    Arguments (SI units, keyword-only): L, P_0, S, S_1, gamma, rho, x_0.
    """
    _c0 = (1/2)*gamma
    _c1 = _c0 + 1
    return numpy.sqrt(2)*S_1*numpy.sqrt(rho)*x_0**(-_c0)*(L**_c1 - x_0**_c1)/(numpy.sqrt(P_0)*S*(gamma + 2))


def vacuum_surface_position(*, P_0, S, S_1, gamma, rho, t, x_0):
    r"""Closed-form x(t) for a jet into vacuum (P_A = 0).

    .. math::

        x(t) = \left(\frac{\sqrt{2} \sqrt{P_{0}} S t x_{0}^{\frac{\gamma}{2}} \left(\frac{\gamma}{2} + 1\right)}{S_{1} \sqrt{\rho}} + x_{0}^{\frac{\gamma}{2} + 1}\right)^{\frac{1}{\frac{\gamma}{2} + 1}}

    Arguments (SI units, keyword-only): P_0, S, S_1, gamma, rho, t, x_0.
    """
    _c0 = (1/2)*gamma
    _c1 = _c0 + 1
    return (numpy.sqrt(2)*numpy.sqrt(P_0)*S*_c1*t*x_0**_c0/(S_1*numpy.sqrt(rho)) + x_0**_c1)**(_c1**(-1.0))
