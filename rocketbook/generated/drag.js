// Generated from book/09-drag-coast.ipynb by `make codegen`. Do not edit.
/**
 * Drag and the coast with quadratic drag (beyond the paper).
 *
 * The JavaScript twin of rocketbook/generated/drag.py: every function
 * was derived and verified in book/09-drag-coast.ipynb; change the chapter and run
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
 * Drag of frontal area A at speed V in air of density rho_a [N]. Paper eq. (drag).
 * Fields (SI units): A, C_D, V, rho_a.
 */
export function drag_force(args) {
  need("drag_force", args, ["A", "C_D", "V", "rho_a"]);
  const {A, C_D, V, rho_a} = args;
  return (1/2)*A*C_D*Math.pow(V, 2)*rho_a;
}

/**
 * Time a fall from rest takes to reach the downward speed w_b < v_t, with drag [s].
 * Fields (SI units): g, v_t, w_b.
 */
export function fall_start_time(args) {
  need("fall_start_time", args, ["g", "v_t", "w_b"]);
  const {g, v_t, w_b} = args;
  return v_t*Math.atanh(w_b/v_t)/g;
}

/**
 * Time to fall a height H from rest, with drag [s].
 * Fields (SI units): H, g, v_t.
 */
export function fall_time(args) {
  need("fall_time", args, ["H", "g", "v_t"]);
  const {H, g, v_t} = args;
  const _c0 = H*g/Math.pow(v_t, 2);
  return v_t*Math.log1p(Math.expm1(_c0) + Math.sqrt(Math.expm1(2*_c0)))/g;
}

/**
 * Distance fallen a time t after a fall from rest began, with drag [m].
 * Fields (SI units): g, t, v_t.
 */
export function fallen_distance(args) {
  need("fallen_distance", args, ["g", "t", "v_t"]);
  const {g, t, v_t} = args;
  return Math.pow(v_t, 2)*Math.log1p(2*Math.pow(Math.sinh((1/2)*g*t/v_t), 2))/g;
}

/**
 * Downward speed a time t after a fall from rest began, with drag [m/s].
 * Fields (SI units): g, t, v_t.
 */
export function falling_speed(args) {
  need("falling_speed", args, ["g", "t", "v_t"]);
  const {g, t, v_t} = args;
  return v_t*Math.tanh(g*t/v_t);
}

/**
 * Horizontal speed at heading theta of a coast with drag that had horizontal speed u_0
 * at heading theta_0 (the hodograph) [m/s].
 * Fields (SI units): g, theta, theta_0, u_0, v_t.
 */
export function horizontal_speed(args) {
  need("horizontal_speed", args, ["g", "theta", "theta_0", "u_0", "v_t"]);
  const {g, theta, theta_0, u_0, v_t} = args;
  const _c0 = Math.tan(theta);
  const _c1 = (1/Math.cos(theta));
  const _c2 = Math.tan(theta_0);
  const _c3 = (1/Math.cos(theta_0));
  return Math.pow((-_c0*_c1 + _c2*_c3 - Math.log(_c0 + _c1) + Math.log(_c2 + _c3))/Math.pow(v_t, 2) + Math.pow(u_0, -2), -1/2);
}

/**
 * Speed after falling a height H from rest, with drag [m/s].
 * Fields (SI units): H, g, v_t.
 */
export function impact_speed(args) {
  need("impact_speed", args, ["H", "g", "v_t"]);
  const {H, g, v_t} = args;
  return v_t*Math.sqrt(-Math.expm1(-2*H*g/Math.pow(v_t, 2)));
}

/**
 * Height gained from an upward speed V_b to the apex, with drag [m].
 * Fields (SI units): V_b, g, v_t.
 */
export function rise_height(args) {
  need("rise_height", args, ["V_b", "g", "v_t"]);
  const {V_b, g, v_t} = args;
  const _c0 = Math.pow(v_t, 2);
  return (1/2)*_c0*Math.log1p(Math.pow(V_b, 2)/_c0)/g;
}

/**
 * Height gained a time t after the coast began at V_b, with drag [m].
 * Fields (SI units): V_b, g, t, v_t.
 */
export function rising_height(args) {
  need("rising_height", args, ["V_b", "g", "t", "v_t"]);
  const {V_b, g, t, v_t} = args;
  const _c0 = Math.pow(v_t, 2);
  const _c1 = 1/v_t;
  return _c0*Math.log(Math.sqrt(Math.pow(V_b, 2)/_c0 + 1)*Math.cos(_c1*g*t - Math.atan(V_b*_c1)))/g;
}

/**
 * Upward speed a time t after the coast began at V_b, with drag [m/s].
 * Fields (SI units): V_b, g, t, v_t.
 */
export function rising_velocity(args) {
  need("rising_velocity", args, ["V_b", "g", "t", "v_t"]);
  const {V_b, g, t, v_t} = args;
  const _c0 = 1/v_t;
  return -v_t*Math.tan(_c0*g*t - Math.atan(V_b*_c0));
}

/**
 * Speed at which the drag equals the weight [m/s].
 * Fields (SI units): A, C_D, M, g, rho_a.
 */
export function terminal_speed(args) {
  need("terminal_speed", args, ["A", "C_D", "M", "g", "rho_a"]);
  const {A, C_D, M, g, rho_a} = args;
  return Math.sqrt(2)*Math.sqrt(M)*Math.sqrt(g)/(Math.sqrt(A)*Math.sqrt(C_D)*Math.sqrt(rho_a));
}

/**
 * Time from an upward speed V_b to the apex, vertical coast with drag [s].
 * Fields (SI units): V_b, g, v_t.
 */
export function time_to_apex(args) {
  need("time_to_apex", args, ["V_b", "g", "v_t"]);
  const {V_b, g, v_t} = args;
  return v_t*Math.atan(V_b/v_t)/g;
}
