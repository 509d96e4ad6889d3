/* The _mrt extension: shared declarations of its units.
 *
 * Every unit includes this header. numpy's C API table lives in module.c
 * (MRTPY_DEFINE_NUMPY_API there); the other units see it through
 * PY_ARRAY_UNIQUE_SYMBOL, as numpy documents for multi-file extensions. */
#ifndef MRT_PY_H
#define MRT_PY_H

/* Python.h before any system header, as CPython requires: every unit
 * includes this header first. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL mrtpy_ARRAY_API
#ifndef MRTPY_DEFINE_NUMPY_API
#define NO_IMPORT_ARRAY
#endif
#include <numpy/arrayobject.h>

#include <mrt/mrt.h>

/* error.c: mrt.Error, raised with the status name and mrt_last_error(). */
extern PyObject *mrtpy_Error;
int mrtpy_error_init(PyObject *module);
/* Raises mrt.Error for a failed C call, with mrt_last_error() as its message
 * (read on the calling thread, right after the call). Returns NULL. */
PyObject *mrtpy_raise_status(mrt_status status);
/* Raises mrt.Error for input the binding itself refuses before any C call
 * (a frame of the wrong shape), with the status that the C API uses for
 * the same fault. Returns NULL. */
PyObject *mrtpy_raise_message(mrt_status status, const char *format, ...);

/* params.c: Tracker keywords <-> mrt_params, field by field by name. */
/* Sets params (already from mrt_params_default) from the keywords of
 * kwargs; 0 on success, -1 with an exception naming the keyword. */
int mrtpy_params_set_from_kwargs(mrt_params *params, PyObject *kwargs);
PyObject *mrtpy_params_to_dict(const mrt_params *params);

/* records.c: the C API's result structs as Python objects. */
int mrtpy_records_set_dtypes(PyObject *pose_dtype, PyObject *rejection_dtype);
PyArray_Descr *mrtpy_pose_descr(void);      /* borrowed; NULL before set */
PyArray_Descr *mrtpy_rejection_descr(void); /* borrowed; NULL before set */
PyObject *mrtpy_pose_layout(void);          /* {"itemsize": sizeof, "offsets": {field: offsetof}} */
PyObject *mrtpy_rejection_layout(void);
PyObject *mrtpy_frame_info_to_dict(const mrt_frame_info *info);
PyObject *mrtpy_timings_to_dict(const mrt_timings *timings);
PyObject *mrtpy_reject_reason_names(void);

/* frame_view.c: a frame object -> bytes laid out as the C API reads them. */
typedef struct mrtpy_frame_view {
  PyArrayObject *array;  /* the frame as a numpy array (owned reference) */
  const uint8_t *bytes;  /* what the C API reads: the array's data, or staging */
  size_t stride;         /* bytes per row at `bytes` */
  size_t size;           /* readable bytes at `bytes` that the call needs */
  uint8_t *copy_to;      /* staging to copy the array into first (== bytes), or NULL: no copy */
  int rows, cols;        /* of the copy */
} mrtpy_frame_view;

/* A growable scratch buffer for frames that must be copied (non-contiguous
 * views, a stride other than the tracker's). */
typedef struct mrtpy_staging {
  uint8_t *data;
  size_t size;
} mrtpy_staging;

/* Views `obj` (a 2-D uint8 array of rows x cols, or a 1-D buffer of bytes
 * laid out with `stride`) as C-API input; copies it into staging at
 * `staging_offset` when its layout is not rows of `stride` contiguous bytes.
 * `what` names the argument in messages ("frame", "tiles[2]").
 * 0 on success, -1 with TypeError or mrt.Error set. The copy itself is
 * left to mrtpy_frame_view_fill. */
int mrtpy_frame_view_acquire(PyObject *obj, int rows, int cols, size_t stride, const char *what,
                             mrtpy_staging *staging, size_t staging_offset, mrtpy_frame_view *out);
/* Copies the frame into staging where acquire said so; touches no Python
 * object, so it runs with the GIL released (the view holds the array). */
void mrtpy_frame_view_fill(const mrtpy_frame_view *view);
void mrtpy_frame_view_release(mrtpy_frame_view *view);
/* Grows staging to at least size bytes (never shrinks, so views into it
 * stay valid once reserved). 0, or -1 with MemoryError. */
int mrtpy_staging_reserve(mrtpy_staging *staging, size_t size);
void mrtpy_staging_free(mrtpy_staging *staging);

/* rig.c: a rig calibration from a Python dict (the rig file's keys). */
typedef struct mrtpy_rig {
  mrt_rig_calibration rig; /* cameras points into cameras[] below */
  mrt_camera_calibration cameras[MRT_MAX_CAMERAS];
} mrtpy_rig;
/* 0, or -1 with KeyError / TypeError / ValueError naming the member. */
int mrtpy_rig_from_object(PyObject *obj, mrtpy_rig *out);

/* context.c and tracker.c: the two handle types. */
typedef struct mrtpy_context {
  PyObject_HEAD
  mrt_context *handle;
} mrtpy_context;

extern PyTypeObject mrtpy_ContextType;
extern PyTypeObject mrtpy_TrackerType;
/* A new Context for a device spec (str or None). */
PyObject *mrtpy_context_open(PyObject *spec);

#endif /* MRT_PY_H */
