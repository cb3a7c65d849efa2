// Generated from book/11-distance.ipynb by `make codegen`. Do not edit.
/**
 * Flying for distance (beyond the paper): the drag-free range of a projectile launched
 * from a height.
 *
 * The JavaScript twin of rocketbook/generated/distance.py: every function
 * was derived and verified in book/11-distance.ipynb; change the chapter and run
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
 * Drag-free range of a projectile launched at speed V and angle theta from a height h
 * above the landing level [m].
 * Fields (SI units): V, theta, h, g.
 */
export function ballistic_range(args) {
  need("ballistic_range", args, ["V", "theta", "h", "g"]);
  const {V, theta, h, g} = args;
  const _c0 = Math.sin(theta);
  return V*(V*_c0 + Math.sqrt(Math.pow(V, 2)*Math.pow(_c0, 2) + 2*g*h))*Math.cos(theta)/g;
}

/**
 * Launch angle of the longest drag-free range from a height h [rad].
 * Fields (SI units): V, h, g.
 */
export function best_ballistic_angle(args) {
  need("best_ballistic_angle", args, ["V", "h", "g"]);
  const {V, h, g} = args;
  return Math.atan(V/Math.sqrt(Math.pow(V, 2) + 2*g*h));
}

/**
 * The longest drag-free range from a height h, at the best angle [m].
 * Fields (SI units): V, h, g.
 */
export function max_ballistic_range(args) {
  need("max_ballistic_range", args, ["V", "h", "g"]);
  const {V, h, g} = args;
  return V*Math.sqrt(Math.pow(V, 2) + 2*g*h)/g;
}
