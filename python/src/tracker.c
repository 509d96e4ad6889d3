/* mrt.Tracker: one mrt_tracker with its context. Frames go to
 * mrt_track_frame / mrt_track_tiles with the GIL released; a per-tracker
 * lock serialises calls from several Python threads (the C tracker is not
 * thread-safe), while separate trackers run in parallel. */
#include "mrt_py.h"
#include <string.h>

typedef struct tracker_object {
  PyObject_HEAD
  mrtpy_context *context; /* strong reference: the context outlives its tracker */
  mrt_tracker *handle;
  mrt_params params;      /* as created, stride resolved (0 -> width) */
  PyThread_type_lock lock;
  mrt_pose *poses;        /* params.max_robots of them: a call reports no more */
  size_t pose_capacity;
  mrtpy_staging staging;  /* frames whose layout must be copied */
  mrt_frame_info info;    /* of the last successful call */
  int tracked;            /* a call has succeeded: info and timings are set */
  /* Frames submitted and not yet collected, oldest at pending_head: the C
   * tracker reads each in place until its collect, so its view (a
   * reference to the array, or its copy in that slot's staging) is held
   * until then. */
  mrtpy_frame_view pending[MRT_PIPELINE_DEPTH];
  mrtpy_staging pending_staging[MRT_PIPELINE_DEPTH];
  int pending_head, pending_count;
  /* The rig of set_calibration (0 cameras: none): each camera's image size,
   * which track_cameras views its frames by. */
  int camera_count;
  int camera_width[MRT_MAX_CAMERAS], camera_height[MRT_MAX_CAMERAS];
} tracker_object;

/* Takes the tracker's lock; waits with the GIL released when another
 * thread holds it, so that thread can finish. */
static void lock_tracker(tracker_object *self) {
  if (PyThread_acquire_lock(self->lock, NOWAIT_LOCK)) return;
  Py_BEGIN_ALLOW_THREADS
  PyThread_acquire_lock(self->lock, WAIT_LOCK);
  Py_END_ALLOW_THREADS
}

static void unlock_tracker(tracker_object *self) { PyThread_release_lock(self->lock); }

static int tracker_init(tracker_object *self, PyObject *args, PyObject *kwargs) {
  if (PyTuple_GET_SIZE(args) != 0) {
    PyErr_SetString(PyExc_TypeError, "Tracker() takes keywords only: Tracker(width=, height=, radius=, ...)");
    return -1;
  }
  if (self->handle) {
    PyErr_SetString(PyExc_TypeError, "Tracker is already initialised");
    return -1;
  }
  PyObject *device = NULL;
  PyObject *params_kwargs = kwargs ? PyDict_Copy(kwargs) : PyDict_New();
  if (!params_kwargs) return -1;
  device = PyDict_GetItemString(params_kwargs, "device"); /* borrowed */
  Py_XINCREF(device);
  if (device) PyDict_DelItemString(params_kwargs, "device");

  mrt_params params;
  mrt_params_default(&params);
  int rc = mrtpy_params_set_from_kwargs(&params, params_kwargs);
  Py_DECREF(params_kwargs);
  if (rc < 0) {
    Py_XDECREF(device);
    return -1;
  }

  PyObject *context;
  if (device && PyObject_TypeCheck(device, &mrtpy_ContextType)) {
    context = device;
    Py_INCREF(context);
  } else {
    PyObject *spec = device ? device : PyUnicode_FromString("pocl");
    context = spec ? mrtpy_context_open(spec) : NULL;
    if (!device) Py_XDECREF(spec);
  }
  Py_XDECREF(device);
  if (!context) return -1;

  mrt_tracker *handle = NULL;
  mrt_status s;
  Py_BEGIN_ALLOW_THREADS
  s = mrt_tracker_create(((mrtpy_context *)context)->handle, &params, &handle);
  Py_END_ALLOW_THREADS
  if (s != MRT_SUCCESS) {
    mrtpy_raise_status(s);
    Py_DECREF(context);
    return -1;
  }
  self->poses = PyMem_RawMalloc(sizeof(mrt_pose) * (size_t)params.max_robots);
  self->lock = PyThread_allocate_lock();
  if (!self->poses || !self->lock) {
    mrt_tracker_destroy(handle);
    Py_DECREF(context);
    PyErr_NoMemory();
    return -1;
  }
  self->pose_capacity = (size_t)params.max_robots;
  if (params.stride == 0) params.stride = params.width;
  self->params = params;
  self->context = (mrtpy_context *)context;
  self->handle = handle;
  return 0;
}

static void tracker_dealloc(tracker_object *self) {
  /* Waits for the device work of frames in flight, which read the views below. */
  if (self->handle) mrt_tracker_destroy(self->handle);
  for (int i = 0; i < MRT_PIPELINE_DEPTH; ++i) {
    mrtpy_frame_view_release(&self->pending[i]);
    mrtpy_staging_free(&self->pending_staging[i]);
  }
  Py_XDECREF(self->context); /* after the tracker: a context outlives its trackers */
  if (self->lock) PyThread_free_lock(self->lock);
  PyMem_RawFree(self->poses);
  mrtpy_staging_free(&self->staging);
  Py_TYPE(self)->tp_free((PyObject *)self);
}

static int check_ready(tracker_object *self) {
  if (self->handle) return 0;
  PyErr_SetString(PyExc_TypeError, "Tracker was not initialised (Tracker.__init__ failed or was not called)");
  return -1;
}

/* The poses of a successful call as a structured array of the mrt_pose dtype. */
static PyObject *poses_to_array(tracker_object *self, size_t count) {
  PyArray_Descr *descr = mrtpy_pose_descr();
  if (!descr) {
    PyErr_SetString(PyExc_ImportError, "mrt: the pose dtype was not registered (import mrt, not mrt._mrt)");
    return NULL;
  }
  npy_intp n = (npy_intp)count;
  Py_INCREF(descr); /* PyArray_NewFromDescr steals it */
  PyObject *out = PyArray_NewFromDescr(&PyArray_Type, descr, 1, &n, NULL, NULL, 0, NULL);
  if (out && count) memcpy(PyArray_DATA((PyArrayObject *)out), self->poses, count * sizeof(mrt_pose));
  return out;
}

/* Ends a tracking call: raises on failure, keeps info on success. */
static PyObject *finish_call(tracker_object *self, mrt_status s, size_t count, const mrt_frame_info *info) {
  if (s != MRT_SUCCESS) return mrtpy_raise_status(s);
  self->info = *info;
  self->tracked = 1;
  return poses_to_array(self, count < self->pose_capacity ? count : self->pose_capacity);
}

static PyObject *tracker_track(tracker_object *self, PyObject *frame) {
  if (check_ready(self) < 0) return NULL;
  lock_tracker(self);
  mrtpy_frame_view view;
  const mrt_params *p = &self->params;
  if (mrtpy_frame_view_acquire(frame, p->height, p->width, (size_t)p->stride, "frame", &self->staging, 0, &view) < 0) {
    unlock_tracker(self);
    return NULL;
  }
  mrt_frame_info info;
  memset(&info, 0, sizeof info);
  size_t count = 0;
  mrt_status s;
  Py_BEGIN_ALLOW_THREADS
  mrtpy_frame_view_fill(&view);
  s = mrt_track_frame(self->handle, view.bytes, view.size, self->poses, self->pose_capacity, &count, &info);
  Py_END_ALLOW_THREADS
  PyObject *out = finish_call(self, s, count, &info);
  mrtpy_frame_view_release(&view);
  unlock_tracker(self);
  return out;
}

static PyObject *tracker_submit(tracker_object *self, PyObject *frame) {
  if (check_ready(self) < 0) return NULL;
  lock_tracker(self);
  const mrt_params *p = &self->params;
  /* A full pipeline still goes to the C call, through a view that is not
   * kept, so the error is the library's own (MRT_PIPELINE_FULL). */
  const int full = self->pending_count >= MRT_PIPELINE_DEPTH;
  const int slot = (self->pending_head + self->pending_count) % MRT_PIPELINE_DEPTH;
  mrtpy_frame_view scratch;
  mrtpy_frame_view *view = full ? &scratch : &self->pending[slot];
  mrtpy_staging *staging = full ? &self->staging : &self->pending_staging[slot];
  if (mrtpy_frame_view_acquire(frame, p->height, p->width, (size_t)p->stride, "frame", staging, 0, view) < 0) {
    unlock_tracker(self);
    return NULL;
  }
  mrt_status s;
  Py_BEGIN_ALLOW_THREADS
  mrtpy_frame_view_fill(view);
  s = mrt_tracker_submit(self->handle, view->bytes, view->size);
  Py_END_ALLOW_THREADS
  if (s == MRT_SUCCESS)
    ++self->pending_count;
  else
    mrtpy_frame_view_release(view);
  unlock_tracker(self);
  if (s != MRT_SUCCESS) return mrtpy_raise_status(s);
  Py_RETURN_NONE;
}

static PyObject *tracker_collect(tracker_object *self, PyObject *unused) {
  (void)unused;
  if (check_ready(self) < 0) return NULL;
  lock_tracker(self);
  mrt_frame_info info;
  memset(&info, 0, sizeof info);
  size_t count = 0;
  mrt_status s;
  Py_BEGIN_ALLOW_THREADS
  s = mrt_tracker_collect(self->handle, self->poses, self->pose_capacity, &count, &info);
  Py_END_ALLOW_THREADS
  /* The C tracker is done with the oldest frame unless the call returned
   * before taking it (nothing in flight) or kept it (an array too small,
   * which the max_robots-sized array here never is). */
  const int kept = s == MRT_PIPELINE_EMPTY || s == MRT_CAPACITY_TOO_SMALL || self->pending_count == 0;
  if (!kept) {
    mrtpy_frame_view_release(&self->pending[self->pending_head]);
    self->pending_head = (self->pending_head + 1) % MRT_PIPELINE_DEPTH;
    --self->pending_count;
  }
  PyObject *out = finish_call(self, s, count, &info);
  unlock_tracker(self);
  return out;
}

/* The C call takes one tile_stride for all four tiles: the row stride they
 * share when all four are 2-D arrays of contiguous rows with the same one
 * (four views into one mosaic buffer go without a copy); otherwise the tile
 * width, and tiles laid out differently are copied (a 1-D buffer is then
 * read as rows of the tile width). */
static size_t shared_tile_stride(PyObject *seq, int tile_width) {
  npy_intp shared = -1;
  for (int i = 0; i < 4; ++i) {
    PyObject *tile = PySequence_Fast_GET_ITEM(seq, i);
    if (!PyArray_Check(tile) || PyArray_NDIM((PyArrayObject *)tile) != 2 ||
        PyArray_STRIDE((PyArrayObject *)tile, 1) != 1)
      return (size_t)tile_width;
    const npy_intp row = PyArray_STRIDE((PyArrayObject *)tile, 0);
    if (row < tile_width || (shared >= 0 && row != shared)) return (size_t)tile_width;
    shared = row;
  }
  return (size_t)shared;
}

static PyObject *tracker_track_tiles(tracker_object *self, PyObject *tiles) {
  if (check_ready(self) < 0) return NULL;
  PyObject *seq = PySequence_Fast(tiles, "tiles must be a sequence of 4 arrays (top-left, top-right, bottom-left, bottom-right)");
  if (!seq) return NULL;
  if (PySequence_Fast_GET_SIZE(seq) != 4) {
    PyErr_Format(PyExc_TypeError, "tiles must hold 4 frames (2 x 2: top-left, top-right, bottom-left, bottom-right), not %zd",
                 PySequence_Fast_GET_SIZE(seq));
    Py_DECREF(seq);
    return NULL;
  }
  const int tw = self->params.width / 2, th = self->params.height / 2;
  const size_t tile_stride = shared_tile_stride(seq, tw);
  const size_t tile_bytes = tile_stride * (size_t)th;

  lock_tracker(self);
  mrtpy_frame_view views[4];
  memset(views, 0, sizeof views);
  PyObject *out = NULL;
  if (mrtpy_staging_reserve(&self->staging, 4 * tile_bytes) < 0) goto done;
  for (int i = 0; i < 4; ++i) {
    char what[16];
    PyOS_snprintf(what, sizeof what, "tiles[%d]", i);
    if (mrtpy_frame_view_acquire(PySequence_Fast_GET_ITEM(seq, i), th, tw, tile_stride, what, &self->staging,
                                 (size_t)i * tile_bytes, &views[i]) < 0)
      goto done;
  }
  {
    const uint8_t *ptrs[4] = {views[0].bytes, views[1].bytes, views[2].bytes, views[3].bytes};
    size_t tile_size = views[0].size;
    for (int i = 1; i < 4; ++i)
      if (views[i].size < tile_size) tile_size = views[i].size;
    mrt_frame_info info;
    memset(&info, 0, sizeof info);
    size_t count = 0;
    mrt_status s;
    Py_BEGIN_ALLOW_THREADS
    for (int i = 0; i < 4; ++i) mrtpy_frame_view_fill(&views[i]);
    s = mrt_track_tiles(self->handle, ptrs, tile_stride, tile_size, self->poses, self->pose_capacity, &count, &info);
    Py_END_ALLOW_THREADS
    out = finish_call(self, s, count, &info);
  }
done:
  for (int i = 0; i < 4; ++i) mrtpy_frame_view_release(&views[i]);
  unlock_tracker(self);
  Py_DECREF(seq);
  return out;
}

static PyObject *tracker_set_calibration(tracker_object *self, PyObject *rig_object) {
  if (check_ready(self) < 0) return NULL;
  mrtpy_rig *rig = PyMem_RawMalloc(sizeof *rig);
  if (!rig) return PyErr_NoMemory();
  if (mrtpy_rig_from_object(rig_object, rig) < 0) {
    PyMem_RawFree(rig);
    return NULL;
  }
  lock_tracker(self);
  mrt_status s;
  Py_BEGIN_ALLOW_THREADS
  s = mrt_tracker_set_calibration(self->handle, &rig->rig);
  Py_END_ALLOW_THREADS
  if (s == MRT_SUCCESS) {
    self->camera_count = (int)rig->rig.camera_count;
    for (int i = 0; i < self->camera_count; ++i) {
      self->camera_width[i] = rig->cameras[i].image_width;
      self->camera_height[i] = rig->cameras[i].image_height;
    }
  }
  unlock_tracker(self);
  PyMem_RawFree(rig);
  if (s != MRT_SUCCESS) return mrtpy_raise_status(s);
  Py_RETURN_NONE;
}

/* The row stride a camera's frame is read with in place: a 2-D array's own
 * when its rows are contiguous (a view into a larger buffer goes without a
 * copy), else the image width (other layouts are copied). */
static size_t own_stride(PyObject *frame, int width) {
  if (!PyArray_Check(frame) || PyArray_NDIM((PyArrayObject *)frame) != 2 ||
      PyArray_STRIDE((PyArrayObject *)frame, 1) != 1)
    return (size_t)width;
  const npy_intp row = PyArray_STRIDE((PyArrayObject *)frame, 0);
  return row >= width ? (size_t)row : (size_t)width;
}

static PyObject *tracker_track_cameras(tracker_object *self, PyObject *frames) {
  if (check_ready(self) < 0) return NULL;
  if (self->camera_count == 0)
    return mrtpy_raise_message(MRT_INVALID_VALUE, "track_cameras: the tracker has no rig (call set_calibration first)");
  PyObject *seq = PySequence_Fast(frames, "frames must be a sequence of arrays, one per camera of the rig");
  if (!seq) return NULL;
  const int n = self->camera_count;
  if (PySequence_Fast_GET_SIZE(seq) != n) {
    PyErr_Format(PyExc_TypeError, "frames holds %zd frames, the rig has %d cameras", PySequence_Fast_GET_SIZE(seq), n);
    Py_DECREF(seq);
    return NULL;
  }
  lock_tracker(self);
  mrtpy_frame_view views[MRT_MAX_CAMERAS];
  memset(views, 0, sizeof views);
  size_t strides[MRT_MAX_CAMERAS], offsets[MRT_MAX_CAMERAS], total = 0;
  for (int i = 0; i < n; ++i) {
    strides[i] = own_stride(PySequence_Fast_GET_ITEM(seq, i), self->camera_width[i]);
    offsets[i] = total;
    /* Room for a copy at that stride: staging must not grow (and move) once
     * an earlier frame's view points into it. */
    total += strides[i] * (size_t)self->camera_height[i];
  }
  PyObject *out = NULL;
  if (mrtpy_staging_reserve(&self->staging, total) < 0) goto done;
  for (int i = 0; i < n; ++i) {
    char what[24];
    PyOS_snprintf(what, sizeof what, "frames[%d]", i);
    if (mrtpy_frame_view_acquire(PySequence_Fast_GET_ITEM(seq, i), self->camera_height[i], self->camera_width[i],
                                 strides[i], what, &self->staging, offsets[i], &views[i]) < 0)
      goto done;
  }
  {
    const uint8_t *ptrs[MRT_MAX_CAMERAS];
    size_t sizes[MRT_MAX_CAMERAS], view_strides[MRT_MAX_CAMERAS];
    for (int i = 0; i < n; ++i) {
      ptrs[i] = views[i].bytes;
      sizes[i] = views[i].size;
      view_strides[i] = views[i].stride;
    }
    mrt_frame_info info;
    memset(&info, 0, sizeof info);
    size_t count = 0;
    mrt_status s;
    Py_BEGIN_ALLOW_THREADS
    for (int i = 0; i < n; ++i) mrtpy_frame_view_fill(&views[i]);
    s = mrt_track_cameras(self->handle, ptrs, view_strides, sizes, (size_t)n, self->poses, self->pose_capacity, &count,
                          &info);
    Py_END_ALLOW_THREADS
    out = finish_call(self, s, count, &info);
  }
done:
  for (int i = 0; i < n; ++i) mrtpy_frame_view_release(&views[i]);
  unlock_tracker(self);
  Py_DECREF(seq);
  return out;
}

static PyObject *tracker_rejections(tracker_object *self, PyObject *unused) {
  (void)unused;
  if (check_ready(self) < 0) return NULL;
  PyArray_Descr *descr = mrtpy_rejection_descr();
  if (!descr) {
    PyErr_SetString(PyExc_ImportError, "mrt: the rejection dtype was not registered (import mrt, not mrt._mrt)");
    return NULL;
  }
  lock_tracker(self);
  size_t count = 0;
  mrt_status s = mrt_tracker_rejections(self->handle, NULL, 0, &count);
  PyObject *out = NULL;
  if (s == MRT_SUCCESS || s == MRT_CAPACITY_TOO_SMALL) {
    npy_intp n = (npy_intp)count;
    Py_INCREF(descr);
    out = PyArray_NewFromDescr(&PyArray_Type, descr, 1, &n, NULL, NULL, 0, NULL);
    if (out && count) {
      s = mrt_tracker_rejections(self->handle, (mrt_rejection *)PyArray_DATA((PyArrayObject *)out), count, &count);
      if (s != MRT_SUCCESS) Py_CLEAR(out);
    } else {
      s = MRT_SUCCESS;
    }
  }
  if (!out && s != MRT_SUCCESS && !PyErr_Occurred()) mrtpy_raise_status(s);
  unlock_tracker(self);
  return out;
}

static PyObject *tracker_frame_info(tracker_object *self, void *closure) {
  (void)closure;
  if (check_ready(self) < 0) return NULL;
  if (!self->tracked) Py_RETURN_NONE;
  lock_tracker(self);
  PyObject *out = mrtpy_frame_info_to_dict(&self->info);
  unlock_tracker(self);
  return out;
}

static PyObject *tracker_timings(tracker_object *self, void *closure) {
  (void)closure;
  if (check_ready(self) < 0) return NULL;
  if (!self->tracked) Py_RETURN_NONE;
  lock_tracker(self);
  mrt_timings t;
  mrt_status s = mrt_tracker_timings(self->handle, &t);
  PyObject *out = s == MRT_SUCCESS ? mrtpy_timings_to_dict(&t) : mrtpy_raise_status(s);
  unlock_tracker(self);
  return out;
}

static PyObject *tracker_params(tracker_object *self, void *closure) {
  (void)closure;
  if (check_ready(self) < 0) return NULL;
  return mrtpy_params_to_dict(&self->params);
}

static PyObject *tracker_context(tracker_object *self, void *closure) {
  (void)closure;
  if (check_ready(self) < 0) return NULL;
  Py_INCREF(self->context);
  return (PyObject *)self->context;
}

static PyObject *tracker_shape(tracker_object *self, void *closure) {
  (void)closure;
  if (check_ready(self) < 0) return NULL;
  return Py_BuildValue("(ii)", self->params.height, self->params.width);
}

static PyObject *tracker_warm_up(tracker_object *self, PyObject *unused) {
  (void)unused;
  if (check_ready(self) < 0) return NULL;
  lock_tracker(self);
  mrt_status s;
  Py_BEGIN_ALLOW_THREADS
  s = mrt_tracker_warm_up(self->handle);
  Py_END_ALLOW_THREADS
  unlock_tracker(self);
  if (s != MRT_SUCCESS) return mrtpy_raise_status(s);
  Py_RETURN_NONE;
}

static PyMethodDef tracker_methods[] = {
    {"warm_up", (PyCFunction)tracker_warm_up, METH_NOARGS,
     "warm_up()\n\nRuns every kernel the tracker uses once on a blank frame (mrt_tracker_warm_up), so\n"
     "that the first real frame does not pay the driver's first-launch compile (PoCL: seconds on a\n"
     "cold cache). Leaves frame_info, timings and rejections as they were."},
    {"track", (PyCFunction)tracker_track, METH_O,
     "track(frame) -> poses\n\nTracks one arena frame: a 2-D uint8 array of (height, width), any strides, or a\n"
     "buffer of stride * (height - 1) + width bytes. Returns a structured array of mrt.POSE_DTYPE\n"
     "(x, y, heading, id, color, confidence, radius), sorted by id then x."},
    {"track_tiles", (PyCFunction)tracker_track_tiles, METH_O,
     "track_tiles([t0, t1, t2, t3]) -> poses\n\nTracks four camera tiles laid 2 x 2 (top-left, top-right,\n"
     "bottom-left, bottom-right), each a (height/2, width/2) uint8 array; poses in arena pixels."},
    {"submit", (PyCFunction)tracker_submit, METH_O,
     "submit(frame)\n\nStarts tracking a frame (mrt_tracker_submit): its detection is enqueued on the device\n"
     "and the call returns without waiting; collect() gives its poses. At most mrt.PIPELINE_DEPTH\n"
     "frames are in flight (one more raises MRT_PIPELINE_FULL). The tracker holds the frame (no copy\n"
     "of a 2-D uint8 array with the tracker's stride) until its collect: do not write to it before."},
    {"collect", (PyCFunction)tracker_collect, METH_NOARGS,
     "collect() -> poses\n\nThe oldest submitted frame's poses, as track() gives them (frame_info,\n"
     "timings and rejections() are then that frame's); MRT_PIPELINE_EMPTY with nothing in flight.\n"
     "Keep the next frame submitted while collecting this one: the device works on it meanwhile."},
    {"set_calibration", (PyCFunction)tracker_set_calibration, METH_O,
     "set_calibration(rig)\n\nGives the tracker a calibrated rig (mrt_tracker_set_calibration): a dict with the\n"
     "rig file's keys (marker_height_mm, marker_radius_mm, cameras: a list of dicts with id,\n"
     "image_width, image_height, camera_matrix (3 x 3), distortion_coefficients (4, 5 or 8), rvec,\n"
     "tvec), as mrt.read_rig(path) reads docs/calibration.md's file. Replaces an earlier rig."},
    {"track_cameras", (PyCFunction)tracker_track_cameras, METH_O,
     "track_cameras([frame0, frame1, ...]) -> poses\n\nTracks one frame per camera of the rig (mrt_track_cameras),\n"
     "each a 2-D uint8 array of its calibration's (image_height, image_width): poses with field_x,\n"
     "field_y (mm), field_heading, camera and camera_mask, a robot in an overlap once."},
    {"rejections", (PyCFunction)tracker_rejections, METH_NOARGS,
     "rejections() -> array of mrt.REJECTION_DTYPE: the clusters the last call rejected, with\n"
     "their reason (an index into mrt.REJECT_REASONS)."},
    {NULL, NULL, 0, NULL},
};

static PyGetSetDef tracker_getset[] = {
    {"frame_info", (getter)tracker_frame_info, NULL,
     "mrt_frame_info of the last successful call as a dict (rejected: counts per reason name); None before", NULL},
    {"timings", (getter)tracker_timings, NULL, "per-stage times of the last successful call, ms (dict); None before",
     NULL},
    {"params", (getter)tracker_params, NULL, "the mrt_params the tracker was made with (dict)", NULL},
    {"context", (getter)tracker_context, NULL, "the tracker's mrt.Context", NULL},
    {"shape", (getter)tracker_shape, NULL, "(height, width) of the frames it takes", NULL},
    {NULL, NULL, NULL, NULL, NULL},
};

PyTypeObject mrtpy_TrackerType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "mrt.Tracker",
    .tp_basicsize = sizeof(tracker_object),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Tracker(width=, height=, radius=13.0, bayer='GRBG', device='pocl', **params)\n\n"
              "Every mrt_params field is a keyword (radius is radius_px; colors a list of\n"
              "(h_low, h_high, s_low, s_high, v_low, v_high) tuples; detector 'csw' or 'cht'), defaulting\n"
              "to mrt_params_default(): see mrt.default_params(). device is a spec of mrt_context_create\n"
              "or an mrt.Context to share. Calls on one tracker from several threads take turns.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)tracker_init,
    .tp_dealloc = (destructor)tracker_dealloc,
    .tp_methods = tracker_methods,
    .tp_getset = tracker_getset,
};
