# Generated from book/13-thrust-stand.ipynb by `make codegen`. Do not edit.
"""The first-order high-pass response of a thrust stand.

Every function here was derived and verified in book/13-thrust-stand.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['high_pass_decay', 'high_pass_gain']


def high_pass_decay(*, Delta_t, tau):
    r"""Factor by which the reading relaxes over one sample step.

    Paper eq. (stand).

    .. math::

        \operatorname{high_pass_decay} = e^{- \frac{\Delta_{t}}{\tau}}

    Arguments (SI units, keyword-only): Delta_t, tau.
    """
    return numpy.exp(-Delta_t/tau)


def high_pass_gain(*, Delta_t, tau):
    r"""Reading gained per newton of force change over one step, the force linear within the step.

    Paper eq. (stand).

    .. math::

        \operatorname{high_pass_gain} = - \frac{\tau \operatorname{expm}_{1}{\left(- \frac{\Delta_{t}}{\tau} \right)}}{\Delta_{t}}

    Arguments (SI units, keyword-only): Delta_t, tau.
    """
    return -tau*numpy.expm1(-Delta_t/tau)/Delta_t
