/* The C API's result structs as Python objects: mrt_pose and mrt_rejection
 * as numpy structured arrays (the dtypes are declared in mrt/__init__.py and
 * checked here against the compiler's sizeof/offsetof before any use), and
 * mrt_frame_info / mrt_timings as dicts. */
#include "mrt_py.h"
#include <stddef.h>
#include <string.h>

static PyArray_Descr *pose_descr = NULL;
static PyArray_Descr *rejection_descr = NULL;

typedef struct struct_field {
  const char *name;
  size_t offset, size;
} struct_field;

#define MEMBER(type, name) {#name, offsetof(type, name), sizeof(((type *)0)->name)}
static const struct_field pose_fields[] = {
    MEMBER(mrt_pose, x),          MEMBER(mrt_pose, y),          MEMBER(mrt_pose, heading),
    MEMBER(mrt_pose, id),         MEMBER(mrt_pose, color),      MEMBER(mrt_pose, confidence),
    MEMBER(mrt_pose, radius),     MEMBER(mrt_pose, field_x),    MEMBER(mrt_pose, field_y),
    MEMBER(mrt_pose, field_heading), MEMBER(mrt_pose, camera),  MEMBER(mrt_pose, camera_mask),
};
static const struct_field rejection_fields[] = {
    MEMBER(mrt_rejection, x),      MEMBER(mrt_rejection, y),     MEMBER(mrt_rejection, radius),
    MEMBER(mrt_rejection, reason), MEMBER(mrt_rejection, color),
};
#undef MEMBER

static PyObject *layout(const struct_field *fields, size_t count, size_t itemsize) {
  PyObject *offsets = PyDict_New();
  for (size_t i = 0; offsets && i < count; ++i) {
    PyObject *v = Py_BuildValue("(nn)", (Py_ssize_t)fields[i].offset, (Py_ssize_t)fields[i].size);
    if (!v || PyDict_SetItemString(offsets, fields[i].name, v) < 0) Py_CLEAR(offsets);
    Py_XDECREF(v);
  }
  if (!offsets) return NULL;
  return Py_BuildValue("{s:n,s:N}", "itemsize", (Py_ssize_t)itemsize, "fields", offsets);
}

PyObject *mrtpy_pose_layout(void) {
  return layout(pose_fields, sizeof pose_fields / sizeof pose_fields[0], sizeof(mrt_pose));
}

PyObject *mrtpy_rejection_layout(void) {
  return layout(rejection_fields, sizeof rejection_fields / sizeof rejection_fields[0], sizeof(mrt_rejection));
}

/* The dtype must be the C struct byte for byte: same itemsize, and each C
 * member a field of the same name, offset and size (results are memcpy'd). */
static int check_dtype(PyObject *obj, const char *cname, const struct_field *fields, size_t count, size_t itemsize,
                       PyArray_Descr **out) {
  PyArray_Descr *descr = NULL;
  if (!PyArray_DescrConverter(obj, &descr)) return -1;
  if ((size_t)PyDataType_ELSIZE(descr) != itemsize) {
    PyErr_Format(PyExc_ImportError, "mrt: the %s dtype is %zd bytes, the C struct %zu (mrt.h and mrt/__init__.py disagree)",
                 cname, (Py_ssize_t)PyDataType_ELSIZE(descr), itemsize);
    Py_DECREF(descr);
    return -1;
  }
  PyObject *dtype_fields = PyDataType_FIELDS(descr);
  for (size_t i = 0; i < count; ++i) {
    PyObject *entry = dtype_fields ? PyDict_GetItemString(dtype_fields, fields[i].name) : NULL;
    PyArray_Descr *ftype = entry ? (PyArray_Descr *)PyTuple_GetItem(entry, 0) : NULL;
    Py_ssize_t off = entry ? PyLong_AsSsize_t(PyTuple_GetItem(entry, 1)) : -1;
    if (!ftype || off != (Py_ssize_t)fields[i].offset || (size_t)PyDataType_ELSIZE(ftype) != fields[i].size) {
      PyErr_Clear();
      PyErr_Format(PyExc_ImportError, "mrt: the %s dtype's field '%s' is not at offset %zu with %zu bytes as in mrt.h",
                   cname, fields[i].name, fields[i].offset, fields[i].size);
      Py_DECREF(descr);
      return -1;
    }
  }
  Py_XSETREF(*out, descr);
  return 0;
}

int mrtpy_records_set_dtypes(PyObject *pose_dtype, PyObject *rejection_dtype) {
  if (check_dtype(pose_dtype, "mrt_pose", pose_fields, sizeof pose_fields / sizeof pose_fields[0], sizeof(mrt_pose),
                  &pose_descr) < 0)
    return -1;
  return check_dtype(rejection_dtype, "mrt_rejection", rejection_fields,
                     sizeof rejection_fields / sizeof rejection_fields[0], sizeof(mrt_rejection), &rejection_descr);
}

PyArray_Descr *mrtpy_pose_descr(void) { return pose_descr; }
PyArray_Descr *mrtpy_rejection_descr(void) { return rejection_descr; }

PyObject *mrtpy_reject_reason_names(void) {
  PyObject *list = PyList_New(MRT_REJECT_REASONS);
  for (int i = 0; list && i < MRT_REJECT_REASONS; ++i) {
    const char *name = mrt_reject_reason_name((mrt_reject_reason)i);
    PyObject *s = PyUnicode_FromString(name ? name : "?");
    if (!s) {
      Py_CLEAR(list);
      break;
    }
    PyList_SET_ITEM(list, i, s);
  }
  return list;
}

static int set_u32(PyObject *dict, const char *key, uint32_t v) {
  PyObject *o = PyLong_FromUnsignedLong(v);
  int rc = o ? PyDict_SetItemString(dict, key, o) : -1;
  Py_XDECREF(o);
  return rc;
}

static int set_double(PyObject *dict, const char *key, double v) {
  PyObject *o = PyFloat_FromDouble(v);
  int rc = o ? PyDict_SetItemString(dict, key, o) : -1;
  Py_XDECREF(o);
  return rc;
}

static int set_flag(PyObject *dict, const char *key, int on) {
  return PyDict_SetItemString(dict, key, on ? Py_True : Py_False);
}

PyObject *mrtpy_frame_info_to_dict(const mrt_frame_info *info) {
  PyObject *d = PyDict_New();
  PyObject *rejected = PyDict_New();
  if (!d || !rejected) goto fail;
  for (int i = 0; i < MRT_REJECT_REASONS; ++i) {
    const char *name = mrt_reject_reason_name((mrt_reject_reason)i);
    if (set_u32(rejected, name ? name : "?", info->rejected[i]) < 0) goto fail;
  }
  if (set_u32(d, "flags", info->flags) < 0 ||
      set_flag(d, "candidates_saturated", info->flags & MRT_FLAG_CANDIDATES_SATURATED) < 0 ||
      set_flag(d, "robots_truncated", info->flags & MRT_FLAG_ROBOTS_TRUNCATED) < 0 ||
      set_flag(d, "radius_unknown", info->flags & MRT_FLAG_RADIUS_UNKNOWN) < 0 ||
      set_u32(d, "candidates", info->candidates) < 0 || set_u32(d, "clusters", info->clusters) < 0 ||
      set_u32(d, "robots", info->robots) < 0 || PyDict_SetItemString(d, "rejected", rejected) < 0 ||
      set_u32(d, "unknown_ids", info->unknown_ids) < 0 || set_u32(d, "unknown_headings", info->unknown_headings) < 0 ||
      set_u32(d, "id_conflicts", info->id_conflicts) < 0 || set_double(d, "radius_px", info->radius_px) < 0 ||
      set_double(d, "radius_median_px", info->radius_median_px) < 0 ||
      set_u32(d, "ids_by_elimination", info->ids_by_elimination) < 0 ||
      set_u32(d, "white_balanced_regions", info->white_balanced_regions) < 0 ||
      set_u32(d, "overlap_merged", info->overlap_merged) < 0)
    goto fail;
  PyObject *gains = Py_BuildValue("(ddd)", (double)info->white_balance_gains[0], (double)info->white_balance_gains[1],
                                  (double)info->white_balance_gains[2]);
  if (!gains || PyDict_SetItemString(d, "white_balance_gains", gains) < 0) {
    Py_XDECREF(gains);
    goto fail;
  }
  Py_DECREF(gains);
  Py_DECREF(rejected);
  return d;
fail:
  Py_XDECREF(rejected);
  Py_XDECREF(d);
  return NULL;
}

PyObject *mrtpy_timings_to_dict(const mrt_timings *t) {
  PyObject *d = PyDict_New();
  if (!d) return NULL;
  if (set_double(d, "upload_ms", t->upload_ms) < 0 || set_double(d, "segment_ms", t->segment_ms) < 0 ||
      set_double(d, "sobel_ms", t->sobel_ms) < 0 || set_double(d, "detect_ms", t->detect_ms) < 0 ||
      set_double(d, "compact_ms", t->compact_ms) < 0 || set_double(d, "readback_ms", t->readback_ms) < 0 ||
      set_double(d, "cluster_ms", t->cluster_ms) < 0 || set_double(d, "decode_ms", t->decode_ms) < 0 ||
      set_double(d, "total_ms", t->total_ms) < 0) {
    Py_DECREF(d);
    return NULL;
  }
  return d;
}
