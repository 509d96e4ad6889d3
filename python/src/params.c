/* Tracker keywords <-> mrt_params. Each keyword is an mrt_params field of
 * the same name (radius is radius_px), found in one table by name, so a
 * field added to mrt.h is one line here; every value starts from
 * mrt_params_default(), and range checks stay in the C API (which names the
 * field in its message). */
#include "mrt_py.h"
#include <stddef.h>
#include <string.h>

typedef enum field_kind {
  FIELD_INT,      /* an int field; Python int (or bool for the 0/1 flags) */
  FIELD_FLOAT,    /* a float field; Python int or float */
  FIELD_BAYER,    /* mrt_bayer: "GRBG" etc. or the enum's int */
  FIELD_DETECTOR, /* mrt_detector: "csw", "cht" or the enum's int */
  FIELD_COLORS    /* mrt_hsv_range[2]: a list of (h_low, h_high, s_low, s_high, v_low, v_high) */
} field_kind;

typedef struct param_field {
  const char *name;
  field_kind kind;
  size_t offset;
} param_field;

#define FIELD(name, kind) {#name, kind, offsetof(mrt_params, name)}
static const param_field param_fields[] = {
    FIELD(width, FIELD_INT),
    FIELD(height, FIELD_INT),
    FIELD(stride, FIELD_INT),
    FIELD(bayer, FIELD_BAYER),
    FIELD(radius_px, FIELD_FLOAT),
    FIELD(num_colors, FIELD_INT),
    FIELD(colors, FIELD_COLORS),
    FIELD(downscale, FIELD_INT),
    FIELD(detector, FIELD_DETECTOR),
    FIELD(votes, FIELD_INT),
    FIELD(vote_threshold, FIELD_INT),
    FIELD(sobel_threshold, FIELD_INT),
    FIELD(sobel_exact, FIELD_INT),
    FIELD(cluster_distance, FIELD_FLOAT),
    FIELD(max_robots, FIELD_INT),
    FIELD(max_candidates, FIELD_INT),
    FIELD(decode_threads, FIELD_INT),
    FIELD(radius_min_px, FIELD_FLOAT),
    FIELD(radius_max_px, FIELD_FLOAT),
    FIELD(unique_ids, FIELD_INT),
    FIELD(white_balance, FIELD_INT),
    FIELD(white_balance_cols, FIELD_INT),
    FIELD(white_balance_rows, FIELD_INT),
};
#undef FIELD
#define PARAM_FIELD_COUNT (sizeof param_fields / sizeof param_fields[0])

/* Python keywords that are another name of a field. */
static const struct { const char *alias, *field; } param_aliases[] = {{"radius", "radius_px"}};

static const char *const detector_names[] = {"csw", "cht"}; /* by mrt_detector value */
#define DETECTOR_NAME_COUNT (sizeof detector_names / sizeof detector_names[0])
#define COLOR_SLOTS (sizeof(((mrt_params *)0)->colors) / sizeof(((mrt_params *)0)->colors[0]))

static const param_field *find_field(const char *name) {
  for (size_t i = 0; i < sizeof param_aliases / sizeof param_aliases[0]; ++i)
    if (strcmp(name, param_aliases[i].alias) == 0) name = param_aliases[i].field;
  for (size_t i = 0; i < PARAM_FIELD_COUNT; ++i)
    if (strcmp(name, param_fields[i].name) == 0) return &param_fields[i];
  return NULL;
}

/* Ints: anything with __index__ (int, bool, numpy's integers), not floats. */
static int to_int(PyObject *value, const char *name, int *out) {
  if (!PyIndex_Check(value)) {
    PyErr_Format(PyExc_TypeError, "%s must be an int, not %.100s", name, Py_TYPE(value)->tp_name);
    return -1;
  }
  PyObject *index = PyNumber_Index(value);
  if (!index) return -1;
  int overflow = 0;
  long v = PyLong_AsLongAndOverflow(index, &overflow);
  Py_DECREF(index);
  if (v == -1 && PyErr_Occurred()) return -1;
  if (overflow || v < INT_MIN || v > INT_MAX) {
    mrtpy_raise_message(MRT_INVALID_PARAMETER, "%s = %R does not fit a C int", name, value);
    return -1;
  }
  *out = (int)v;
  return 0;
}

/* Floats: any real number (int, float, numpy's scalars), not str. */
static int to_float(PyObject *value, const char *name, float *out) {
  if (!PyFloat_Check(value) && !PyIndex_Check(value) &&
      !(Py_TYPE(value)->tp_as_number && Py_TYPE(value)->tp_as_number->nb_float)) {
    PyErr_Format(PyExc_TypeError, "%s must be a number, not %.100s", name, Py_TYPE(value)->tp_name);
    return -1;
  }
  double v = PyFloat_AsDouble(value);
  if (v == -1.0 && PyErr_Occurred()) return -1;
  *out = (float)v;
  return 0;
}

/* An enum field: its name (matched by `parse`) or its int value. */
static int set_bayer(PyObject *value, mrt_bayer *out) {
  if (PyIndex_Check(value)) {
    int v;
    if (to_int(value, "bayer", &v) < 0) return -1;
    *out = (mrt_bayer)v; /* mrt_tracker_create refuses values outside the enum */
    return 0;
  }
  if (!PyUnicode_Check(value)) {
    PyErr_Format(PyExc_TypeError, "bayer must be a str such as 'GRBG', not %.100s", Py_TYPE(value)->tp_name);
    return -1;
  }
  const char *name = PyUnicode_AsUTF8(value);
  if (!name) return -1;
  mrt_status s = mrt_bayer_parse(name, out);
  if (s != MRT_SUCCESS) {
    mrtpy_raise_message(s, "bayer: %s", mrt_last_error());
    return -1;
  }
  return 0;
}

static int set_detector(PyObject *value, mrt_detector *out) {
  if (PyIndex_Check(value)) {
    int v;
    if (to_int(value, "detector", &v) < 0) return -1;
    *out = (mrt_detector)v; /* mrt_tracker_create refuses values outside the enum */
    return 0;
  }
  if (!PyUnicode_Check(value)) {
    PyErr_Format(PyExc_TypeError, "detector must be 'csw' or 'cht', not %.100s", Py_TYPE(value)->tp_name);
    return -1;
  }
  const char *name = PyUnicode_AsUTF8(value);
  if (!name) return -1;
  for (size_t i = 0; i < DETECTOR_NAME_COUNT; ++i)
    if (PyOS_stricmp(name, detector_names[i]) == 0) {
      *out = (mrt_detector)i;
      return 0;
    }
  mrtpy_raise_message(MRT_INVALID_PARAMETER, "detector '%s' is not 'csw' or 'cht'", name);
  return -1;
}

static int set_colors(PyObject *value, mrt_params *params, int *count) {
  PyObject *seq = PySequence_Fast(value, "colors must be a list of (h_low, h_high, s_low, s_high, v_low, v_high)");
  if (!seq) return -1;
  Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
  if (n < 1 || (size_t)n > COLOR_SLOTS) {
    Py_DECREF(seq);
    mrtpy_raise_message(MRT_INVALID_PARAMETER, "colors holds %zd ranges; 1 to %d are allowed", n, (int)COLOR_SLOTS);
    return -1;
  }
  for (Py_ssize_t i = 0; i < n; ++i) {
    PyObject *range = PySequence_Fast(PySequence_Fast_GET_ITEM(seq, i), "colors[i] must be a tuple of 6 ints");
    if (!range) goto fail;
    if (PySequence_Fast_GET_SIZE(range) != 6) {
      PyErr_Format(PyExc_TypeError, "colors[%zd] must hold 6 ints (h_low, h_high, s_low, s_high, v_low, v_high), not %zd",
                   i, PySequence_Fast_GET_SIZE(range));
      Py_DECREF(range);
      goto fail;
    }
    uint8_t bytes[6];
    for (int k = 0; k < 6; ++k) {
      char name[32];
      PyOS_snprintf(name, sizeof name, "colors[%d][%d]", (int)i, k);
      int v;
      if (to_int(PySequence_Fast_GET_ITEM(range, k), name, &v) < 0) {
        Py_DECREF(range);
        goto fail;
      }
      if (v < 0 || v > 255) {
        mrtpy_raise_message(MRT_INVALID_PARAMETER, "%s = %d is outside 0..255", name, v);
        Py_DECREF(range);
        goto fail;
      }
      bytes[k] = (uint8_t)v;
    }
    Py_DECREF(range);
    mrt_hsv_range *r = &params->colors[i];
    r->h_low = bytes[0], r->h_high = bytes[1], r->s_low = bytes[2];
    r->s_high = bytes[3], r->v_low = bytes[4], r->v_high = bytes[5];
  }
  Py_DECREF(seq);
  *count = (int)n;
  return 0;
fail:
  Py_DECREF(seq);
  return -1;
}

int mrtpy_params_set_from_kwargs(mrt_params *params, PyObject *kwargs) {
  if (!kwargs) return 0;
  int colors_given = 0, num_colors_given = 0;
  PyObject *key, *value;
  Py_ssize_t pos = 0;
  const param_field *seen[PARAM_FIELD_COUNT] = {0};
  size_t seen_count = 0;
  while (PyDict_Next(kwargs, &pos, &key, &value)) {
    const char *name = PyUnicode_AsUTF8(key);
    if (!name) return -1;
    const param_field *f = find_field(name);
    if (!f) {
      PyErr_Format(PyExc_TypeError, "Tracker() got an unexpected keyword '%s' (not an mrt_params field)", name);
      return -1;
    }
    for (size_t i = 0; i < seen_count; ++i)
      if (seen[i] == f) {
        PyErr_Format(PyExc_TypeError, "Tracker() got %s twice (radius is radius_px)", f->name);
        return -1;
      }
    seen[seen_count++] = f;
    char *field = (char *)params + f->offset;
    int rc = 0;
    switch (f->kind) {
      case FIELD_INT: rc = to_int(value, f->name, (int *)field); break;
      case FIELD_FLOAT: rc = to_float(value, f->name, (float *)field); break;
      case FIELD_BAYER: rc = set_bayer(value, (mrt_bayer *)field); break;
      case FIELD_DETECTOR: rc = set_detector(value, (mrt_detector *)field); break;
      case FIELD_COLORS: rc = set_colors(value, params, &colors_given); break;
    }
    if (rc < 0) return -1;
    if (strcmp(f->name, "num_colors") == 0) num_colors_given = 1;
  }
  /* colors=[red] or [red, blue] says how many colours to look for. */
  if (colors_given && !num_colors_given) params->num_colors = colors_given;
  return 0;
}

static PyObject *field_value(const mrt_params *params, const param_field *f) {
  const char *field = (const char *)params + f->offset;
  switch (f->kind) {
    case FIELD_INT: return PyLong_FromLong(*(const int *)field);
    case FIELD_FLOAT: return PyFloat_FromDouble(*(const float *)field);
    case FIELD_BAYER: {
      const char *name = mrt_bayer_name(*(const mrt_bayer *)field);
      return name ? PyUnicode_FromString(name) : PyLong_FromLong(*(const int *)field);
    }
    case FIELD_DETECTOR: {
      int v = *(const int *)field;
      return (v >= 0 && (size_t)v < DETECTOR_NAME_COUNT) ? PyUnicode_FromString(detector_names[v]) : PyLong_FromLong(v);
    }
    case FIELD_COLORS: {
      PyObject *list = PyList_New((Py_ssize_t)COLOR_SLOTS);
      for (size_t i = 0; list && i < COLOR_SLOTS; ++i) {
        const mrt_hsv_range *r = &params->colors[i];
        PyObject *t = Py_BuildValue("(iiiiii)", r->h_low, r->h_high, r->s_low, r->s_high, r->v_low, r->v_high);
        if (!t) {
          Py_CLEAR(list);
          break;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)i, t);
      }
      return list;
    }
  }
  PyErr_SetString(PyExc_SystemError, "mrt: unknown parameter kind");
  return NULL;
}

PyObject *mrtpy_params_to_dict(const mrt_params *params) {
  PyObject *dict = PyDict_New();
  for (size_t i = 0; dict && i < PARAM_FIELD_COUNT; ++i) {
    PyObject *v = field_value(params, &param_fields[i]);
    if (!v || PyDict_SetItemString(dict, param_fields[i].name, v) < 0) Py_CLEAR(dict);
    Py_XDECREF(v);
  }
  return dict;
}
