// Generated from book/10-real-nozzle-launch.ipynb by `make codegen`. Do not edit.
/**
 * The real nozzle and the launch (beyond the paper): velocity coefficient, inertial
 * head, air mass, launch tube.
 *
 * The JavaScript twin of rocketbook/generated/real_jet.py: every function
 * was derived and verified in book/10-real-nozzle-launch.ipynb; change the chapter and run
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
 * Mass of the air of volume V_0 at pressure P and temperature T [kg].
 * Fields (SI units): P, R, T, V_0, m_0.
 */
export function air_mass(args) {
  need("air_mass", args, ["P", "R", "T", "V_0", "m_0"]);
  const {P, R, T, V_0, m_0} = args;
  return P*V_0*m_0/(R*T);
}

/**
 * Jet speed with the neck's losses, C_v times (2-1) [m/s].
 * Fields (SI units): C_v, P, P_A, rho.
 */
export function exhaust_velocity_real(args) {
  need("exhaust_velocity_real", args, ["C_v", "P", "P_A", "rho"]);
  const {C_v, P, P_A, rho} = args;
  return C_v*Math.sqrt(2*P - 2*P_A)/Math.sqrt(rho);
}

/**
 * Squared jet speed with the inertial head of the column L - x under a given specific
 * force f (f = g on the pad) [m²/s²].
 * Fields (SI units): C_v, L, P, P_A, f, rho, x.
 */
export function jet_speed_squared_at_rest(args) {
  need("jet_speed_squared_at_rest", args, ["C_v", "L", "P", "P_A", "f", "rho", "x"]);
  const {C_v, L, P, P_A, f, rho, x} = args;
  return 2*Math.pow(C_v, 2)*(P - P_A + f*rho*(L - x))/rho;
}

/**
 * Squared jet speed with the inertial head in flight, where the specific force is (rho S
 * u² - D)/M [m²/s²].
 * Fields (SI units): C_v, D, L, M, P, P_A, S, rho, x.
 */
export function jet_speed_squared_in_flight(args) {
  need("jet_speed_squared_in_flight", args, ["C_v", "D", "L", "M", "P", "P_A", "S", "rho", "x"]);
  const {C_v, D, L, M, P, P_A, S, rho, x} = args;
  const _c0 = 2*Math.pow(C_v, 2);
  const _c1 = S*_c0*rho;
  return _c0*(-D*L*rho + D*rho*x + M*P - M*P_A)/(rho*(-L*_c1 + M + _c1*x));
}

/**
 * Bottle, the water still in it and the air on board [kg]. Paper eq. (3-2).
 * Fields (SI units): L, M_0, S_1, m_a, rho, x.
 */
export function rocket_mass_with_air(args) {
  need("rocket_mass_with_air", args, ["L", "M_0", "S_1", "m_a", "rho", "x"]);
  const {L, M_0, S_1, m_a, rho, x} = args;
  return M_0 + S_1*rho*(L - x) + m_a;
}

/**
 * Air pressure when the bottle leaves the launch tube [Pa].
 * Fields (SI units): A_t, L_t, P_0, S_1, gamma, x_0.
 */
export function tube_exit_pressure(args) {
  need("tube_exit_pressure", args, ["A_t", "L_t", "P_0", "S_1", "gamma", "x_0"]);
  const {A_t, L_t, P_0, S_1, gamma, x_0} = args;
  return P_0*Math.pow(-A_t*L_t/(S_1*x_0) + 1, gamma);
}

/**
 * Air temperature when the bottle leaves the launch tube [K].
 * Fields (SI units): A_t, L_t, S_1, T_0, gamma, x_0.
 */
export function tube_exit_temperature(args) {
  need("tube_exit_temperature", args, ["A_t", "L_t", "S_1", "T_0", "gamma", "x_0"]);
  const {A_t, L_t, S_1, T_0, gamma, x_0} = args;
  return T_0*Math.pow((-A_t*L_t + S_1*x_0)/(S_1*x_0), gamma - 1);
}

/**
 * Push of the air on the launch tube's cross-section [N].
 * Fields (SI units): A_t, P, P_A.
 */
export function tube_force(args) {
  need("tube_force", args, ["A_t", "P", "P_A"]);
  const {A_t, P, P_A} = args;
  return A_t*(P - P_A);
}

/**
 * Air pressure after the bottle slid a distance s up the launch tube [Pa].
 * Fields (SI units): A_t, L_t, P_0, S_1, gamma, s, x_0.
 */
export function tube_pressure(args) {
  need("tube_pressure", args, ["A_t", "L_t", "P_0", "S_1", "gamma", "s", "x_0"]);
  const {A_t, L_t, P_0, S_1, gamma, s, x_0} = args;
  const _c0 = A_t*L_t;
  return P_0*Math.pow((S_1*x_0 - _c0)/(A_t*s + S_1*x_0 - _c0), gamma);
}

/**
 * Work of the air on the launch tube over its length, net of the outside air [J].
 * Fields (SI units): A_t, L_t, P_0, P_A, S_1, gamma, x_0.
 */
export function tube_work(args) {
  need("tube_work", args, ["A_t", "L_t", "P_0", "P_A", "S_1", "gamma", "x_0"]);
  const {A_t, L_t, P_0, P_A, S_1, gamma, x_0} = args;
  const _c0 = A_t*L_t;
  const _c1 = gamma - 1;
  return -P_0*(S_1*x_0 - _c0)*Math.expm1(_c1*Math.log1p(-_c0/(S_1*x_0)))/_c1 - P_A*_c0;
}
