/* The installed header from C11 (issue 14): the version macros equal the
 * loaded library's mrt_version(), MRT_CHECK_VERSION compiles in #if, the
 * inline mrt_params_default records this program's struct sizes, and a
 * tracker made from an "old" params struct (smaller struct_size) works.
 * 1.1's entry points (mrt_cl.h, submit / collect) compile and link from C
 * and keep their statuses.
 * Plain C, no test framework: exit 0 when every check holds. */
#include <mrt/mrt.h>
#include <mrt/mrt_cl.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if !MRT_CHECK_VERSION(1, 0, 0)
#error "MRT_CHECK_VERSION(1, 0, 0) is false for a 1.x header"
#endif
#if !MRT_CHECK_VERSION(1, 1, 0)
#error "this header has the 1.1 entry points (mrt_cl.h, submit / collect)"
#endif
#if MRT_CHECK_VERSION(MRT_VERSION_MAJOR + 1, 0, 0)
#error "MRT_CHECK_VERSION says the header is newer than it is"
#endif

static int failures = 0;
static const uint8_t frame_none[1] = {0};
#define EXPECT(cond)                                               \
  do {                                                             \
    if (!(cond)) {                                                 \
      fprintf(stderr, "%s:%d: failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                  \
    }                                                              \
  } while (0)

int main(void) {
  int major = -1, minor = -1, patch = -1;
  mrt_version(&major, &minor, &patch);
  EXPECT(major == MRT_VERSION_MAJOR && minor == MRT_VERSION_MINOR && patch == MRT_VERSION_PATCH);
  EXPECT(strcmp(mrt_version_string(), MRT_VERSION_STRING) == 0);

  mrt_params p;
  mrt_params_default(&p);
  EXPECT(p.struct_size == sizeof(mrt_params));
  EXPECT(p.pose_size == sizeof(mrt_pose));
  EXPECT(p.frame_info_size == sizeof(mrt_frame_info));
  EXPECT(p.rejection_size == sizeof(mrt_rejection));
  EXPECT(p.timings_size == sizeof(mrt_timings));

  const char *spec = getenv("MRT_TEST_DEVICE");
  mrt_context *ctx = NULL;
  mrt_status s = mrt_context_create(spec ? spec : "pocl", &ctx);
  if (s != MRT_SUCCESS) {
    fprintf(stderr, "mrt_context_create: %s: %s\n", mrt_status_string(s), mrt_last_error());
    return 1;
  }
  /* An old program's params: a struct that ends before max_robots, all
   * bytes after it not its own. */
  unsigned char raw[sizeof(mrt_params)];
  memset(raw, 0xEE, sizeof raw);
  p.width = 128;
  p.height = 64;
  p.struct_size = offsetof(mrt_params, max_robots);
  memcpy(raw, &p, p.struct_size);
  mrt_tracker *t = NULL;
  s = mrt_tracker_create(ctx, (const mrt_params *)(const void *)raw, &t);
  if (s != MRT_SUCCESS) fprintf(stderr, "mrt_tracker_create: %s\n", mrt_last_error());
  EXPECT(s == MRT_SUCCESS);
  if (t) {
    unsigned char frame[128 * 64];
    memset(frame, 90, sizeof frame);
    size_t n = 99;
    EXPECT(mrt_tracker_warm_up(t) == MRT_SUCCESS);
    EXPECT(mrt_track_frame(t, frame, sizeof frame, NULL, 0, &n, NULL) == MRT_SUCCESS);
    EXPECT(n == 0);
    /* 1.1: submit / collect, in order and out of it. */
    EXPECT(mrt_tracker_submit(t, frame, sizeof frame) == MRT_SUCCESS);
    EXPECT(mrt_track_frame(t, frame, sizeof frame, NULL, 0, &n, NULL) == MRT_FRAMES_IN_FLIGHT);
    EXPECT(mrt_tracker_submit(t, frame, sizeof frame) == MRT_SUCCESS);
    EXPECT(mrt_tracker_submit(t, frame, sizeof frame) == MRT_PIPELINE_FULL);
    n = 99;
    EXPECT(mrt_tracker_collect(t, NULL, 0, &n, NULL) == MRT_SUCCESS && n == 0);
    EXPECT(mrt_tracker_collect(t, NULL, 0, &n, NULL) == MRT_SUCCESS && n == 0);
    EXPECT(mrt_tracker_collect(t, NULL, 0, &n, NULL) == MRT_PIPELINE_EMPTY);
    EXPECT(mrt_track_frame_cl(t, NULL, 0, NULL, 0, &n, NULL) == MRT_INVALID_VALUE);
    EXPECT(strstr(mrt_last_error(), "buffer is NULL") != NULL);
    EXPECT(mrt_tracker_submit(t, frame, sizeof frame) == MRT_SUCCESS);
    mrt_tracker_destroy(t); /* with a frame in flight */
  }
  mrt_context_destroy(ctx);
  {
    mrt_context *from_cl = NULL;
    EXPECT(mrt_context_create_from_cl(NULL, NULL, NULL, &from_cl) == MRT_INVALID_VALUE && from_cl == NULL);
    EXPECT(strstr(mrt_last_error(), "context is NULL") != NULL);
    EXPECT(mrt_tracker_submit(NULL, frame_none, 0) == MRT_INVALID_VALUE);
    EXPECT(MRT_PIPELINE_DEPTH >= 2);
  }
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  else printf("mrt %s: header and library agree\n", mrt_version_string());
  return failures ? 1 : 0;
}
