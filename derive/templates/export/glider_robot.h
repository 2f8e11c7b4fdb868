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
/*@VECTORS@*/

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
