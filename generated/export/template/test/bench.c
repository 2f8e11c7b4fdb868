/*
 * bench.c - nanoseconds per call of the library on this machine (host only: clock_gettime).
 * `make bench` prints one line per call: "BENCH <name> <ns per call>" (median of 7 runs of N calls,
 * after a warm-up), on the first golden state. Not a test: it asserts nothing.
 *
 * GENERATED FILE - DO NOT EDIT BY HAND (derive/templates/export/test/bench.c).
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>

#include "glider_robot.h"
#include "golden_vectors.h"

#define N_CALLS 20000
#define N_RUNS 7

static glider g;
static glider_output out;
static glider_reference ref;
static glider_real x[GLIDER_N_STATE], y[GLIDER_N_MEASUREMENT], pid_state[GLIDER_N_PID_STATE];

static void load(glider_real *to, const double *from, int n)
{
    int i;
    for (i = 0; i < n; i++) to[i] = (glider_real)from[i];
}

#if GLIDER_ROBUST
static glider_real memory[GLIDER_N_ROBUST_LOCAL], memory_work[GLIDER_N_ROBUST_LOCAL], u_applied[3];
static void call_law(void) { (void)glider_robust_law(&glider_vehicle, memory, x, &ref, &out); }
static void call_advance(void)
{
    int i;
    for (i = 0; i < GLIDER_N_ROBUST_LOCAL; i++) memory_work[i] = memory[i];
    (void)glider_robust_advance(&glider_vehicle, memory_work, x, out.zeta, out.F, u_applied, ref.u);
}
#else
static void call_law(void) { (void)glider_law(&glider_vehicle, x, &ref, &out); }
#endif
static void call_pid(void) { (void)glider_pid_law(&glider_vehicle, pid_state, x, &ref, &out); }
static void call_estimate(void) { (void)glider_estimate(&g, y, x); }
static void call_observe(void) { (void)glider_observe(&g, y, out.u); }
static void call_step(void) { (void)glider_step(&g, y, &ref, &out); }

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static void bench(const char *name, void (*fn)(void))
{
    double runs[N_RUNS], t0, tmp;
    int r, i, j;
    for (i = 0; i < N_CALLS / 10; i++) fn();
    for (r = 0; r < N_RUNS; r++) {
        t0 = now_ns();
        for (i = 0; i < N_CALLS; i++) fn();
        runs[r] = (now_ns() - t0) / N_CALLS;
    }
    for (i = 1; i < N_RUNS; i++)
        for (j = i; j > 0 && runs[j - 1] > runs[j]; j--) { tmp = runs[j]; runs[j] = runs[j - 1]; runs[j - 1] = tmp; }
    printf("BENCH %s %.1f\n", name, runs[N_RUNS / 2]);
}

int main(void)
{
    glider_real v0[3];
    load(x, golden_law_in[0], GLIDER_N_STATE);
    load(ref.pose, golden_law_in[0] + 12, 4);
    load(ref.pose_dot, golden_law_in[0] + 16, 4);
    load(ref.pose_ddot, golden_law_in[0] + 20, 4);
    load(ref.u, golden_law_in[0] + 24, GLIDER_N_INPUT);
#if GLIDER_ROBUST
    load(memory, golden_law_in[1] + GOLDEN_LAW_MEMORY, GLIDER_N_ROBUST_LOCAL);  /* a started memory */
    load(x, golden_law_in[1], GLIDER_N_STATE);
    load(ref.pose, golden_law_in[1] + 12, 4);
    load(ref.pose_dot, golden_law_in[1] + 16, 4);
    load(ref.pose_ddot, golden_law_in[1] + 20, 4);
    load(ref.u, golden_law_in[1] + 24, GLIDER_N_INPUT);
    load(u_applied, golden_law_in[1] + GOLDEN_LAW_MEMORY + GLIDER_N_ROBUST_LOCAL, 3);
#endif
    load(y, golden_bc_y[0], GLIDER_N_MEASUREMENT);
    load(v0, golden_bc_init + GLIDER_N_MEASUREMENT, 3);
    if (glider_init(&g, NULL, GLIDER_BACKSTEPPING, y, v0) != GLIDER_OK) return 1;
    printf("glider_robot %s, %d calls per run, median of %d runs (ns per call)\n", glider_build(),
           N_CALLS, N_RUNS);
    bench("glider_law", call_law);  /* glider_robust_law for the robust law */
#if GLIDER_ROBUST
    bench("glider_robust_advance", call_advance);
#endif
    bench("glider_pid_law", call_pid);
    bench("glider_estimate", call_estimate);
    bench("glider_observe", call_observe);
    bench("glider_step", call_step);
    return 0;
}
