/* A rig calibration given from Python (a dict as mrt.read_rig returns it,
 * with the rig file's keys: docs/calibration.md) as the C API's
 * mrt_rig_calibration. Only the shape is checked here (keys present,
 * numbers where numbers go, array lengths); the values are the library's to
 * check (mrt_tracker_set_calibration names the bad field). */
#include "mrt_py.h"
#include <limits.h>
#include <string.h>

/* `n` doubles of obj (any nesting: a 3 x 3 list or array flattens to 9); a
 * count of 0 takes 4, 5 or 8 (distortion), written to *count. */
static int read_doubles(PyObject *obj, const char *what, int camera, double *out, int n, int *count) {
  PyArrayObject *a = (PyArrayObject *)PyArray_FROMANY(obj, NPY_DOUBLE, 0, 0, NPY_ARRAY_IN_ARRAY | NPY_ARRAY_FORCECAST);
  if (!a) {
    PyErr_Clear();
    PyErr_Format(PyExc_TypeError, "rig: cameras[%d].%s must be numbers", camera, what);
    return -1;
  }
  const npy_intp size = PyArray_SIZE(a);
  const int ok = n ? size == n : (size == 4 || size == 5 || size == 8);
  if (!ok) {
    if (n)
      PyErr_Format(PyExc_TypeError, "rig: cameras[%d].%s has %zd numbers, needs %d", camera, what, (Py_ssize_t)size, n);
    else
      PyErr_Format(PyExc_TypeError, "rig: cameras[%d].%s has %zd numbers, needs 4, 5 or 8", camera, what,
                   (Py_ssize_t)size);
    Py_DECREF(a);
    return -1;
  }
  memcpy(out, PyArray_DATA(a), sizeof(double) * (size_t)size);
  if (count) *count = (int)size;
  Py_DECREF(a);
  return 0;
}

/* dict[key] (a new reference: a mapping other than a dict may make the
 * value on the fly), or NULL with KeyError naming it. */
static PyObject *member(PyObject *dict, const char *key, const char *where) {
  PyObject *v = PyMapping_Check(dict) ? PyMapping_GetItemString(dict, key) : NULL;
  if (!v) {
    PyErr_Clear();
    PyErr_Format(PyExc_KeyError, "rig: %s has no '%s'", where, key);
  }
  return v;
}

static int read_int(PyObject *dict, const char *key, const char *where, int *out) {
  PyObject *v = member(dict, key, where);
  if (!v) return -1;
  const long x = PyLong_AsLong(v);
  Py_DECREF(v);
  if (x == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    PyErr_Format(PyExc_TypeError, "rig: %s.%s must be an integer", where, key);
    return -1;
  }
  if (x < INT_MIN || x > INT_MAX) {
    PyErr_Format(PyExc_ValueError, "rig: %s.%s = %ld is out of range", where, key, x);
    return -1;
  }
  *out = (int)x;
  return 0;
}

static int read_double(PyObject *dict, const char *key, const char *where, double *out) {
  PyObject *v = member(dict, key, where);
  if (!v) return -1;
  const double x = PyFloat_AsDouble(v);
  Py_DECREF(v);
  if (x == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    PyErr_Format(PyExc_TypeError, "rig: %s.%s must be a number", where, key);
    return -1;
  }
  *out = x;
  return 0;
}

/* read_doubles of camera `camera`'s member `key`. */
static int read_camera_doubles(PyObject *cam, const char *key, const char *where, int camera, double *out, int n,
                               int *count) {
  PyObject *v = member(cam, key, where);
  if (!v) return -1;
  const int rc = read_doubles(v, key, camera, out, n, count);
  Py_DECREF(v);
  return rc;
}

int mrtpy_rig_from_object(PyObject *obj, mrtpy_rig *out) {
  memset(out, 0, sizeof *out);
  mrt_rig_calibration_init(&out->rig);
  if (read_double(obj, "marker_height_mm", "the rig", &out->rig.marker_height_mm) < 0 ||
      read_double(obj, "marker_radius_mm", "the rig", &out->rig.marker_radius_mm) < 0)
    return -1;
  PyObject *cameras = member(obj, "cameras", "the rig");
  if (!cameras) return -1;
  PyObject *seq = PySequence_Fast(cameras, "rig: cameras must be a list of camera dicts");
  Py_DECREF(cameras);
  if (!seq) return -1;
  const Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
  if (n < 1 || n > MRT_MAX_CAMERAS) {
    PyErr_Format(PyExc_ValueError, "rig: cameras has %zd entries, needs 1..%d", n, MRT_MAX_CAMERAS);
    Py_DECREF(seq);
    return -1;
  }
  for (Py_ssize_t i = 0; i < n; ++i) {
    PyObject *cam = PySequence_Fast_GET_ITEM(seq, i);
    mrt_camera_calibration *c = &out->cameras[i];
    char where[32];
    PyOS_snprintf(where, sizeof where, "cameras[%d]", (int)i);
    if (read_int(cam, "id", where, &c->id) < 0 || read_int(cam, "image_width", where, &c->image_width) < 0 ||
        read_int(cam, "image_height", where, &c->image_height) < 0 ||
        read_camera_doubles(cam, "camera_matrix", where, (int)i, c->camera_matrix, 9, NULL) < 0 ||
        read_camera_doubles(cam, "distortion_coefficients", where, (int)i, c->distortion, 0, &c->distortion_count) < 0 ||
        read_camera_doubles(cam, "rvec", where, (int)i, c->rvec, 3, NULL) < 0 ||
        read_camera_doubles(cam, "tvec", where, (int)i, c->tvec, 3, NULL) < 0) {
      Py_DECREF(seq);
      return -1;
    }
  }
  Py_DECREF(seq);
  out->rig.camera_count = (size_t)n;
  out->rig.cameras = out->cameras;
  return 0;
}
