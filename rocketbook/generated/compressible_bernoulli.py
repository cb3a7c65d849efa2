# Generated from book/03-compressible-bernoulli.ipynb by `make codegen`. Do not edit.
"""Bernoulli for a compressible fluid (paper §4): heat capacities, internal energy, enthalpy, sound speed, ideal-gas state.

Every function here was derived and verified in book/03-compressible-bernoulli.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['bernoulli_constant', 'enthalpy_per_mass', 'gas_density', 'gas_temperature', 'heat_capacity_p', 'heat_capacity_v', 'internal_energy_per_mass', 'sound_speed']


def bernoulli_constant(*, P, gamma, rho, v):
    r"""The quantity constant along a steady stream tube of an ideal gas.

    Paper eq. (4-2).

    .. math::

        \frac{v^2}{2} + \frac{\gamma}{\gamma-1}\frac{P}{\rho} = \frac{P \gamma}{\rho \left(\gamma - 1\right)} + \frac{v^{2}}{2}

    Arguments (SI units, keyword-only): P, gamma, rho, v.
    """
    return P*gamma/(rho*(gamma - 1)) + (1/2)*v**2


def enthalpy_per_mass(*, P, gamma, rho):
    r"""Enthalpy per unit mass, E + P/rho.

    Paper eq. (4-2).

    .. math::

        E + \frac{P}{\rho} = \frac{P \gamma}{\rho \left(\gamma - 1\right)}

    Arguments (SI units, keyword-only): P, gamma, rho.
    """
    return P*gamma/(rho*(gamma - 1))


def gas_density(*, P, R, T, m_0):
    r"""Density from the ideal-gas law m0 P = rho R T.

    Paper eq. (5-4).

    .. math::

        \rho = \frac{P m_{0}}{R T}

    Arguments (SI units, keyword-only): P, R, T, m_0.
    """
    return P*m_0/(R*T)


def gas_temperature(*, P, R, m_0, rho):
    r"""Temperature from the ideal-gas law m0 P = rho R T.

    Paper eq. (5-4).

    .. math::

        T = \frac{P m_{0}}{R \rho}

    Arguments (SI units, keyword-only): P, R, m_0, rho.
    """
    return P*m_0/(R*rho)


def heat_capacity_p(*, R, gamma):
    r"""Molar heat capacity at constant pressure.

    Paper eq. (§4, Mayer).

    .. math::

        C_P = \frac{R \gamma}{\gamma - 1}

    Arguments (SI units, keyword-only): R, gamma.
    """
    return R*gamma/(gamma - 1)


def heat_capacity_v(*, R, gamma):
    r"""Molar heat capacity at constant volume, from C_P - C_V = R and gamma = C_P/C_V.

    Paper eq. (§4, Mayer).

    .. math::

        C_V = \frac{R}{\gamma - 1}

    Arguments (SI units, keyword-only): R, gamma.
    """
    return R/(gamma - 1)


def internal_energy_per_mass(*, P, gamma, rho):
    r"""Internal energy per unit mass of an ideal gas, P/(rho (gamma - 1)).

    Paper eq. (§4).

    .. math::

        E = \frac{P}{\rho \left(\gamma - 1\right)}

    Arguments (SI units, keyword-only): P, gamma, rho.
    """
    return P/(rho*(gamma - 1))


def sound_speed(*, P, gamma, rho):
    r"""Speed of sound sqrt(gamma P / rho).

    Paper eq. (4-2).

    .. math::

        c = \frac{\sqrt{P} \sqrt{\gamma}}{\sqrt{\rho}}

    Arguments (SI units, keyword-only): P, gamma, rho.
    """
    return numpy.sqrt(P)*numpy.sqrt(gamma)/numpy.sqrt(rho)
