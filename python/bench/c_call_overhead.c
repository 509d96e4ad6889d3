/* The C side of bench_overhead.py: the same blank frames tracked from C,
 * timed the same way (wall clock around mrt_track_frame minus the call's
 * own mrt_timings.total_ms), so what the Python binding adds is the
 * difference of the two scripts' "overhead" columns.
 *
 *   cc -O2 -std=c11 python/bench/c_call_overhead.c -Iinclude -Lbuild/src -lmrt -o build/c_call_overhead
 *   LD_LIBRARY_PATH=build/src build/c_call_overhead [reps]
 */
#define _POSIX_C_SOURCE 200809L
#include <mrt/mrt.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_us(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec / 1e3;
}

static int by_value(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static int run(mrt_context *ctx, int side, int reps) {
  mrt_params p;
  mrt_params_default(&p);
  p.width = p.height = side;
  mrt_tracker *t;
  mrt_status s = mrt_tracker_create(ctx, &p, &t);
  if (s != MRT_SUCCESS) return fprintf(stderr, "%s: %s\n", mrt_status_string(s), mrt_last_error()), 1;
  size_t bytes = (size_t)side * side, n;
  uint8_t *frame = calloc(bytes, 1);
  mrt_pose *poses = malloc(sizeof(mrt_pose) * (size_t)p.max_robots);
  double *wall = malloc(sizeof(double) * reps), *over = malloc(sizeof(double) * reps);
  mrt_frame_info info;
  mrt_timings tm;
  for (int i = 0; i < 20 + reps; ++i) {
    double t0 = now_us();
    s = mrt_track_frame(t, frame, bytes, poses, (size_t)p.max_robots, &n, &info);
    double t1 = now_us();
    if (s != MRT_SUCCESS) return fprintf(stderr, "%s: %s\n", mrt_status_string(s), mrt_last_error()), 1;
    mrt_tracker_timings(t, &tm);
    if (i >= 20) wall[i - 20] = t1 - t0, over[i - 20] = (t1 - t0) - tm.total_ms * 1000.0;
  }
  qsort(wall, reps, sizeof(double), by_value);
  qsort(over, reps, sizeof(double), by_value);
  printf("%dx%d blank, from C %*s %10.1f %10.1f %12.2f %8.2f\n", side, side, side < 100 ? 22 : 18, "", wall[reps / 2],
         wall[reps / 2] - over[reps / 2], over[reps / 2], over[reps * 9 / 10]);
  free(wall), free(over), free(poses), free(frame);
  mrt_tracker_destroy(t);
  return 0;
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 2000;
  mrt_context *ctx;
  mrt_status s = mrt_context_create("pocl", &ctx);
  if (s != MRT_SUCCESS) return fprintf(stderr, "%s: %s\n", mrt_status_string(s), mrt_last_error()), 1;
  printf("%-44s %10s %10s %12s %8s\n", "case", "wall us", "C us", "overhead us", "p90 us");
  int rc = run(ctx, 64, reps) || run(ctx, 1024, reps);
  mrt_context_destroy(ctx);
  return rc;
}
