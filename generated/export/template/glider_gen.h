/*
 * glider_gen.h - what the generated functions (glider_controller*.c, glider_robust_update*.c,
 * glider_observer_*.c, glider_pid.c) need from the build: the real type and how a constant input
 * is read.
 *
 * GENERATED FILE - DO NOT EDIT BY HAND (derive/templates/export/glider_gen.h).
 *
 * GLIDER_CONST(arg[k], TAG, i) reads entry i of constant input k (the vehicle's parameters P,
 * the gains GAINS, OBS, PID, the robust law's settings ROBUST, the period DT): from the config's
 * arrays, or, in a baked build (GLIDER_BAKED=1), as the literal GLIDER_BAKED_<TAG>_<i> from
 * glider_robot_config.h, so the compiler folds every subexpression of constants.
 */
#ifndef GLIDER_GEN_H
#define GLIDER_GEN_H

#include "glider_robot_config.h"

#ifndef casadi_real
#define casadi_real GLIDER_REAL
#endif
#ifndef casadi_int
#define casadi_int int
#endif

#if GLIDER_BAKED
#define GLIDER_CONST(a, tag, i) GLIDER_BAKED_##tag##_##i
#else
#define GLIDER_CONST(a, tag, i) ((a) ? (a)[i] : 0)
#endif

#endif /* GLIDER_GEN_H */
