/*
 * GENERATED FILE - DO NOT EDIT BY HAND.
 * Written by `make generate` (python -m derive.generate) from the CasADi expressions in derive/,
 * with CasADi 3.8.2. Edit derive/ and rerun `make generate`; `make check-generated` verifies.
 */

#ifndef GLIDER_GENERATED_H
#define GLIDER_GENERATED_H

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Every function below uses CasADi's calling convention: arg[i] points to input i,
 * res[i] to output i, iw and w are work arrays of the sizes given in the comment
 * (also from <name>_work), mem is 0. Units are SI. */

/*
 * glider_dynamics: Right-hand side of the 6-DOF dynamics of the gliding robotic fish (docs/model.md).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0, rp1, delta] (kg, m, rad)
 *   2. p[34] (vector 'params'): paper vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. xdot[12] (vector 'state'): dX/dt (state units per s)
 * Cost: 291 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 34. Returns 0 on success.
 */
int glider_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_dynamics_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_jacobians: Jacobians of the dynamics of the gliding robotic fish by automatic differentiation.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0, rp1, delta] (kg, m, rad)
 *   2. p[34] (vector 'params'): paper vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. A[12x12]: df/dX
 *   1. B[12x3]: df/du
 * Cost: 972 CasADi instructions. Work: sz_arg 3, sz_res 2, sz_iw 0, sz_w 91. Returns 0 on success.
 */
int glider_jacobians(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_jacobians_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_input_affine: Input-affine decomposition of the accelerations of the gliding robotic fish, Eq. 3, and its check.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0, rp1, delta] (kg, m, rad)
 *   2. p[34] (vector 'params'): paper vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. f0[6]: accelerations at u = 0 (m/s^2, rad/s^2)
 *   1. G[6x4]: coefficients of the inputs (and delta^2), Eq. 3
 *   2. vanishing[6x9]: derivatives Eq. 3's form says vanish
 * Cost: 320 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 39. Returns 0 on success.
 */
int glider_input_affine(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_input_affine_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_steady_residual: Residual of a steady spiral (or glide) of the gliding robotic fish for Newton's method.
 * Inputs (arg[i], dense, column-major):
 *   0. z[6] (vector 'steady'): [v1 v2 v3 (m/s), phi theta (rad), Omega (rad/s)]
 *   1. u[3] (vector 'input'): input [m0, rp1, delta] (kg, m, rad)
 *   2. p[34] (vector 'params'): paper vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. r[6]: accelerations of the steady spiral (m/s^2, rad/s^2)
 *   1. J[6x6]: dr/dz
 *   2. x[12] (vector 'state'): the corresponding state
 * Cost: 900 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 91. Returns 0 on success.
 */
int glider_steady_residual(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_steady_residual_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_rk4: One RK4 step of the gliding robotic fish with the input held.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0, rp1, delta] (kg, m, rad)
 *   2. p[34] (vector 'params'): paper vehicle parameters and limits, in manifest order
 *   3. h[1]: step (s)
 * Outputs (res[i]):
 *   0. x_next[12] (vector 'state'): state after one RK4 step
 * Cost: 1114 CasADi instructions. Work: sz_arg 4, sz_res 1, sz_iw 0, sz_w 130. Returns 0 on success.
 */
int glider_rk4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_rk4_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_pose: Pose and its two time derivatives along the dynamics of the gliding robotic fish (the virtual copy's reference).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0, rp1, delta] (kg, m, rad)
 *   2. p[34] (vector 'params'): paper vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. pose[4] (vector 'pose'): [x y z (m), theta (rad)]
 *   1. pose_dot[4] (vector 'pose'): d pose/dt (m/s, rad/s)
 *   2. pose_ddot[4] (vector 'pose'): d2 pose/dt2 (m/s^2, rad/s^2)
 * Cost: 368 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 54. Returns 0 on success.
 */
int glider_pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_pose_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_dynamics: Right-hand side of the 6-DOF dynamics of the glide configuration (docs/model.md).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[2] (vector 'input_glide'): input [m0, rp1] (kg, m, rad)
 *   2. p[50] (vector 'params_glide'): glide vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. xdot[12] (vector 'state'): dX/dt (state units per s)
 * Cost: 866 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 87. Returns 0 on success.
 */
int glider_glide_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_dynamics_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_jacobians: Jacobians of the dynamics of the glide configuration by automatic differentiation.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[2] (vector 'input_glide'): input [m0, rp1] (kg, m, rad)
 *   2. p[50] (vector 'params_glide'): glide vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. A[12x12]: df/dX
 *   1. B[12x2]: df/du
 * Cost: 4037 CasADi instructions. Work: sz_arg 3, sz_res 2, sz_iw 0, sz_w 240. Returns 0 on success.
 */
int glider_glide_jacobians(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_jacobians_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_input_affine: Input-affine decomposition of the accelerations of the glide configuration, Eq. 3, and its check.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[2] (vector 'input_glide'): input [m0, rp1] (kg, m, rad)
 *   2. p[50] (vector 'params_glide'): glide vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. f0[6]: accelerations at u = 0 (m/s^2, rad/s^2)
 *   1. G[6x2]: coefficients of the inputs (and delta^2), Eq. 3
 *   2. vanishing[6x4]: derivatives Eq. 3's form says vanish
 * Cost: 10940 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 635. Returns 0 on success.
 */
int glider_glide_input_affine(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_input_affine_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_steady_residual: Residual of a steady spiral (or glide) of the glide configuration for Newton's method.
 * Inputs (arg[i], dense, column-major):
 *   0. z[6] (vector 'steady'): [v1 v2 v3 (m/s), phi theta (rad), Omega (rad/s)]
 *   1. u[2] (vector 'input_glide'): input [m0, rp1] (kg, m, rad)
 *   2. p[50] (vector 'params_glide'): glide vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. r[6]: accelerations of the steady spiral (m/s^2, rad/s^2)
 *   1. J[6x6]: dr/dz
 *   2. x[12] (vector 'state'): the corresponding state
 * Cost: 2212 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 169. Returns 0 on success.
 */
int glider_glide_steady_residual(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_steady_residual_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_rk4: One RK4 step of the glide configuration with the input held.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[2] (vector 'input_glide'): input [m0, rp1] (kg, m, rad)
 *   2. p[50] (vector 'params_glide'): glide vehicle parameters and limits, in manifest order
 *   3. h[1]: step (s)
 * Outputs (res[i]):
 *   0. x_next[12] (vector 'state'): state after one RK4 step
 * Cost: 2110 CasADi instructions. Work: sz_arg 4, sz_res 1, sz_iw 0, sz_w 190. Returns 0 on success.
 */
int glider_glide_rk4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_rk4_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_pose: Pose and its two time derivatives along the dynamics of the glide configuration (the virtual copy's reference).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[2] (vector 'input_glide'): input [m0, rp1] (kg, m, rad)
 *   2. p[50] (vector 'params_glide'): glide vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. pose[4] (vector 'pose'): [x y z (m), theta (rad)]
 *   1. pose_dot[4] (vector 'pose'): d pose/dt (m/s, rad/s)
 *   2. pose_ddot[4] (vector 'pose'): d2 pose/dt2 (m/s^2, rad/s^2)
 * Cost: 961 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 105. Returns 0 on success.
 */
int glider_glide_pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_pose_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_roll_dynamics: Right-hand side of the 6-DOF dynamics of the roll configuration (docs/model.md).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input_roll'): input [m0, rp1, gamma] (kg, m, rad)
 *   2. p[51] (vector 'params_roll'): roll vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. xdot[12] (vector 'state'): dX/dt (state units per s)
 * Cost: 888 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 87. Returns 0 on success.
 */
int glider_roll_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_roll_dynamics_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_roll_jacobians: Jacobians of the dynamics of the roll configuration by automatic differentiation.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input_roll'): input [m0, rp1, gamma] (kg, m, rad)
 *   2. p[51] (vector 'params_roll'): roll vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. A[12x12]: df/dX
 *   1. B[12x3]: df/du
 * Cost: 5027 CasADi instructions. Work: sz_arg 3, sz_res 2, sz_iw 0, sz_w 287. Returns 0 on success.
 */
int glider_roll_jacobians(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_roll_jacobians_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_roll_steady_residual: Residual of a steady spiral (or glide) of the roll configuration for Newton's method.
 * Inputs (arg[i], dense, column-major):
 *   0. z[6] (vector 'steady'): [v1 v2 v3 (m/s), phi theta (rad), Omega (rad/s)]
 *   1. u[3] (vector 'input_roll'): input [m0, rp1, gamma] (kg, m, rad)
 *   2. p[51] (vector 'params_roll'): roll vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. r[6]: accelerations of the steady spiral (m/s^2, rad/s^2)
 *   1. J[6x6]: dr/dz
 *   2. x[12] (vector 'state'): the corresponding state
 * Cost: 2234 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 169. Returns 0 on success.
 */
int glider_roll_steady_residual(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_roll_steady_residual_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_roll_rk4: One RK4 step of the roll configuration with the input held.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input_roll'): input [m0, rp1, gamma] (kg, m, rad)
 *   2. p[51] (vector 'params_roll'): roll vehicle parameters and limits, in manifest order
 *   3. h[1]: step (s)
 * Outputs (res[i]):
 *   0. x_next[12] (vector 'state'): state after one RK4 step
 * Cost: 2132 CasADi instructions. Work: sz_arg 4, sz_res 1, sz_iw 0, sz_w 190. Returns 0 on success.
 */
int glider_roll_rk4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_roll_rk4_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_roll_pose: Pose and its two time derivatives along the dynamics of the roll configuration (the virtual copy's reference).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input_roll'): input [m0, rp1, gamma] (kg, m, rad)
 *   2. p[51] (vector 'params_roll'): roll vehicle parameters and limits, in manifest order
 * Outputs (res[i]):
 *   0. pose[4] (vector 'pose'): [x y z (m), theta (rad)]
 *   1. pose_dot[4] (vector 'pose'): d pose/dt (m/s, rad/s)
 *   2. pose_ddot[4] (vector 'pose'): d2 pose/dt2 (m/s^2, rad/s^2)
 * Cost: 983 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 105. Returns 0 on success.
 */
int glider_roll_pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_roll_pose_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_tracking: Tracking errors (Eq. 4, 6), hybrid error xi (Eq. 5) and zeta (Sec. III.A).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   2. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   3. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   4. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 * Outputs (res[i]):
 *   0. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   1. rates[5] (vector 'rates'): their time derivatives (psi_e' and xi' with the eps of Eq. 6)
 *   2. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 * Cost: 199 CasADi instructions. Work: sz_arg 5, sz_res 3, sz_iw 0, sz_w 35. Returns 0 on success.
 */
int glider_tracking(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_tracking_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_zeta_rates: Time derivatives of the zeta-chain and their coefficients.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   2. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   3. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   4. ddpd[4] (vector 'pose'): its second time derivative (m/s^2, rad/s^2)
 *   5. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   6. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 * Outputs (res[i]):
 *   0. zeta_dot[3]: d zeta/dt along the dynamics at input u
 *   1. zeta_dot_simplified[3]: the same with d2eta/dt2 dropped in row 2
 *   2. F[3x5]: f_ij table of zeta_dot
 *   3. F_simplified[3x5]: f_ij table of zeta_dot_simplified
 *   4. vanishing[3x9]: derivatives the affine-quadratic form says vanish
 * Cost: 940 CasADi instructions. Work: sz_arg 7, sz_res 5, sz_iw 0, sz_w 113. Returns 0 on success.
 */
int glider_zeta_rates(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_zeta_rates_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_controller: Backstepping controller, the paper's simplified law (Eq. 7).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   2. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   3. ddpd[4] (vector 'pose'): its second time derivative (m/s^2, rad/s^2)
 *   4. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   5. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 * Outputs (res[i]):
 *   0. u[3] (vector 'input'): saturated input [m0 (kg), rp1 (m), delta (rad)]
 *   1. u_raw[3] (vector 'input'): unsaturated input
 *   2. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   3. rates[5] (vector 'rates'): their time derivatives (psi_e' and xi' with the eps of Eq. 6)
 *   4. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   5. lyapunov[2] (vector 'lyapunov'): [V, V_A]
 *   6. F[3x5]: coefficients f_i1..f_i4 of m0, rp1, delta, delta^2 and f_i5
 *   7. flags[8] (vector 'flags'): diagnostics, 1 raised (see the manifest's flags vector)
 * Cost: 1021 CasADi instructions. Work: sz_arg 6, sz_res 8, sz_iw 0, sz_w 121. Returns 0 on success.
 */
int glider_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_controller_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_controller_exact: Backstepping controller keeping every term (row 2 a quadratic in delta).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   2. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   3. ddpd[4] (vector 'pose'): its second time derivative (m/s^2, rad/s^2)
 *   4. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   5. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 * Outputs (res[i]):
 *   0. u[3] (vector 'input'): saturated input [m0 (kg), rp1 (m), delta (rad)]
 *   1. u_raw[3] (vector 'input'): unsaturated input
 *   2. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   3. rates[5] (vector 'rates'): their time derivatives (psi_e' and xi' with the eps of Eq. 6)
 *   4. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   5. lyapunov[2] (vector 'lyapunov'): [V, V_A]
 *   6. F[3x5]: coefficients f_i1..f_i4 of m0, rp1, delta, delta^2 and f_i5
 *   7. flags[8] (vector 'flags'): diagnostics, 1 raised (see the manifest's flags vector)
 * Cost: 1138 CasADi instructions. Work: sz_arg 6, sz_res 8, sz_iw 0, sz_w 128. Returns 0 on success.
 */
int glider_controller_exact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_controller_exact_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_controller_robust: The robust backstepping law: the exact law with a disturbance estimator on the zeta-chain, a measurement filter, a smooth target neighbourhood and a buoyancy governor (docs/robust.md).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   2. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   3. ddpd[4] (vector 'pose'): its second time derivative (m/s^2, rad/s^2)
 *   4. u_ref[3] (vector 'input'): the reference's input (the virtual copy's): its m0 times 1 + the learned trim ratio is the centre of the buoyancy band; NaN where not known (no band, the ratio held)
 *   5. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   6. robust_gains[16] (vector 'robust_gains'): the robust law's settings: estimator bandwidth (1/s), filter time constants (s) and bias gain, smooth switch, depth_scale (m), buoyancy governor (1/s, 1/s, floor), buoyancy band (kg), its learned centre's time constant (s) and lead (s), saturation-aware priority (0/1)
 *   7. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   8. robust_state[32] (vector 'robust_state'): the robust law's memory: started, disturbance estimate, estimator zeta, filtered state, the governor's shed fraction, the band's trim ratio, the filter's bias estimate
 *   9. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. u[3] (vector 'input'): saturated input [m0 (kg), rp1 (m), delta (rad)]
 *   1. u_raw[3] (vector 'input'): unsaturated input
 *   2. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   3. rates[5] (vector 'rates'): their time derivatives (psi_e' and xi' with the eps of Eq. 6)
 *   4. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   5. lyapunov[2] (vector 'lyapunov'): [V, V_A]
 *   6. F[3x5]: coefficients f_i1..f_i4 of m0, rp1, delta, delta^2 and f_i5
 *   7. flags[8] (vector 'flags'): diagnostics, 1 raised (see the manifest's flags vector)
 *   8. x_seen[12] (vector 'state'): the filtered state the law used
 * Cost: 1761 CasADi instructions. Work: sz_arg 10, sz_res 9, sz_iw 0, sz_w 177. Returns 0 on success.
 */
int glider_controller_robust(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_controller_robust_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_robust_update: The robust law's memory after one period (estimator, governor and band-trim steps with the applied input).
 * Inputs (arg[i], dense, column-major):
 *   0. robust_state[32] (vector 'robust_state'): the robust law's memory: started, disturbance estimate, estimator zeta, filtered state, the governor's shed fraction, the band's trim ratio, the filter's bias estimate
 *   1. x_seen[12] (vector 'state'): the filtered state the law used
 *   2. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   3. F[3x5]: the law's coefficient table
 *   4. u[3] (vector 'input'): the input the actuators applied over the period
 *   5. u_ref[3] (vector 'input'): the reference's input (the virtual copy's): its m0 times 1 + the learned trim ratio is the centre of the buoyancy band; NaN where not known (no band, the ratio held)
 *   6. robust_gains[16] (vector 'robust_gains'): the robust law's settings: estimator bandwidth (1/s), filter time constants (s) and bias gain, smooth switch, depth_scale (m), buoyancy governor (1/s, 1/s, floor), buoyancy band (kg), its learned centre's time constant (s) and lead (s), saturation-aware priority (0/1)
 *   7. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. robust_state_next[32] (vector 'robust_state'): the robust law's memory after the period
 * Cost: 1574 CasADi instructions. Work: sz_arg 9, sz_res 1, sz_iw 0, sz_w 140. Returns 0 on success.
 */
int glider_robust_update(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_robust_update_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_controller_robust_local: The robust backstepping law, measurement-centred memory (the embedded export; the same law as glider_controller_robust in exact arithmetic).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   2. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   3. ddpd[4] (vector 'pose'): its second time derivative (m/s^2, rad/s^2)
 *   4. u_ref[3] (vector 'input'): the reference's input (the virtual copy's): its m0 times 1 + the learned trim ratio is the centre of the buoyancy band; NaN where not known (no band, the ratio held)
 *   5. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   6. robust_gains[16] (vector 'robust_gains'): the robust law's settings: estimator bandwidth (1/s), filter time constants (s) and bias gain, smooth switch, depth_scale (m), buoyancy governor (1/s, 1/s, floor), buoyancy band (kg), its learned centre's time constant (s) and lead (s), saturation-aware priority (0/1)
 *   7. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   8. robust_state[44] (vector 'robust_local'): the robust law's memory, measurement-centred: started, disturbance estimate, estimator zeta, the prediction's offset from the last state given, that state, the governor's shed fraction, the band's trim ratio, the filter's bias estimate
 *   9. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. u[3] (vector 'input'): saturated input [m0 (kg), rp1 (m), delta (rad)]
 *   1. u_raw[3] (vector 'input'): unsaturated input
 *   2. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   3. rates[5] (vector 'rates'): their time derivatives (psi_e' and xi' with the eps of Eq. 6)
 *   4. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   5. lyapunov[2] (vector 'lyapunov'): [V, V_A]
 *   6. F[3x5]: coefficients f_i1..f_i4 of m0, rp1, delta, delta^2 and f_i5
 *   7. flags[8] (vector 'flags'): diagnostics, 1 raised (see the manifest's flags vector)
 *   8. x_seen[12] (vector 'state'): the filtered state the law used
 * Cost: 1764 CasADi instructions. Work: sz_arg 10, sz_res 9, sz_iw 0, sz_w 177. Returns 0 on success.
 */
int glider_controller_robust_local(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_controller_robust_local_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_robust_update_local: The robust law's measurement-centred memory after one period (estimator step with the applied input; the prediction relative to x).
 * Inputs (arg[i], dense, column-major):
 *   0. robust_state[44] (vector 'robust_local'): the robust law's memory, measurement-centred: started, disturbance estimate, estimator zeta, the prediction's offset from the last state given, that state, the governor's shed fraction, the band's trim ratio, the filter's bias estimate
 *   1. x[12] (vector 'state'): the state the law was given this period
 *   2. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   3. F[3x5]: the law's coefficient table
 *   4. u[3] (vector 'input'): the input the actuators applied over the period
 *   5. u_ref[3] (vector 'input'): the reference's input (the virtual copy's): its m0 times 1 + the learned trim ratio is the centre of the buoyancy band; NaN where not known (no band, the ratio held)
 *   6. robust_gains[16] (vector 'robust_gains'): the robust law's settings: estimator bandwidth (1/s), filter time constants (s) and bias gain, smooth switch, depth_scale (m), buoyancy governor (1/s, 1/s, floor), buoyancy band (kg), its learned centre's time constant (s) and lead (s), saturation-aware priority (0/1)
 *   7. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. robust_state_next[44] (vector 'robust_local'): the robust law's memory after the period
 * Cost: 1717 CasADi instructions. Work: sz_arg 9, sz_res 1, sz_iw 0, sz_w 167. Returns 0 on success.
 */
int glider_robust_update_local(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_robust_update_local_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_pid: The PID baseline (Sec. IV) for one control period, with clamping anti-windup.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   2. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   3. pid_state[7] (vector 'pid_state'): the PID's memory: integrals, previous errors, started (0/1)
 *   4. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   5. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   6. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   7. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. u[3] (vector 'input'): saturated input [m0 (kg), rp1 (m), delta (rad)]
 *   1. u_raw[3] (vector 'input'): unsaturated input
 *   2. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   3. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   4. lyapunov[2] (vector 'lyapunov'): [V, V_A]
 *   5. flags[8] (vector 'flags'): diagnostics, 1 raised (see the manifest's flags vector)
 *   6. pid_state_next[7] (vector 'pid_state'): the PID's memory after the period
 * Cost: 394 CasADi instructions. Work: sz_arg 8, sz_res 7, sz_iw 0, sz_w 51. Returns 0 on success.
 */
int glider_pid(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_pid_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_glide_vertical_controller: The vertical-plane backstepping law (rows 1 and 3 of the zeta-chain, inputs m0 and rp1) for glide-only vehicles.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u_now[2] (vector 'input_glide'): the actuators' current position (for the mass matrix)
 *   2. pd[4] (vector 'pose'): reference pose [x_d y_d z_d (m), theta_d (rad)]
 *   3. dpd[4] (vector 'pose'): its first time derivative (m/s, rad/s)
 *   4. ddpd[4] (vector 'pose'): its second time derivative (m/s^2, rad/s^2)
 *   5. gains[9] (vector 'gains'): backstepping gains, in manifest order
 *   6. p[50] (vector 'params_glide'): glide vehicle parameters
 * Outputs (res[i]):
 *   0. u[2] (vector 'input_glide'): saturated input [m0 (kg), rp1 (m)]
 *   1. u_raw[2] (vector 'input_glide'): unsaturated input
 *   2. errors[5] (vector 'errors'): [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]
 *   3. zeta[3] (vector 'zeta'): [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]
 *   4. lyapunov[2] (vector 'lyapunov'): [V, V_A]
 *   5. F[2x3]: [d zeta1'/du, d zeta3'/du | zeta1', zeta3' at u = 0]
 *   6. flags[8] (vector 'flags'): diagnostics, 1 raised (see the manifest's flags vector)
 *   7. vanishing[2x4]: second derivatives in u (zero: affine)
 * Cost: 1421 CasADi instructions. Work: sz_arg 7, sz_res 8, sz_iw 0, sz_w 117. Returns 0 on success.
 */
int glider_glide_vertical_controller(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_glide_vertical_controller_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_measure: What the vehicle measures of its state, with noise.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. noise[9] (vector 'measurement'): additive measurement noise and bias
 * Outputs (res[i]):
 *   0. y[9] (vector 'measurement'): measurement [x y z (m), phi theta psi (rad), w (rad/s)]
 * Cost: 36 CasADi instructions. Work: sz_arg 2, sz_res 1, sz_iw 0, sz_w 2. Returns 0 on success.
 */
int glider_measure(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_measure_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_estimate: The observer's output: the 12-state handed to the law.
 * Inputs (arg[i], dense, column-major):
 *   0. z_hat[6] (vector 'observer_state'): observer state [p_hat (m), v_hat (m/s)]
 *   1. y[9] (vector 'measurement'): measurement [x y z (m), phi theta psi (rad), w (rad/s)]
 *   2. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 * Outputs (res[i]):
 *   0. x_hat[12] (vector 'state'): the state the law sees: measured pose and rates, estimated v
 * Cost: 36 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 4. Returns 0 on success.
 */
int glider_observer_estimate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_estimate_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_start: The observer's first estimate (measured position, scaled true velocity).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. noise[9] (vector 'measurement'): additive measurement noise and bias
 *   2. init_error[1]: relative initial velocity error (-)
 * Outputs (res[i]):
 *   0. z_hat[6] (vector 'observer_state'): observer state [p_hat (m), v_hat (m/s)]
 * Cost: 24 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 2. Returns 0 on success.
 */
int glider_observer_start(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_start_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_rhs: Sliding mode velocity observer, continuous time.
 * Inputs (arg[i], dense, column-major):
 *   0. z_hat[6] (vector 'observer_state'): observer state [p_hat (m), v_hat (m/s)]
 *   1. y[9] (vector 'measurement'): measurement [x y z (m), phi theta psi (rad), w (rad/s)]
 *   2. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   3. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   4. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 * Outputs (res[i]):
 *   0. z_hat_dot[6] (vector 'observer_state'): d z_hat/dt
 * Cost: 244 CasADi instructions. Work: sz_arg 5, sz_res 1, sz_iw 0, sz_w 39. Returns 0 on success.
 */
int glider_observer_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_rhs_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_step: One RK4 step of the observer with measurement and input held.
 * Inputs (arg[i], dense, column-major):
 *   0. z_hat[6] (vector 'observer_state'): observer state [p_hat (m), v_hat (m/s)]
 *   1. y[9] (vector 'measurement'): measurement [x y z (m), phi theta psi (rad), w (rad/s)]
 *   2. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   3. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   4. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   5. h[1]: step (s)
 * Outputs (res[i]):
 *   0. z_hat_next[6] (vector 'observer_state'): observer state after one RK4 step
 * Cost: 791 CasADi instructions. Work: sz_arg 6, sz_res 1, sz_iw 0, sz_w 84. Returns 0 on success.
 */
int glider_observer_step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_step_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_estimate_local: The observer's output, measurement-centred form (p_hat = anchor + r_hat).
 * Inputs (arg[i], dense, column-major):
 *   0. r_hat[6] (vector 'observer_local'): measurement-centred observer state [p_hat - anchor (m), v_hat (m/s)]
 *   1. anchor[3] (vector 'anchor'): the measured position r_hat is relative to (m)
 *   2. y[9] (vector 'measurement'): measurement [x y z (m), phi theta psi (rad), w (rad/s)]
 *   3. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 * Outputs (res[i]):
 *   0. x_hat[12] (vector 'state'): the state the law sees: measured pose and rates, estimated v
 * Cost: 40 CasADi instructions. Work: sz_arg 4, sz_res 1, sz_iw 0, sz_w 4. Returns 0 on success.
 */
int glider_observer_estimate_local(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_estimate_local_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_step_local: One RK4 step of the observer in the frame centred on the measured position (single-precision friendly: no absolute position is rounded).
 * Inputs (arg[i], dense, column-major):
 *   0. r_hat[6] (vector 'observer_local'): measurement-centred observer state [p_hat - anchor (m), v_hat (m/s)]
 *   1. anchor[3] (vector 'anchor'): the measured position r_hat is relative to (m)
 *   2. y[9] (vector 'measurement'): measurement [x y z (m), phi theta psi (rad), w (rad/s)]
 *   3. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   4. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   5. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   6. h[1]: step (s)
 * Outputs (res[i]):
 *   0. r_hat_next[6] (vector 'observer_local'): observer state after one RK4 step, relative to y's position (the next anchor)
 * Cost: 812 CasADi instructions. Work: sz_arg 7, sz_res 1, sz_iw 0, sz_w 81. Returns 0 on success.
 */
int glider_observer_step_local(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_step_local_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_observer_design: Matrix of the observer's velocity-error dynamics (design rule).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   2. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 * Outputs (res[i]):
 *   0. M[3x3]: R A_vv R^T + R' R^T (1/s)
 * Cost: 583 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 63. Returns 0 on success.
 */
int glider_observer_design(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_observer_design_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_water: The current at a depth and time (uniform + tide + depth profile).
 * Inputs (arg[i], dense, column-major):
 *   0. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   1. depth[1]: depth z (m)
 *   2. t[1]: time (s)
 * Outputs (res[i]):
 *   0. water[3] (vector 'water'): the water's velocity (inertial, m/s)
 *   1. gradient[3]: its derivative in depth (1/s)
 *   2. rate[3]: its derivative in time (m/s^2)
 * Cost: 272 CasADi instructions. Work: sz_arg 3, sz_res 3, sz_iw 0, sz_w 55. Returns 0 on success.
 */
int glider_water(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_water_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_dynamics_in_current: The paper configuration's dynamics in a current (relative-velocity form).
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   2. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   3. water[3] (vector 'water'): the water's velocity at the vehicle (inertial)
 *   4. gradient[3]: its derivative in depth (1/s)
 *   5. rate[3]: its derivative in time (m/s^2)
 * Outputs (res[i]):
 *   0. xdot[12] (vector 'state'): dX/dt (state units per s)
 * Cost: 397 CasADi instructions. Work: sz_arg 6, sz_res 1, sz_iw 0, sz_w 59. Returns 0 on success.
 */
int glider_dynamics_in_current(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_dynamics_in_current_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_rk4_in_current: One RK4 step of the plant in a current, input held.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. u[3] (vector 'input'): input [m0 (kg), rp1 (m), delta (rad)]
 *   2. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 *   3. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   4. t[1]: time at the step's start (s)
 *   5. h[1]: step (s)
 * Outputs (res[i]):
 *   0. x_next[12] (vector 'state'): state after one RK4 step
 * Cost: 1720 CasADi instructions. Work: sz_arg 6, sz_res 1, sz_iw 0, sz_w 156. Returns 0 on success.
 */
int glider_rk4_in_current(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_rk4_in_current_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_actuate: Actuator dynamics over one period: lag, rate limit, position limits.
 * Inputs (arg[i], dense, column-major):
 *   0. position[3] (vector 'input'): the actuators' position [m0 (kg), rp1 (m), delta (rad)]
 *   1. command[3] (vector 'input'): the command
 *   2. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   3. p[34] (vector 'params'): vehicle parameters and actuator limits, in manifest order
 * Outputs (res[i]):
 *   0. next[3] (vector 'input'): the position after the period (applied over it)
 * Cost: 96 CasADi instructions. Work: sz_arg 4, sz_res 1, sz_iw 0, sz_w 7. Returns 0 on success.
 */
int glider_actuate(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_actuate_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_sense: Sensor timing: sampling, latency and quantisation of each channel.
 * Inputs (arg[i], dense, column-major):
 *   0. x[12] (vector 'state'): state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]
 *   1. noise[9] (vector 'measurement'): additive measurement noise and bias
 *   2. buffer[45] (vector 'sensor_buffer'): the channels' last samples, newest first
 *   3. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   4. step[1]: the period's index
 * Outputs (res[i]):
 *   0. y[9] (vector 'measurement'): the measurement the observer sees
 *   1. buffer_next[45] (vector 'sensor_buffer'): the buffer after the period
 * Cost: 484 CasADi instructions. Work: sz_arg 5, sz_res 2, sz_iw 0, sz_w 54. Returns 0 on success.
 */
int glider_sense(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_sense_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_simplified_state: One closed-loop control period, bc_simplified_state.
 * Inputs (arg[i], dense, column-major):
 *   0. s[24]: step state [x, x_copy]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[24]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 3194 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 239. Returns 0 on success.
 */
int glider_step_bc_simplified_state(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_simplified_state_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_simplified_observer: One closed-loop control period, bc_simplified_observer.
 * Inputs (arg[i], dense, column-major):
 *   0. s[30]: step state [x, x_copy, observer_state]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[30]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 3974 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 273. Returns 0 on success.
 */
int glider_step_bc_simplified_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_simplified_observer_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_exact_state: One closed-loop control period, bc_exact_state.
 * Inputs (arg[i], dense, column-major):
 *   0. s[24]: step state [x, x_copy]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[24]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 3308 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 239. Returns 0 on success.
 */
int glider_step_bc_exact_state(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_exact_state_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_exact_observer: One closed-loop control period, bc_exact_observer.
 * Inputs (arg[i], dense, column-major):
 *   0. s[30]: step state [x, x_copy, observer_state]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[30]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 4087 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 274. Returns 0 on success.
 */
int glider_step_bc_exact_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_exact_observer_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_robust_state: One closed-loop control period, bc_robust_state.
 * Inputs (arg[i], dense, column-major):
 *   0. s[56]: step state [x, x_copy, robust_state]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. robust_gains[16] (vector 'robust_gains'): the robust law's estimator bandwidth, filter time constants and bias gain, smooth switch, depth first, buoyancy governor
 *   9. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[56]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 5274 CasADi instructions. Work: sz_arg 10, sz_res 2, sz_iw 0, sz_w 340. Returns 0 on success.
 */
int glider_step_bc_robust_state(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_robust_state_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_robust_observer: One closed-loop control period, bc_robust_observer.
 * Inputs (arg[i], dense, column-major):
 *   0. s[62]: step state [x, x_copy, robust_state, observer_state]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. robust_gains[16] (vector 'robust_gains'): the robust law's estimator bandwidth, filter time constants and bias gain, smooth switch, depth first, buoyancy governor
 *   9. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[62]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 6051 CasADi instructions. Work: sz_arg 10, sz_res 2, sz_iw 0, sz_w 356. Returns 0 on success.
 */
int glider_step_bc_robust_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_robust_observer_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_pid_state: One closed-loop control period, pid_state.
 * Inputs (arg[i], dense, column-major):
 *   0. s[31]: step state [x, x_copy, pid_state]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[31]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 2666 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 188. Returns 0 on success.
 */
int glider_step_pid_state(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_pid_state_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_pid_observer: One closed-loop control period, pid_observer.
 * Inputs (arg[i], dense, column-major):
 *   0. s[37]: step state [x, x_copy, pid_state, observer_state]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[37]: step state after the period
 *   1. out[72]: record of the period, taken at its start (manifest: rollout)
 * Cost: 3466 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 199. Returns 0 on success.
 */
int glider_step_pid_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_pid_observer_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_simplified_state_field: One closed-loop control period, bc_simplified_state_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[31]: step state [x, actuator, x_copy, copy_actuator, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[31]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 4021 CasADi instructions. Work: sz_arg 13, sz_res 2, sz_iw 0, sz_w 304. Returns 0 on success.
 */
int glider_step_bc_simplified_state_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_simplified_state_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_simplified_observer_field: One closed-loop control period, bc_simplified_observer_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[82]: step state [x, actuator, x_copy, copy_actuator, observer_state, sensor_buffer, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[82]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 5216 CasADi instructions. Work: sz_arg 13, sz_res 2, sz_iw 0, sz_w 401. Returns 0 on success.
 */
int glider_step_bc_simplified_observer_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_simplified_observer_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_exact_state_field: One closed-loop control period, bc_exact_state_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[31]: step state [x, actuator, x_copy, copy_actuator, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[31]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 4135 CasADi instructions. Work: sz_arg 13, sz_res 2, sz_iw 0, sz_w 305. Returns 0 on success.
 */
int glider_step_bc_exact_state_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_exact_state_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_exact_observer_field: One closed-loop control period, bc_exact_observer_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[82]: step state [x, actuator, x_copy, copy_actuator, observer_state, sensor_buffer, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[82]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 5328 CasADi instructions. Work: sz_arg 13, sz_res 2, sz_iw 0, sz_w 402. Returns 0 on success.
 */
int glider_step_bc_exact_observer_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_exact_observer_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_robust_state_field: One closed-loop control period, bc_robust_state_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[63]: step state [x, actuator, x_copy, copy_actuator, robust_state, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. robust_gains[16] (vector 'robust_gains'): the robust law's estimator bandwidth, filter time constants and bias gain, smooth switch, depth first, buoyancy governor
 *   9. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   10. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   11. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   12. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   13. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[63]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 6072 CasADi instructions. Work: sz_arg 14, sz_res 2, sz_iw 0, sz_w 422. Returns 0 on success.
 */
int glider_step_bc_robust_state_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_robust_state_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_bc_robust_observer_field: One closed-loop control period, bc_robust_observer_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[114]: step state [x, actuator, x_copy, copy_actuator, robust_state, observer_state, sensor_buffer, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. robust_gains[16] (vector 'robust_gains'): the robust law's estimator bandwidth, filter time constants and bias gain, smooth switch, depth first, buoyancy governor
 *   9. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   10. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   11. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   12. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   13. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[114]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 7292 CasADi instructions. Work: sz_arg 14, sz_res 2, sz_iw 0, sz_w 484. Returns 0 on success.
 */
int glider_step_bc_robust_observer_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_bc_robust_observer_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_pid_state_field: One closed-loop control period, pid_state_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[38]: step state [x, actuator, x_copy, copy_actuator, pid_state, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[38]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 3464 CasADi instructions. Work: sz_arg 13, sz_res 2, sz_iw 0, sz_w 205. Returns 0 on success.
 */
int glider_step_pid_state_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_pid_state_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_pid_observer_field: One closed-loop control period, pid_observer_field.
 * Inputs (arg[i], dense, column-major):
 *   0. s[89]: step state [x, actuator, x_copy, copy_actuator, pid_state, observer_state, sensor_buffer, clock]
 *   1. u_copy[3] (vector 'input'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[89]: step state after the period
 *   1. out[81]: record of the period, taken at its start (manifest: rollout)
 * Cost: 4708 CasADi instructions. Work: sz_arg 13, sz_res 2, sz_iw 0, sz_w 255. Returns 0 on success.
 */
int glider_step_pid_observer_field(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_pid_observer_field_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_glide_bc_vertical_state: One closed-loop control period, glide_bc_vertical_state.
 * Inputs (arg[i], dense, column-major):
 *   0. s[26]: step state [x, x_copy, actuator]
 *   1. u_copy[2] (vector 'input_glide'): the virtual copy's commanded input this period
 *   2. noise[9] (vector 'measurement'): measurement noise this period (observer feedback)
 *   3. p_plant[50] (vector 'params_glide'): the plant's parameters (may differ from p: mismatch)
 *   4. p[50] (vector 'params_glide'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[26]: step state after the period
 *   1. out[70]: record of the period, taken at its start (manifest: rollout)
 * Cost: 5527 CasADi instructions. Work: sz_arg 9, sz_res 2, sz_iw 0, sz_w 322. Returns 0 on success.
 */
int glider_step_glide_bc_vertical_state(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_glide_bc_vertical_state_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_nav_process: The navigation filter's process model over one period.
 * Inputs (arg[i], dense, column-major):
 *   0. mean[6]: filter mean [x y (m), c_north c_east, s_north s_east (m/s)]
 *   1. v_body[3]: through-water body velocity (m/s), the observer's
 *   2. attitude[3]: Euler angles [phi theta psi] (rad)
 *   3. surface[1]: 1 at the surface, 0 underwater
 *   4. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. mean_next[6]: the filter's mean after the period
 * Cost: 66 CasADi instructions. Work: sz_arg 5, sz_res 1, sz_iw 0, sz_w 17. Returns 0 on success.
 */
int glider_nav_process(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_nav_process_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_nav_jacobians: Jacobians of the navigation filter's process and GPS measurement (AD).
 * Inputs (arg[i], dense, column-major):
 *   0. mean[6]: filter mean [x y (m), c_north c_east, s_north s_east (m/s)]
 *   1. v_body[3]: through-water body velocity (m/s), the observer's
 *   2. attitude[3]: Euler angles [phi theta psi] (rad)
 *   3. surface[1]: 1 at the surface, 0 underwater
 *   4. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. F[6x6]: d mean_next / d mean
 *   1. G_v[6x3]: d mean_next / d v_body
 *   2. G_a[6x3]: d mean_next / d attitude
 *   3. H[2x6]: d fix / d mean
 * Cost: 192 CasADi instructions. Work: sz_arg 5, sz_res 4, sz_iw 0, sz_w 22. Returns 0 on success.
 */
int glider_nav_jacobians(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_nav_jacobians_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_nav_predict: The navigation filter's prediction (extended Kalman filter) over one period.
 * Inputs (arg[i], dense, column-major):
 *   0. nav[27] (vector 'nav_state'): navigation filter: [x y (m), c, s (m/s)] and covariance
 *   1. v_body[3]: through-water body velocity (m/s), the observer's
 *   2. attitude[3]: Euler angles [phi theta psi] (rad)
 *   3. surface[1]: 1 at the surface, 0 underwater
 *   4. navigation[7] (vector 'nav_settings'): the navigation filter's noise model (GPS, velocity, heading, current walks)
 *   5. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. nav_next[27] (vector 'nav_state'): the filter after the prediction
 * Cost: 250 CasADi instructions. Work: sz_arg 6, sz_res 1, sz_iw 0, sz_w 39. Returns 0 on success.
 */
int glider_nav_predict(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_nav_predict_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_nav_update: The navigation filter's update with a GPS fix.
 * Inputs (arg[i], dense, column-major):
 *   0. nav[27] (vector 'nav_state'): navigation filter: [x y (m), c, s (m/s)] and covariance
 *   1. fix[2]: GPS fix [north east] (m, local frame)
 *   2. navigation[7] (vector 'nav_settings'): the navigation filter's noise model (GPS, velocity, heading, current walks)
 * Outputs (res[i]):
 *   0. nav_next[27] (vector 'nav_state'): the filter after the fix
 * Cost: 431 CasADi instructions. Work: sz_arg 3, sz_res 1, sz_iw 0, sz_w 38. Returns 0 on success.
 */
int glider_nav_update(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_nav_update_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_nav_seed_current: The first dive's depth-averaged current from the deployment's surface drift.
 * Inputs (arg[i], dense, column-major):
 *   0. nav[27] (vector 'nav_state'): navigation filter: [x y (m), c, s (m/s)] and covariance
 *   1. navigation[7] (vector 'nav_settings'): the navigation filter's noise model (GPS, velocity, heading, current walks)
 * Outputs (res[i]):
 *   0. nav_next[27] (vector 'nav_state'): the filter with the first dive's current prior
 * Cost: 652 CasADi instructions. Work: sz_arg 2, sz_res 1, sz_iw 0, sz_w 56. Returns 0 on success.
 */
int glider_nav_seed_current(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_nav_seed_current_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_guidance: Guidance: the virtual copy's input toward a waypoint within the yo.
 * Inputs (arg[i], dense, column-major):
 *   0. x_copy[12] (vector 'state'): the virtual copy's state
 *   1. phase[1]: 1 ascent, 2 descent
 *   2. target[2]: waypoint [north east] (m)
 *   3. position[2]: estimated position [north east] (m)
 *   4. current_estimate[2]: estimated current [north east] (m/s)
 *   5. mission[52] (vector 'mission'): waypoints, capture radius, yo band, surfacing rule, GPS wait, aborts, guidance
 * Outputs (res[i]):
 *   0. u_copy[3] (vector 'input'): the copy's commanded input
 *   1. psi_d[1]: the heading steered to (rad)
 * Cost: 135 CasADi instructions. Work: sz_arg 6, sz_res 2, sz_iw 0, sz_w 18. Returns 0 on success.
 */
int glider_guidance(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_guidance_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_mission_bc_exact: One period of a mission, mission_bc_exact.
 * Inputs (arg[i], dense, column-major):
 *   0. s[163]: step state [x, actuator, x_copy, copy_actuator, observer_state, sensor_buffer, clock, nav_state, mission_state]
 *   1. u_copy[3] (vector 'input'): unused (guidance computes the copy's input)
 *   2. noise[11] (vector 'mission_noise'): measurement noise and the GPS fix's error (north, east; m) this period
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   9. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   10. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   11. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   12. mission[52] (vector 'mission'): waypoints, capture radius, yo band, surfacing rule, GPS wait, aborts, guidance
 *   13. navigation[7] (vector 'nav_settings'): the navigation filter's noise model (GPS, velocity, heading, current walks)
 *   14. energy[6] (vector 'energy'): the energy account's coefficients (pump, movable mass, tail, hotel, surface)
 *   15. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[163]: step state after the period
 *   1. out[162]: record of the period (manifest: rollout)
 * Cost: 7699 CasADi instructions. Work: sz_arg 16, sz_res 2, sz_iw 0, sz_w 518. Returns 0 on success.
 */
int glider_step_mission_bc_exact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_mission_bc_exact_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/*
 * glider_step_mission_bc_robust: One period of a mission, mission_bc_robust.
 * Inputs (arg[i], dense, column-major):
 *   0. s[195]: step state [x, actuator, x_copy, copy_actuator, robust_state, observer_state, sensor_buffer, clock, nav_state, mission_state]
 *   1. u_copy[3] (vector 'input'): unused (guidance computes the copy's input)
 *   2. noise[11] (vector 'mission_noise'): measurement noise and the GPS fix's error (north, east; m) this period
 *   3. p_plant[34] (vector 'params'): the plant's parameters (may differ from p: mismatch)
 *   4. p[34] (vector 'params'): the parameters known to the copy, the law and the observer
 *   5. gains[9] (vector 'gains'): backstepping gains (they also define the PID's errors)
 *   6. pid_gains[9] (vector 'pid_gains'): kp, ki (1/s), kd (s) of z_e, xi, psi_e
 *   7. obs_gains[4] (vector 'obs_gains'): [lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]
 *   8. robust_gains[16] (vector 'robust_gains'): the robust law's estimator bandwidth, filter time constants and bias gain, smooth switch, depth first, buoyancy governor
 *   9. current[57] (vector 'current'): the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)
 *   10. actuators[6] (vector 'actuators'): the plant's actuators per period: largest step, lag's kept fraction
 *   11. copy_actuators[6] (vector 'actuators'): the virtual copy's actuators
 *   12. sensor_timing[12] (vector 'sensor_timing'): per channel: sample every N periods, latency (samples), quantum
 *   13. mission[52] (vector 'mission'): waypoints, capture radius, yo band, surfacing rule, GPS wait, aborts, guidance
 *   14. navigation[7] (vector 'nav_settings'): the navigation filter's noise model (GPS, velocity, heading, current walks)
 *   15. energy[6] (vector 'energy'): the energy account's coefficients (pump, movable mass, tail, hotel, surface)
 *   16. dt[1]: control period (s)
 * Outputs (res[i]):
 *   0. s_next[195]: step state after the period
 *   1. out[162]: record of the period (manifest: rollout)
 * Cost: 9761 CasADi instructions. Work: sz_arg 17, sz_res 2, sz_iw 0, sz_w 604. Returns 0 on success.
 */
int glider_step_mission_bc_robust(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
int glider_step_mission_bc_robust_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w);

/* Whole runs: see the comment above each definition in glider_closed_loop.c and glider_mission.c. */
long long int glider_rollout_bc_simplified_state(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_simplified_observer(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_exact_state(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_exact_observer(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_robust_state(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* robust_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_robust_observer(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* robust_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_pid_state(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_pid_observer(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_simplified_state_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_simplified_observer_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_exact_state_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_exact_observer_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_robust_state_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* robust_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_bc_robust_observer_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* robust_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_pid_state_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_pid_observer_field(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_glide_bc_vertical_state(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_mission_bc_exact(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing, const casadi_real* mission, const casadi_real* navigation, const casadi_real* energy,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);
long long int glider_rollout_mission_bc_robust(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p, const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains, const casadi_real* robust_gains, const casadi_real* current, const casadi_real* actuators, const casadi_real* copy_actuators, const casadi_real* sensor_timing, const casadi_real* mission, const casadi_real* navigation, const casadi_real* energy,
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason);

#endif
