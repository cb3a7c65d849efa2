# Generated from book/04-gas-jet.ipynb by `make codegen`. Do not edit.
"""The gas jet (paper §5-6): subsonic and choked exit states, the vessel's mass and energy balances, critical ratios, energy rates.

Every function here was derived and verified in book/04-gas-jet.ipynb; change the
chapter and run `make codegen`, never this file."""
import numpy

__all__ = ['choking_pressure', 'critical_density_ratio', 'critical_pressure_ratio', 'critical_speed_ratio', 'critical_temperature_ratio', 'density_rate', 'density_rate_choked', 'density_rate_subsonic', 'density_rate_subsonic_excess', 'exit_density_choked', 'exit_density_subsonic', 'exit_pressure_choked', 'exit_temperature_choked', 'exit_temperature_subsonic', 'exit_velocity_choked', 'exit_velocity_subsonic', 'exit_velocity_subsonic_excess', 'internal_energy_power', 'kinetic_power', 'pressure_rate', 'pressure_rate_choked', 'pressure_rate_choked_consistent', 'pressure_rate_subsonic', 'pressure_rate_subsonic_excess', 'stream_mass_flux', 'work_power']


def choking_pressure(*, P_A, gamma):
    r"""Vessel pressure above which the exit is choked (P* = P_A).

    Paper eq. (§6).

    .. math::

        P = P_{A} \left(\frac{2}{\gamma + 1}\right)^{- \frac{\gamma}{\gamma - 1}}

    Arguments (SI units, keyword-only): P_A, gamma.
    """
    return P_A*(2/(gamma + 1))**(-gamma/(gamma - 1))


def critical_density_ratio(*, gamma):
    r"""Critical density over the vessel density.

    Paper eq. (§6).

    .. math::

        \frac{\rho_*}{\rho} = \left(\frac{2}{\gamma + 1}\right)^{\frac{1}{\gamma - 1}}

    Arguments (SI units, keyword-only): gamma.
    """
    return (2/(gamma + 1))**((gamma - 1)**(-1.0))


def critical_pressure_ratio(*, gamma):
    r"""Critical pressure over the vessel pressure.

    Paper eq. (§6).

    .. math::

        \frac{P_*}{P} = \left(\frac{2}{\gamma + 1}\right)^{\frac{\gamma}{\gamma - 1}}

    Arguments (SI units, keyword-only): gamma.
    """
    return (2/(gamma + 1))**(gamma/(gamma - 1))


def critical_speed_ratio(*, gamma):
    r"""Local sound speed at the sonic point over the vessel's.

    Paper eq. (§6).

    .. math::

        \frac{c_*}{c} = \frac{\sqrt{2}}{\sqrt{\gamma + 1}}

    Arguments (SI units, keyword-only): gamma.
    """
    return numpy.sqrt(2)/numpy.sqrt(gamma + 1)


def critical_temperature_ratio(*, gamma):
    r"""Critical temperature over the vessel temperature.

    Paper eq. (§6).

    .. math::

        \frac{T_*}{T} = \frac{2}{\gamma + 1}

    Arguments (SI units, keyword-only): gamma.
    """
    return 2/(gamma + 1)


def density_rate(*, S, V_0, rho_e, v):
    r"""Rate of change of the vessel density for a given exit state.

    Paper eq. (5-3).

    .. math::

        \frac{d\rho}{dt} = - \frac{S \rho_{e} v}{V_{0}}

    Arguments (SI units, keyword-only): S, V_0, rho_e, v.
    """
    return -S*rho_e*v/V_0


def density_rate_choked(*, P, S, V_0, gamma, rho):
    r"""d rho/dt with the choked exit.

    Paper eq. (5-3), (6-2), (6-3).

    .. math::

        F(P, \rho) = - \frac{\sqrt{2} \sqrt{P} S \sqrt{\gamma} \sqrt{\rho} \left(\frac{2}{\gamma + 1}\right)^{\frac{1}{\gamma - 1}}}{V_{0} \sqrt{\gamma + 1}}

    Arguments (SI units, keyword-only): P, S, V_0, gamma, rho.
    """
    _c0 = gamma + 1
    return -numpy.sqrt(2)*numpy.sqrt(P)*S*numpy.sqrt(gamma)*numpy.sqrt(rho)*(2/_c0)**((gamma - 1)**(-1.0))/(V_0*numpy.sqrt(_c0))


def density_rate_subsonic(*, P, P_A, S, V_0, gamma, rho):
    r"""d rho/dt with the subsonic exit.

    Paper eq. (5-3′).

    .. math::

        F(P, \rho) = - \frac{\sqrt{2} \sqrt{P} S \sqrt{\gamma} \sqrt{\rho} \left(\frac{P_{A}}{P}\right)^{\frac{1}{\gamma}} \sqrt{\frac{1 - \left(\frac{P_{A}}{P}\right)^{\frac{\gamma - 1}{\gamma}}}{\gamma - 1}}}{V_{0}}

    Arguments (SI units, keyword-only): P, P_A, S, V_0, gamma, rho.
    """
    _c0 = P_A/P
    _c1 = gamma**(-1.0)
    _c2 = gamma - 1
    return -numpy.sqrt(2)*numpy.sqrt(P)*S*_c0**_c1*numpy.sqrt(gamma)*numpy.sqrt(rho)*numpy.sqrt((1 - _c0**(_c1*_c2))/_c2)/V_0


def density_rate_subsonic_excess(*, P_A, S, V_0, gamma, rho, e_A):
    r"""d rho/dt with the subsonic exit, in terms of e_A = P - P_A.

    Paper eq. (5-3′).

    .. math::

        F(P, \rho) = - \frac{\sqrt{2} S \sqrt{\gamma} \sqrt{\rho} \left(\frac{P_{A}}{P_{A} + e_{A}}\right)^{\frac{1}{\gamma}} \sqrt{- \frac{\operatorname{expm}_{1}{\left(\frac{\left(1 - \gamma\right) \operatorname{log1p}{\left(\frac{e_{A}}{P_{A}} \right)}}{\gamma} \right)}}{\gamma - 1}} \sqrt{P_{A} + e_{A}}}{V_{0}}

    Arguments (SI units, keyword-only): P_A, S, V_0, gamma, rho, e_A.
    """
    _c0 = P_A + e_A
    _c1 = gamma**(-1.0)
    _c2 = gamma - 1
    return -numpy.sqrt(2)*S*numpy.sqrt(_c0)*numpy.sqrt(gamma)*numpy.sqrt(rho)*(P_A/_c0)**_c1*numpy.sqrt(-numpy.expm1(-_c1*_c2*numpy.log1p(e_A/P_A))/_c2)/V_0


def exit_density_choked(*, gamma, rho):
    r"""Jet density of the choked exit: the critical density.

    Paper eq. (6-3).

    .. math::

        \rho' = \rho \left(\frac{2}{\gamma + 1}\right)^{\frac{1}{\gamma - 1}}

    Arguments (SI units, keyword-only): gamma, rho.
    """
    return rho*(2/(gamma + 1))**((gamma - 1)**(-1.0))


def exit_density_subsonic(*, P, P_A, gamma, rho):
    r"""Jet density with the exit at P_A.

    Paper eq. (5-2).

    .. math::

        \rho' = \rho \left(\frac{P_{A}}{P}\right)^{\frac{1}{\gamma}}

    Arguments (SI units, keyword-only): P, P_A, gamma, rho.
    """
    return rho*(P_A/P)**(gamma**(-1.0))


def exit_pressure_choked(*, P, gamma):
    r"""Exit pressure of the choked jet: the critical pressure P*.

    Paper eq. (§6).

    .. math::

        P' = P \left(\frac{2}{\gamma + 1}\right)^{\frac{\gamma}{\gamma - 1}}

    Arguments (SI units, keyword-only): P, gamma.
    """
    return P*(2/(gamma + 1))**(gamma/(gamma - 1))


def exit_temperature_choked(*, P, R, gamma, m_0, rho):
    r"""Jet temperature of the choked exit: the critical temperature.

    Paper eq. (6-4).

    .. math::

        T' = \frac{2 P m_{0}}{R \rho \left(\gamma + 1\right)}

    Arguments (SI units, keyword-only): P, R, gamma, m_0, rho.
    """
    return 2*P*m_0/(R*rho*(gamma + 1))


def exit_temperature_subsonic(*, P, P_A, R, gamma, m_0, rho):
    r"""Jet temperature with the exit at P_A.

    Paper eq. (5-6).

    .. math::

        T' = \frac{P m_{0} \left(\frac{P_{A}}{P}\right)^{\frac{\gamma - 1}{\gamma}}}{R \rho}

    Arguments (SI units, keyword-only): P, P_A, R, gamma, m_0, rho.
    """
    return P*m_0*(P_A/P)**((gamma - 1)/gamma)/(R*rho)


def exit_velocity_choked(*, P, gamma, rho):
    r"""Jet speed of the choked exit: the local sound speed c*.

    Paper eq. (6-2).

    .. math::

        v = \frac{\sqrt{2} \sqrt{P} \sqrt{\gamma}}{\sqrt{\rho} \sqrt{\gamma + 1}}

    Arguments (SI units, keyword-only): P, gamma, rho.
    """
    return numpy.sqrt(2)*numpy.sqrt(P)*numpy.sqrt(gamma)/(numpy.sqrt(rho)*numpy.sqrt(gamma + 1))


def exit_velocity_subsonic(*, P, P_A, gamma, rho):
    r"""Jet speed with the exit at P_A (subsonic exit).

    Paper eq. (5-1′).

    .. math::

        v = \frac{\sqrt{2} \sqrt{P} \sqrt{\gamma} \sqrt{\frac{1 - \left(\frac{P_{A}}{P}\right)^{\frac{\gamma - 1}{\gamma}}}{\gamma - 1}}}{\sqrt{\rho}}

    Arguments (SI units, keyword-only): P, P_A, gamma, rho.
    """
    _c0 = gamma - 1
    return numpy.sqrt(2)*numpy.sqrt(P)*numpy.sqrt(gamma)*numpy.sqrt((1 - (P_A/P)**(_c0/gamma))/_c0)/numpy.sqrt(rho)


def exit_velocity_subsonic_excess(*, P_A, gamma, rho, e_A):
    r"""Jet speed with the exit at P_A, written with the excess pressure e_A = P - P_A, free of rounding as P approaches P_A.

    Paper eq. (5-1′).

    .. math::

        v = \frac{\sqrt{2} \sqrt{\gamma} \sqrt{- \frac{\operatorname{expm}_{1}{\left(\frac{\left(1 - \gamma\right) \operatorname{log1p}{\left(\frac{e_{A}}{P_{A}} \right)}}{\gamma} \right)}}{\gamma - 1}} \sqrt{P_{A} + e_{A}}}{\sqrt{\rho}}

    Arguments (SI units, keyword-only): P_A, gamma, rho, e_A.
    """
    _c0 = gamma - 1
    return numpy.sqrt(2)*numpy.sqrt(gamma)*numpy.sqrt(-numpy.expm1(-_c0*numpy.log1p(e_A/P_A)/gamma)/_c0)*numpy.sqrt(P_A + e_A)/numpy.sqrt(rho)


def internal_energy_power(*, R, S, T_e, gamma, m_0, rho_e, v):
    r"""Rate at which the jet carries internal energy out of the vessel [J/s].

    Paper eq. (5-5).

    .. math::

        U = \frac{R S T_{e} \rho_{e} v}{m_{0} \left(\gamma - 1\right)}

    Arguments (SI units, keyword-only): R, S, T_e, gamma, m_0, rho_e, v.
    """
    return R*S*T_e*rho_e*v/(m_0*(gamma - 1))


def kinetic_power(*, S, rho_e, v):
    r"""Rate at which the jet carries kinetic energy [J/s].

    Paper eq. (5-5).

    .. math::

        K = \frac{S \rho_{e} v^{3}}{2}

    Arguments (SI units, keyword-only): S, rho_e, v.
    """
    return (1/2)*S*rho_e*v**3


def pressure_rate(*, P_w, R, S, T_e, V_0, gamma, m_0, rho_e, v):
    r"""Rate of change of the vessel pressure for a given exit state; P_w is the pressure charged with the exit work (the paper: P_A).

    Paper eq. (5-5).

    .. math::

        \frac{dP}{dt} = - \frac{S v \left(2 R T_{e} \rho_{e} + m_{0} \left(2 P_{w} + \rho_{e} v^{2}\right) \left(\gamma - 1\right)\right)}{2 V_{0} m_{0}}

    Arguments (SI units, keyword-only): P_w, R, S, T_e, V_0, gamma, m_0, rho_e, v.
    """
    return -1/2*S*v*(2*R*T_e*rho_e + m_0*(2*P_w + rho_e*v**2)*(gamma - 1))/(V_0*m_0)


def pressure_rate_choked(*, P, P_A, S, V_0, gamma, rho):
    r"""dP/dt with the choked exit and the paper's exit work P_A S v.

    Paper eq. (5-5), (6-2)-(6-4).

    .. math::

        G(P, \rho) = - \frac{\sqrt{2} \sqrt{P} S \sqrt{\gamma} \left(\gamma + 1\right)^{- \frac{3 \gamma - 1}{2 \left(\gamma - 1\right)}} \left(2^{1 + \frac{1}{\gamma - 1}} P + \left(\gamma - 1\right) \left(2^{\frac{1}{\gamma - 1}} P \gamma + P_{A} \left(\gamma + 1\right)^{\frac{\gamma}{\gamma - 1}}\right)\right)}{V_{0} \sqrt{\rho}}

    Arguments (SI units, keyword-only): P, P_A, S, V_0, gamma, rho.
    """
    _c0 = gamma + 1
    _c1 = gamma - 1
    _c2 = _c1**(-1.0)
    return -numpy.sqrt(2)*numpy.sqrt(P)*S*_c0**(-1/2*_c2*(3*gamma - 1))*numpy.sqrt(gamma)*(2**(_c2 + 1)*P + _c1*(2**_c2*P*gamma + P_A*_c0**(_c2*gamma)))/(V_0*numpy.sqrt(rho))


def pressure_rate_choked_consistent(*, P, S, V_0, gamma, rho):
    r"""dP/dt with the choked exit and the exit work charged at the exit pressure P*.

    Paper eq. (5-5), (6-2)-(6-4).

    .. math::

        G(P, \rho) = - \frac{\sqrt{2} P^{\frac{3}{2}} S \sqrt{\gamma} \left(2^{1 + \frac{1}{\gamma - 1}} + \left(2^{\frac{\gamma}{\gamma - 1}} + 2^{\frac{1}{\gamma - 1}} \gamma\right) \left(\gamma - 1\right)\right) \left(\gamma + 1\right)^{- \frac{3 \gamma - 1}{2 \left(\gamma - 1\right)}}}{V_{0} \sqrt{\rho}}

    Arguments (SI units, keyword-only): P, S, V_0, gamma, rho.
    """
    _c0 = gamma - 1
    _c1 = _c0**(-1.0)
    return -numpy.sqrt(2)*P**(3/2)*S*numpy.sqrt(gamma)*(2**(_c1 + 1) + _c0*(2**_c1*gamma + 2**(_c1*gamma)))*(gamma + 1)**(-1/2*_c1*(3*gamma - 1))/(V_0*numpy.sqrt(rho))


def pressure_rate_subsonic(*, P, P_A, S, V_0, gamma, rho):
    r"""dP/dt with the subsonic exit (exit at P_A).

    Paper eq. (5-5′).

    .. math::

        G(P, \rho) = - \frac{\sqrt{2} P P^{- \frac{1}{\gamma}} P_{A}^{\frac{1}{\gamma}} S \gamma^{\frac{3}{2}} \sqrt{\frac{P - P^{\frac{1}{\gamma}} P_{A}^{1 - \frac{1}{\gamma}}}{\gamma - 1}}}{V_{0} \sqrt{\rho}}

    Arguments (SI units, keyword-only): P, P_A, S, V_0, gamma, rho.
    """
    _c0 = gamma**(-1.0)
    _c1 = P**_c0
    return -numpy.sqrt(2)*P*P_A**_c0*S*gamma**(3/2)*numpy.sqrt((P - P_A**(1 - _c0)*_c1)/(gamma - 1))/(V_0*_c1*numpy.sqrt(rho))


def pressure_rate_subsonic_excess(*, P_A, S, V_0, gamma, rho, e_A):
    r"""dP/dt with the subsonic exit, in terms of e_A = P - P_A.

    Paper eq. (5-5′).

    .. math::

        G(P, \rho) = - \frac{\sqrt{2} S \gamma^{\frac{3}{2}} \left(\frac{P_{A}}{P_{A} + e_{A}}\right)^{\frac{1}{\gamma}} \sqrt{- \frac{\operatorname{expm}_{1}{\left(\frac{\left(1 - \gamma\right) \operatorname{log1p}{\left(\frac{e_{A}}{P_{A}} \right)}}{\gamma} \right)}}{\gamma - 1}} \left(P_{A} + e_{A}\right)^{\frac{3}{2}}}{V_{0} \sqrt{\rho}}

    Arguments (SI units, keyword-only): P_A, S, V_0, gamma, rho, e_A.
    """
    _c0 = P_A + e_A
    _c1 = gamma**(-1.0)
    _c2 = gamma - 1
    return -numpy.sqrt(2)*S*_c0**(3/2)*gamma**(3/2)*(P_A/_c0)**_c1*numpy.sqrt(-numpy.expm1(-_c1*_c2*numpy.log1p(e_A/P_A))/_c2)/(V_0*numpy.sqrt(rho))


def stream_mass_flux(*, P, gamma, rho, v):
    r"""Mass flux per unit area at the point of the stream where the speed is v.

    Paper eq. (§6).

    .. math::

        j = \rho v \left(1 - \frac{\rho v^{2} \left(\frac{\gamma}{2} - \frac{1}{2}\right)}{P \gamma}\right)^{\frac{1}{\gamma - 1}}

    Arguments (SI units, keyword-only): P, gamma, rho, v.
    """
    return rho*v*(1 - rho*v**2*((1/2)*gamma - 1/2)/(P*gamma))**((gamma - 1)**(-1.0))


def work_power(*, P_w, S, v):
    r"""Rate of work done at the exit against the pressure P_w [J/s].

    Paper eq. (5-5).

    .. math::

        W = P_{w} S v

    Arguments (SI units, keyword-only): P_w, S, v.
    """
    return P_w*S*v
