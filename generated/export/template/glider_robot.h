/*
 * glider_robot.h - the glider's controller and observer as a standalone C99 library.
 *
 * GENERATED FILE - DO NOT EDIT BY HAND: derive/templates/export/glider_robot.h with the vectors
 * of derive/symbols.py, copied by `glider export c` (see README.md in this folder).
 *
 * What it does, once per control period (50 Hz by default), for one vehicle:
 *   1. the velocity observer's estimate of the state from the measurement (glider_estimate),
 *   2. the backstepping law or the PID baseline (glider_pid_law) -> the command,
 *   3. after the period, with the input the actuators applied over it: the observer's RK4 step
 *      (glider_observe) and, for the robust law, the update of its memory (glider_robust_advance).
 * Two ways to run it, the same values when the actuators apply the command:
 *   - glider_step(): 1, 2, 3 with the command taken as applied (the order of the simulation's
 *     closed loop);
 *   - the two-phase step, for actuators that lag, rate-limit or saturate: glider_control_step() at
 *     the tick (1, 2), write the command to the actuators, and once the period is over (before the
 *     next tick) glider_control_applied() with the positions the actuators held over it (3). If
 *     glider_control_applied() is not called, the next glider_control_step() takes the command as
 *     applied first (as the package's BacksteppingController.step does).
 * The law is the export's (GLIDER_LAW_NAME in glider_robot_config.h). The robust law
 * (GLIDER_ROBUST 1) has memory (a disturbance estimator on the zeta-chain and a model-based
 * measurement filter; the package's docs/robust.md): it lives in the instance
 * (glider.robust_state), its settings in the config (robust_gains), and its estimator is fed the
 * applied input, so a command that saturates or that the actuators cannot follow does not wind
 * its disturbance estimate up. A heading in any range works (the robust law keeps its memory of
 * psi relative to the last one given, so a heading that wraps at +-pi or winds up over many turns
 * costs nothing); keep the positions in a local frame as said below.
 *
 * Conventions. SI units throughout (m, s, kg, rad). Vectors are plain arrays in the orders below
 * (GLIDER_<VECTOR>_<name> is the index of an entry). The state is
 *   x = [x y z (m, inertial, z down), phi theta psi (rad, ZYX Euler), v1 v2 v3 (m/s, body),
 *        w1 w2 w3 (rad/s, body)],
 * the input u = [m0 (kg, net buoyancy), rp1 (m, movable mass), delta (rad, tail)], the pose
 * [x y z (m), theta (rad)], the measurement y = [x y z (m), phi theta psi (rad), w1 w2 w3 (rad/s)].
 * Positions may be in any local frame (the laws and the observer only use differences of
 * positions), but in single precision keep them within about 1 km of its origin: a float holds a
 * position 1 km away to 61 um, 10 km away to 1 mm (README.md, "Single precision").
 *
 * Memory. Nothing is allocated and there is no writable global: every call works on the structs it
 * is given (reentrant; any number of instances). The calls use the stack only: `make m4-test`
 * reports the peak of one glider_step (on a Cortex-M4F about 0.6 KB in float and 1.3 KB in double
 * for the exact law, 1.0 and 1.9 KB for the robust law; a baked build a little less).
 * Parameters and gains live in a glider_config, passed at glider_init and read through the
 * instance; glider_vehicle is the exported vehicle's (const, in flash). A build with GLIDER_BAKED=1
 * compiles those values into the code as constants instead (README.md, "Parameters").
 *
 * Safety. A law meets a non-finite value (a NaN measurement, an overflow): its command is then the
 * safe input (neutral trim, u = 0 within the limits), flags[GLIDER_FLAGS_non_finite] = 1 and the
 * call returns GLIDER_SAFE_INPUT. The observer's and the PID's memory is never overwritten with a
 * non-finite value (GLIDER_MEMORY_HELD: the previous one is kept), and the observer's is not stepped
 * with an angular rate one step of the period cannot take (|w| dt > 2: a gyro's spike, held the same
 * way; the PID's steps on); the robust law's memory starts over instead (GLIDER_MEMORY_RESTARTED:
 * its first period then uses the state as given).
 */
#ifndef GLIDER_ROBOT_H
#define GLIDER_ROBOT_H

#include <stddef.h>

#include "glider_robot_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** The floating-point type of every value: float (GLIDER_SINGLE 1) or double. */
typedef GLIDER_REAL glider_real;

/* ---- the vectors: size, order, index of each entry -------------------------------------- */
/* state[12]: x y z phi theta psi v1 v2 v3 w1 w2 w3 */
#define GLIDER_N_STATE 12
enum {
    GLIDER_STATE_x = 0,
    GLIDER_STATE_y = 1,
    GLIDER_STATE_z = 2,
    GLIDER_STATE_phi = 3,
    GLIDER_STATE_theta = 4,
    GLIDER_STATE_psi = 5,
    GLIDER_STATE_v1 = 6,
    GLIDER_STATE_v2 = 7,
    GLIDER_STATE_v3 = 8,
    GLIDER_STATE_w1 = 9,
    GLIDER_STATE_w2 = 10,
    GLIDER_STATE_w3 = 11
};
/* input[3]: m0 rp1 delta */
#define GLIDER_N_INPUT 3
enum {
    GLIDER_INPUT_m0 = 0,
    GLIDER_INPUT_rp1 = 1,
    GLIDER_INPUT_delta = 2
};
/* pose[4]: x y z theta */
#define GLIDER_N_POSE 4
enum {
    GLIDER_POSE_x = 0,
    GLIDER_POSE_y = 1,
    GLIDER_POSE_z = 2,
    GLIDER_POSE_theta = 3
};
/* measurement[9]: x y z phi theta psi w1 w2 w3 */
#define GLIDER_N_MEASUREMENT 9
enum {
    GLIDER_MEASUREMENT_x = 0,
    GLIDER_MEASUREMENT_y = 1,
    GLIDER_MEASUREMENT_z = 2,
    GLIDER_MEASUREMENT_phi = 3,
    GLIDER_MEASUREMENT_theta = 4,
    GLIDER_MEASUREMENT_psi = 5,
    GLIDER_MEASUREMENT_w1 = 6,
    GLIDER_MEASUREMENT_w2 = 7,
    GLIDER_MEASUREMENT_w3 = 8
};
/* params[34]: rho g S m1 m2 m3 J1 J2 J3 mbar m_w r_w C_D0 C_D_a C_D_d C_L0 C_L_a C_FS_b C_FS_d C_M0 C_M_a C_MR_b C_MY_b C_MY_d K_q1 K_q2 K_q3 m_rb m0_min m0_max rp1_min rp1_max delta_min delta_max */
#define GLIDER_N_PARAMS 34
enum {
    GLIDER_PARAMS_rho = 0,
    GLIDER_PARAMS_g = 1,
    GLIDER_PARAMS_S = 2,
    GLIDER_PARAMS_m1 = 3,
    GLIDER_PARAMS_m2 = 4,
    GLIDER_PARAMS_m3 = 5,
    GLIDER_PARAMS_J1 = 6,
    GLIDER_PARAMS_J2 = 7,
    GLIDER_PARAMS_J3 = 8,
    GLIDER_PARAMS_mbar = 9,
    GLIDER_PARAMS_m_w = 10,
    GLIDER_PARAMS_r_w = 11,
    GLIDER_PARAMS_C_D0 = 12,
    GLIDER_PARAMS_C_D_a = 13,
    GLIDER_PARAMS_C_D_d = 14,
    GLIDER_PARAMS_C_L0 = 15,
    GLIDER_PARAMS_C_L_a = 16,
    GLIDER_PARAMS_C_FS_b = 17,
    GLIDER_PARAMS_C_FS_d = 18,
    GLIDER_PARAMS_C_M0 = 19,
    GLIDER_PARAMS_C_M_a = 20,
    GLIDER_PARAMS_C_MR_b = 21,
    GLIDER_PARAMS_C_MY_b = 22,
    GLIDER_PARAMS_C_MY_d = 23,
    GLIDER_PARAMS_K_q1 = 24,
    GLIDER_PARAMS_K_q2 = 25,
    GLIDER_PARAMS_K_q3 = 26,
    GLIDER_PARAMS_m_rb = 27,
    GLIDER_PARAMS_m0_min = 28,
    GLIDER_PARAMS_m0_max = 29,
    GLIDER_PARAMS_rp1_min = 30,
    GLIDER_PARAMS_rp1_max = 31,
    GLIDER_PARAMS_delta_min = 32,
    GLIDER_PARAMS_delta_max = 33
};
/* gains[9]: c k_z k_psi k_xi k1 k2 k3 eps l */
#define GLIDER_N_GAINS 9
enum {
    GLIDER_GAINS_c = 0,
    GLIDER_GAINS_k_z = 1,
    GLIDER_GAINS_k_psi = 2,
    GLIDER_GAINS_k_xi = 3,
    GLIDER_GAINS_k1 = 4,
    GLIDER_GAINS_k2 = 5,
    GLIDER_GAINS_k3 = 6,
    GLIDER_GAINS_eps = 7,
    GLIDER_GAINS_l = 8
};
/* obs_gains[4]: lambda1 lambda2 layer dead_reckoning */
#define GLIDER_N_OBS_GAINS 4
enum {
    GLIDER_OBS_GAINS_lambda1 = 0,
    GLIDER_OBS_GAINS_lambda2 = 1,
    GLIDER_OBS_GAINS_layer = 2,
    GLIDER_OBS_GAINS_dead_reckoning = 3
};
/* pid_gains[9]: z_e_kp z_e_ki z_e_kd xi_kp xi_ki xi_kd psi_e_kp psi_e_ki psi_e_kd */
#define GLIDER_N_PID_GAINS 9
enum {
    GLIDER_PID_GAINS_z_e_kp = 0,
    GLIDER_PID_GAINS_z_e_ki = 1,
    GLIDER_PID_GAINS_z_e_kd = 2,
    GLIDER_PID_GAINS_xi_kp = 3,
    GLIDER_PID_GAINS_xi_ki = 4,
    GLIDER_PID_GAINS_xi_kd = 5,
    GLIDER_PID_GAINS_psi_e_kp = 6,
    GLIDER_PID_GAINS_psi_e_ki = 7,
    GLIDER_PID_GAINS_psi_e_kd = 8
};
/* robust_gains[16]: w_d tau_angle tau_rate tau_depth tau_velocity k_bias smooth depth_scale m0_shed m0_restore m0_floor m0_band tau_trim m0_lead resolve pitch_ratio */
#define GLIDER_N_ROBUST_GAINS 16
enum {
    GLIDER_ROBUST_GAINS_w_d = 0,
    GLIDER_ROBUST_GAINS_tau_angle = 1,
    GLIDER_ROBUST_GAINS_tau_rate = 2,
    GLIDER_ROBUST_GAINS_tau_depth = 3,
    GLIDER_ROBUST_GAINS_tau_velocity = 4,
    GLIDER_ROBUST_GAINS_k_bias = 5,
    GLIDER_ROBUST_GAINS_smooth = 6,
    GLIDER_ROBUST_GAINS_depth_scale = 7,
    GLIDER_ROBUST_GAINS_m0_shed = 8,
    GLIDER_ROBUST_GAINS_m0_restore = 9,
    GLIDER_ROBUST_GAINS_m0_floor = 10,
    GLIDER_ROBUST_GAINS_m0_band = 11,
    GLIDER_ROBUST_GAINS_tau_trim = 12,
    GLIDER_ROBUST_GAINS_m0_lead = 13,
    GLIDER_ROBUST_GAINS_resolve = 14,
    GLIDER_ROBUST_GAINS_pitch_ratio = 15
};
/* pid_state[7]: int_z_e int_xi int_psi_e prev_z_e prev_xi prev_psi_e started */
#define GLIDER_N_PID_STATE 7
enum {
    GLIDER_PID_STATE_int_z_e = 0,
    GLIDER_PID_STATE_int_xi = 1,
    GLIDER_PID_STATE_int_psi_e = 2,
    GLIDER_PID_STATE_prev_z_e = 3,
    GLIDER_PID_STATE_prev_xi = 4,
    GLIDER_PID_STATE_prev_psi_e = 5,
    GLIDER_PID_STATE_started = 6
};
/* observer_local[6]: dx_hat dy_hat dz_hat v1_hat v2_hat v3_hat */
#define GLIDER_N_OBSERVER_LOCAL 6
enum {
    GLIDER_OBSERVER_LOCAL_dx_hat = 0,
    GLIDER_OBSERVER_LOCAL_dy_hat = 1,
    GLIDER_OBSERVER_LOCAL_dz_hat = 2,
    GLIDER_OBSERVER_LOCAL_v1_hat = 3,
    GLIDER_OBSERVER_LOCAL_v2_hat = 4,
    GLIDER_OBSERVER_LOCAL_v3_hat = 5
};
/* anchor[3]: x_anchor y_anchor z_anchor */
#define GLIDER_N_ANCHOR 3
enum {
    GLIDER_ANCHOR_x_anchor = 0,
    GLIDER_ANCHOR_y_anchor = 1,
    GLIDER_ANCHOR_z_anchor = 2
};
/* robust_local[44]: started d_hat1 d_hat2 d_hat3 zeta_hat1 zeta_hat2 zeta_hat3 dx_pred dy_pred dz_pred dphi_pred dtheta_pred dpsi_pred dv1_pred dv2_pred dv3_pred dw1_pred dw2_pred dw3_pred x_last y_last z_last phi_last theta_last psi_last v1_last v2_last v3_last w1_last w2_last w3_last m0_shed m0_ratio m0_ref_last z_bias phi_bias theta_bias psi_bias v1_bias v2_bias v3_bias w1_bias w2_bias w3_bias */
#define GLIDER_N_ROBUST_LOCAL 44
enum {
    GLIDER_ROBUST_LOCAL_started = 0,
    GLIDER_ROBUST_LOCAL_d_hat1 = 1,
    GLIDER_ROBUST_LOCAL_d_hat2 = 2,
    GLIDER_ROBUST_LOCAL_d_hat3 = 3,
    GLIDER_ROBUST_LOCAL_zeta_hat1 = 4,
    GLIDER_ROBUST_LOCAL_zeta_hat2 = 5,
    GLIDER_ROBUST_LOCAL_zeta_hat3 = 6,
    GLIDER_ROBUST_LOCAL_dx_pred = 7,
    GLIDER_ROBUST_LOCAL_dy_pred = 8,
    GLIDER_ROBUST_LOCAL_dz_pred = 9,
    GLIDER_ROBUST_LOCAL_dphi_pred = 10,
    GLIDER_ROBUST_LOCAL_dtheta_pred = 11,
    GLIDER_ROBUST_LOCAL_dpsi_pred = 12,
    GLIDER_ROBUST_LOCAL_dv1_pred = 13,
    GLIDER_ROBUST_LOCAL_dv2_pred = 14,
    GLIDER_ROBUST_LOCAL_dv3_pred = 15,
    GLIDER_ROBUST_LOCAL_dw1_pred = 16,
    GLIDER_ROBUST_LOCAL_dw2_pred = 17,
    GLIDER_ROBUST_LOCAL_dw3_pred = 18,
    GLIDER_ROBUST_LOCAL_x_last = 19,
    GLIDER_ROBUST_LOCAL_y_last = 20,
    GLIDER_ROBUST_LOCAL_z_last = 21,
    GLIDER_ROBUST_LOCAL_phi_last = 22,
    GLIDER_ROBUST_LOCAL_theta_last = 23,
    GLIDER_ROBUST_LOCAL_psi_last = 24,
    GLIDER_ROBUST_LOCAL_v1_last = 25,
    GLIDER_ROBUST_LOCAL_v2_last = 26,
    GLIDER_ROBUST_LOCAL_v3_last = 27,
    GLIDER_ROBUST_LOCAL_w1_last = 28,
    GLIDER_ROBUST_LOCAL_w2_last = 29,
    GLIDER_ROBUST_LOCAL_w3_last = 30,
    GLIDER_ROBUST_LOCAL_m0_shed = 31,
    GLIDER_ROBUST_LOCAL_m0_ratio = 32,
    GLIDER_ROBUST_LOCAL_m0_ref_last = 33,
    GLIDER_ROBUST_LOCAL_z_bias = 34,
    GLIDER_ROBUST_LOCAL_phi_bias = 35,
    GLIDER_ROBUST_LOCAL_theta_bias = 36,
    GLIDER_ROBUST_LOCAL_psi_bias = 37,
    GLIDER_ROBUST_LOCAL_v1_bias = 38,
    GLIDER_ROBUST_LOCAL_v2_bias = 39,
    GLIDER_ROBUST_LOCAL_v3_bias = 40,
    GLIDER_ROBUST_LOCAL_w1_bias = 41,
    GLIDER_ROBUST_LOCAL_w2_bias = 42,
    GLIDER_ROBUST_LOCAL_w3_bias = 43
};
/* errors[5]: rho_e psi_e z_e theta_e xi */
#define GLIDER_N_ERRORS 5
enum {
    GLIDER_ERRORS_rho_e = 0,
    GLIDER_ERRORS_psi_e = 1,
    GLIDER_ERRORS_z_e = 2,
    GLIDER_ERRORS_theta_e = 3,
    GLIDER_ERRORS_xi = 4
};
/* rates[5]: rho_e_dot psi_e_dot z_e_dot theta_e_dot xi_dot */
#define GLIDER_N_RATES 5
enum {
    GLIDER_RATES_rho_e_dot = 0,
    GLIDER_RATES_psi_e_dot = 1,
    GLIDER_RATES_z_e_dot = 2,
    GLIDER_RATES_theta_e_dot = 3,
    GLIDER_RATES_xi_dot = 4
};
/* zeta[3]: zeta1 zeta2 zeta3 */
#define GLIDER_N_ZETA 3
enum {
    GLIDER_ZETA_zeta1 = 0,
    GLIDER_ZETA_zeta2 = 1,
    GLIDER_ZETA_zeta3 = 2
};
/* lyapunov[2]: V V_A */
#define GLIDER_N_LYAPUNOV 2
enum {
    GLIDER_LYAPUNOV_V = 0,
    GLIDER_LYAPUNOV_V_A = 1
};
/* flags[8]: saturated_m0 saturated_rp1 saturated_delta singular_denominator singular_pitch no_real_root near_target non_finite */
#define GLIDER_N_FLAGS 8
enum {
    GLIDER_FLAGS_saturated_m0 = 0,
    GLIDER_FLAGS_saturated_rp1 = 1,
    GLIDER_FLAGS_saturated_delta = 2,
    GLIDER_FLAGS_singular_denominator = 3,
    GLIDER_FLAGS_singular_pitch = 4,
    GLIDER_FLAGS_no_real_root = 5,
    GLIDER_FLAGS_near_target = 6,
    GLIDER_FLAGS_non_finite = 7
};

/* ---- return values ------------------------------------------------------------------------ */
enum {
    GLIDER_OK = 0,
    GLIDER_SAFE_INPUT = 1,   /**< bit: the command is the safe input (a non-finite value met) */
    GLIDER_MEMORY_HELD = 2,  /**< bit: the observer's or PID's next state was not finite: kept */
    GLIDER_MEMORY_RESTARTED = 4, /**< bit: the robust law's next memory was not finite: it starts
                                      over (started = 0) */
    GLIDER_EINVAL = -1,      /**< a NULL pointer, an unknown controller, a non-finite start or
                                  applied input */
    GLIDER_ECONFIG = -2,     /**< a config that glider_config_ok refuses: a non-finite entry,
                                  dt <= 0, an input's limits not holding 0, a gain not positive
                                  (or k1 k_z, k2 k_psi, k3 k_xi not above 1/4), an observer gain
                                  not positive or its dead_reckoning not 0 or 1 (robust: a negative
                                  setting but pitch_ratio, smooth not 0 or 1, resolve not 0, 1
                                  or 2, m0_floor or k_bias above 1, |pitch_ratio| above 0.5) */
    GLIDER_EBAKED = -3,      /**< a baked build (GLIDER_BAKED=1) given a config other than
                                  glider_vehicle (its values are compiled in), by glider_init or
                                  a law's call */
    GLIDER_EGENERATED = -4,  /**< a generated function reported an error (never expected) */
    GLIDER_ENOSTEP = -5      /**< glider_control_applied without a glider_control_step before it
                                  (nothing changed) */
};

/** Which controller glider_step runs. */
enum { GLIDER_BACKSTEPPING = 0, GLIDER_PID = 1 };

/** How far beyond a limit, as a fraction of the input's range, glider_control_applied takes an
 *  applied input (the actuators' readings; the package's glider.control.APPLIED_SLACK). */
#define GLIDER_APPLIED_SLACK 0.01

/** Everything that is constant for a vehicle: parameters, gains and the control period. */
typedef struct glider_config {
    glider_real p[GLIDER_N_PARAMS];          /**< vehicle parameters, then the actuator limits
                                                  m0_min..delta_max (kg, m, rad) */
    glider_real gains[GLIDER_N_GAINS];       /**< backstepping gains c (rad), k_z k_psi k_xi k1 k2
                                                  k3 (1/s), eps l (m); c, eps, l also define the
                                                  PID's errors */
    glider_real obs_gains[GLIDER_N_OBS_GAINS]; /**< lambda1 (m/s), lambda2 (m/s^2), layer (m),
                                                    dead_reckoning (0/1: x, y not measured) */
    glider_real pid_gains[GLIDER_N_PID_GAINS]; /**< kp, ki (1/s), kd (s) of z_e -> m0, xi -> rp1,
                                                    psi_e -> delta */
#if GLIDER_ROBUST
    glider_real robust_gains[GLIDER_N_ROBUST_GAINS]; /**< the robust law's settings: w_d (1/s, the
                                                    disturbance estimator's bandwidth; 0: none),
                                                    tau_angle, tau_rate, tau_depth,
                                                    tau_velocity (s, the measurement filter's
                                                    time constants for the angles, the rates,
                                                    depth and the linear velocities; 0: none),
                                                    k_bias (its estimate of the model's error
                                                    per period; 0: none), smooth (1: the
                                                    smooth look-behind and the along-track
                                                    planar term e . h, 0: the paper's switch
                                                    at eps and rho_e cos psi_e), depth_scale (m,
                                                    depth first: the depth error beyond which
                                                    the hybrid error's planar term fades; 0:
                                                    none), m0_shed, m0_restore (1/s, the
                                                    buoyancy governor's rates; 0: none),
                                                    m0_floor (at most 1; k_bias too),
                                                    m0_band (kg, the buoyancy band around
                                                    ref->u's m0; 0: none), tau_trim (s, its
                                                    learned centre), m0_lead (s, how far
                                                    ahead the centre runs along ref->u's m0
                                                    ramp; 0: none), resolve (1: one input
                                                    re-solved from its own row when the
                                                    other is clipped; 2: and delta from
                                                    its row with both; 0, 1 or 2),
                                                    pitch_ratio (the law tracks the pitch
                                                    reference times 1 + pitch_ratio, within
                                                    [-0.5, 0.5]; 0: ref's own) */
#endif
    glider_real dt;                          /**< control period (s): the observer's RK4 step, the
                                                  PID's sample time, the robust law's period */
} glider_config;

/** The exported vehicle's values (glider_vehicle.c; const, so in flash). */
extern const glider_config glider_vehicle;

/** The reference at one instant: the pose and its first two time derivatives. */
typedef struct glider_reference {
    glider_real pose[GLIDER_N_POSE];       /**< [x_d y_d z_d (m), theta_d (rad)] */
    glider_real pose_dot[GLIDER_N_POSE];   /**< (m/s, rad/s) */
    glider_real pose_ddot[GLIDER_N_POSE];  /**< (m/s^2, rad/s^2) */
    glider_real u[GLIDER_N_INPUT];         /**< the reference's own input, the virtual copy's
                                                [m0 (kg), rp1 (m), delta (rad)]: the robust law
                                                keeps m0 within m0_band of its m0 times 1 + the
                                                trim ratio it learns (the buoyancy band),
                                                run m0_lead s ahead along its ramp; NaN
                                                where not known (no band, the ratio held). The
                                                other laws do not read it. */
} glider_reference;

/** One evaluation of the controller. */
typedef struct glider_output {
    glider_real u[GLIDER_N_INPUT];          /**< the command: saturated to the limits, or the safe
                                                 input; write it to the actuators */
    glider_real u_raw[GLIDER_N_INPUT];      /**< the law's unsaturated input */
    glider_real errors[GLIDER_N_ERRORS];    /**< rho_e (m), psi_e (rad), z_e (m), theta_e, xi (rad) */
    glider_real rates[GLIDER_N_RATES];      /**< their time derivatives (backstepping; 0 for PID) */
    glider_real zeta[GLIDER_N_ZETA];        /**< zeta1 (m/s), zeta2, zeta3 (rad/s) */
    glider_real lyapunov[GLIDER_N_LYAPUNOV]; /**< V, V_A */
    glider_real F[15];                      /**< 3x5 column-major table f_i1..f_i4, f_i5 of the
                                                 law (backstepping; 0 for PID) */
    glider_real flags[GLIDER_N_FLAGS];      /**< 1 raised, 0 not (GLIDER_FLAGS_*) */
    glider_real x_hat[GLIDER_N_STATE];      /**< the state the controller was given: the
                                                 observer's estimate (glider_step,
                                                 glider_control_step) */
#if GLIDER_ROBUST
    glider_real x_seen[GLIDER_N_STATE];     /**< the robust law's filtered state, the one its
                                                 inversion used (backstepping; x_hat for PID) */
#endif
    int status;                             /**< what glider_step / glider_control_step returned */
} glider_output;

/** One vehicle's controller: its configuration and memory. Allocate it statically (or on the
 *  stack) and pass it to every call; do not touch its fields between calls. */
typedef struct glider {
    const glider_config *config;
    int controller;                               /**< GLIDER_BACKSTEPPING or GLIDER_PID */
    glider_real r_hat[GLIDER_N_OBSERVER_LOCAL];   /**< observer: [p_hat - anchor (m), v_hat (m/s)] */
    glider_real anchor[GLIDER_N_ANCHOR];          /**< the measured position r_hat is relative to */
    glider_real pid_state[GLIDER_N_PID_STATE];    /**< PID integrals, previous errors, started */
#if GLIDER_ROBUST
    glider_real robust_state[GLIDER_N_ROBUST_LOCAL]; /**< the robust law's memory (GLIDER_ROBUST_LOCAL_*):
                                                    started (0/1), disturbance estimate d_hat
                                                    (per s of each zeta), the estimator's zeta,
                                                    the model's prediction of this period's state
                                                    as its offset from the state the law was given
                                                    last period, that state, the buoyancy
                                                    governor's shed fraction, the buoyancy band's
                                                    learned trim ratio, and the filter's
                                                    estimate of the model's error per period */
#endif
    /* The period glider_control_step ran and glider_control_applied has not closed yet. */
    int pending;                                  /**< 1 between the two calls */
    glider_real y_pending[GLIDER_N_MEASUREMENT];  /**< its measurement (the observer's step) */
    glider_real u_pending[GLIDER_N_INPUT];        /**< its command (taken if none is reported) */
#if GLIDER_ROBUST
    glider_real x_pending[GLIDER_N_STATE];        /**< the state the law was given */
    glider_real zeta_pending[GLIDER_N_ZETA];      /**< the law's zeta */
    glider_real F_pending[15];                    /**< the law's coefficient table */
    glider_real u_ref_pending[GLIDER_N_INPUT];    /**< the reference's input it was given */
#endif
    unsigned long steps;                          /**< periods run (control steps) */
} glider;

/**
 * Start an instance. config: the vehicle (NULL: glider_vehicle; it must outlive the instance).
 * controller: GLIDER_BACKSTEPPING or GLIDER_PID. y0: the first measurement (its position is the
 * observer's first position estimate). v0: the first estimate of the body velocity (m/s), e.g.
 * the steady glide's or zeros. Returns GLIDER_OK, GLIDER_EINVAL, GLIDER_ECONFIG or GLIDER_EBAKED.
 */
int glider_init(glider *g, const glider_config *config, int controller,
                const glider_real y0[GLIDER_N_MEASUREMENT], const glider_real v0[3]);

/**
 * One control period: estimate -> controller -> observer step (and the robust law's memory) with
 * the command taken as applied. y: this period's measurement; ref: the reference now. out receives
 * the command and the diagnostics. Returns a combination of GLIDER_SAFE_INPUT, GLIDER_MEMORY_HELD
 * and GLIDER_MEMORY_RESTARTED (>= 0), or a negative error. The same as glider_control_step
 * followed by glider_control_applied(g, out->u).
 */
int glider_step(glider *g, const glider_real y[GLIDER_N_MEASUREMENT], const glider_reference *ref,
                glider_output *out);

/**
 * The two-phase step, phase 1, at the tick: (if the last period is still open, close it with its
 * command as applied,) estimate -> controller. y: this period's measurement; ref: the reference
 * now; out receives the command (write out->u to the actuators) and the diagnostics. The period
 * stays open until glider_control_applied. Returns as glider_step (the status bits of closing the
 * last period included), or a negative error.
 */
int glider_control_step(glider *g, const glider_real y[GLIDER_N_MEASUREMENT],
                        const glider_reference *ref, glider_output *out);

/**
 * The two-phase step, phase 2, after the period: u_applied is the input the actuators held over
 * the period that glider_control_step opened [m0 (kg), rp1 (m), delta (rad)] (measured, or the
 * command through the actuators' model). The observer steps over the period with it and, for the
 * robust law, its estimator and its prediction of the next state take it. Call it once per
 * glider_control_step, before the next one. Returns GLIDER_OK, GLIDER_MEMORY_HELD and/or
 * GLIDER_MEMORY_RESTARTED; GLIDER_ENOSTEP without an open period; GLIDER_EINVAL for a NULL or
 * non-finite u_applied, or one outside the limits by more than GLIDER_APPLIED_SLACK of a range
 * (nothing changes: the period stays open, and the next glider_control_step closes it with the
 * command).
 */
int glider_control_applied(glider *g, const glider_real u_applied[GLIDER_N_INPUT]);

/** The observer's estimate of the state from the measurement y (x_hat[12]). Returns GLIDER_OK. */
int glider_estimate(const glider *g, const glider_real y[GLIDER_N_MEASUREMENT],
                    glider_real x_hat[GLIDER_N_STATE]);

/** The observer's step over one period with y and the applied input u held; then re-anchors on
 *  y's position. Returns GLIDER_OK or GLIDER_MEMORY_HELD (a non-finite next state, or a rate in y
 *  with |w| dt > 2: nothing changes). */
int glider_observe(glider *g, const glider_real y[GLIDER_N_MEASUREMENT],
                   const glider_real u[GLIDER_N_INPUT]);

#if GLIDER_ROBUST
/** The robust law's command at the state x it is given, from its memory robust_state (read
 *  only; zeros: a fresh start) and the reference. out->x_seen is the filtered state it used.
 *  Returns GLIDER_OK or GLIDER_SAFE_INPUT (out->x_hat and out->status are not written). */
int glider_robust_law(const glider_config *config,
                      const glider_real robust_state[GLIDER_N_ROBUST_LOCAL],
                      const glider_real x[GLIDER_N_STATE], const glider_reference *ref,
                      glider_output *out);

/** The robust law's memory after the period, in place: x, zeta and F are what glider_robust_law
 *  was given and gave (x, out->zeta, out->F), u_applied the input the actuators applied over the
 *  period, u_ref the reference's input it was given (ref->u; the buoyancy band's trim learns the
 *  applied m0 over it; NaN: not learned). Returns GLIDER_OK or GLIDER_MEMORY_RESTARTED (a
 *  non-finite value: zeros, a fresh start). */
int glider_robust_advance(const glider_config *config,
                          glider_real robust_state[GLIDER_N_ROBUST_LOCAL],
                          const glider_real x[GLIDER_N_STATE], const glider_real zeta[GLIDER_N_ZETA],
                          const glider_real F[15], const glider_real u_applied[GLIDER_N_INPUT],
                          const glider_real u_ref[GLIDER_N_INPUT]);
#else
/** The backstepping law (stateless) at the state x seen and the reference. Returns GLIDER_OK or
 *  GLIDER_SAFE_INPUT (out->x_hat and out->status are not written). */
int glider_law(const glider_config *config, const glider_real x[GLIDER_N_STATE],
               const glider_reference *ref, glider_output *out);
#endif

/** The PID baseline for one period; pid_state is its memory (zeros to start). Returns GLIDER_OK,
 *  GLIDER_SAFE_INPUT and/or GLIDER_MEMORY_HELD. */
int glider_pid_law(const glider_config *config, glider_real pid_state[GLIDER_N_PID_STATE],
                   const glider_real x[GLIDER_N_STATE], const glider_reference *ref,
                   glider_output *out);

/** 1 if config passes the package's own checks, else 0: every entry finite, dt > 0, each
 * input's limits min <= 0 <= max with min < max (so that the safe input, 0 clamped into them,
 * is the neutral trim), the law's gains positive with k1 k_z, k2 k_psi, k3 k_xi above 1/4, the
 * observer's lambda1, lambda2 positive, layer >= 0 and dead_reckoning 0 or 1 (robust: its
 * settings >= 0 but pitch_ratio, |pitch_ratio| <= 0.5, smooth 0 or 1, resolve 0, 1 or 2,
 * m0_floor <= 1, k_bias <= 1). Edit a copy of glider_vehicle within these. */
int glider_config_ok(const glider_config *config);

/** The library's build: "exact double struct", "robust float baked" and the like (law,
 *  precision, parameters). */
const char *glider_build(void);

/** sizeof of the structs, for bindings that check their layout (ctypes, FFI). */
enum { GLIDER_SIZEOF_CONFIG = 0, GLIDER_SIZEOF_REFERENCE = 1, GLIDER_SIZEOF_OUTPUT = 2,
       GLIDER_SIZEOF_GLIDER = 3 };
size_t glider_sizeof(int which);

#ifdef __cplusplus
}
#endif

#endif /* GLIDER_ROBOT_H */
