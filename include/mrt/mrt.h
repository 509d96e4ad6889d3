/*
 * mrt — multi-robot tracker: raw Bayer frames in, robot poses out, on OpenCL.
 *
 * Public C API. Everything is reached through opaque handles made by a
 * *_create call and released by the matching *_destroy call. Every call that
 * can fail returns an mrt_status; mrt_status_string() names it and
 * mrt_last_error() gives the detailed message of the calling thread's last
 * failure (for instance the list of OpenCL devices found when a device spec
 * matched none). Every call that returns an mrt_status sets that message
 * when it fails (MRT_CAPACITY_TOO_SMALL included) and clears it ("") when it
 * returns MRT_SUCCESS; calls that return no status leave it as it is.
 *
 * Thread safety:
 *  - mrt_status_string, mrt_version*, mrt_params_default, mrt_bayer_* are
 *    pure and may be called from any thread at any time.
 *  - mrt_last_error() is per thread (thread-local storage).
 *  - An mrt_context may be shared by several threads: creating and destroying
 *    trackers on one context from several threads at once is safe.
 *  - An mrt_tracker is NOT thread-safe: use one tracker per thread, or
 *    serialise calls on it yourself. Separate trackers (on the same or on
 *    different contexts) may be used from separate threads at once.
 *  - mrt_context_destroy may come before the destroy of its trackers: the
 *    context's device, queue and kernels live on until its last tracker is
 *    destroyed (the trackers keep it alive), only the handle is gone.
 *
 * Coordinates, the marker and the pose format follow mrt's marker contract,
 * installed with this header as share/doc/mrt/marker.md (docs/marker.md in
 * the source tree): x right, y down, centre of the top-left pixel at (0, 0);
 * heading = atan2(fy, fx) in (-pi, pi].
 *
 * Versions and binary compatibility (README.md, "Versions and ABI"): the
 * soname is libmrt.so.MAJOR; a minor version only adds (functions, enum
 * values, struct fields at the end of a struct); anything that would break
 * a program built against an older header of the same major bumps the major.
 * Structs grow without breaking older programs because the library learns
 * the caller's struct sizes from mrt_params (struct_size, pose_size, ...),
 * which mrt_params_default() fills in as the program was compiled.
 */
#ifndef MRT_MRT_H
#define MRT_MRT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* MRT_VERSION_MAJOR/MINOR/PATCH/STRING and MRT_CHECK_VERSION(major, minor,
 * patch), generated from meson.build. */
#include <mrt/mrt_version.h>

#if defined(_WIN32)
#define MRT_API __declspec(dllexport)
#elif defined(__GNUC__)
#define MRT_API __attribute__((visibility("default")))
#else
#define MRT_API
#endif

/* Status codes. Values that mean the same as an OpenCL error code have that
 * code's value (as CLBlast does), so a CL error seen inside the library is
 * passed on unchanged; mrt's own codes live at -2000 and below. */
typedef enum mrt_status {
  MRT_SUCCESS = 0,
  MRT_DEVICE_NOT_FOUND = -1,        /* CL_DEVICE_NOT_FOUND: no device matched the spec */
  MRT_DEVICE_NOT_AVAILABLE = -2,    /* CL_DEVICE_NOT_AVAILABLE */
  MRT_OUT_OF_RESOURCES = -5,        /* CL_OUT_OF_RESOURCES */
  MRT_OUT_OF_HOST_MEMORY = -6,      /* CL_OUT_OF_HOST_MEMORY */
  MRT_BUILD_PROGRAM_FAILURE = -11,  /* CL_BUILD_PROGRAM_FAILURE: kernels failed to build */
  MRT_INVALID_VALUE = -30,          /* CL_INVALID_VALUE: a NULL pointer or bad argument */
  MRT_INVALID_BINARY = -42,         /* CL_INVALID_BINARY: a program binary that does not fit */
  MRT_INVALID_BUFFER_SIZE = -61,    /* CL_INVALID_BUFFER_SIZE: a frame or tile buffer smaller than its
                                       image, stride * (height - 1) + width bytes */
  MRT_OPENCL_ERROR = -2000,         /* another OpenCL failure (see mrt_last_error) */
  MRT_INVALID_DIMENSIONS = -2001,   /* width/height zero, odd, too large, or stride < width */
  MRT_INVALID_BAYER_PATTERN = -2002,/* not one of GRBG, RGGB, BGGR, GBRG */
  MRT_INVALID_PARAMETER = -2003,    /* a tracker parameter out of range (see mrt_last_error) */
  MRT_CAPACITY_TOO_SMALL = -2004,   /* the pose array is too small; *count says how many are needed */
  MRT_IO_ERROR = -2005,             /* a file could not be read or written */
  MRT_INTERNAL_ERROR = -2006,       /* a bug in mrt: please report it with mrt_last_error() */
  /* Since 1.1: the order of mrt_tracker_submit / mrt_tracker_collect. */
  MRT_PIPELINE_EMPTY = -2007,       /* mrt_tracker_collect with no frame submitted and not yet collected */
  MRT_PIPELINE_FULL = -2008,        /* mrt_tracker_submit with MRT_PIPELINE_DEPTH frames in flight */
  MRT_FRAMES_IN_FLIGHT = -2009      /* a one-frame call (mrt_track_frame, _tiles, _warm_up) on a tracker
                                       with submitted frames not yet collected: collect them first */
} mrt_status;

/* The name of a status ("MRT_INVALID_VALUE") followed by a short meaning.
 * Never NULL; unknown values give "unknown mrt_status". */
MRT_API const char *mrt_status_string(mrt_status status);

/* Detailed message of the calling thread's last call that returned a status:
 * the failure's message, or "" when that call returned MRT_SUCCESS (or no
 * call has returned a status yet on this thread). Valid until the thread's
 * next call that returns a status. */
MRT_API const char *mrt_last_error(void);

/* Version of the library actually loaded (compare with MRT_VERSION_* of the
 * header the program was compiled against: the same major, and a minor at
 * least the header's, run it). */
MRT_API void mrt_version(int *major, int *minor, int *patch);
MRT_API const char *mrt_version_string(void);

/* ----------------------------------------------------------------------- */
/* Frames                                                                   */

/* Bayer mosaic layout, named by the colours of the top-left 2x2 block read
 * row by row. GRBG is the reference design's "G1 R / B G2". */
typedef enum mrt_bayer {
  MRT_BAYER_GRBG = 0,
  MRT_BAYER_RGGB = 1,
  MRT_BAYER_BGGR = 2,
  MRT_BAYER_GBRG = 3
} mrt_bayer;

/* "GRBG" etc. (case-insensitive) -> enum. MRT_INVALID_BAYER_PATTERN if unknown. */
MRT_API mrt_status mrt_bayer_parse(const char *name, mrt_bayer *out);
/* enum -> "GRBG" etc.; NULL for values outside the enum. */
MRT_API const char *mrt_bayer_name(mrt_bayer bayer);

typedef enum mrt_color { MRT_COLOR_RED = 0, MRT_COLOR_BLUE = 1 } mrt_color;

typedef enum mrt_detector {
  MRT_DETECTOR_CSW = 0, /* circle scanning window: cost independent of robot count */
  MRT_DETECTOR_CHT = 1  /* circular Hough transform: cost grows with edge pixels */
} mrt_detector;

/* An 8-bit HSV box in OpenCV's convention: H 0..179 (degrees / 2),
 * S 0..255, V 0..255. A hue range with h_low > h_high wraps through 0
 * (red: h_low = 170, h_high = 10 accepts 170..179 and 0..10). */
typedef struct mrt_hsv_range {
  uint8_t h_low, h_high;
  uint8_t s_low, s_high;
  uint8_t v_low, v_high;
} mrt_hsv_range;

/* The ring radii the decoder handles (mrt_params.radius_px, radius_min_px,
 * radius_max_px), in px: MRT_RADIUS_MIN_PX..MRT_RADIUS_MAX_PX at full
 * resolution (downscale = 0). Detection on the 2x downscaled frame
 * (downscale = 1, the default) needs radius_px >= MRT_RADIUS_MIN_DOWNSCALED_PX;
 * mrt_tracker_create refuses a smaller one with MRT_INVALID_PARAMETER naming
 * radius_px and downscale. */
#define MRT_RADIUS_MIN_PX 4.0f
#define MRT_RADIUS_MIN_DOWNSCALED_PX 8.0f
#define MRT_RADIUS_MAX_PX 200.0f
/* The default range of ring radii around radius_px: a lab's cameras hang
 * at slightly different heights and their lenses shrink rings towards the
 * image corners (a barrel lens 8 % short at a tile's edge: 0.70 x at its
 * corner), so rings from 0.68 to 1.25 x radius_px are all found. */
#define MRT_RADIUS_RANGE_LOW 0.68f
#define MRT_RADIUS_RANGE_HIGH 1.25f

/* Tracker parameters. Always start from mrt_params_default(), which sets the
 * defaults given after each field, then change what differs.
 *
 * The first five fields are the sizes of the public structs as the program
 * was compiled; mrt_params_default() sets them (sizeof of this header's
 * structs) and a program leaves them alone. With them a library newer than
 * the header reads only the mrt_params fields within struct_size (later
 * fields take their defaults) and writes only pose_size bytes per pose (the
 * pose array's element stride), frame_info_size bytes of mrt_frame_info,
 * rejection_size per mrt_rejection and timings_size of mrt_timings. A size
 * below its MRT_*_MIN_SIZE, above this library's struct, or not a multiple
 * of 4 gives MRT_INVALID_PARAMETER naming the field (a struct zeroed by hand
 * instead of mrt_params_default() has struct_size 0). */
typedef struct mrt_params {
  size_t struct_size;    /* sizeof(mrt_params) */
  size_t pose_size;      /* sizeof(mrt_pose) */
  size_t frame_info_size;/* sizeof(mrt_frame_info) */
  size_t rejection_size; /* sizeof(mrt_rejection) */
  size_t timings_size;   /* sizeof(mrt_timings) */
  int width;            /* arena frame width in px; no default (0): must be set, even */
  int height;           /* arena frame height in px; no default (0): must be set, even */
  int stride;           /* bytes per row of the frame; 0 (default) means width */
  mrt_bayer bayer;      /* MRT_BAYER_GRBG */
  float radius_px;      /* outer ring radius R at full resolution, MRT_RADIUS_MIN_PX..MRT_RADIUS_MAX_PX
                           (from MRT_RADIUS_MIN_DOWNSCALED_PX with downscale = 1), or 0: estimated from
                           the first frame with rings in it (mrt_frame_info.radius_px says what is
                           used): 13.0 */
  int num_colors;       /* ring colours to look for, 1 (red) or 2 (red, blue): 1 */
  mrt_hsv_range colors[2]; /* red {160,20, 70,255, 40,255}; blue {95,135, 70,255, 40,255}: wide
                              enough for a camera's white balance +-30 %, blur and 0.4 x exposure */
  int downscale;        /* 1: detect on the 2x downscaled frame (faster; radius_px from
                           MRT_RADIUS_MIN_DOWNSCALED_PX), 0: full res: 1 */
  mrt_detector detector;/* MRT_DETECTOR_CSW */
  int votes;            /* points on the detection circle, 16 or 32: 16 */
  int vote_threshold;   /* votes needed for a centre candidate; 0 = 62.5 % of votes: 0 */
  int sobel_threshold;  /* edge where the 1/8-normalised gradient >= this (1..255): 32 */
  int sobel_exact;      /* 1: sqrt(Gx^2+Gy^2), 0: |Gx|+|Gy|: 0 */
  float cluster_distance; /* Chebyshev linking distance in full-res px; 0 = 0.8 R: 0 */
  int max_robots;       /* most poses one call reports (1..65536): 1024 */
  int max_candidates;   /* centre candidates kept per frame (1024..16M): 262144 */
  int decode_threads;   /* threads for per-robot decoding; 0 = all cores: 0 */
  float radius_min_px;  /* smallest ring radius reported, px; 0 = MRT_RADIUS_RANGE_LOW x radius_px: 0 */
  float radius_max_px;  /* largest ring radius reported, px; 0 = MRT_RADIUS_RANGE_HIGH x radius_px: 0 */
  int unique_ids;       /* 1: each ID is on one robot at most, so two robots read as one ID are at
                           least one misread: one read twice as surely as each other keeps it, the other(s)
                           become MRT_ID_UNKNOWN (mrt_frame_info.id_conflicts); and a robot whose
                           cells leave a few IDs, all but one held surely by other robots of the
                           frame, carries that one (mrt_frame_info.ids_by_elimination); 0: IDs
                           repeat: 1 */
  int white_balance;    /* 1: automatic white balance per region: each frame, channel gains (R and B
                           relative to G) are measured per region of a white_balance_cols x
                           white_balance_rows grid over the frame from its neutral floor (grey world,
                           so a camera whose rings are not found at all is corrected on its first
                           frame), and the ring colours are read through them; gains within 4 % of 1
                           are taken as 1. 0: the frame's colours as they are: 1 */
  int white_balance_cols; /* regions across the frame, 1..MRT_WHITE_BALANCE_MAX_REGIONS: 2 (the
                           2 x 2 camera tiles; region sides are rounded up to 64 px) */
  int white_balance_rows; /* regions down the frame, 1..MRT_WHITE_BALANCE_MAX_REGIONS: 2 */
} mrt_params;

/* The most white balance regions per side (mrt_params.white_balance_cols, _rows). */
#define MRT_WHITE_BALANCE_MAX_REGIONS 16

/* The smallest struct sizes the library takes (mrt_params.struct_size etc.):
 * the fields every version has had. */
#define MRT_PARAMS_MIN_SIZE (offsetof(mrt_params, height) + sizeof(int))
#define MRT_POSE_MIN_SIZE (2 * sizeof(float))       /* x, y */
#define MRT_FRAME_INFO_MIN_SIZE sizeof(uint32_t)    /* flags */
#define MRT_REJECTION_MIN_SIZE (2 * sizeof(float))  /* x, y */
#define MRT_TIMINGS_MIN_SIZE sizeof(double)         /* upload_ms */

/* The defaults, for a params struct of struct_size bytes (its size in the
 * header the caller was compiled with): the fields within struct_size are
 * set (bytes past this library's own struct are zeroed), struct_size is
 * recorded, and pose_size etc. are this library's sizes. Call it through
 * mrt_params_default(), which then records the caller's struct sizes.
 * Does nothing when params is NULL or struct_size < MRT_PARAMS_MIN_SIZE. */
MRT_API void mrt_params_default_sized(mrt_params *params, size_t struct_size);

/* ----------------------------------------------------------------------- */
/* Devices: what mrt_context_create can open.                               */

typedef enum mrt_device_kind {
  MRT_DEVICE_KIND_OTHER = 0,
  MRT_DEVICE_KIND_CPU = 1,
  MRT_DEVICE_KIND_GPU = 2,
  MRT_DEVICE_KIND_ACCELERATOR = 3 /* FPGAs and other CL_DEVICE_TYPE_ACCELERATOR */
} mrt_device_kind;

/* One OpenCL device. Names longer than their field are cut to fit
 * (always NUL-terminated). */
typedef struct mrt_device_info {
  char spec[32];          /* "N:M": mrt_context_create(spec) opens this device */
  char platform[128];     /* platform name, as the driver gives it */
  char device[128];       /* device name */
  mrt_device_kind kind;
  int platform_index;     /* N of spec: platforms in enumeration order */
  int device_index;       /* M of spec: the platform's devices in order */
} mrt_device_info;

/* The smallest element size mrt_device_list_sized takes (spec only). */
#define MRT_DEVICE_INFO_MIN_SIZE 32

/* Every OpenCL device of every platform, in enumeration order, as elements
 * info_size bytes apart (sizeof(mrt_device_info) as the caller was
 * compiled; only that much of each is written). Fills out[0 .. min(*count,
 * capacity)) and sets *count to the number of devices; MRT_CAPACITY_TOO_SMALL
 * when capacity < *count, so capacity 0 (out may then be NULL) asks how
 * many. No platform at all is MRT_SUCCESS with *count 0. Call it through
 * mrt_device_list(). */
MRT_API mrt_status mrt_device_list_sized(mrt_device_info *out, size_t capacity, size_t *count,
                                         size_t info_size);
static inline mrt_status mrt_device_list(mrt_device_info *out, size_t capacity, size_t *count) {
  return mrt_device_list_sized(out, capacity, count, sizeof(mrt_device_info));
}

/* ----------------------------------------------------------------------- */
/* Context: one OpenCL device, its queue and its built kernels.             */

typedef struct mrt_context mrt_context;

/* spec picks the device:
 *   "cpu", "gpu", "accelerator"  first device of that type;
 *   "pocl"                        the PoCL platform;
 *   "N" or "N:M"                  platform N (device M) in enumeration order;
 *   "binary:FILE", or a path      a program binary (an .aocx for FPGAs) made
 *   with a '/' in it ("./k.bin",  by tools/mrt-clc, with its FILE.mrtmeta
 *   "/opt/k.aocx")                record beside it; a binary whose record
 *                                 names another kernel source, device, driver
 *                                 or build options is refused with
 *                                 MRT_INVALID_BINARY, a file that does not
 *                                 exist or cannot be read with MRT_IO_ERROR
 *                                 naming it;
 *   any other text                a case-insensitive substring of the
 *                                 platform or device name (never a file, even
 *                                 where a file of that name exists in the
 *                                 working directory: "pocl" is PoCL).
 * NULL or "" reads the environment variable MRT_DEVICE (the same spec), and
 * if that is unset takes the first GPU, else the first device found.
 * Kernels built from source are kept in an on-disk program cache keyed by
 * device, driver, kernel source and options, so later start-ups skip the
 * build: $MRT_PROGRAM_CACHE names its folder ("off" disables it), default
 * $XDG_CACHE_HOME/mrt or ~/.cache/mrt.
 * When nothing matches: MRT_DEVICE_NOT_FOUND, and mrt_last_error() lists the
 * platforms and devices that were found. */
MRT_API mrt_status mrt_context_create(const char *spec, mrt_context **out);
/* Releases the handle. Trackers made from it keep working: the device,
 * queue and kernels are freed with the last of them. */
MRT_API void mrt_context_destroy(mrt_context *ctx);
/* "platform / device" of the context; valid while the context lives. */
MRT_API const char *mrt_context_device_name(const mrt_context *ctx);

/* ----------------------------------------------------------------------- */
/* Tracker                                                                  */

typedef struct mrt_tracker mrt_tracker;

/* A robot whose ring was found is reported even when the rest of its marker
 * cannot be read: its id is MRT_ID_UNKNOWN when a barcode cell is ambiguous
 * (a wrong ID is worse than an unknown one), and its heading is NaN when the
 * pentagon cannot be read. */
#define MRT_ID_UNKNOWN (-1)

typedef struct mrt_pose {
  float x, y;        /* ring centre, arena pixels, sub-pixel */
  float heading;     /* radians in (-pi, pi], MARKER.md convention; NaN when unreadable */
  int id;            /* 0..63 for red rings, 64..127 for blue rings; MRT_ID_UNKNOWN when unreadable */
  mrt_color color;   /* ring colour */
  float confidence;  /* 0..1: how well the marker model fits (1 = perfect); lower without id or heading */
  float radius;      /* fitted outer ring radius, px (lens and camera height show here) */
  /* Since 1.1: the field pose, from a tracker given a rig calibration
   * (mrt_tracker_set_calibration, mrt_track_cameras); NaN, NaN, NaN, -1, 0
   * from mrt_track_frame and mrt_track_tiles. x, y above are then pixels
   * of camera `camera`'s own image. */
  float field_x, field_y; /* mm on the markers' plane, field frame of marker.md (origin at the
                             arena centre, z up) */
  float field_heading;    /* rad in (-pi, pi], counter-clockwise from field +x; NaN when unreadable */
  int camera;             /* the id (mrt_camera_calibration.id) of the camera whose pixels x, y are */
  uint32_t camera_mask;   /* bit k set for each camera k of the rig (its index in the calibration's
                             array) that saw the robot: two or more bits for a robot in an overlap,
                             reported once, its field pose fused from each */
} mrt_pose;

/* Flags of the last tracking call (mrt_frame_info.flags). */
#define MRT_FLAG_CANDIDATES_SATURATED 0x1u /* more candidates than max_candidates: some were dropped */
#define MRT_FLAG_ROBOTS_TRUNCATED 0x2u     /* more robots than max_robots: the least confident were dropped */
#define MRT_FLAG_RADIUS_UNKNOWN 0x4u       /* radius_px = 0 and no ring seen yet to measure it from */

/* Why a candidate cluster was not reported as a robot. */
typedef enum mrt_reject_reason {
  MRT_REJECT_NO_RING = 0,       /* no ring edge around the cluster (clutter, or the wrong colours) */
  MRT_REJECT_RING_FAINT,        /* a ring too faint against the noise (exposure, colours) */
  MRT_REJECT_RING_OUTSIDE,      /* the ring lies mostly outside the frame */
  MRT_REJECT_RING_BROKEN,       /* too few rays found the ring's edge (occluded, torn up) */
  MRT_REJECT_RADIUS,            /* ring radius outside radius_min_px..radius_max_px (wrong radius_px?) */
  MRT_REJECT_RING_WIDTH,        /* ring band too thin or too wide for a marker (a filled shape) */
  MRT_REJECT_RING_SHAPE,        /* not round enough: axis ratio below 0.65, or ragged edges */
  MRT_REJECT_DISC_COLOURED,     /* the disc inside the ring has the ring's colour (a solid disc) */
  MRT_REJECT_NO_CONTRAST,       /* no black and white inside the ring (blank, or far out of focus) */
  MRT_REJECT_NOT_A_MARKER,      /* black and white inside, but no marker's pattern */
  MRT_REJECT_DUPLICATE,         /* the same robot as another cluster's, closer than 0.5 R */
  MRT_REJECT_OTHER,             /* outside the frame, colour not configured, bad input */
  MRT_REJECT_REASONS            /* the number of reasons */
} mrt_reject_reason;

/* "no ring" etc.; NULL for values outside the enum. */
MRT_API const char *mrt_reject_reason_name(mrt_reject_reason reason);

typedef struct mrt_frame_info {
  uint32_t flags;          /* MRT_FLAG_* */
  uint32_t candidates;     /* centre candidates the detector found (may exceed max_candidates) */
  uint32_t clusters;       /* candidate clusters examined */
  uint32_t robots;         /* robots decoded (before the caller's capacity) */
  uint32_t rejected[MRT_REJECT_REASONS]; /* clusters not reported, per reason */
  uint32_t unknown_ids;    /* robots reported with id MRT_ID_UNKNOWN (a barcode cell was ambiguous) */
  uint32_t unknown_headings; /* robots reported with a NaN heading (the pentagon was unreadable) */
  uint32_t id_conflicts;   /* of unknown_ids: read as an ID another robot in the frame held as well */
  float radius_px;         /* the radius_px the frame was tracked with (the estimate when it was 0) */
  float radius_median_px;  /* median fitted radius of the frame's robots, 0 if none */
  uint32_t ids_by_elimination; /* robots whose ID the cells left to a few, all but one held by other
                                  robots of the frame (unique_ids): they carry that one, with a
                                  confidence that counts the ID as unread */
  uint32_t white_balanced_regions; /* white balance regions whose gains were not 1 (0 when off) */
  float white_balance_gains[3];    /* the largest correction of the frame: R, G, B gains of the region
                                      whose gains are furthest from 1 (1, 1, 1 when none) */
  uint32_t overlap_merged;         /* since 1.1, mrt_track_cameras: sightings merged into another
                                      camera's (a robot seen by n cameras counts n - 1); 0 otherwise */
} mrt_frame_info;

/* One rejected cluster of the last tracking call, for drawing and
 * diagnosis (mrt-replay --explain). */
typedef struct mrt_rejection {
  float x, y;              /* where the decoder looked (refined where it got that far), arena px */
  float radius;            /* fitted ring radius, px, or 0 when no ring was fitted */
  mrt_reject_reason reason;
  mrt_color color;
} mrt_rejection;

/* Per-stage times of the last call that tracked a frame, in milliseconds.
 * Device stages come from OpenCL profiling events; host stages from a
 * steady clock. */
typedef struct mrt_timings {
  double upload_ms;     /* host -> device copy of the mosaic */
  double segment_ms;    /* debayer + HSV + colour mask (+ downscale) */
  double sobel_ms;      /* Sobel + threshold */
  double detect_ms;     /* CSW or CHT votes (CSW: with its candidate list) */
  double compact_ms;    /* candidate list compaction after CHT, and the counter reset */
  double readback_ms;   /* candidate list device -> host */
  double cluster_ms;    /* host: graph clustering, chained clusters split on the decode threads */
  double decode_ms;     /* host: pose decoding of every cluster */
  double total_ms;      /* wall time of the whole call */
} mrt_timings;

/* The defaults and this header's struct sizes (see mrt_params): inline, so
 * that the sizes are those the calling program was compiled with. */
static inline void mrt_params_default(mrt_params *params) {
  mrt_params_default_sized(params, sizeof(mrt_params));
  if (params) {
    params->pose_size = sizeof(mrt_pose);
    params->frame_info_size = sizeof(mrt_frame_info);
    params->rejection_size = sizeof(mrt_rejection);
    params->timings_size = sizeof(mrt_timings);
  }
}

/* Creates a tracker on ctx: device buffers for the frame size and its own
 * command queue. The kernels were built (or loaded from the program cache)
 * with the context, but creation does not launch them, and an OpenCL
 * driver may compile a kernel for the device at its first launch (PoCL
 * does: seconds per kernel on a cold cache), so the first frame is slow
 * unless mrt_tracker_warm_up() ran first.
 * Bad parameters give
 * MRT_INVALID_DIMENSIONS, MRT_INVALID_BAYER_PATTERN or MRT_INVALID_PARAMETER
 * with a message naming the field.
 * On a context whose program binary holds the streaming (FPGA) form of the
 * kernels (an .aocx, or mrt-clc --stream for PoCL) the tracker runs that
 * form. Its compile-time sizes must match params: width, radius_px (the
 * circle it makes), votes and downscale; otherwise MRT_INVALID_BINARY, with
 * a message naming the binary's value and params'. Height, Bayer pattern,
 * colours and thresholds are free. The streaming form has one detector, the
 * circle scanning window (MRT_DETECTOR_CHT gives the same scores). Trackers
 * of one FPGA context share its one pipeline: their frames take turns. */
MRT_API mrt_status mrt_tracker_create(mrt_context *ctx, const mrt_params *params,
                                      mrt_tracker **out);
/* Frees the tracker; with frames submitted and not collected it first waits
 * for their device work (mrt_tracker_submit). */
MRT_API void mrt_tracker_destroy(mrt_tracker *tracker);

/* Launches every kernel the tracker uses once, on a blank frame of its size,
 * so that a driver that compiles kernels at their first launch (PoCL) does
 * so now and the first real frame is as fast as the rest. Optional: without
 * it the first tracking call compiles them. Leaves what the tracker reports
 * (poses, mrt_frame_info, rejections, timings) as it was; later frames track
 * exactly as without it. A tracker with radius_px = 0 warms up the detector
 * of its first radius guess. MRT_INVALID_VALUE for a NULL tracker; an OpenCL
 * failure gives its status. */
MRT_API mrt_status mrt_tracker_warm_up(mrt_tracker *tracker);

/* Tracks one arena frame: `frame` holds height rows of `stride` bytes
 * (params.stride), `size` is the number of bytes readable at `frame`:
 * at least stride * (height - 1) + width (the last row needs no padding),
 * else MRT_INVALID_BUFFER_SIZE; more is fine and is not read.
 * Fills poses[0 .. min(*count, capacity)) sorted by id then x, and sets
 * *count to the number of robots found. If capacity < *count the call
 * returns MRT_CAPACITY_TOO_SMALL after filling `capacity` poses (the most
 * confident ones), so the caller can grow its array and knows by how much.
 * MRT_CAPACITY_TOO_SMALL still tracked the frame: info, rejections and
 * timings are that frame's, as after MRT_SUCCESS. poses is an array of
 * elements params.pose_size bytes apart (sizeof(mrt_pose) as compiled);
 * it may be NULL when capacity is 0. info may be NULL. A call that fails
 * otherwise leaves info, rejections and timings as they were. */
MRT_API mrt_status mrt_track_frame(mrt_tracker *tracker, const uint8_t *frame, size_t size,
                                   mrt_pose *poses, size_t capacity, size_t *count,
                                   mrt_frame_info *info);

/* As mrt_track_frame, for four camera tiles laid 2 x 2 (0 top-left,
 * 1 top-right, 2 bottom-left, 3 bottom-right), each width/2 x height/2 of
 * the tracker's parameters, with `tile_stride` bytes per row and `tile_size`
 * readable bytes each: at least tile_stride * (height/2 - 1) + width/2, else
 * MRT_INVALID_BUFFER_SIZE; more is fine and is not read. The caller does not merge them: the tiles are copied
 * straight into their quadrant of the device frame, so robots on a seam are
 * seen whole, once. width/2 and height/2 must be even. */
MRT_API mrt_status mrt_track_tiles(mrt_tracker *tracker, const uint8_t *const tiles[4],
                                   size_t tile_stride, size_t tile_size, mrt_pose *poses,
                                   size_t capacity, size_t *count, mrt_frame_info *info);

/* Asynchronous tracking (since 1.1): one tracker keeps a frame on the
 * device while the host decodes the one before it. mrt_tracker_submit
 * measures the frame's white balance and enqueues its detection; it does
 * not wait for the device, and it does not copy the frame: the device and
 * the decoder read it where it lies, so it must stay valid and unchanged
 * until the mrt_tracker_collect that reports it returns (or the tracker is
 * destroyed), as a camera's grab buffer does until it is given back. mrt_tracker_collect waits for the oldest submitted
 * frame's detection, decodes it and reports it exactly as mrt_track_frame
 * would have (the same poses in the same order, info, and from then on its
 * rejections and timings; timings.total_ms runs from its submit to its
 * collect). Frames come back in the order they were submitted. The usual
 * loop keeps two in flight:
 *
 *   mrt_tracker_submit(t, f[0], size);
 *   for (i = 0; i < n; ++i) {
 *     if (i + 1 < n) mrt_tracker_submit(t, f[i + 1], size);  // on the device ...
 *     mrt_tracker_collect(t, poses, cap, &count, &info);     // ... while frame i decodes
 *   }
 *
 * At most MRT_PIPELINE_DEPTH frames are in flight (submitted, not yet
 * collected): one more is MRT_PIPELINE_FULL, a collect with none is
 * MRT_PIPELINE_EMPTY, and mrt_track_frame, mrt_track_tiles or
 * mrt_tracker_warm_up with any in flight is MRT_FRAMES_IN_FLIGHT; none of
 * them changes the pipeline. A collect that returns MRT_CAPACITY_TOO_SMALL
 * keeps its frame at the head of the pipeline (the next collect reports it
 * again), so the caller can grow its array; any other failure of a collect
 * drops its frame. mrt_tracker_destroy with frames in flight waits for
 * their device work and frees them. With radius_px = 0, a frame submitted
 * before the radius is known is tracked in full by its submit (as
 * mrt_track_frame would) and only reported by its collect. */
#define MRT_PIPELINE_DEPTH 2

/* `frame` and `size` as for mrt_track_frame. MRT_PIPELINE_FULL when
 * MRT_PIPELINE_DEPTH frames are in flight. */
MRT_API mrt_status mrt_tracker_submit(mrt_tracker *tracker, const uint8_t *frame, size_t size);
/* The oldest submitted frame's poses, count and info, as mrt_track_frame
 * gives them; MRT_PIPELINE_EMPTY when no frame is in flight. */
MRT_API mrt_status mrt_tracker_collect(mrt_tracker *tracker, mrt_pose *poses, size_t capacity, size_t *count,
                                       mrt_frame_info *info);

/* ----------------------------------------------------------------------- */
/* Calibrated cameras: poses in field millimetres (since 1.1)              */
/*
 * A rig of 1..MRT_MAX_CAMERAS calibrated cameras looking at the field, in
 * OpenCV's conventions: a field point X (mm; marker.md's field frame,
 * origin at the arena centre, z up) is x_cam = R(rvec) X + tvec in a
 * camera's frame, then goes through OpenCV's distortion model and the
 * camera matrix to pixels. The rig file (docs/calibration.md) holds the
 * same numbers; the tools read it (libmrt reads no files and has no OpenCV).
 */
#define MRT_MAX_CAMERAS 16

typedef struct mrt_camera_calibration {
  int id;                  /* the camera's number, >= 0, unique in the rig (mrt_pose.camera) */
  int image_width;         /* px: the size of the frames mrt_track_cameras gets from this camera; */
  int image_height;        /* even, as any mrt frame */
  double camera_matrix[9]; /* row-major: fx skew cx / 0 fy cy / 0 0 1; fx, fy > 0; skew is not
                              used, as OpenCV's projectPoints and undistortPoints do not use it */
  int distortion_count;    /* 4, 5 or 8 terms of distortion[] */
  double distortion[8];    /* OpenCV's order k1 k2 p1 p2 [k3 [k4 k5 k6]]; the rest is not read */
  double rvec[3];          /* Rodrigues vector, field -> camera */
  double tvec[3];          /* mm, field -> camera */
} mrt_camera_calibration;

typedef struct mrt_rig_calibration {
  size_t struct_size;      /* sizeof(mrt_rig_calibration): mrt_rig_calibration_init sets it */
  size_t camera_size;      /* sizeof(mrt_camera_calibration): the stride of cameras[] */
  double marker_height_mm; /* the markers' plane above the floor, finite, >= 0 */
  double marker_radius_mm; /* the ring's outer radius, > 0 */
  size_t camera_count;     /* 1..MRT_MAX_CAMERAS */
  const mrt_camera_calibration *cameras; /* camera_count elements camera_size bytes apart */
} mrt_rig_calibration;

/* The smallest struct sizes taken: the fields of 1.1, the first version. */
#define MRT_RIG_CALIBRATION_MIN_SIZE sizeof(mrt_rig_calibration)
#define MRT_CAMERA_CALIBRATION_MIN_SIZE sizeof(mrt_camera_calibration)

/* Zeroes *rig and sets its struct sizes as the program was compiled. */
static inline void mrt_rig_calibration_init(mrt_rig_calibration *rig) {
  if (!rig) return;
  const mrt_rig_calibration zero = {0, 0, 0.0, 0.0, 0, NULL};
  *rig = zero;
  rig->struct_size = sizeof(mrt_rig_calibration);
  rig->camera_size = sizeof(mrt_camera_calibration);
}

/* Gives the tracker a rig (copied: the caller's structs may go after the
 * call). Each camera gets its own detector for its image size, looking for
 * rings of the radius the calibration predicts for it (marker_radius_mm at
 * its focal length and distance from the markers' plane, where its optical
 * axis meets the plane; the tracker's radius_px is not used, its
 * radius_min_px/radius_max_px are, where set), with the tracker's other
 * params. A later call replaces the rig. MRT_INVALID_VALUE for a NULL
 * tracker, rig or cameras; MRT_INVALID_PARAMETER, with a message naming the
 * field (e.g. "cameras[2].camera_matrix: fx is 0, must be > 0"), for bad
 * struct sizes, a camera count outside 1..MRT_MAX_CAMERAS, repeated ids, an
 * odd or zero image size, a non-finite number, a distortion_count other
 * than 4, 5 or 8, a camera not above the markers' plane, or a ring radius
 * that comes out outside the range the decoder handles. A failed call
 * leaves the tracker's rig as it was. */
MRT_API mrt_status mrt_tracker_set_calibration(mrt_tracker *tracker, const mrt_rig_calibration *rig);

/* Tracks one frame per camera of the tracker's rig, frame_count of them
 * (the rig's camera_count), frames[i] from cameras[i]: strides[i] bytes
 * per row (strides may be NULL: each its camera's image_width), sizes[i]
 * readable bytes (at least stride * (image_height - 1) + image_width, else
 * MRT_INVALID_BUFFER_SIZE naming the frame). Each camera's frame is its own
 * view (clusters never link across two cameras' pixels); every ring is
 * mapped to the markers' plane (undistorted centre and heading point, the
 * camera ray intersected with z = marker_height_mm); a robot seen by two or
 * more cameras is reported once, its field pose the mean of theirs weighted
 * by each ring's margin from its image border and its confidence, and its
 * x, y, radius and camera those of the camera where it sits furthest inside.
 * Poses are sorted by id then field x; capacity, count, info and
 * MRT_CAPACITY_TOO_SMALL as for mrt_track_frame (info's counts summed over
 * the cameras, robots after the merge, overlap_merged set, radius_px the
 * cameras' mean; ids_by_elimination counts the cameras' sightings before
 * the merge, id_conflicts those and, with unique_ids, the robots after it
 * that two cameras read as one ID at two places of the field: neither keeps
 * it, the cameras' evidence being their own). Rejections are every camera's, in camera order, in its
 * pixels; timings the sums over the cameras. MRT_INVALID_VALUE for a
 * tracker without a rig or a frame_count that is not the rig's. */
MRT_API mrt_status mrt_track_cameras(mrt_tracker *tracker, const uint8_t *const frames[], const size_t strides[],
                                     const size_t sizes[], size_t frame_count, mrt_pose *poses, size_t capacity,
                                     size_t *count, mrt_frame_info *info);

/* The clusters rejected by the last call that tracked a frame (or the
 * frame the last mrt_tracker_collect reported), up to
 * capacity of them (elements params.rejection_size bytes apart);
 * *count is set to how many there were. MRT_CAPACITY_TOO_SMALL when
 * capacity < *count (the first capacity are filled). */
MRT_API mrt_status mrt_tracker_rejections(const mrt_tracker *tracker, mrt_rejection *out, size_t capacity,
                                          size_t *count);

/* Per-stage times of the tracker's last call that tracked a frame (one
 * that returned MRT_SUCCESS or MRT_CAPACITY_TOO_SMALL, mrt_tracker_collect
 * included); params.timings_size
 * bytes of *out are written. MRT_INVALID_VALUE before the first such call. */
MRT_API mrt_status mrt_tracker_timings(const mrt_tracker *tracker, mrt_timings *out);

/* ----------------------------------------------------------------------- */
/* Filter: tracks over time                                                 */
/*
 * A multi-robot filter on the poses of successive frames: one
 * constant-velocity Kalman filter per track on x, y and heading (heading
 * wrapped), global association of each frame's poses to the tracks, an ID
 * voted over recent frames, tracks that coast through missed detections.
 * It works in the units of the poses it is given: arena pixels from
 * mrt_track_frame, or the caller's own (field mm) when it maps them first;
 * the speed, acceleration and noise parameters are in the same units.
 * Defaults are in pixels for the nominal marker (R = 13 px for a 10 cm
 * marker, so 260 px per metre) on robots of 1-2 m/s.
 *
 * A filter is NOT thread-safe (one per thread, or serialise calls); it
 * needs no context and no device.
 */

typedef struct mrt_filter mrt_filter;

/* Always start from mrt_filter_params_default(), which sets the defaults
 * given after each field and, like mrt_params_default(), the struct sizes
 * the program was compiled with: the library reads only the fields within
 * struct_size (later ones take their defaults), reads poses pose_size bytes
 * apart (of which the fields within pose_size) and writes tracks
 * track_size bytes apart, so structs can grow without breaking older
 * programs. A size below its MRT_FILTER_*_MIN_SIZE or above this library's
 * struct, or not a multiple of 4, is MRT_INVALID_PARAMETER naming it. */
typedef struct mrt_filter_params {
  size_t struct_size;        /* sizeof(mrt_filter_params) */
  size_t pose_size;          /* sizeof(mrt_pose): the stride of mrt_filter_update's poses */
  size_t track_size;         /* sizeof(mrt_track): the stride of mrt_filter_tracks' array */
  /* Gating: a pose can continue a track only where a robot can get to. */
  double max_speed;          /* units/s; 700 px/s = 2.7 m/s at 260 px/m. Bounds a new track's first step */
  double max_acceleration;   /* units/s^2; 20000 px/s^2 = 77 m/s^2: a bump's, not a drive's (a robot
                                bouncing off a wall at 1.2 m/s reverses within a 30 fps frame): the
                                largest departure from the predicted path, a t^2 / 2 after t unseen,
                                at most the predicted step plus max_speed's step */
  double gate_sigmas;        /* 4: the gate adds this many standard deviations of the prediction */
  /* The Kalman model. */
  double position_noise;     /* units; 0.15 px: a pose's RMS error per axis (decoder, blur) */
  double heading_noise;      /* rad; 0.02 (1.1 deg): a heading's RMS error */
  double acceleration_noise; /* units/s^2; 800 px/s^2 = 3 m/s^2: RMS acceleration (process noise) */
  double angular_acceleration_noise; /* rad/s^2; 40: RMS angular acceleration */
  /* Track life. */
  double coast_s;            /* 0.5: a confirmed track unseen this long ends (visibility falls to 0) */
  double tentative_coast_s;  /* 0.1: the same for a track not yet confirmed */
  int confirm_hits;          /* 3: poses that make a track confirmed */
  size_t max_tracks;         /* 1024: new poses start no track past this many */
  /* IDs. */
  double id_memory_s;        /* 1.0: time constant of the ID vote's memory */
  double id_min_support;     /* 0.5: summed confidence an ID needs before a track reports it */
  double id_switch_ratio;    /* 2.0: a track's ID changes only to an ID with this many times its support */
  double id_mismatch_cost;   /* 9: association cost (as a squared Mahalanobis distance) of a pose whose
                                read ID differs from the track's */
} mrt_filter_params;

/* One track (mrt_filter_tracks). */
typedef struct mrt_track {
  uint32_t track;      /* track number: stays with its robot for the track's life, never reused */
  int id;              /* voted ID, MRT_ID_UNKNOWN until one has support (or while a better
                          supported track holds it) */
  mrt_color color;     /* ring colour */
  float x, y;          /* filtered position at the last update's timestamp, units of the poses */
  float heading;       /* filtered heading, rad in (-pi, pi]; NaN until a pose had a heading */
  float vx, vy;        /* velocity, units/s */
  float omega;         /* angular velocity, rad/s (0 without heading) */
  float visibility;    /* 1 when seen at the last update, falling linearly to 0 at the coast time */
  float age_s;         /* since the track's first pose */
  float since_seen_s;  /* since its last pose (0 when seen at the last update) */
  uint32_t hits;       /* poses the track took */
  int confirmed;       /* 1 once it took confirm_hits poses */
  float id_support;    /* the reported ID's vote, summed decayed confidence (0 without ID) */
} mrt_track;

/* The smallest sizes the filter takes: the three size fields; a pose up to
 * its confidence (what the filter reads); a track up to its colour. */
#define MRT_FILTER_PARAMS_MIN_SIZE (3 * sizeof(size_t))
#define MRT_FILTER_POSE_MIN_SIZE (offsetof(mrt_pose, confidence) + sizeof(float))
#define MRT_FILTER_TRACK_MIN_SIZE (offsetof(mrt_track, color) + sizeof(mrt_color))

/* The documented defaults above, for a params struct of struct_size bytes
 * (its size in the caller's header; bytes past this library's struct are
 * zeroed); pose_size and track_size are this library's sizes. Call it
 * through mrt_filter_params_default(). Does nothing when params is NULL or
 * struct_size < MRT_FILTER_PARAMS_MIN_SIZE. */
MRT_API void mrt_filter_params_default_sized(mrt_filter_params *params, size_t struct_size);
/* The defaults and this header's struct sizes: inline, so that the sizes
 * are those the calling program was compiled with. */
static inline void mrt_filter_params_default(mrt_filter_params *params) {
  mrt_filter_params_default_sized(params, sizeof(mrt_filter_params));
  if (params) {
    params->pose_size = sizeof(mrt_pose);
    params->track_size = sizeof(mrt_track);
  }
}
/* MRT_INVALID_PARAMETER, with a message naming the field, for a value out of
 * range (every length, speed, noise and time > 0 and finite, below bounds
 * far past any robot's (the message names them; times <= 3600 s);
 * confirm_hits >= 1; max_tracks >= 1; id_switch_ratio >= 1; costs >= 0). */
MRT_API mrt_status mrt_filter_create(const mrt_filter_params *params, mrt_filter **out);
MRT_API void mrt_filter_destroy(mrt_filter *filter);
/* One frame's poses (count of them; poses may be NULL when count is 0),
 * taken at timestamp_s (seconds, any origin, increasing from call to call).
 * Every pose is checked before the filter changes: a NaN, infinite or
 * |value| > 1e7 x or y, an infinite heading (NaN is "no heading"), an id outside -1..127, a
 * confidence outside 0..1 or a colour outside the enum give
 * MRT_INVALID_VALUE naming the pose and field; a timestamp not after the
 * last one MRT_INVALID_VALUE naming timestamp_s. */
MRT_API mrt_status mrt_filter_update(mrt_filter *filter, const mrt_pose *poses, size_t count,
                                     double timestamp_s);
/* The tracks after the last update, by track number, up to capacity of them;
 * *count is set to how many there are. MRT_CAPACITY_TOO_SMALL when
 * capacity < *count (the first capacity are filled). */
MRT_API mrt_status mrt_filter_tracks(const mrt_filter *filter, mrt_track *out, size_t capacity,
                                     size_t *count);

#ifdef __cplusplus
}
#endif

#endif /* MRT_MRT_H */
