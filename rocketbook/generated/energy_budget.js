// Generated from book/12-loss-budget.ipynb by `make codegen`. Do not edit.
/**
 * The energy budget of a rocket that loses mass (beyond the paper).
 *
 * The JavaScript twin of rocketbook/generated/energy_budget.py: every function
 * was derived and verified in book/12-loss-budget.ipynb; change the chapter and run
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
 * Power carried away by mass leaving at the rate -Mdot with the rocket's speed V and
 * height h [W].
 * Fields (SI units): Mdot, V, g, h.
 */
export function ejecta_power(args) {
  need("ejecta_power", args, ["Mdot", "V", "g", "h"]);
  const {Mdot, V, g, h} = args;
  return -1/2*Mdot*(Math.pow(V, 2) + 2*g*h);
}

/**
 * Kinetic and potential energy of a rocket of mass M at speed V and height h [J].
 * Fields (SI units): M, V, g, h.
 */
export function mechanical_energy(args) {
  need("mechanical_energy", args, ["M", "V", "g", "h"]);
  const {M, V, g, h} = args;
  return (1/2)*M*Math.pow(V, 2) + M*g*h;
}
