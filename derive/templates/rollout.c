/* ${rollout}: n closed-loop periods of ${step} in one call (variant ${variant}).
 *
 * s        (${n_state}): the step state [${state_layout}]; updated in place to the state
 *          after the last valid step.
 * u_copy   (${u_copy_size}): the virtual copy's input ${u_copy_doc}.
 * noise    (${n_noise} n): ${noise_doc}.
 * ${constants_doc}, dt: the step's constant inputs (see ${step}).
 * every    (>= 1): record every this many steps (steps 0, every, 2 every, ...).
 * out      (${n_out} ceil(n / every)): the records, each taken at the start of its step
 *          [${record_layout}].
 * w, iw:   work arrays of at least ${sz_w} + ${n_state} + ${n_out} doubles and ${sz_iw} integers.
 *
 * Returns n when every step stayed finite. Otherwise it returns k, the number of valid steps
 * (their records are valid), and sets *reason: 1 the law's input became non-finite at step k, 2 the
 * plant state became non-finite after step k - 1, 3 the virtual copy became non-finite at step k,
 * 4 the step function reported an error at step k.${mission_reason} Reentrant: all state is in the arguments. */
CASADI_SYMBOL_EXPORT long long int ${rollout}(long long int n, casadi_real* s,
    const casadi_real* u_copy, const casadi_real* noise, ${constants_params},
    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, casadi_int* iw,
    int* reason) {
  const casadi_real* arg[${sz_arg}];
  casadi_real* res[${sz_res}];
  casadi_real* s_next = w;
  casadi_real* scratch = w + ${n_state};
  casadi_real* work = w + ${n_state} + ${n_out};
  long long int k;
  int i;
  *reason = 0;
  if (every < 1) { *reason = 4; return 0; }
  for (k = 0; k < n; ++k) {
    casadi_real* rec = (k % every == 0) ? out + ${n_out} * (k / every) : scratch;
    arg[0] = s; arg[1] = u_copy + ${u_stride} * k; arg[2] = noise + ${n_noise} * k;
    ${constants_assign}
    arg[${dt_at}] = &dt;
    res[0] = s_next; res[1] = rec;
    if (${step}(arg, res, iw, work, 0)) { *reason = 4; return k; }
    for (i = ${pose_at}; i < ${pose_at} + 12; ++i) if (!isfinite(rec[i])) { *reason = 3; return k; }
    for (i = ${u_raw_at}; i < ${u_raw_at} + ${n_u}; ++i) if (!isfinite(rec[i])) { *reason = 1; return k; }
    for (i = 0; i < 12; ++i) if (!isfinite(s_next[i])) { *reason = 2; return k + 1; }
    for (i = 0; i < ${n_state}; ++i) s[i] = s_next[i];${mission_exit}
  }
  return n;
}
