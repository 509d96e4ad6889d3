/* Embedding mrt the way another tracker would: through the installed header
 * and pkg-config, in plain C.
 *
 *   cc track_frame.c $(pkg-config --cflags --libs mrt) -o track_frame
 *   ./track_frame FRAME.pgm [RADIUS] [BAYER]
 *
 * Reads one binary PGM Bayer mosaic, tracks it on the default OpenCL device
 * and prints the poses as one JSON line (shared/MARKER.md). */
#include <mrt/mrt.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char *read_pgm(const char *path, int *w, int *h) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  int maxval = 0;
  unsigned char *data = NULL;
  if (fscanf(f, "P5 %d %d %d", w, h, &maxval) == 3 && maxval == 255 && *w > 0 && *h > 0 && *w <= 16384 &&
      *h <= 16384 && fgetc(f) != EOF) {
    size_t n = (size_t)*w * (size_t)*h;
    data = malloc(n);
    if (data && fread(data, 1, n, f) != n) {
      free(data);
      data = NULL;
    }
  }
  fclose(f);
  return data;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s FRAME.pgm [RADIUS] [BAYER]\n", argv[0]);
    return 2;
  }
  int w = 0, h = 0;
  unsigned char *frame = read_pgm(argv[1], &w, &h);
  if (!frame) {
    fprintf(stderr, "%s: not a readable 8-bit binary PGM\n", argv[1]);
    return 1;
  }
  mrt_params params;
  mrt_params_default(&params);
  params.width = w;
  params.height = h;
  if (argc > 2) params.radius_px = (float)atof(argv[2]);
  if (argc > 3 && mrt_bayer_parse(argv[3], &params.bayer) != MRT_SUCCESS) {
    fprintf(stderr, "%s\n", mrt_last_error());
    free(frame);
    return 2;
  }

  mrt_context *ctx = NULL;
  mrt_tracker *tracker = NULL;
  mrt_status s = mrt_context_create(NULL, &ctx);
  if (s == MRT_SUCCESS) s = mrt_tracker_create(ctx, &params, &tracker);
  /* Compile the kernels now (PoCL does at first launch) rather than in the
   * first frame's call. */
  if (s == MRT_SUCCESS) s = mrt_tracker_warm_up(tracker);
  size_t count = 0, capacity = 64;
  mrt_pose *poses = malloc(capacity * sizeof *poses);
  if (s == MRT_SUCCESS && poses) {
    s = mrt_track_frame(tracker, frame, (size_t)w * h, poses, capacity, &count, NULL);
    if (s == MRT_CAPACITY_TOO_SMALL) { /* grow to what the tracker asked for */
      capacity = count;
      mrt_pose *grown = realloc(poses, capacity * sizeof *poses);
      if (grown) {
        poses = grown;
        s = mrt_track_frame(tracker, frame, (size_t)w * h, poses, capacity, &count, NULL);
      }
    }
  }
  if (s != MRT_SUCCESS) {
    fprintf(stderr, "mrt %s: %s\n%s\n", mrt_version_string(), mrt_status_string(s), mrt_last_error());
  } else {
    printf("{\"frame\": 0, \"source\": \"%s\", \"device\": \"%s\", \"robots\": [", argv[1],
           mrt_context_device_name(ctx));
    for (size_t i = 0; i < count; ++i) {
      /* A robot whose pentagon is unreadable has a NaN heading: null in JSON. */
      char heading[32] = "null";
      if (poses[i].heading == poses[i].heading) snprintf(heading, sizeof heading, "%.4f", poses[i].heading);
      printf("%s{\"id\": %d, \"x\": %.3f, \"y\": %.3f, \"heading\": %s, \"confidence\": %.3f, \"radius\": %.2f}",
             i ? ", " : "", poses[i].id, poses[i].x, poses[i].y, heading, poses[i].confidence, poses[i].radius);
    }
    printf("]}\n");
  }
  free(poses);
  /* Either order: a tracker keeps its context's device and kernels alive. */
  mrt_context_destroy(ctx);
  mrt_tracker_destroy(tracker);
  free(frame);
  return s == MRT_SUCCESS ? 0 : 1;
}
