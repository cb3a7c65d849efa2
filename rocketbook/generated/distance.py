# Generated from book/11-distance.ipynb by `make codegen`. Do not edit.
"""Flying for distance (beyond the paper): the drag-free range of a projectile launched from a height.

Every function here was derived and verified in book/11-distance.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['ballistic_range', 'best_ballistic_angle', 'max_ballistic_range']


def ballistic_range(*, V, theta, h, g):
    r"""Drag-free range of a projectile launched at speed V and angle theta from a height h above the landing level [m].

    .. math::

        R = \frac{V \left(V \sin{\left(\theta \right)} + \sqrt{V^{2} \sin^{2}{\left(\theta \right)} + 2 g h}\right) \cos{\left(\theta \right)}}{g}

    Arguments (SI units, keyword-only): V, theta, h, g.
    """
    _c0 = numpy.sin(theta)
    return V*(V*_c0 + numpy.sqrt(V**2*_c0**2 + 2*g*h))*numpy.cos(theta)/g


def best_ballistic_angle(*, V, h, g):
    r"""Launch angle of the longest drag-free range from a height h [rad].

    .. math::

        \theta^* = \operatorname{atan}{\left(\frac{V}{\sqrt{V^{2} + 2 g h}} \right)}

    Arguments (SI units, keyword-only): V, h, g.
    """
    return numpy.arctan(V/numpy.sqrt(V**2 + 2*g*h))


def max_ballistic_range(*, V, h, g):
    r"""The longest drag-free range from a height h, at the best angle [m].

    .. math::

        R^* = \frac{V \sqrt{V^{2} + 2 g h}}{g}

    Arguments (SI units, keyword-only): V, h, g.
    """
    return V*numpy.sqrt(V**2 + 2*g*h)/g
