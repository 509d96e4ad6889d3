/* A frame object -> bytes laid out as the C API reads them (rows of
 * `stride` bytes). A 2-D uint8 array whose rows already are that is passed
 * as it is (no copy); any other layout (a strided view, a flipped one, a
 * Fortran-ordered array, a tracker stride other than the array's) is copied
 * row by row into the tracker's staging buffer (by mrtpy_frame_view_fill,
 * which needs no GIL, so the copy of a large frame does not stop other
 * threads). Any object with the buffer
 * protocol is read through numpy, so its dtype and shape are checked alike. */
#include "mrt_py.h"
#include <string.h>

void mrtpy_staging_free(mrtpy_staging *staging) {
  PyMem_RawFree(staging->data);
  staging->data = NULL;
  staging->size = 0;
}

int mrtpy_staging_reserve(mrtpy_staging *staging, size_t size) {
  if (staging->size >= size) return 0;
  uint8_t *grown = PyMem_RawRealloc(staging->data, size);
  if (!grown) {
    PyErr_NoMemory();
    return -1;
  }
  staging->data = grown;
  staging->size = size;
  return 0;
}

static PyArrayObject *as_array(PyObject *obj, const char *what) {
  if (PyArray_Check(obj)) {
    Py_INCREF(obj);
    return (PyArrayObject *)obj;
  }
  if (!PyObject_CheckBuffer(obj)) {
    PyErr_Format(PyExc_TypeError, "%s must be a 2-D uint8 numpy array or an object with the buffer protocol, not %.100s",
                 what, Py_TYPE(obj)->tp_name);
    return NULL;
  }
  /* Through a memoryview: bytes and bytearray become uint8 arrays instead of
   * numpy's 'S' scalars, and the buffer's own format decides the dtype. */
  PyObject *view = PyMemoryView_FromObject(obj);
  if (!view) return NULL;
  PyObject *arr = PyArray_FromAny(view, NULL, 0, 0, 0, NULL);
  Py_DECREF(view);
  return (PyArrayObject *)arr;
}

static void copy_rows(const PyArrayObject *a, int rows, int cols, uint8_t *dst, size_t stride) {
  const char *base = PyArray_BYTES((PyArrayObject *)a);
  const npy_intp row_step = PyArray_STRIDE((PyArrayObject *)a, 0), col_step = PyArray_STRIDE((PyArrayObject *)a, 1);
  for (int r = 0; r < rows; ++r) {
    const char *src = base + (npy_intp)r * row_step;
    uint8_t *out = dst + (size_t)r * stride;
    if (col_step == 1) {
      memcpy(out, src, (size_t)cols);
    } else {
      for (int c = 0; c < cols; ++c) out[c] = (uint8_t)src[(npy_intp)c * col_step];
    }
  }
}

int mrtpy_frame_view_acquire(PyObject *obj, int rows, int cols, size_t stride, const char *what,
                             mrtpy_staging *staging, size_t staging_offset, mrtpy_frame_view *out) {
  memset(out, 0, sizeof *out);
  PyArrayObject *a = as_array(obj, what);
  if (!a) return -1;
  if (PyArray_TYPE(a) != NPY_UINT8) {
    PyObject *dtype = PyObject_Str((PyObject *)PyArray_DESCR(a));
    PyErr_Format(PyExc_TypeError, "%s must hold uint8 pixels (the raw 8-bit Bayer mosaic), not %S", what,
                 dtype ? dtype : Py_None);
    Py_XDECREF(dtype);
    Py_DECREF(a);
    return -1;
  }
  const size_t need = stride * (size_t)(rows - 1) + (size_t)cols; /* what the C API reads */
  const int ndim = PyArray_NDIM(a);
  if (ndim == 1) {
    /* Raw bytes, rows of `stride`: the C API checks the size itself. */
    if (!PyArray_IS_C_CONTIGUOUS(a)) {
      PyArrayObject *c = (PyArrayObject *)PyArray_NewCopy(a, NPY_CORDER);
      Py_DECREF(a);
      if (!c) return -1;
      a = c;
    }
    const size_t have = (size_t)PyArray_NBYTES(a);
    out->array = a;
    out->bytes = (const uint8_t *)PyArray_DATA(a);
    out->stride = stride;
    out->size = have < need ? have : need;
    return 0;
  }
  if (ndim != 2 || PyArray_DIM(a, 0) != rows || PyArray_DIM(a, 1) != cols) {
    PyObject *shape = PyArray_IntTupleFromIntp(ndim, PyArray_DIMS(a));
    mrtpy_raise_message(MRT_INVALID_DIMENSIONS, "%s has shape %S; the tracker takes (height, width) = (%d, %d) uint8",
                        what, shape ? shape : Py_None, rows, cols);
    Py_XDECREF(shape);
    Py_DECREF(a);
    return -1;
  }
  out->array = a;
  out->stride = stride;
  out->size = need;
  if (PyArray_STRIDE(a, 1) == 1 && PyArray_STRIDE(a, 0) == (npy_intp)stride) {
    out->bytes = (const uint8_t *)PyArray_DATA(a);
    return 0;
  }
  if (mrtpy_staging_reserve(staging, staging_offset + stride * (size_t)rows) < 0) {
    mrtpy_frame_view_release(out);
    return -1;
  }
  out->copy_to = staging->data + staging_offset;
  out->rows = rows;
  out->cols = cols;
  out->bytes = out->copy_to;
  return 0;
}

void mrtpy_frame_view_fill(const mrtpy_frame_view *view) {
  if (view->copy_to) copy_rows(view->array, view->rows, view->cols, view->copy_to, view->stride);
}

void mrtpy_frame_view_release(mrtpy_frame_view *view) {
  Py_CLEAR(view->array);
  view->bytes = NULL;
}
