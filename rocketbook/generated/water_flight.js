// Generated from book/02-water-flight.ipynb by `make codegen`. Do not edit.
/**
 * The water rocket's motion (paper §3): mass, thrust, acceleration.
 *
 * The JavaScript twin of rocketbook/generated/water_flight.py: every function
 * was derived and verified in book/02-water-flight.ipynb; change the chapter and run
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
 * Upward acceleration of the rocket while the jet runs. Paper eq. (3-1′).
 * Fields (SI units): L, M_0, P, P_A, S, S_1, g, rho, x.
 */
export function acceleration(args) {
  need("acceleration", args, ["L", "M_0", "P", "P_A", "S", "S_1", "g", "rho", "x"]);
  const {L, M_0, P, P_A, S, S_1, g, rho, x} = args;
  return 2*S*(P - P_A)/(M_0 + S_1*rho*(L - x)) - g;
}

/**
 * The same acceleration from the surface speed dx/dt instead of P. Paper eq. (3-1′) with
 * (2-2).
 * Fields (SI units): L, M_0, S, S_1, g, rho, x, xdot.
 */
export function acceleration_of_surface_speed(args) {
  need("acceleration_of_surface_speed", args, ["L", "M_0", "S", "S_1", "g", "rho", "x", "xdot"]);
  const {L, M_0, S, S_1, g, rho, x, xdot} = args;
  return -g + Math.pow(S_1, 2)*rho*Math.pow(xdot, 2)/(S*(M_0 + S_1*rho*(L - x)));
}

/**
 * Mass of bottle plus the water still in it, at air-column length x. Paper eq. (3-2).
 * Fields (SI units): L, M_0, S_1, rho, x.
 */
export function rocket_mass(args) {
  need("rocket_mass", args, ["L", "M_0", "S_1", "rho", "x"]);
  const {L, M_0, S_1, rho, x} = args;
  return M_0 + S_1*rho*(L - x);
}

/**
 * Thrust: momentum flux rho S v^2 of the jet, with v from (2-1). Paper eq. (3-1).
 * Fields (SI units): P, P_A, S.
 */
export function thrust(args) {
  need("thrust", args, ["P", "P_A", "S"]);
  const {P, P_A, S} = args;
  return 2*S*(P - P_A);
}
