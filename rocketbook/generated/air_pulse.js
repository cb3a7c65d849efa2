// Generated from book/08-air-pulse.ipynb by `make codegen`. Do not edit.
/**
 * The air pulse (beyond the paper): the gas rocket of §5-6 started from the end of the
 * water phase.
 *
 * The JavaScript twin of rocketbook/generated/air_pulse.py: every function
 * was derived and verified in book/08-air-pulse.ipynb; change the chapter and run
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
 * Air density when the water is gone [kg/m³].
 * Fields (SI units): L, P_0, R, T_0, m_0, x_0.
 */
export function pulse_start_density(args) {
  need("pulse_start_density", args, ["L", "P_0", "R", "T_0", "m_0", "x_0"]);
  const {L, P_0, R, T_0, m_0, x_0} = args;
  return P_0*m_0*x_0/(L*R*T_0);
}

/**
 * Air pressure when the water is gone (x = L) [Pa]. Paper eq. (2-3).
 * Fields (SI units): L, P_0, gamma, x_0.
 */
export function pulse_start_pressure(args) {
  need("pulse_start_pressure", args, ["L", "P_0", "gamma", "x_0"]);
  const {L, P_0, gamma, x_0} = args;
  return P_0*Math.pow(x_0/L, gamma);
}

/**
 * Air temperature when the water is gone [K].
 * Fields (SI units): L, T_0, gamma, x_0.
 */
export function pulse_start_temperature(args) {
  need("pulse_start_temperature", args, ["L", "T_0", "gamma", "x_0"]);
  const {L, T_0, gamma, x_0} = args;
  return T_0*Math.pow(x_0/L, gamma - 1);
}

/**
 * Thrust of the choked air jet, momentum and pressure thrust, at bottle pressure P [N].
 * Fields (SI units): P, P_A, S, gamma.
 */
export function thrust_choked(args) {
  need("thrust_choked", args, ["P", "P_A", "S", "gamma"]);
  const {P, P_A, S, gamma} = args;
  const _c0 = gamma + 1;
  return S*(P*_c0*Math.pow(2/_c0, gamma/(gamma - 1)) - P_A);
}

/**
 * Thrust of the subsonic air jet at bottle pressure P [N].
 * Fields (SI units): P, P_A, S, gamma.
 */
export function thrust_subsonic(args) {
  need("thrust_subsonic", args, ["P", "P_A", "S", "gamma"]);
  const {P, P_A, S, gamma} = args;
  const _c0 = gamma - 1;
  const _c1 = P_A/P;
  const _c2 = 1/gamma;
  return 2*P*S*Math.pow(_c1, _c2)*gamma*(1 - Math.pow(_c1, _c0*_c2))/_c0;
}
