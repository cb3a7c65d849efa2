// Generated from book/01-water-jet.ipynb by `make codegen`. Do not edit.
/**
 * The water jet (paper §2): jet speed, surface motion, air state, energy rates.
 *
 * The JavaScript twin of rocketbook/generated/water_jet.py: every function
 * was derived and verified in book/01-water-jet.ipynb; change the chapter and run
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
 * Internal energy n C_V T = P V/(γ-1) of the air column [J].
 * Fields (SI units): P, S_1, gamma, x.
 */
export function air_internal_energy(args) {
  need("air_internal_energy", args, ["P", "S_1", "gamma", "x"]);
  const {P, S_1, gamma, x} = args;
  return P*S_1*x/(gamma - 1);
}

/**
 * Pressure of the air column of length x after adiabatic expansion from x0. Paper eq.
 * (2-3).
 * Fields (SI units): P_0, x_0, x, gamma.
 */
export function air_pressure(args) {
  need("air_pressure", args, ["P_0", "x_0", "x", "gamma"]);
  const {P_0, x_0, x, gamma} = args;
  return P_0*Math.pow(x_0/x, gamma);
}

/**
 * Temperature of the air column of length x (first law, adiabatic). Paper eq. (§2, T
 * V^(γ-1) = const).
 * Fields (SI units): T_0, x_0, x, gamma.
 */
export function air_temperature(args) {
  need("air_temperature", args, ["T_0", "x_0", "x", "gamma"]);
  const {T_0, x_0, x, gamma} = args;
  return T_0*Math.pow(x_0/x, gamma - 1);
}

/**
 * Rate W of work done by the jet pushing the atmosphere away [J/s]. Paper eq. (§2 energy
 * balance).
 * Fields (SI units): P_A, S, v.
 */
export function atmosphere_work_power(args) {
  need("atmosphere_work_power", args, ["P_A", "S", "v"]);
  const {P_A, S, v} = args;
  return P_A*S*v;
}

/**
 * Jet speed relative to the bottle for air pressure P (quasi-steady Bernoulli). Paper
 * eq. (2-1).
 * Fields (SI units): P, P_A, rho.
 */
export function exhaust_velocity(args) {
  need("exhaust_velocity", args, ["P", "P_A", "rho"]);
  const {P, P_A, rho} = args;
  return Math.sqrt(2*P - 2*P_A)/Math.sqrt(rho);
}

/**
 * Air-column length at which the air is back at P_A and the jet stops.
 * Fields (SI units): P_0, P_A, gamma, x_0.
 */
export function jet_stop_position(args) {
  need("jet_stop_position", args, ["P_0", "P_A", "gamma", "x_0"]);
  const {P_0, P_A, gamma, x_0} = args;
  return Math.pow(P_0*Math.pow(x_0, gamma)/P_A, 1/gamma);
}

/**
 * Rate K at which the jet carries away kinetic energy [J/s]. Paper eq. (§2 energy
 * balance).
 * Fields (SI units): S, rho, v.
 */
export function kinetic_power(args) {
  need("kinetic_power", args, ["S", "rho", "v"]);
  const {S, rho, v} = args;
  return (1/2)*S*rho*Math.pow(v, 3);
}

/**
 * Speed of the water surface, dx/dt, at air-column length x. Paper eq. (2-2′).
 * Fields (SI units): P_0, P_A, S, S_1, gamma, rho, x, x_0.
 */
export function surface_speed(args) {
  need("surface_speed", args, ["P_0", "P_A", "S", "S_1", "gamma", "rho", "x", "x_0"]);
  const {P_0, P_A, S, S_1, gamma, rho, x, x_0} = args;
  return S*Math.sqrt(2*P_0*Math.pow(x_0/x, gamma) - 2*P_A)/(S_1*Math.sqrt(rho));
}

/**
 * dx/dt written with d_e = x_e - x, free of rounding as x approaches x_e. Paper eq.
 * (2-2′).
 * Fields (SI units): P_A, S, S_1, gamma, rho, x, d_e.
 */
export function surface_speed_near_stop(args) {
  need("surface_speed_near_stop", args, ["P_A", "S", "S_1", "gamma", "rho", "x", "d_e"]);
  const {P_A, S, S_1, gamma, rho, x, d_e} = args;
  return Math.sqrt(2)*Math.sqrt(P_A)*S*Math.sqrt(Math.expm1(gamma*Math.log1p(d_e/x)))/(S_1*Math.sqrt(rho));
}

/**
 * Closed-form time for the surface to reach L when P_A = 0.
 * Fields (SI units): L, P_0, S, S_1, gamma, rho, x_0.
 */
export function vacuum_burn_time(args) {
  need("vacuum_burn_time", args, ["L", "P_0", "S", "S_1", "gamma", "rho", "x_0"]);
  const {L, P_0, S, S_1, gamma, rho, x_0} = args;
  const _c0 = (1/2)*gamma;
  const _c1 = _c0 + 1;
  return Math.sqrt(2)*S_1*Math.sqrt(rho)*Math.pow(x_0, -_c0)*(Math.pow(L, _c1) - Math.pow(x_0, _c1))/(Math.sqrt(P_0)*S*(gamma + 2));
}

/**
 * Closed-form x(t) for a jet into vacuum (P_A = 0).
 * Fields (SI units): P_0, S, S_1, gamma, rho, t, x_0.
 */
export function vacuum_surface_position(args) {
  need("vacuum_surface_position", args, ["P_0", "S", "S_1", "gamma", "rho", "t", "x_0"]);
  const {P_0, S, S_1, gamma, rho, t, x_0} = args;
  const _c0 = (1/2)*gamma;
  const _c1 = _c0 + 1;
  return Math.pow(Math.sqrt(2)*Math.sqrt(P_0)*S*_c1*t*Math.pow(x_0, _c0)/(S_1*Math.sqrt(rho)) + Math.pow(x_0, _c1), 1/_c1);
}
