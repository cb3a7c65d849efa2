# Generated from book/02-water-flight.ipynb by `make codegen`. Do not edit.
"""The water rocket's motion (paper §3): mass, thrust, acceleration.

Every function here was derived and verified in book/02-water-flight.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['acceleration', 'acceleration_of_surface_speed', 'rocket_mass', 'thrust']


def acceleration(*, L, M_0, P, P_A, S, S_1, g, rho, x):
    r"""Upward acceleration of the rocket while the jet runs.

    Paper eq. (3-1′).

    .. math::

        \frac{dV}{dt} = \frac{2 S \left(P - P_{A}\right)}{M_{0} + S_{1} \rho \left(L - x\right)} - g

    Arguments (SI units, keyword-only): L, M_0, P, P_A, S, S_1, g, rho, x.
    """
    return 2*S*(P - P_A)/(M_0 + S_1*rho*(L - x)) - g


def acceleration_of_surface_speed(*, L, M_0, S, S_1, g, rho, x, xdot):
    r"""The same acceleration from the surface speed dx/dt instead of P.

    Paper eq. (3-1′) with (2-2).

    .. math::

        \frac{dV}{dt} = - g + \frac{S_{1}^{2} \rho \dot{x}^{2}}{S \left(M_{0} + S_{1} \rho \left(L - x\right)\right)}

    Arguments (SI units, keyword-only): L, M_0, S, S_1, g, rho, x, xdot.
    """
    return -g + S_1**2*rho*xdot**2/(S*(M_0 + S_1*rho*(L - x)))


def rocket_mass(*, L, M_0, S_1, rho, x):
    r"""Mass of bottle plus the water still in it, at air-column length x.

    Paper eq. (3-2).

    .. math::

        M = M_{0} + S_{1} \rho \left(L - x\right)

    Arguments (SI units, keyword-only): L, M_0, S_1, rho, x.
    """
    return M_0 + S_1*rho*(L - x)


def thrust(*, P, P_A, S):
    r"""Thrust: momentum flux rho S v^2 of the jet, with v from (2-1).

    Paper eq. (3-1).

    .. math::

        \rho S v^2 = 2 S \left(P - P_{A}\right)

    Arguments (SI units, keyword-only): P, P_A, S.
    """
    return 2*S*(P - P_A)
