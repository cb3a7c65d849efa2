// Generated from book/04-gas-jet.ipynb by `make codegen`. Do not edit.
/**
 * The gas jet (paper §5-6): subsonic and choked exit states, the vessel's mass and
 * energy balances, critical ratios, energy rates.
 *
 * The JavaScript twin of rocketbook/generated/gas_jet.py: every function
 * was derived and verified in book/04-gas-jet.ipynb; change the chapter and run
 * `make codegen`, never this file.  Each function takes one object of named
 * fields, the Python function's keyword arguments.
 */

function need(name, args, fields) {
  for (const field of fields) {
    if (typeof args[field] !== "number") {
      throw new TypeError(`${name}: field ${field} must be a number, got ` +
                          `${args[field]}`);
    }
  }
}

/**
 * Vessel pressure above which the exit is choked (P* = P_A). Paper eq. (§6).
 * Fields (SI units): P_A, gamma.
 */
export function choking_pressure(args) {
  need("choking_pressure", args, ["P_A", "gamma"]);
  const {P_A, gamma} = args;
  return P_A*Math.pow(2/(gamma + 1), -gamma/(gamma - 1));
}

/**
 * Critical density over the vessel density. Paper eq. (§6).
 * Fields (SI units): gamma.
 */
export function critical_density_ratio(args) {
  need("critical_density_ratio", args, ["gamma"]);
  const {gamma} = args;
  return Math.pow(2/(gamma + 1), 1/(gamma - 1));
}

/**
 * Critical pressure over the vessel pressure. Paper eq. (§6).
 * Fields (SI units): gamma.
 */
export function critical_pressure_ratio(args) {
  need("critical_pressure_ratio", args, ["gamma"]);
  const {gamma} = args;
  return Math.pow(2/(gamma + 1), gamma/(gamma - 1));
}

/**
 * Local sound speed at the sonic point over the vessel's. Paper eq. (§6).
 * Fields (SI units): gamma.
 */
export function critical_speed_ratio(args) {
  need("critical_speed_ratio", args, ["gamma"]);
  const {gamma} = args;
  return Math.sqrt(2)/Math.sqrt(gamma + 1);
}

/**
 * Critical temperature over the vessel temperature. Paper eq. (§6).
 * Fields (SI units): gamma.
 */
export function critical_temperature_ratio(args) {
  need("critical_temperature_ratio", args, ["gamma"]);
  const {gamma} = args;
  return 2/(gamma + 1);
}

/**
 * Rate of change of the vessel density for a given exit state. Paper eq. (5-3).
 * Fields (SI units): S, V_0, rho_e, v.
 */
export function density_rate(args) {
  need("density_rate", args, ["S", "V_0", "rho_e", "v"]);
  const {S, V_0, rho_e, v} = args;
  return -S*rho_e*v/V_0;
}

/**
 * d rho/dt with the choked exit. Paper eq. (5-3), (6-2), (6-3).
 * Fields (SI units): P, S, V_0, gamma, rho.
 */
export function density_rate_choked(args) {
  need("density_rate_choked", args, ["P", "S", "V_0", "gamma", "rho"]);
  const {P, S, V_0, gamma, rho} = args;
  const _c0 = gamma + 1;
  return -Math.sqrt(2)*Math.sqrt(P)*S*Math.sqrt(gamma)*Math.sqrt(rho)*Math.pow(2/_c0, 1/(gamma - 1))/(V_0*Math.sqrt(_c0));
}

/**
 * d rho/dt with the subsonic exit. Paper eq. (5-3′).
 * Fields (SI units): P, P_A, S, V_0, gamma, rho.
 */
export function density_rate_subsonic(args) {
  need("density_rate_subsonic", args, ["P", "P_A", "S", "V_0", "gamma", "rho"]);
  const {P, P_A, S, V_0, gamma, rho} = args;
  const _c0 = P_A/P;
  const _c1 = 1/gamma;
  const _c2 = gamma - 1;
  return -Math.sqrt(2)*Math.sqrt(P)*S*Math.pow(_c0, _c1)*Math.sqrt(gamma)*Math.sqrt(rho)*Math.sqrt((1 - Math.pow(_c0, _c1*_c2))/_c2)/V_0;
}

/**
 * d rho/dt with the subsonic exit, in terms of e_A = P - P_A. Paper eq. (5-3′).
 * Fields (SI units): P_A, S, V_0, gamma, rho, e_A.
 */
export function density_rate_subsonic_excess(args) {
  need("density_rate_subsonic_excess", args, ["P_A", "S", "V_0", "gamma", "rho", "e_A"]);
  const {P_A, S, V_0, gamma, rho, e_A} = args;
  const _c0 = P_A + e_A;
  const _c1 = 1/gamma;
  const _c2 = gamma - 1;
  return -Math.sqrt(2)*S*Math.sqrt(_c0)*Math.sqrt(gamma)*Math.sqrt(rho)*Math.pow(P_A/_c0, _c1)*Math.sqrt(-Math.expm1(-_c1*_c2*Math.log1p(e_A/P_A))/_c2)/V_0;
}

/**
 * Jet density of the choked exit: the critical density. Paper eq. (6-3).
 * Fields (SI units): gamma, rho.
 */
export function exit_density_choked(args) {
  need("exit_density_choked", args, ["gamma", "rho"]);
  const {gamma, rho} = args;
  return rho*Math.pow(2/(gamma + 1), 1/(gamma - 1));
}

/**
 * Jet density with the exit at P_A. Paper eq. (5-2).
 * Fields (SI units): P, P_A, gamma, rho.
 */
export function exit_density_subsonic(args) {
  need("exit_density_subsonic", args, ["P", "P_A", "gamma", "rho"]);
  const {P, P_A, gamma, rho} = args;
  return rho*Math.pow(P_A/P, 1/gamma);
}

/**
 * Exit pressure of the choked jet: the critical pressure P*. Paper eq. (§6).
 * Fields (SI units): P, gamma.
 */
export function exit_pressure_choked(args) {
  need("exit_pressure_choked", args, ["P", "gamma"]);
  const {P, gamma} = args;
  return P*Math.pow(2/(gamma + 1), gamma/(gamma - 1));
}

/**
 * Jet temperature of the choked exit: the critical temperature. Paper eq. (6-4).
 * Fields (SI units): P, R, gamma, m_0, rho.
 */
export function exit_temperature_choked(args) {
  need("exit_temperature_choked", args, ["P", "R", "gamma", "m_0", "rho"]);
  const {P, R, gamma, m_0, rho} = args;
  return 2*P*m_0/(R*rho*(gamma + 1));
}

/**
 * Jet temperature with the exit at P_A. Paper eq. (5-6).
 * Fields (SI units): P, P_A, R, gamma, m_0, rho.
 */
export function exit_temperature_subsonic(args) {
  need("exit_temperature_subsonic", args, ["P", "P_A", "R", "gamma", "m_0", "rho"]);
  const {P, P_A, R, gamma, m_0, rho} = args;
  return P*m_0*Math.pow(P_A/P, (gamma - 1)/gamma)/(R*rho);
}

/**
 * Jet speed of the choked exit: the local sound speed c*. Paper eq. (6-2).
 * Fields (SI units): P, gamma, rho.
 */
export function exit_velocity_choked(args) {
  need("exit_velocity_choked", args, ["P", "gamma", "rho"]);
  const {P, gamma, rho} = args;
  return Math.sqrt(2)*Math.sqrt(P)*Math.sqrt(gamma)/(Math.sqrt(rho)*Math.sqrt(gamma + 1));
}

/**
 * Jet speed with the exit at P_A (subsonic exit). Paper eq. (5-1′).
 * Fields (SI units): P, P_A, gamma, rho.
 */
export function exit_velocity_subsonic(args) {
  need("exit_velocity_subsonic", args, ["P", "P_A", "gamma", "rho"]);
  const {P, P_A, gamma, rho} = args;
  const _c0 = gamma - 1;
  return Math.sqrt(2)*Math.sqrt(P)*Math.sqrt(gamma)*Math.sqrt((1 - Math.pow(P_A/P, _c0/gamma))/_c0)/Math.sqrt(rho);
}

/**
 * Jet speed with the exit at P_A, written with the excess pressure e_A = P - P_A, free
 * of rounding as P approaches P_A. Paper eq. (5-1′).
 * Fields (SI units): P_A, gamma, rho, e_A.
 */
export function exit_velocity_subsonic_excess(args) {
  need("exit_velocity_subsonic_excess", args, ["P_A", "gamma", "rho", "e_A"]);
  const {P_A, gamma, rho, e_A} = args;
  const _c0 = gamma - 1;
  return Math.sqrt(2)*Math.sqrt(gamma)*Math.sqrt(-Math.expm1(-_c0*Math.log1p(e_A/P_A)/gamma)/_c0)*Math.sqrt(P_A + e_A)/Math.sqrt(rho);
}

/**
 * Rate at which the jet carries internal energy out of the vessel [J/s]. Paper eq.
 * (5-5).
 * Fields (SI units): R, S, T_e, gamma, m_0, rho_e, v.
 */
export function internal_energy_power(args) {
  need("internal_energy_power", args, ["R", "S", "T_e", "gamma", "m_0", "rho_e", "v"]);
  const {R, S, T_e, gamma, m_0, rho_e, v} = args;
  return R*S*T_e*rho_e*v/(m_0*(gamma - 1));
}

/**
 * Rate at which the jet carries kinetic energy [J/s]. Paper eq. (5-5).
 * Fields (SI units): S, rho_e, v.
 */
export function kinetic_power(args) {
  need("kinetic_power", args, ["S", "rho_e", "v"]);
  const {S, rho_e, v} = args;
  return (1/2)*S*rho_e*Math.pow(v, 3);
}

/**
 * Rate of change of the vessel pressure for a given exit state; P_w is the pressure
 * charged with the exit work (the paper: P_A). Paper eq. (5-5).
 * Fields (SI units): P_w, R, S, T_e, V_0, gamma, m_0, rho_e, v.
 */
export function pressure_rate(args) {
  need("pressure_rate", args, ["P_w", "R", "S", "T_e", "V_0", "gamma", "m_0", "rho_e", "v"]);
  const {P_w, R, S, T_e, V_0, gamma, m_0, rho_e, v} = args;
  return -1/2*S*v*(2*R*T_e*rho_e + m_0*(2*P_w + rho_e*Math.pow(v, 2))*(gamma - 1))/(V_0*m_0);
}

/**
 * dP/dt with the choked exit and the paper's exit work P_A S v. Paper eq. (5-5),
 * (6-2)-(6-4).
 * Fields (SI units): P, P_A, S, V_0, gamma, rho.
 */
export function pressure_rate_choked(args) {
  need("pressure_rate_choked", args, ["P", "P_A", "S", "V_0", "gamma", "rho"]);
  const {P, P_A, S, V_0, gamma, rho} = args;
  const _c0 = gamma + 1;
  const _c1 = gamma - 1;
  const _c2 = 1/_c1;
  return -Math.sqrt(2)*Math.sqrt(P)*S*Math.pow(_c0, -1/2*_c2*(3*gamma - 1))*Math.sqrt(gamma)*(Math.pow(2, _c2 + 1)*P + _c1*(Math.pow(2, _c2)*P*gamma + P_A*Math.pow(_c0, _c2*gamma)))/(V_0*Math.sqrt(rho));
}

/**
 * dP/dt with the choked exit and the exit work charged at the exit pressure P*. Paper
 * eq. (5-5), (6-2)-(6-4).
 * Fields (SI units): P, S, V_0, gamma, rho.
 */
export function pressure_rate_choked_consistent(args) {
  need("pressure_rate_choked_consistent", args, ["P", "S", "V_0", "gamma", "rho"]);
  const {P, S, V_0, gamma, rho} = args;
  const _c0 = gamma - 1;
  const _c1 = 1/_c0;
  return -Math.sqrt(2)*Math.pow(P, 3/2)*S*Math.sqrt(gamma)*(Math.pow(2, _c1 + 1) + _c0*(Math.pow(2, _c1)*gamma + Math.pow(2, _c1*gamma)))*Math.pow(gamma + 1, -1/2*_c1*(3*gamma - 1))/(V_0*Math.sqrt(rho));
}

/**
 * dP/dt with the subsonic exit (exit at P_A). Paper eq. (5-5′).
 * Fields (SI units): P, P_A, S, V_0, gamma, rho.
 */
export function pressure_rate_subsonic(args) {
  need("pressure_rate_subsonic", args, ["P", "P_A", "S", "V_0", "gamma", "rho"]);
  const {P, P_A, S, V_0, gamma, rho} = args;
  const _c0 = 1/gamma;
  const _c1 = Math.pow(P, _c0);
  return -Math.sqrt(2)*P*Math.pow(P_A, _c0)*S*Math.pow(gamma, 3/2)*Math.sqrt((P - Math.pow(P_A, 1 - _c0)*_c1)/(gamma - 1))/(V_0*_c1*Math.sqrt(rho));
}

/**
 * dP/dt with the subsonic exit, in terms of e_A = P - P_A. Paper eq. (5-5′).
 * Fields (SI units): P_A, S, V_0, gamma, rho, e_A.
 */
export function pressure_rate_subsonic_excess(args) {
  need("pressure_rate_subsonic_excess", args, ["P_A", "S", "V_0", "gamma", "rho", "e_A"]);
  const {P_A, S, V_0, gamma, rho, e_A} = args;
  const _c0 = P_A + e_A;
  const _c1 = 1/gamma;
  const _c2 = gamma - 1;
  return -Math.sqrt(2)*S*Math.pow(_c0, 3/2)*Math.pow(gamma, 3/2)*Math.pow(P_A/_c0, _c1)*Math.sqrt(-Math.expm1(-_c1*_c2*Math.log1p(e_A/P_A))/_c2)/(V_0*Math.sqrt(rho));
}

/**
 * Mass flux per unit area at the point of the stream where the speed is v. Paper eq.
 * (§6).
 * Fields (SI units): P, gamma, rho, v.
 */
export function stream_mass_flux(args) {
  need("stream_mass_flux", args, ["P", "gamma", "rho", "v"]);
  const {P, gamma, rho, v} = args;
  return rho*v*Math.pow(1 - rho*Math.pow(v, 2)*((1/2)*gamma - 1/2)/(P*gamma), 1/(gamma - 1));
}

/**
 * Rate of work done at the exit against the pressure P_w [J/s]. Paper eq. (5-5).
 * Fields (SI units): P_w, S, v.
 */
export function work_power(args) {
  need("work_power", args, ["P_w", "S", "v"]);
  const {P_w, S, v} = args;
  return P_w*S*v;
}
