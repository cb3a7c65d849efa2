// Generated from book/13-thrust-stand.ipynb by `make codegen`. Do not edit.
/**
 * The first-order high-pass response of a thrust stand.
 *
 * The JavaScript twin of rocketbook/generated/stand_response.py: every function
 * was derived and verified in book/13-thrust-stand.ipynb; change the chapter and run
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
 * Factor by which the reading relaxes over one sample step. Paper eq. (stand).
 * Fields (SI units): Delta_t, tau.
 */
export function high_pass_decay(args) {
  need("high_pass_decay", args, ["Delta_t", "tau"]);
  const {Delta_t, tau} = args;
  return Math.exp(-Delta_t/tau);
}

/**
 * Reading gained per newton of force change over one step, the force linear within the
 * step. Paper eq. (stand).
 * Fields (SI units): Delta_t, tau.
 */
export function high_pass_gain(args) {
  need("high_pass_gain", args, ["Delta_t", "tau"]);
  const {Delta_t, tau} = args;
  return -tau*Math.expm1(-Delta_t/tau)/Delta_t;
}
