# Generated from book/09-drag-coast.ipynb by `make codegen`. Do not edit.
"""Drag and the coast with quadratic drag (beyond the paper).

Every function here was derived and verified in book/09-drag-coast.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['drag_force', 'fall_start_time', 'fall_time', 'fallen_distance', 'falling_speed', 'horizontal_speed', 'impact_speed', 'rise_height', 'rising_height', 'rising_velocity', 'terminal_speed', 'time_to_apex']


def drag_force(*, A, C_D, V, rho_a):
    r"""Drag of frontal area A at speed V in air of density rho_a [N].

    Paper eq. (drag).

    .. math::

        D = \frac{A C_{D} V^{2} \rho_{a}}{2}

    Arguments (SI units, keyword-only): A, C_D, V, rho_a.
    """
    return (1/2)*A*C_D*V**2*rho_a


def fall_start_time(*, g, v_t, w_b):
    r"""Time a fall from rest takes to reach the downward speed w_b < v_t, with drag [s].

    .. math::

        t_0 = \frac{v_{t} \operatorname{atanh}{\left(\frac{w_{b}}{v_{t}} \right)}}{g}

    Arguments (SI units, keyword-only): g, v_t, w_b.
    """
    return v_t*numpy.arctanh(w_b/v_t)/g


def fall_time(*, H, g, v_t):
    r"""Time to fall a height H from rest, with drag [s].

    .. math::

        t_f = \frac{v_{t} \operatorname{log1p}{\left(\operatorname{expm}_{1}{\left(\frac{H g}{v_{t}^{2}} \right)} + \sqrt{\operatorname{expm}_{1}{\left(\frac{2 H g}{v_{t}^{2}} \right)}} \right)}}{g}

    Arguments (SI units, keyword-only): H, g, v_t.
    """
    _c0 = H*g/v_t**2
    return v_t*numpy.log1p(numpy.expm1(_c0) + numpy.sqrt(numpy.expm1(2*_c0)))/g


def fallen_distance(*, g, t, v_t):
    r"""Distance fallen a time t after a fall from rest began, with drag [m].

    .. math::

        y = \frac{v_{t}^{2} \operatorname{log1p}{\left(2 \sinh^{2}{\left(\frac{g t}{2 v_{t}} \right)} \right)}}{g}

    Arguments (SI units, keyword-only): g, t, v_t.
    """
    return v_t**2*numpy.log1p(2*numpy.sinh((1/2)*g*t/v_t)**2)/g


def falling_speed(*, g, t, v_t):
    r"""Downward speed a time t after a fall from rest began, with drag [m/s].

    .. math::

        w = v_{t} \tanh{\left(\frac{g t}{v_{t}} \right)}

    Arguments (SI units, keyword-only): g, t, v_t.
    """
    return v_t*numpy.tanh(g*t/v_t)


def horizontal_speed(*, g, theta, theta_0, u_0, v_t):
    r"""Horizontal speed at heading theta of a coast with drag that had horizontal speed u_0 at heading theta_0 (the hodograph) [m/s].

    .. math::

        u = \frac{1}{\sqrt{\frac{- \log{\left(\tan{\left(\theta \right)} + \sec{\left(\theta \right)} \right)} + \log{\left(\tan{\left(\theta_{0} \right)} + \sec{\left(\theta_{0} \right)} \right)} - \tan{\left(\theta \right)} \sec{\left(\theta \right)} + \tan{\left(\theta_{0} \right)} \sec{\left(\theta_{0} \right)}}{v_{t}^{2}} + \frac{1}{u_{0}^{2}}}}

    Arguments (SI units, keyword-only): g, theta, theta_0, u_0, v_t.
    """
    _c0 = numpy.tan(theta)
    _c1 = (numpy.cos(theta)**(-1.0))
    _c2 = numpy.tan(theta_0)
    _c3 = (numpy.cos(theta_0)**(-1.0))
    return 1/numpy.sqrt((-_c0*_c1 + _c2*_c3 - numpy.log(_c0 + _c1) + numpy.log(_c2 + _c3))/v_t**2 + u_0**(-2.0))


def impact_speed(*, H, g, v_t):
    r"""Speed after falling a height H from rest, with drag [m/s].

    .. math::

        w_f = v_{t} \sqrt{- \operatorname{expm}_{1}{\left(- \frac{2 H g}{v_{t}^{2}} \right)}}

    Arguments (SI units, keyword-only): H, g, v_t.
    """
    return v_t*numpy.sqrt(-numpy.expm1(-2*H*g/v_t**2))


def rise_height(*, V_b, g, v_t):
    r"""Height gained from an upward speed V_b to the apex, with drag [m].

    .. math::

        h_a = \frac{v_{t}^{2} \operatorname{log1p}{\left(\frac{V_{b}^{2}}{v_{t}^{2}} \right)}}{2 g}

    Arguments (SI units, keyword-only): V_b, g, v_t.
    """
    _c0 = v_t**2
    return (1/2)*_c0*numpy.log1p(V_b**2/_c0)/g


def rising_height(*, V_b, g, t, v_t):
    r"""Height gained a time t after the coast began at V_b, with drag [m].

    .. math::

        h = \frac{v_{t}^{2} \log{\left(\sqrt{\frac{V_{b}^{2}}{v_{t}^{2}} + 1} \cos{\left(\frac{g t}{v_{t}} - \operatorname{atan}{\left(\frac{V_{b}}{v_{t}} \right)} \right)} \right)}}{g}

    Arguments (SI units, keyword-only): V_b, g, t, v_t.
    """
    _c0 = v_t**2
    _c1 = v_t**(-1.0)
    return _c0*numpy.log(numpy.sqrt(V_b**2/_c0 + 1)*numpy.cos(_c1*g*t - numpy.arctan(V_b*_c1)))/g


def rising_velocity(*, V_b, g, t, v_t):
    r"""Upward speed a time t after the coast began at V_b, with drag [m/s].

    .. math::

        V = - v_{t} \tan{\left(\frac{g t}{v_{t}} - \operatorname{atan}{\left(\frac{V_{b}}{v_{t}} \right)} \right)}

    Arguments (SI units, keyword-only): V_b, g, t, v_t.
    """
    _c0 = v_t**(-1.0)
    return -v_t*numpy.tan(_c0*g*t - numpy.arctan(V_b*_c0))


def terminal_speed(*, A, C_D, M, g, rho_a):
    r"""Speed at which the drag equals the weight [m/s].

    .. math::

        v_t = \frac{\sqrt{2} \sqrt{M} \sqrt{g}}{\sqrt{A} \sqrt{C_{D}} \sqrt{\rho_{a}}}

    Arguments (SI units, keyword-only): A, C_D, M, g, rho_a.
    """
    return numpy.sqrt(2)*numpy.sqrt(M)*numpy.sqrt(g)/(numpy.sqrt(A)*numpy.sqrt(C_D)*numpy.sqrt(rho_a))


def time_to_apex(*, V_b, g, v_t):
    r"""Time from an upward speed V_b to the apex, vertical coast with drag [s].

    .. math::

        t_a = \frac{v_{t} \operatorname{atan}{\left(\frac{V_{b}}{v_{t}} \right)}}{g}

    Arguments (SI units, keyword-only): V_b, g, v_t.
    """
    return v_t*numpy.arctan(V_b/v_t)/g
