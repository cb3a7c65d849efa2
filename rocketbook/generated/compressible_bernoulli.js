// Generated from book/03-compressible-bernoulli.ipynb by `make codegen`. Do not edit.
/**
 * Bernoulli for a compressible fluid (paper §4): heat capacities, internal energy,
 * enthalpy, sound speed, ideal-gas state.
 *
 * The JavaScript twin of rocketbook/generated/compressible_bernoulli.py: every function
 * was derived and verified in book/03-compressible-bernoulli.ipynb; change the chapter and run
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
 * The quantity constant along a steady stream tube of an ideal gas. Paper eq. (4-2).
 * Fields (SI units): P, gamma, rho, v.
 */
export function bernoulli_constant(args) {
  need("bernoulli_constant", args, ["P", "gamma", "rho", "v"]);
  const {P, gamma, rho, v} = args;
  return P*gamma/(rho*(gamma - 1)) + (1/2)*Math.pow(v, 2);
}

/**
 * Enthalpy per unit mass, E + P/rho. Paper eq. (4-2).
 * Fields (SI units): P, gamma, rho.
 */
export function enthalpy_per_mass(args) {
  need("enthalpy_per_mass", args, ["P", "gamma", "rho"]);
  const {P, gamma, rho} = args;
  return P*gamma/(rho*(gamma - 1));
}

/**
 * Density from the ideal-gas law m0 P = rho R T. Paper eq. (5-4).
 * Fields (SI units): P, R, T, m_0.
 */
export function gas_density(args) {
  need("gas_density", args, ["P", "R", "T", "m_0"]);
  const {P, R, T, m_0} = args;
  return P*m_0/(R*T);
}

/**
 * Temperature from the ideal-gas law m0 P = rho R T. Paper eq. (5-4).
 * Fields (SI units): P, R, m_0, rho.
 */
export function gas_temperature(args) {
  need("gas_temperature", args, ["P", "R", "m_0", "rho"]);
  const {P, R, m_0, rho} = args;
  return P*m_0/(R*rho);
}

/**
 * Molar heat capacity at constant pressure. Paper eq. (§4, Mayer).
 * Fields (SI units): R, gamma.
 */
export function heat_capacity_p(args) {
  need("heat_capacity_p", args, ["R", "gamma"]);
  const {R, gamma} = args;
  return R*gamma/(gamma - 1);
}

/**
 * Molar heat capacity at constant volume, from C_P - C_V = R and gamma = C_P/C_V. Paper
 * eq. (§4, Mayer).
 * Fields (SI units): R, gamma.
 */
export function heat_capacity_v(args) {
  need("heat_capacity_v", args, ["R", "gamma"]);
  const {R, gamma} = args;
  return R/(gamma - 1);
}

/**
 * Internal energy per unit mass of an ideal gas, P/(rho (gamma - 1)). Paper eq. (§4).
 * Fields (SI units): P, gamma, rho.
 */
export function internal_energy_per_mass(args) {
  need("internal_energy_per_mass", args, ["P", "gamma", "rho"]);
  const {P, gamma, rho} = args;
  return P/(rho*(gamma - 1));
}

/**
 * Speed of sound sqrt(gamma P / rho). Paper eq. (4-2).
 * Fields (SI units): P, gamma, rho.
 */
export function sound_speed(args) {
  need("sound_speed", args, ["P", "gamma", "rho"]);
  const {P, gamma, rho} = args;
  return Math.sqrt(P)*Math.sqrt(gamma)/Math.sqrt(rho);
}
