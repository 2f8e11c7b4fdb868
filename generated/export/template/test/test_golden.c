/*
 * test_golden.c - the library against golden vectors computed by the glider package's own
 * functions (test/golden_vectors.h, written by `glider export c`). Host and Cortex-M4 (QEMU
 * semihosting): the exit status is the verdict (0 pass, 1 fail).
 *
 * GENERATED FILE - DO NOT EDIT BY HAND (derive/templates/export/test/test_golden.c).
 *
 * 1. law cases: glider_law on independent (state, reference) pairs from closed-loop runs of the
 *    package, a non-finite state among them (the safe input); for the robust law
 *    glider_robust_law with the memory it had there, then glider_robust_advance with an applied
 *    input (the command or another);
 * 2. sequences: glider_step over consecutive periods (backstepping, and the PID), with a
 *    non-finite measurement in the middle (the safe input, the memory held), compared period by
 *    period; run once each, then again interleaved on two instances (reentrancy); and the
 *    two-phase step (glider_control_step, glider_control_applied with the actuators' positions,
 *    some periods unreported, one non-finite: refused);
 * 3. the bound: per output block, max |got - want| <= rtol * max |want| + atol (flags and the
 *    status exactly, NaN where the package gives NaN); see golden_vectors.h for rtol, atol.
 * On the target, bench_mark() brackets every call (instruction counts, tools/counts.awk).
 */
#include <math.h>
#include <stdio.h>

#include "glider_robot.h"
#include "golden_vectors.h"

#if defined(__ARM_ARCH) && !defined(__linux__)
#include "bench.h"
#define ON_TARGET 1
#else
#define ON_TARGET 0
static void bench_mark(void) { }
static void bench_stack_paint(void) { }
static unsigned long bench_stack_used(void) { return 0ul; }
#endif

#define N_BLOCKS_MAX GOLDEN_N_BLOCKS_MAX   /* the block tables: golden_vectors.h */

typedef struct check {
    const char *name;
    double worst[N_BLOCKS_MAX];   /* max over cases of error / bound, per block */
    long failures;
} check;

static int same_nan(double got, double want) { return isnan(got) && isnan(want); }

/* Compare one case: blocks of sizes[] (flat), exact[] says which blocks must match exactly. */
static void compare(check *c, int case_index, const double *got, const double *want, int n_blocks,
                    const int *sizes, const char *const *names, const int *exact)
{
    int b, j, at = 0;
    for (b = 0; b < n_blocks; at += sizes[b++]) {
        double scale = 0, err = 0, bound, ratio;
        int bad_nan = 0;
        for (j = 0; j < sizes[b]; j++)
            if (!isnan(want[at + j]) && fabs(want[at + j]) > scale) scale = fabs(want[at + j]);
        for (j = 0; j < sizes[b]; j++) {
            double g = got[at + j], w = want[at + j];
            if (isnan(w) || isnan(g)) {
                if (!same_nan(g, w)) bad_nan = 1;
                continue;
            }
            if (fabs(g - w) > err) err = fabs(g - w);
        }
        bound = exact[b] ? 0.0 : golden_rtol * scale + golden_atol;
        ratio = err == 0 ? 0.0 : (bound > 0 ? err / bound : 1e300);
        if (bad_nan || ratio > 1.0) {
            if (c->failures < 10)
                printf("  %s case %d block %s: error %.3g, bound %.3g%s\n", c->name, case_index,
                       names[b], err, bound, bad_nan ? " (NaN mismatch)" : "");
            c->failures++;
        }
        if (ratio > c->worst[b]) c->worst[b] = ratio;
    }
}

static void report(const check *c, int n_blocks, const char *const *names)
{
    int b;
    printf("%-10s %s; worst error / bound:", c->name, c->failures ? "FAIL" : "pass");
    for (b = 0; b < n_blocks; b++) printf(" %s %.2g", names[b], c->worst[b]);
    printf("\n");
}

static void load(glider_real *to, const double *from, int n)
{
    int i;
    for (i = 0; i < n; i++) to[i] = (glider_real)from[i];
}

static void unload(double *to, const glider_real *from, int n)
{
    int i;
    for (i = 0; i < n; i++) to[i] = (double)from[i];
}

static void reference_of(glider_reference *ref, const double *r)
{
    load(ref->pose, r, 4);
    load(ref->pose_dot, r + 4, 4);
    load(ref->pose_ddot, r + 8, 4);
    load(ref->u, r + 12, GLIDER_N_INPUT);
}

/* The law cases' output blocks (names, sizes, which must match exactly): golden_vectors.h. */
#define N_LAW_BLOCKS GOLDEN_N_LAW_BLOCKS
#define LAW_WIDTH GOLDEN_LAW_WIDTH
#define law_names golden_law_names
#define law_sizes golden_law_sizes
#define law_exact golden_law_exact

static void law_row(double *got, const glider_output *out)
{
    unload(got, out->u, 3);
    unload(got + 3, out->u_raw, 3);
    unload(got + 6, out->errors, 5);
    unload(got + 11, out->rates, 5);
    unload(got + 16, out->zeta, 3);
    unload(got + 19, out->lyapunov, 2);
    unload(got + 21, out->F, 15);
    unload(got + 36, out->flags, 8);
}

#if GLIDER_ROBUST
/* glider_robust_advance, bracketed by bench_mark() when counted (a group of its own). */
static int advance(glider_real *memory, const glider_real *x, const glider_output *out,
                   const glider_real *u, const glider_reference *ref, int counted)
{
    int status;
    if (counted) bench_mark();
    status = glider_robust_advance(&glider_vehicle, memory, x, out->zeta, out->F, u, ref->u);
    if (counted) bench_mark();
    return status;
}

/* The instruction count of glider_robust_advance alone: the law cases again (not compared). */
static void count_advance(void)
{
    glider_output out;
    glider_real x[GLIDER_N_STATE], memory[GLIDER_N_ROBUST_LOCAL], u[GLIDER_N_INPUT];
    glider_reference ref;
    int k;
    for (k = 0; k < GOLDEN_N_LAW; k++) {
        load(x, golden_law_in[k], GLIDER_N_STATE);
        reference_of(&ref, golden_law_in[k] + GLIDER_N_STATE);
        load(memory, golden_law_in[k] + GOLDEN_LAW_MEMORY, GLIDER_N_ROBUST_LOCAL);
        load(u, golden_law_in[k] + GOLDEN_LAW_MEMORY + GLIDER_N_ROBUST_LOCAL, GLIDER_N_INPUT);
        (void)glider_robust_law(&glider_vehicle, memory, x, &ref, &out);
        (void)advance(memory, x, &out, u, &ref, 1);
    }
}
#endif

static long test_law(void)
{
    check c = {"law", {0}, 0};
    glider_output out;
    glider_real x[GLIDER_N_STATE];
    glider_reference ref;
    double got[LAW_WIDTH];
    int k;
    for (k = 0; k < GOLDEN_N_LAW; k++) {
#if GLIDER_ROBUST
        glider_real memory[GLIDER_N_ROBUST_LOCAL], u[GLIDER_N_INPUT];
        int status;
        load(x, golden_law_in[k], GLIDER_N_STATE);
        reference_of(&ref, golden_law_in[k] + GLIDER_N_STATE);
        load(memory, golden_law_in[k] + GOLDEN_LAW_MEMORY, GLIDER_N_ROBUST_LOCAL);
        load(u, golden_law_in[k] + GOLDEN_LAW_MEMORY + GLIDER_N_ROBUST_LOCAL, GLIDER_N_INPUT);
        bench_mark();
        status = glider_robust_law(&glider_vehicle, memory, x, &ref, &out);
        bench_mark();
        status |= advance(memory, x, &out, u, &ref, 0);
        law_row(got, &out);
        unload(got + 44, out.x_seen, 12);
        unload(got + 56, memory, GLIDER_N_ROBUST_LOCAL);
        got[56 + GLIDER_N_ROBUST_LOCAL] = (double)status;
#else
        load(x, golden_law_in[k], GLIDER_N_STATE);
        reference_of(&ref, golden_law_in[k] + GLIDER_N_STATE);
        bench_mark();
        (void)glider_law(&glider_vehicle, x, &ref, &out);
        bench_mark();
        law_row(got, &out);
#endif
        compare(&c, k, got, golden_law_out[k], N_LAW_BLOCKS, law_sizes, law_names, law_exact);
    }
    report(&c, N_LAW_BLOCKS, law_names);
    return c.failures;
}

/* The sequences: per period u[3], x_hat[12], flags[8], the memory after the period (observer
 * r_hat[6] and anchor[3], PID state[7]), the status, what glider_control_applied returned (the
 * two-phase step; 0 otherwise), and for the robust law x_seen[12] and its memory after the period
 * (golden_vectors.h: GOLDEN_SEQ_WIDTH and the block tables). */
#define N_SEQ_BLOCKS GOLDEN_N_SEQ_BLOCKS
#define seq_names golden_seq_names
#define seq_sizes golden_seq_sizes
#define seq_exact golden_seq_exact

static void seq_row(double *got, const glider *g, const glider_output *out, int status, int applied)
{
    unload(got, out->u, 3);
    unload(got + 3, out->x_hat, 12);
    unload(got + 15, out->flags, 8);
    unload(got + 23, g->r_hat, 6);
    unload(got + 29, g->anchor, 3);
    unload(got + 32, g->pid_state, 7);
    got[39] = (double)status;
    got[40] = (double)applied;
#if GLIDER_ROBUST
    unload(got + 41, out->x_seen, 12);
    unload(got + 53, g->robust_state, GLIDER_N_ROBUST_LOCAL);
#endif
}

static int start(glider *g, int controller, const double *init)
{
    glider_real y0[GLIDER_N_MEASUREMENT], v0[3];
    load(y0, init, GLIDER_N_MEASUREMENT);
    load(v0, init + GLIDER_N_MEASUREMENT, 3);
    return glider_init(g, NULL, controller, y0, v0);
}

static long test_sequences(int interleaved)
{
    check cb = {interleaved ? "bc, 2 inst" : "bc steps", {0}, 0};
    check cp = {interleaved ? "pid, 2 inst" : "pid steps", {0}, 0};
    glider a, b;
    glider_output out;
    glider_reference ref;
    glider_real y[GLIDER_N_MEASUREMENT];
    double got[GOLDEN_SEQ_WIDTH];
    int k, status;
    if (start(&a, GLIDER_BACKSTEPPING, golden_bc_init) || start(&b, GLIDER_PID, golden_pid_init)) {
        printf("glider_init failed\n");
        return 1;
    }
    for (k = 0; k < GOLDEN_N_BC; k++) {
        load(y, golden_bc_y[k], GLIDER_N_MEASUREMENT);
        reference_of(&ref, golden_bc_ref[k]);
        bench_mark();
        status = glider_step(&a, y, &ref, &out);
        bench_mark();
        seq_row(got, &a, &out, status, 0);
        compare(&cb, k, got, golden_bc_out[k], N_SEQ_BLOCKS, seq_sizes, seq_names, seq_exact);
        if (interleaved && k < GOLDEN_N_PID) {
            load(y, golden_pid_y[k], GLIDER_N_MEASUREMENT);
            reference_of(&ref, golden_pid_ref[k]);
            status = glider_step(&b, y, &ref, &out);
            seq_row(got, &b, &out, status, 0);
            compare(&cp, k, got, golden_pid_out[k], N_SEQ_BLOCKS, seq_sizes, seq_names, seq_exact);
        }
    }
    for (k = interleaved ? GOLDEN_N_BC : 0; k < GOLDEN_N_PID; k++) {
        load(y, golden_pid_y[k], GLIDER_N_MEASUREMENT);
        reference_of(&ref, golden_pid_ref[k]);
        bench_mark();
        status = glider_step(&b, y, &ref, &out);
        bench_mark();
        seq_row(got, &b, &out, status, 0);
        compare(&cp, k, got, golden_pid_out[k], N_SEQ_BLOCKS, seq_sizes, seq_names, seq_exact);
    }
    report(&cb, N_SEQ_BLOCKS, seq_names);
    report(&cp, N_SEQ_BLOCKS, seq_names);
    return cb.failures + cp.failures;
}

/* The two-phase step: glider_control_step at the tick, glider_control_applied after the period
 * with the actuators' positions (not every period: the next step then takes the command). */
static long test_two_phase(void)
{
    check c = {"two-phase", {0}, 0};
    glider g;
    glider_output out;
    glider_reference ref;
    glider_real y[GLIDER_N_MEASUREMENT], u[GLIDER_N_INPUT] = {0};
    double got[GOLDEN_SEQ_WIDTH];
    int k, status, applied;
    if (start(&g, GLIDER_BACKSTEPPING, golden_two_init)) {
        printf("glider_init failed\n");
        return 1;
    }
    c.failures += glider_control_applied(&g, u) != GLIDER_ENOSTEP;   /* nothing to close yet */
    for (k = 0; k < GOLDEN_N_TWO; k++) {
        load(y, golden_two_y[k], GLIDER_N_MEASUREMENT);
        reference_of(&ref, golden_two_ref[k]);
        status = glider_control_step(&g, y, &ref, &out);
        applied = 0;
        if (golden_two_applied[k][0] != 0) {
            load(u, golden_two_applied[k] + 1, GLIDER_N_INPUT);
            applied = glider_control_applied(&g, u);
        }
        seq_row(got, &g, &out, status, applied);
        compare(&c, k, got, golden_two_out[k], N_SEQ_BLOCKS, seq_sizes, seq_names, seq_exact);
    }
    if (g.pending) c.failures += glider_control_applied(&g, out.u) < 0;
    c.failures += glider_control_applied(&g, out.u) != GLIDER_ENOSTEP;  /* closed: once only */
    report(&c, N_SEQ_BLOCKS, seq_names);
    return c.failures;
}

static long test_errors(void)
{
    glider g;
    glider_config bad = glider_vehicle;
    glider_real y0[GLIDER_N_MEASUREMENT] = {0}, v0[3] = {0};
    long failures = 0;
    bad.dt = 0;
    failures += glider_init(NULL, NULL, GLIDER_BACKSTEPPING, y0, v0) != GLIDER_EINVAL;
    failures += glider_init(&g, NULL, 7, y0, v0) != GLIDER_EINVAL;
#if GLIDER_BAKED
    failures += glider_init(&g, &bad, GLIDER_BACKSTEPPING, y0, v0) != GLIDER_EBAKED;
    {   /* a law's call too: its values are compiled in, another config's would be ignored */
        static const glider_reference ref;       /* zeros */
        static glider_output out;
        glider_real x[GLIDER_N_STATE] = {0}, pid[GLIDER_N_PID_STATE] = {0};
#if GLIDER_ROBUST
        glider_real memory[GLIDER_N_ROBUST_LOCAL] = {0}, zeta[GLIDER_N_ZETA] = {0}, F[15] = {0};
        failures += glider_robust_law(&bad, memory, x, &ref, &out) != GLIDER_EBAKED;
        failures += glider_robust_advance(&bad, memory, x, zeta, F, v0, v0) != GLIDER_EBAKED;
        failures += glider_robust_law(&glider_vehicle, memory, x, &ref, &out) < 0;
#else
        failures += glider_law(&bad, x, &ref, &out) != GLIDER_EBAKED;
        failures += glider_law(&glider_vehicle, x, &ref, &out) < 0;
#endif
        failures += glider_pid_law(&bad, pid, x, &ref, &out) != GLIDER_EBAKED;
    }
#else
    failures += glider_init(&g, &bad, GLIDER_BACKSTEPPING, y0, v0) != GLIDER_ECONFIG;
#endif
    failures += glider_step(NULL, y0, NULL, NULL) != GLIDER_EINVAL;
    failures += glider_control_applied(NULL, v0) != GLIDER_EINVAL;
#if GLIDER_ROBUST
    bad = glider_vehicle;
    bad.robust_gains[GLIDER_ROBUST_GAINS_smooth] = (glider_real)0.5;
    failures += glider_config_ok(&bad) != 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_smooth] = 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_tau_rate] = -1;
    failures += glider_config_ok(&bad) != 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_tau_rate] = 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_m0_floor] = (glider_real)1.5;
    failures += glider_config_ok(&bad) != 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_m0_floor] = 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_k_bias] = (glider_real)1.5;
    failures += glider_config_ok(&bad) != 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_k_bias] = 0;
    bad.robust_gains[GLIDER_ROBUST_GAINS_pitch_ratio] = (glider_real)-0.2;   /* may be negative */
    failures += glider_config_ok(&bad) != 1;
    bad.robust_gains[GLIDER_ROBUST_GAINS_pitch_ratio] = (glider_real)-0.6;
    failures += glider_config_ok(&bad) != 0;
#endif
    {   /* the package's own checks: limits holding 0, positive gains, the observer's switch */
        static const int entry[] = {GLIDER_PARAMS_m0_min, GLIDER_PARAMS_m0_max, GLIDER_PARAMS_rp1_min,
                                    GLIDER_PARAMS_delta_max};
        static const double value[] = {0.01, -0.01, 0.0, -0.5};
        int i;
        for (i = 0; i < 4; i++) {
            bad = glider_vehicle;
            bad.p[entry[i]] = (glider_real)value[i];
            failures += glider_config_ok(&bad) != (i == 2);      /* a limit at 0 still holds 0 */
        }
        bad = glider_vehicle;
        bad.gains[GLIDER_GAINS_eps] = 0;
        failures += glider_config_ok(&bad) != 0;
        bad = glider_vehicle;
        bad.gains[GLIDER_GAINS_k1] = (glider_real)0.2 / bad.gains[GLIDER_GAINS_k_z];
        failures += glider_config_ok(&bad) != 0;
        bad = glider_vehicle;
        bad.obs_gains[GLIDER_OBS_GAINS_dead_reckoning] = (glider_real)0.5;
        failures += glider_config_ok(&bad) != 0;
        bad = glider_vehicle;
        bad.obs_gains[GLIDER_OBS_GAINS_lambda1] = 0;
        failures += glider_config_ok(&bad) != 0;
    }
    failures += glider_config_ok(&glider_vehicle) != 1;
    printf("%-10s %s\n", "errors", failures ? "FAIL" : "pass");
    return failures;
}

int main(void)
{
    long failures = 0;
    printf("glider_robot %s: %d law cases, %d + %d + %d periods; bound rtol %.1g atol %.1g\n",
           glider_build(), GOLDEN_N_LAW, GOLDEN_N_BC, GOLDEN_N_PID, GOLDEN_N_TWO, golden_rtol,
           golden_atol);
#if GLIDER_ROBUST
    printf("GROUPS calibration=1 law=%d advance=%d bc=%d pid=%d\n", GOLDEN_N_LAW, GOLDEN_N_LAW,
           GOLDEN_N_BC, GOLDEN_N_PID);
#else
    printf("GROUPS calibration=1 law=%d bc=%d pid=%d\n", GOLDEN_N_LAW, GOLDEN_N_BC, GOLDEN_N_PID);
#endif
    bench_mark();  /* calibration pair: the cost of bench_mark itself */
    bench_mark();
    failures += test_law();
#if GLIDER_ROBUST
    count_advance();
#endif
    failures += test_sequences(0);
    failures += test_sequences(1);
    failures += test_two_phase();
    failures += test_errors();
    if (ON_TARGET) {
        glider g;
        glider_output out;
        glider_reference ref;
        glider_real y[GLIDER_N_MEASUREMENT];
        (void)start(&g, GLIDER_BACKSTEPPING, golden_bc_init);
        load(y, golden_bc_y[0], GLIDER_N_MEASUREMENT);
        reference_of(&ref, golden_bc_ref[0]);
        bench_stack_paint();
        (void)glider_step(&g, y, &ref, &out);
        printf("STACK glider_step %lu bytes\n", (unsigned long)bench_stack_used());
    }
    printf("%s\n", failures ? "FAIL" : "PASS");
    return failures ? 1 : 0;
}
