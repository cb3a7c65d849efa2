// Generated from book/05-gas-flight.ipynb by `make codegen`. Do not edit.
/**
 * The gas rocket's motion (paper §6): mass, thrust, acceleration, and the blowdown
 * P(rho) in closed form.
 *
 * The JavaScript twin of rocketbook/generated/gas_flight.py: every function
 * was derived and verified in book/05-gas-flight.ipynb; change the chapter and run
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
 * Upward acceleration of the rocket for thrust F. Paper eq. (6-1′).
 * Fields (SI units): F, M_0, V_0, g, rho.
 */
export function acceleration(args) {
  need("acceleration", args, ["F", "M_0", "V_0", "g", "rho"]);
  const {F, M_0, V_0, g, rho} = args;
  return F/(M_0 + V_0*rho) - g;
}

/**
 * Vessel pressure at density rho while the exit is choked (paper's energy balance).
 * Paper eq. (5-3′), (5-5′), (6-2)-(6-4).
 * Fields (SI units): P_0, P_A, gamma, rho, rho_0.
 */
export function blowdown_pressure_choked(args) {
  need("blowdown_pressure_choked", args, ["P_0", "P_A", "gamma", "rho", "rho_0"]);
  const {P_0, P_A, gamma, rho, rho_0} = args;
  const _c0 = gamma - 1;
  const _c1 = gamma + 1;
  const _c2 = Math.pow(gamma, 2) - gamma + 2;
  const _c3 = 1/_c1;
  const _c4 = P_A*_c0*_c1*Math.pow(2*_c3, -1/_c0)/_c2;
  return -_c4 + Math.pow(rho/rho_0, _c2*_c3)*(P_0 + _c4);
}

/**
 * Vessel pressure at density rho while choked, exit work at P* (isentropic). Paper eq.
 * (5-3′), (5-5′), (6-2)-(6-4).
 * Fields (SI units): P_0, gamma, rho, rho_0.
 */
export function blowdown_pressure_choked_consistent(args) {
  need("blowdown_pressure_choked_consistent", args, ["P_0", "gamma", "rho", "rho_0"]);
  const {P_0, gamma, rho, rho_0} = args;
  return P_0*Math.pow(rho/rho_0, gamma);
}

/**
 * Vessel pressure at density rho once the exit is subsonic, from (P_c, rho_c). Paper eq.
 * (5-3′), (5-5′).
 * Fields (SI units): P_c, gamma, rho, rho_c.
 */
export function blowdown_pressure_subsonic(args) {
  need("blowdown_pressure_subsonic", args, ["P_c", "gamma", "rho", "rho_c"]);
  const {P_c, gamma, rho, rho_c} = args;
  return P_c*Math.pow(rho/rho_c, gamma);
}

/**
 * Vessel density where the pressure is back at P_A and the thrust ends.
 * Fields (SI units): P_A, P_c, gamma, rho_c.
 */
export function burnout_density(args) {
  need("burnout_density", args, ["P_A", "P_c", "gamma", "rho_c"]);
  const {P_A, P_c, gamma, rho_c} = args;
  return rho_c*Math.pow(P_A/P_c, 1/gamma);
}

/**
 * Vessel density where the choked exit ends (paper's energy balance).
 * Fields (SI units): P_0, P_A, gamma, rho_0.
 */
export function choke_end_density(args) {
  need("choke_end_density", args, ["P_0", "P_A", "gamma", "rho_0"]);
  const {P_0, P_A, gamma, rho_0} = args;
  const _c0 = gamma + 1;
  const _c1 = 2/_c0;
  const _c2 = gamma - 1;
  const _c3 = 1/_c2;
  const _c4 = _c0/(Math.pow(gamma, 2) - gamma + 2);
  const _c5 = P_A*Math.pow(_c1, -_c3)*_c2*_c4;
  return rho_0*Math.pow((P_A*Math.pow(_c1, -_c3*gamma) + _c5)/(P_0 + _c5), _c4);
}

/**
 * Vessel density where the choked exit ends (exit work at P*).
 * Fields (SI units): P_0, P_A, gamma, rho_0.
 */
export function choke_end_density_consistent(args) {
  need("choke_end_density_consistent", args, ["P_0", "P_A", "gamma", "rho_0"]);
  const {P_0, P_A, gamma, rho_0} = args;
  return rho_0*Math.pow(P_A*Math.pow(2/(gamma + 1), -gamma/(gamma - 1))/P_0, 1/gamma);
}

/**
 * Subsonic jet speed written with d_b = rho - rho_b (on the isentrope that ends at
 * rho_b), free of rounding as the thrust dies. Paper eq. (5-1′).
 * Fields (SI units): P, gamma, rho, rho_b, d_b.
 */
export function exit_velocity_near_burnout(args) {
  need("exit_velocity_near_burnout", args, ["P", "gamma", "rho", "rho_b", "d_b"]);
  const {P, gamma, rho, rho_b, d_b} = args;
  const _c0 = gamma - 1;
  return Math.sqrt(2)*Math.sqrt(P)*Math.sqrt(gamma)*Math.sqrt(-Math.expm1(-_c0*Math.log1p(d_b/rho_b))/_c0)/Math.sqrt(rho);
}

/**
 * Initial density of the vessel gas. Paper eq. (5-4).
 * Fields (SI units): P_0, R, T_0, m_0.
 */
export function initial_density(args) {
  need("initial_density", args, ["P_0", "R", "T_0", "m_0"]);
  const {P_0, R, T_0, m_0} = args;
  return P_0*m_0/(R*T_0);
}

/**
 * Momentum flux of the jet (the paper's thrust). Paper eq. (6-1).
 * Fields (SI units): S, rho_e, v.
 */
export function momentum_thrust(args) {
  need("momentum_thrust", args, ["S", "rho_e", "v"]);
  const {S, rho_e, v} = args;
  return S*rho_e*Math.pow(v, 2);
}

/**
 * Pressure thrust of an exit at pressure P_e (zero for a subsonic exit).
 * Fields (SI units): P_A, P_e, S.
 */
export function pressure_thrust(args) {
  need("pressure_thrust", args, ["P_A", "P_e", "S"]);
  const {P_A, P_e, S} = args;
  return S*(-P_A + P_e);
}

/**
 * Mass of the bottle plus the gas in it. Paper eq. (6-1).
 * Fields (SI units): M_0, V_0, rho.
 */
export function rocket_mass(args) {
  need("rocket_mass", args, ["M_0", "V_0", "rho"]);
  const {M_0, V_0, rho} = args;
  return M_0 + V_0*rho;
}

/**
 * Vessel density at time t for a jet into vacuum (paper's balance).
 * Fields (SI units): P_0, S, V_0, gamma, rho_0, t.
 */
export function vacuum_density(args) {
  need("vacuum_density", args, ["P_0", "S", "V_0", "gamma", "rho_0", "t"]);
  const {P_0, S, V_0, gamma, rho_0, t} = args;
  const _c0 = 1/(gamma + 1);
  const _c1 = (1/2)*_c0*(Math.pow(gamma, 2) - gamma + 2);
  const _c2 = 1/2 - _c1;
  const _c3 = -_c2;
  return Math.pow(Math.sqrt(P_0)*S*_c3*Math.sqrt(gamma)*Math.pow(rho_0, -_c1)*t*Math.pow(2*_c0, 1/2 + 1/(gamma - 1))/V_0 + Math.pow(rho_0, _c2), -1/_c3);
}

/**
 * Vessel density at time t for a jet into vacuum (exit work at P*).
 * Fields (SI units): P_0, S, V_0, gamma, rho_0, t.
 */
export function vacuum_density_consistent(args) {
  need("vacuum_density_consistent", args, ["P_0", "S", "V_0", "gamma", "rho_0", "t"]);
  const {P_0, S, V_0, gamma, rho_0, t} = args;
  const _c0 = (1/2)*gamma;
  const _c1 = _c0 - 1/2;
  return Math.pow(Math.sqrt(P_0)*S*_c1*Math.sqrt(gamma)*Math.pow(rho_0, -_c0)*t*Math.pow(2/(gamma + 1), 1/2 + 1/(gamma - 1))/V_0 + Math.pow(rho_0, -_c1), -1/_c1);
}

/**
 * Total momentum impulse of a blowdown into vacuum (paper's balance).
 * Fields (SI units): P_0, V_0, gamma, rho_0.
 */
export function vacuum_impulse(args) {
  need("vacuum_impulse", args, ["P_0", "V_0", "gamma", "rho_0"]);
  const {P_0, V_0, gamma, rho_0} = args;
  const _c0 = gamma + 1;
  return Math.sqrt(2)*Math.sqrt(P_0)*V_0*Math.sqrt(gamma)*Math.sqrt(rho_0)/(Math.sqrt(_c0)*(1/2 + (1/2)*(Math.pow(gamma, 2) - gamma + 2)/_c0));
}

/**
 * Total momentum impulse of a blowdown into vacuum (exit work at P*).
 * Fields (SI units): P_0, V_0, gamma, rho_0.
 */
export function vacuum_impulse_consistent(args) {
  need("vacuum_impulse_consistent", args, ["P_0", "V_0", "gamma", "rho_0"]);
  const {P_0, V_0, gamma, rho_0} = args;
  return Math.sqrt(2)*Math.sqrt(P_0)*V_0*Math.sqrt(gamma)*Math.sqrt(rho_0)/(((1/2)*gamma + 1/2)*Math.sqrt(gamma + 1));
}
