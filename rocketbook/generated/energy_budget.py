# Generated from book/12-loss-budget.ipynb by `make codegen`. Do not edit.
"""The energy budget of a rocket that loses mass (beyond the paper).

Every function here was derived and verified in book/12-loss-budget.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['ejecta_power', 'mechanical_energy']


def ejecta_power(*, Mdot, V, g, h):
    r"""Power carried away by mass leaving at the rate -Mdot with the rocket's speed V and height h [W].

    .. math::

        P_m = - \frac{\dot{M} \left(V^{2} + 2 g h\right)}{2}

    Arguments (SI units, keyword-only): Mdot, V, g, h.
    """
    return -1/2*Mdot*(V**2 + 2*g*h)


def mechanical_energy(*, M, V, g, h):
    r"""Kinetic and potential energy of a rocket of mass M at speed V and height h [J].

    .. math::

        E = \frac{M V^{2}}{2} + M g h

    Arguments (SI units, keyword-only): M, V, g, h.
    """
    return (1/2)*M*V**2 + M*g*h
