/* C-side timing loop for `make bench`: calls a generated function n times on its buffers and
 * returns the elapsed wall time in nanoseconds, so "C alone" excludes every Python overhead. */
#include <time.h>

typedef int (*casadi_fn)(const double**, double**, long long int*, double*, int);

double glider_time_calls(casadi_fn fn, const double** arg, double** res, long long int* iw,
                         double* w, long long int n) {
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (long long int i = 0; i < n; ++i) fn(arg, res, iw, w, 0);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  return (double)(t1.tv_sec - t0.tv_sec) * 1e9 + (double)(t1.tv_nsec - t0.tv_nsec);
}
