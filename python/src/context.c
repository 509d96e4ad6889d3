/* mrt.Context: one OpenCL device with its built kernels (mrt_context).
 * Trackers hold a reference to theirs, so a context lives until its last
 * tracker is gone, whatever order Python frees them in. */
#include "mrt_py.h"

PyObject *mrtpy_context_open(PyObject *spec) {
  const char *spec_text = NULL;
  if (spec && spec != Py_None) {
    if (!PyUnicode_Check(spec)) {
      PyErr_Format(PyExc_TypeError, "device must be a str (a device spec such as 'pocl') or an mrt.Context, not %.100s",
                   Py_TYPE(spec)->tp_name);
      return NULL;
    }
    spec_text = PyUnicode_AsUTF8(spec);
    if (!spec_text) return NULL;
  }
  mrtpy_context *self = PyObject_New(mrtpy_context, &mrtpy_ContextType);
  if (!self) return NULL;
  self->handle = NULL;
  mrt_status s;
  /* Finding the device and loading (or, on a cold cache, building) the
   * kernels takes from milliseconds to seconds: other threads run meanwhile. */
  Py_BEGIN_ALLOW_THREADS
  s = mrt_context_create(spec_text, &self->handle);
  Py_END_ALLOW_THREADS
  if (s != MRT_SUCCESS) {
    Py_DECREF(self);
    return mrtpy_raise_status(s);
  }
  return (PyObject *)self;
}

static PyObject *context_new(PyTypeObject *type, PyObject *args, PyObject *kwargs) {
  (void)type;
  static char *keywords[] = {"device", NULL};
  PyObject *spec = NULL;
  if (!PyArg_ParseTupleAndKeywords(args, kwargs, "|O:Context", keywords, &spec)) return NULL;
  if (!spec) {
    spec = PyUnicode_FromString("pocl");
    if (!spec) return NULL;
    PyObject *ctx = mrtpy_context_open(spec);
    Py_DECREF(spec);
    return ctx;
  }
  return mrtpy_context_open(spec);
}

static void context_dealloc(mrtpy_context *self) {
  if (self->handle) mrt_context_destroy(self->handle);
  Py_TYPE(self)->tp_free((PyObject *)self);
}

static PyObject *context_device_name(mrtpy_context *self, void *closure) {
  (void)closure;
  return PyUnicode_FromString(mrt_context_device_name(self->handle));
}

static PyObject *context_repr(mrtpy_context *self) {
  return PyUnicode_FromFormat("mrt.Context(%s)", mrt_context_device_name(self->handle));
}

static PyGetSetDef context_getset[] = {
    {"device_name", (getter)context_device_name, NULL, "'platform / device' of the context", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

PyTypeObject mrtpy_ContextType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "mrt.Context",
    .tp_basicsize = sizeof(mrtpy_context),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Context(device='pocl'): one OpenCL device and its built kernels.\n\n"
              "device is a spec of mrt_context_create ('cpu', 'gpu', 'pocl', 'N:M', a name, or None for\n"
              "$MRT_DEVICE). Pass it as Tracker(device=ctx) to share one device among trackers.",
    .tp_new = context_new,
    .tp_dealloc = (destructor)context_dealloc,
    .tp_repr = (reprfunc)context_repr,
    .tp_getset = context_getset,
};
