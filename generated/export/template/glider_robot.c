/*
 * glider_robot.c - the library's calls around the generated functions (see glider_robot.h).
 *
 * GENERATED FILE - DO NOT EDIT BY HAND (derive/templates/export/glider_robot.c).
 *
 * No control arithmetic is written here: every value comes from a generated function (CasADi,
 * from derive/). This file only passes buffers, checks finiteness and copies memory.
 */
#include <math.h>
#include <stddef.h>

#include "glider_robot.h"
#include GLIDER_LAW_HEADER
#if GLIDER_ROBUST
#include GLIDER_UPDATE_HEADER
#endif
#include "glider_observer_estimate_local.h"
#include "glider_observer_step_local.h"
#include "glider_pid.h"

#if GLIDER_BAKED
#define GLIDER_PARAMS_NAME "baked"
#else
#define GLIDER_PARAMS_NAME "struct"
#endif

/* Every generated function takes exactly the buffers passed below (the law's signature is checked
 * by derive/export.py): the pointer arrays are filled completely, without a zeroing memset. */
#define GLIDER_ASSERT(name, cond) typedef char glider_assert_##name[(cond) ? 1 : -1]
#if GLIDER_ROBUST
GLIDER_ASSERT(law_args, GLIDER_LAW_SZ_ARG == 10 && GLIDER_LAW_SZ_RES == 9);
GLIDER_ASSERT(update_args, GLIDER_UPDATE_SZ_ARG == 9 && GLIDER_UPDATE_SZ_RES == 1);
#else
GLIDER_ASSERT(law_args, GLIDER_LAW_SZ_ARG == 6 && GLIDER_LAW_SZ_RES == 8);
#endif
GLIDER_ASSERT(estimate_args, glider_observer_estimate_local_SZ_ARG == 4
              && glider_observer_estimate_local_SZ_RES == 1);
GLIDER_ASSERT(step_args, glider_observer_step_local_SZ_ARG == 7
              && glider_observer_step_local_SZ_RES == 1);
GLIDER_ASSERT(pid_args, glider_pid_SZ_ARG == 8 && glider_pid_SZ_RES == 7);

static int all_finite(const glider_real *v, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* A baked build's functions read the compiled-in values, not a config's: any other config than
 * glider_vehicle would be ignored silently. */
#if GLIDER_BAKED
#define GLIDER_BAKED_ONLY(c) do { if ((c) != &glider_vehicle) return GLIDER_EBAKED; } while (0)
#else
#define GLIDER_BAKED_ONLY(c) do { (void)(c); } while (0)
#endif

/* An angular rate that one RK4 step of the period cannot take (|w| dt > 2, as the package bounds
 * the robust law's w_d dt; far beyond any glider's turn, a gyro's spike): the observer's step from
 * it is finite but wild, and every later one overflows. Such a sample is held as a non-finite one. */
static int rates_steppable(const glider_real *y, glider_real dt)
{
    int i;
    for (i = GLIDER_MEASUREMENT_w1; i <= GLIDER_MEASUREMENT_w3; i++)
        if (!(-2 <= y[i] * dt && y[i] * dt <= 2)) return 0;
    return 1;
}

/* An applied input within the limits in config->p, with a slack of GLIDER_APPLIED_SLACK of each
 * range for the actuators' readings (the package's glider.control.applied_input). */
static int within_limits(const glider_config *c, const glider_real *u)
{
    int i;
    for (i = 0; i < GLIDER_N_INPUT; i++) {
        glider_real lo = c->p[GLIDER_PARAMS_m0_min + 2 * i], hi = c->p[GLIDER_PARAMS_m0_min + 2 * i + 1];
        glider_real slack = (glider_real)GLIDER_APPLIED_SLACK * (hi - lo);
        if (!(lo - slack <= u[i] && u[i] <= hi + slack)) return 0;
    }
    return 1;
}

static void copy(glider_real *to, const glider_real *from, int n)
{
    int i;
    for (i = 0; i < n; i++) to[i] = from[i];
}

static void clear(glider_real *v, int n)
{
    int i;
    for (i = 0; i < n; i++) v[i] = 0;
}

/* The command leaves here finite whatever happened upstream: the generated guard already gives
 * the safe input for a non-finite intermediate; a non-finite command could only come from a
 * corrupted config, and is replaced by neutral trim (u = 0, inside the limits of every vehicle of
 * this configuration). */
static int guard(glider_output *out)
{
    int status = GLIDER_OK;
    if (out->flags[GLIDER_FLAGS_non_finite] != 0) status |= GLIDER_SAFE_INPUT;
    if (!all_finite(out->u, GLIDER_N_INPUT)) {
        clear(out->u, GLIDER_N_INPUT);
        out->flags[GLIDER_FLAGS_non_finite] = 1;
        status |= GLIDER_SAFE_INPUT;
    }
    return status;
}

int glider_config_ok(const glider_config *c)
{
    if (c == NULL) return 0;
#if GLIDER_ROBUST
    {
        int i;
        for (i = 0; i < GLIDER_N_ROBUST_GAINS; i++)
            if (!isfinite(c->robust_gains[i])
                || (c->robust_gains[i] < 0 && i != GLIDER_ROBUST_GAINS_pitch_ratio)) return 0;
        if (c->robust_gains[GLIDER_ROBUST_GAINS_smooth] != 0
            && c->robust_gains[GLIDER_ROBUST_GAINS_smooth] != 1) return 0;
        if (c->robust_gains[GLIDER_ROBUST_GAINS_resolve] != 0
            && c->robust_gains[GLIDER_ROBUST_GAINS_resolve] != 1
            && c->robust_gains[GLIDER_ROBUST_GAINS_resolve] != 2) return 0;
        if (c->robust_gains[GLIDER_ROBUST_GAINS_m0_floor] > 1) return 0;
        if (c->robust_gains[GLIDER_ROBUST_GAINS_k_bias] > 1) return 0;
        if (fabs(c->robust_gains[GLIDER_ROBUST_GAINS_pitch_ratio]) > 0.5) return 0;
    }
#endif
    if (!(all_finite(c->p, GLIDER_N_PARAMS) && all_finite(c->gains, GLIDER_N_GAINS)
          && all_finite(c->obs_gains, GLIDER_N_OBS_GAINS) && all_finite(c->pid_gains, GLIDER_N_PID_GAINS)
          && isfinite(c->dt) && c->dt > 0)) return 0;
    {   /* as the package checks them: each input's limits hold 0 (the safe input, clamped into
           them, is then the neutral 0), the law's gains positive with k1 k_z, k2 k_psi, k3 k_xi
           above 1/4, the observer's gains positive and its dead-reckoning switch 0 or 1 */
        int i;
        for (i = GLIDER_PARAMS_m0_min; i <= GLIDER_PARAMS_delta_min; i += 2)
            if (!(c->p[i] <= 0 && 0 <= c->p[i + 1] && c->p[i] < c->p[i + 1])) return 0;
        for (i = 0; i < GLIDER_N_GAINS; i++)
            if (!(c->gains[i] > 0)) return 0;
        if (!(c->gains[GLIDER_GAINS_k1] * c->gains[GLIDER_GAINS_k_z] > (glider_real)0.25)
            || !(c->gains[GLIDER_GAINS_k2] * c->gains[GLIDER_GAINS_k_psi] > (glider_real)0.25)
            || !(c->gains[GLIDER_GAINS_k3] * c->gains[GLIDER_GAINS_k_xi] > (glider_real)0.25)) return 0;
        if (!(c->obs_gains[GLIDER_OBS_GAINS_lambda1] > 0 && c->obs_gains[GLIDER_OBS_GAINS_lambda2] > 0
              && c->obs_gains[GLIDER_OBS_GAINS_layer] >= 0)) return 0;
        if (c->obs_gains[GLIDER_OBS_GAINS_dead_reckoning] != 0
            && c->obs_gains[GLIDER_OBS_GAINS_dead_reckoning] != 1) return 0;
    }
    return 1;
}

int glider_init(glider *g, const glider_config *config, int controller,
                const glider_real y0[GLIDER_N_MEASUREMENT], const glider_real v0[3])
{
    if (g == NULL || y0 == NULL || v0 == NULL) return GLIDER_EINVAL;
    if (controller != GLIDER_BACKSTEPPING && controller != GLIDER_PID) return GLIDER_EINVAL;
#if GLIDER_BAKED
    if (config != NULL && config != &glider_vehicle) return GLIDER_EBAKED;
#endif
    if (config == NULL) config = &glider_vehicle;
    if (!glider_config_ok(config)) return GLIDER_ECONFIG;
    if (!all_finite(y0, 3) || !all_finite(v0, 3)) return GLIDER_EINVAL;
    g->config = config;
    g->controller = controller;
    copy(g->anchor, y0, GLIDER_N_ANCHOR);
    clear(g->r_hat, 3);
    copy(g->r_hat + 3, v0, 3);
    clear(g->pid_state, GLIDER_N_PID_STATE);
#if GLIDER_ROBUST
    clear(g->robust_state, GLIDER_N_ROBUST_LOCAL);
#endif
    g->pending = 0;
    g->steps = 0;
    return GLIDER_OK;
}

int glider_estimate(const glider *g, const glider_real y[GLIDER_N_MEASUREMENT],
                    glider_real x_hat[GLIDER_N_STATE])
{
    const glider_real *arg[glider_observer_estimate_local_SZ_ARG];
    glider_real *res[glider_observer_estimate_local_SZ_RES];
    if (g == NULL || g->config == NULL || y == NULL || x_hat == NULL) return GLIDER_EINVAL;
    arg[0] = g->r_hat;
    arg[1] = g->anchor;
    arg[2] = y;
    arg[3] = g->config->obs_gains;
    res[0] = x_hat;
    return glider_observer_estimate_local(arg, res, 0, 0, 0) ? GLIDER_EGENERATED : GLIDER_OK;
}

int glider_observe(glider *g, const glider_real y[GLIDER_N_MEASUREMENT],
                   const glider_real u[GLIDER_N_INPUT])
{
    const glider_real *arg[glider_observer_step_local_SZ_ARG];
    glider_real *res[glider_observer_step_local_SZ_RES];
    glider_real next[GLIDER_N_OBSERVER_LOCAL];
    if (g == NULL || g->config == NULL || y == NULL || u == NULL) return GLIDER_EINVAL;
    if (!rates_steppable(y, g->config->dt)) return GLIDER_MEMORY_HELD;
    arg[0] = g->r_hat;
    arg[1] = g->anchor;
    arg[2] = y;
    arg[3] = u;
    arg[4] = g->config->p;
    arg[5] = g->config->obs_gains;
    arg[6] = &g->config->dt;
    res[0] = next;
    if (glider_observer_step_local(arg, res, 0, 0, 0)) return GLIDER_EGENERATED;
    if (!all_finite(next, GLIDER_N_OBSERVER_LOCAL) || !all_finite(y, GLIDER_N_ANCHOR))
        return GLIDER_MEMORY_HELD;
    copy(g->r_hat, next, GLIDER_N_OBSERVER_LOCAL);
    copy(g->anchor, y, GLIDER_N_ANCHOR);  /* the new state is relative to this measurement */
    return GLIDER_OK;
}

#if GLIDER_ROBUST
int glider_robust_law(const glider_config *c, const glider_real robust_state[GLIDER_N_ROBUST_LOCAL],
                      const glider_real x[GLIDER_N_STATE], const glider_reference *ref,
                      glider_output *out)
{
    const glider_real *arg[GLIDER_LAW_SZ_ARG];
    glider_real *res[GLIDER_LAW_SZ_RES];
    if (c == NULL || robust_state == NULL || x == NULL || ref == NULL || out == NULL)
        return GLIDER_EINVAL;
    GLIDER_BAKED_ONLY(c);
    arg[0] = x;
    arg[1] = ref->pose;
    arg[2] = ref->pose_dot;
    arg[3] = ref->pose_ddot;
    arg[4] = ref->u;
    arg[5] = c->gains;
    arg[6] = c->robust_gains;
    arg[7] = c->p;
    arg[8] = robust_state;
    arg[9] = &c->dt;
    res[0] = out->u;
    res[1] = out->u_raw;
    res[2] = out->errors;
    res[3] = out->rates;
    res[4] = out->zeta;
    res[5] = out->lyapunov;
    res[6] = out->F;
    res[7] = out->flags;
    res[8] = out->x_seen;
    if (GLIDER_LAW_FN(arg, res, 0, 0, 0)) return GLIDER_EGENERATED;
    return guard(out);
}

int glider_robust_advance(const glider_config *c, glider_real robust_state[GLIDER_N_ROBUST_LOCAL],
                          const glider_real x[GLIDER_N_STATE], const glider_real zeta[GLIDER_N_ZETA],
                          const glider_real F[15], const glider_real u_applied[GLIDER_N_INPUT],
                          const glider_real u_ref[GLIDER_N_INPUT])
{
    const glider_real *arg[GLIDER_UPDATE_SZ_ARG];
    glider_real *res[GLIDER_UPDATE_SZ_RES];
    glider_real next[GLIDER_N_ROBUST_LOCAL];
    if (c == NULL || robust_state == NULL || x == NULL || zeta == NULL || F == NULL
        || u_applied == NULL || u_ref == NULL) return GLIDER_EINVAL;
    GLIDER_BAKED_ONLY(c);
    arg[0] = robust_state;
    arg[1] = x;
    arg[2] = zeta;
    arg[3] = F;
    arg[4] = u_applied;
    arg[5] = u_ref;
    arg[6] = c->robust_gains;
    arg[7] = c->p;
    arg[8] = &c->dt;
    res[0] = next;
    if (GLIDER_UPDATE_FN(arg, res, 0, 0, 0)) return GLIDER_EGENERATED;
    copy(robust_state, next, GLIDER_N_ROBUST_LOCAL);  /* finite: the update restarts otherwise */
    return next[GLIDER_ROBUST_LOCAL_started] != 0 ? GLIDER_OK : GLIDER_MEMORY_RESTARTED;
}
#else
int glider_law(const glider_config *c, const glider_real x[GLIDER_N_STATE],
               const glider_reference *ref, glider_output *out)
{
    const glider_real *arg[GLIDER_LAW_SZ_ARG];
    glider_real *res[GLIDER_LAW_SZ_RES];
    if (c == NULL || x == NULL || ref == NULL || out == NULL) return GLIDER_EINVAL;
    GLIDER_BAKED_ONLY(c);
    arg[0] = x;
    arg[1] = ref->pose;
    arg[2] = ref->pose_dot;
    arg[3] = ref->pose_ddot;
    arg[4] = c->gains;
    arg[5] = c->p;
    res[0] = out->u;
    res[1] = out->u_raw;
    res[2] = out->errors;
    res[3] = out->rates;
    res[4] = out->zeta;
    res[5] = out->lyapunov;
    res[6] = out->F;
    res[7] = out->flags;
    if (GLIDER_LAW_FN(arg, res, 0, 0, 0)) return GLIDER_EGENERATED;
    return guard(out);
}
#endif

int glider_pid_law(const glider_config *c, glider_real pid_state[GLIDER_N_PID_STATE],
                   const glider_real x[GLIDER_N_STATE], const glider_reference *ref,
                   glider_output *out)
{
    const glider_real *arg[glider_pid_SZ_ARG];
    glider_real *res[glider_pid_SZ_RES];
    glider_real next[GLIDER_N_PID_STATE];
    int status;
    if (c == NULL || pid_state == NULL || x == NULL || ref == NULL || out == NULL)
        return GLIDER_EINVAL;
    GLIDER_BAKED_ONLY(c);
    arg[0] = x;
    arg[1] = ref->pose;
    arg[2] = ref->pose_dot;
    arg[3] = pid_state;
    arg[4] = c->gains;
    arg[5] = c->pid_gains;
    arg[6] = c->p;
    arg[7] = &c->dt;
    res[0] = out->u;
    res[1] = out->u_raw;
    res[2] = out->errors;
    res[3] = out->zeta;
    res[4] = out->lyapunov;
    res[5] = out->flags;
    res[6] = next;
    if (glider_pid(arg, res, 0, 0, 0)) return GLIDER_EGENERATED;
    clear(out->rates, GLIDER_N_RATES);
    clear(out->F, 15);
    status = guard(out);
    if (all_finite(next, GLIDER_N_PID_STATE)) copy(pid_state, next, GLIDER_N_PID_STATE);
    else status |= GLIDER_MEMORY_HELD;
    return status;
}

int glider_control_applied(glider *g, const glider_real u_applied[GLIDER_N_INPUT])
{
    glider_real u[GLIDER_N_INPUT];
    int status;
    if (g == NULL || g->config == NULL || u_applied == NULL) return GLIDER_EINVAL;
    if (!g->pending) return GLIDER_ENOSTEP;
    if (!all_finite(u_applied, GLIDER_N_INPUT) || !within_limits(g->config, u_applied))
        return GLIDER_EINVAL;
    copy(u, u_applied, GLIDER_N_INPUT);
    status = glider_observe(g, g->y_pending, u);
    if (status < 0) return status;
#if GLIDER_ROBUST
    if (g->controller == GLIDER_BACKSTEPPING) {
        int advanced = glider_robust_advance(g->config, g->robust_state, g->x_pending,
                                             g->zeta_pending, g->F_pending, u, g->u_ref_pending);
        if (advanced < 0) return advanced;
        status |= advanced;
    }
#endif
    g->pending = 0;
    return status;
}

int glider_control_step(glider *g, const glider_real y[GLIDER_N_MEASUREMENT],
                        const glider_reference *ref, glider_output *out)
{
    int status = GLIDER_OK, done;
    if (g == NULL || g->config == NULL || y == NULL || ref == NULL || out == NULL)
        return GLIDER_EINVAL;
    if (g->pending) {  /* the last period was not reported: its command was applied */
        done = glider_control_applied(g, g->u_pending);
        if (done < 0) return done;
        status |= done;
    }
    done = glider_estimate(g, y, out->x_hat);
    if (done < 0) return done;
    if (g->controller == GLIDER_PID) {
        done = glider_pid_law(g->config, g->pid_state, out->x_hat, ref, out);
#if GLIDER_ROBUST
        copy(out->x_seen, out->x_hat, GLIDER_N_STATE);
#endif
    } else {
#if GLIDER_ROBUST
        done = glider_robust_law(g->config, g->robust_state, out->x_hat, ref, out);
#else
        done = glider_law(g->config, out->x_hat, ref, out);
#endif
    }
    if (done < 0) return done;
    status |= done;
    copy(g->y_pending, y, GLIDER_N_MEASUREMENT);
    copy(g->u_pending, out->u, GLIDER_N_INPUT);
#if GLIDER_ROBUST
    copy(g->x_pending, out->x_hat, GLIDER_N_STATE);
    copy(g->zeta_pending, out->zeta, GLIDER_N_ZETA);
    copy(g->F_pending, out->F, 15);
    copy(g->u_ref_pending, ref->u, GLIDER_N_INPUT);
#endif
    g->pending = 1;
    g->steps++;
    out->status = status;
    return status;
}

int glider_step(glider *g, const glider_real y[GLIDER_N_MEASUREMENT], const glider_reference *ref,
                glider_output *out)
{
    int status, applied;
    status = glider_control_step(g, y, ref, out);
    if (status < 0) return status;
    applied = glider_control_applied(g, out->u);
    if (applied < 0) return applied;
    out->status = status | applied;
    return out->status;
}

const char *glider_build(void)
{
    return GLIDER_LAW_NAME " " GLIDER_REAL_NAME " " GLIDER_PARAMS_NAME;
}

size_t glider_sizeof(int which)
{
    switch (which) {
    case GLIDER_SIZEOF_CONFIG: return sizeof(glider_config);
    case GLIDER_SIZEOF_REFERENCE: return sizeof(glider_reference);
    case GLIDER_SIZEOF_OUTPUT: return sizeof(glider_output);
    case GLIDER_SIZEOF_GLIDER: return sizeof(glider);
    default: return 0;
    }
}
