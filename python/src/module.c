/* The _mrt extension module: its types, mrt.Error, and the module-level
 * calls of the C API (version, defaults, struct layouts, reason names). */
#define MRTPY_DEFINE_NUMPY_API
#include "mrt_py.h"

static PyObject *py_version(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  return PyUnicode_FromString(mrt_version_string());
}

static PyObject *py_default_params(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  mrt_params p;
  mrt_params_default(&p);
  return mrtpy_params_to_dict(&p);
}

static PyObject *py_pose_layout(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  return mrtpy_pose_layout();
}

static PyObject *py_rejection_layout(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  return mrtpy_rejection_layout();
}

static PyObject *py_reject_reasons(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  return mrtpy_reject_reason_names();
}

static PyObject *py_set_dtypes(PyObject *m, PyObject *args) {
  (void)m;
  PyObject *pose, *rejection;
  if (!PyArg_ParseTuple(args, "OO:_set_dtypes", &pose, &rejection)) return NULL;
  if (mrtpy_records_set_dtypes(pose, rejection) < 0) return NULL;
  Py_RETURN_NONE;
}

static const char *device_kind_name(mrt_device_kind kind) {
  switch (kind) {
    case MRT_DEVICE_KIND_CPU: return "cpu";
    case MRT_DEVICE_KIND_GPU: return "gpu";
    case MRT_DEVICE_KIND_ACCELERATOR: return "accelerator";
    default: return "other";
  }
}

static PyObject *py_devices(PyObject *m, PyObject *unused) {
  (void)m, (void)unused;
  size_t count = 0;
  mrt_status s = mrt_device_list(NULL, 0, &count);
  if (s != MRT_SUCCESS && s != MRT_CAPACITY_TOO_SMALL) return mrtpy_raise_status(s);
  mrt_device_info *info = count ? PyMem_Calloc(count, sizeof *info) : NULL;
  if (count && !info) return PyErr_NoMemory();
  size_t filled = count;
  if (count) {
    s = mrt_device_list(info, count, &filled);
    if (s != MRT_SUCCESS) {
      PyMem_Free(info);
      return mrtpy_raise_status(s);
    }
  }
  PyObject *out = PyList_New(0);
  for (size_t i = 0; out && i < filled; ++i) {
    PyObject *d = Py_BuildValue("{s:s,s:s,s:s,s:s,s:i,s:i}", "spec", info[i].spec, "platform", info[i].platform,
                                "device", info[i].device, "kind", device_kind_name(info[i].kind),
                                "platform_index", info[i].platform_index, "device_index", info[i].device_index);
    if (!d || PyList_Append(out, d) < 0) Py_CLEAR(out);
    Py_XDECREF(d);
  }
  PyMem_Free(info);
  return out;
}

static PyMethodDef module_methods[] = {
    {"devices", py_devices, METH_NOARGS,
     "devices() -> list of dicts (spec, platform, device, kind, platform_index, device_index): every\n"
     "OpenCL device (mrt_device_list); Tracker(device=d['spec']) opens one."},
    {"version", py_version, METH_NOARGS, "version() -> the linked libmrt's version string (mrt_version_string)"},
    {"default_params", py_default_params, METH_NOARGS,
     "default_params() -> dict of every mrt_params field as mrt_params_default() sets it"},
    {"pose_layout", py_pose_layout, METH_NOARGS,
     "pose_layout() -> {'itemsize': sizeof(mrt_pose), 'fields': {name: (offsetof, sizeof)}} as the compiler laid it"},
    {"rejection_layout", py_rejection_layout, METH_NOARGS, "as pose_layout(), for mrt_rejection"},
    {"reject_reasons", py_reject_reasons, METH_NOARGS,
     "reject_reasons() -> the mrt_reject_reason names, indexed by value (mrt_reject_reason_name)"},
    {"_set_dtypes", py_set_dtypes, METH_VARARGS,
     "_set_dtypes(pose_dtype, rejection_dtype): the result dtypes, checked against the C structs"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module_def = {
    PyModuleDef_HEAD_INIT, "mrt._mrt", "The C API of libmrt, thinly bound (use the mrt package).", -1,
    module_methods,        NULL,       NULL,
    NULL,                  NULL,
};

PyMODINIT_FUNC PyInit__mrt(void) {
  import_array();
  if (PyType_Ready(&mrtpy_ContextType) < 0 || PyType_Ready(&mrtpy_TrackerType) < 0) return NULL;
  PyObject *m = PyModule_Create(&module_def);
  if (!m) return NULL;
  if (mrtpy_error_init(m) < 0) goto fail;
  Py_INCREF(&mrtpy_ContextType);
  if (PyModule_AddObject(m, "Context", (PyObject *)&mrtpy_ContextType) < 0) {
    Py_DECREF(&mrtpy_ContextType);
    goto fail;
  }
  Py_INCREF(&mrtpy_TrackerType);
  if (PyModule_AddObject(m, "Tracker", (PyObject *)&mrtpy_TrackerType) < 0) {
    Py_DECREF(&mrtpy_TrackerType);
    goto fail;
  }
  if (PyModule_AddIntConstant(m, "ID_UNKNOWN", MRT_ID_UNKNOWN) < 0 ||
      PyModule_AddIntConstant(m, "COLOR_RED", MRT_COLOR_RED) < 0 ||
      PyModule_AddIntConstant(m, "COLOR_BLUE", MRT_COLOR_BLUE) < 0 ||
      PyModule_AddIntConstant(m, "PIPELINE_DEPTH", MRT_PIPELINE_DEPTH) < 0 ||
      PyModule_AddStringConstant(m, "HEADER_VERSION", MRT_VERSION_STRING) < 0)
    goto fail;
  return m;
fail:
  Py_DECREF(m);
  return NULL;
}
