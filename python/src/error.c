/* mrt.Error: every failure of the C API, raised with the status name
 * (e.g. "MRT_INVALID_DIMENSIONS") and mrt_last_error()'s message. */
#include "mrt_py.h"
#include <stdarg.h>
#include <string.h>

PyObject *mrtpy_Error = NULL;

static const char error_doc[] =
    "A call into the mrt C API failed.\n\n"
    "Attributes: status (the status name, e.g. 'MRT_INVALID_DIMENSIONS'), code (its int value,\n"
    "OpenCL's where the meaning is the same) and message (mrt_last_error(): what was wrong).";

int mrtpy_error_init(PyObject *module) {
  mrtpy_Error = PyErr_NewExceptionWithDoc("mrt.Error", error_doc, PyExc_RuntimeError, NULL);
  if (!mrtpy_Error) return -1;
  Py_INCREF(mrtpy_Error);
  if (PyModule_AddObject(module, "Error", mrtpy_Error) < 0) {
    Py_DECREF(mrtpy_Error);
    return -1;
  }
  return 0;
}

/* "MRT_INVALID_VALUE: a NULL pointer ..." -> "MRT_INVALID_VALUE": the name is
 * what mrt_status_string() puts before its colon. */
static PyObject *status_name(mrt_status status) {
  const char *text = mrt_status_string(status);
  const char *colon = strchr(text, ':');
  if (strncmp(text, "MRT_", 4) != 0 || !colon) return PyUnicode_FromFormat("MRT_STATUS_%d", (int)status);
  return PyUnicode_FromStringAndSize(text, colon - text);
}

static PyObject *raise_with(mrt_status status, PyObject *message) {
  PyObject *name = status_name(status);
  PyObject *text = name ? PyUnicode_FromFormat("%U: %U", name, message) : NULL;
  PyObject *error = text ? PyObject_CallOneArg(mrtpy_Error, text) : NULL;
  if (error && PyObject_SetAttrString(error, "status", name) == 0) {
    PyObject *code = PyLong_FromLong((long)status);
    if (code && PyObject_SetAttrString(error, "code", code) == 0 &&
        PyObject_SetAttrString(error, "message", message) == 0)
      PyErr_SetObject(mrtpy_Error, error);
    Py_XDECREF(code);
  }
  Py_XDECREF(error);
  Py_XDECREF(text);
  Py_XDECREF(name);
  Py_DECREF(message);
  return NULL;
}

PyObject *mrtpy_raise_status(mrt_status status) {
  const char *detail = mrt_last_error();
  if (!detail || !*detail) {
    /* No message from the call: the status's own meaning, after its name. */
    const char *text = mrt_status_string(status);
    const char *colon = strchr(text, ':');
    detail = colon ? colon + 2 : text;
  }
  PyObject *message = PyUnicode_DecodeUTF8(detail, (Py_ssize_t)strlen(detail), "replace");
  return message ? raise_with(status, message) : NULL;
}

PyObject *mrtpy_raise_message(mrt_status status, const char *format, ...) {
  va_list args;
  va_start(args, format);
  PyObject *message = PyUnicode_FromFormatV(format, args);
  va_end(args);
  return message ? raise_with(status, message) : NULL;
}
