"""mrt: raw Bayer frames in, robot poses out (a thin binding of libmrt's C API).

    import mrt
    tracker = mrt.Tracker(width=1024, height=1024, radius=13, bayer="GRBG")
    poses = tracker.track(frame)          # frame: 2-D uint8 numpy array
    for p in poses: print(p["id"], p["x"], p["y"], p["heading"])

Every call goes to the C API (include/mrt/mrt.h); failures raise mrt.Error
with .status (e.g. "MRT_INVALID_DIMENSIONS") and .message (mrt_last_error()).
"""
import numpy as _np

from . import _mrt
from ._mrt import Context, Error, Tracker, default_params, devices, version, ID_UNKNOWN, COLOR_RED, COLOR_BLUE, PIPELINE_DEPTH

# mrt_pose and mrt_rejection, field by field as mrt.h declares them, laid
# out as a C compiler does (align=True: natural alignment). The extension
# checks both against the compiler's sizeof/offsetof when it is imported,
# so a struct that grows in mrt.h without this growing fails the import
# rather than misread memory.
POSE_DTYPE = _np.dtype(
    [
        ("x", "<f4"),           # ring centre, arena px
        ("y", "<f4"),
        ("heading", "<f4"),     # radians in (-pi, pi]; NaN when unreadable
        ("id", "<i4"),          # 0..63 red, 64..127 blue; ID_UNKNOWN (-1) when unreadable
        ("color", "<i4"),       # COLOR_RED or COLOR_BLUE
        ("confidence", "<f4"),  # 0..1, how well the marker model fits
        ("radius", "<f4"),      # fitted outer ring radius, px
        ("field_x", "<f4"),     # since 1.1: field mm from calibrated cameras; NaN without
        ("field_y", "<f4"),
        ("field_heading", "<f4"),  # rad CCW from field +x; NaN without
        ("camera", "<i4"),      # the camera id whose pixels x, y are; -1 without calibration
        ("camera_mask", "<u4"), # bit k: rig camera k saw the robot; 0 without calibration
    ],
    align=True,
)
REJECTION_DTYPE = _np.dtype(
    [("x", "<f4"), ("y", "<f4"), ("radius", "<f4"), ("reason", "<i4"), ("color", "<i4")],
    align=True,
)
_mrt._set_dtypes(POSE_DTYPE, REJECTION_DTYPE)

#: mrt_reject_reason names by value: REJECT_REASONS[rejection["reason"]].
REJECT_REASONS = tuple(_mrt.reject_reasons())

from .rig_file import read_rig

__version__ = version()
__all__ = ["Tracker", "Context", "Error", "version", "default_params", "devices", "POSE_DTYPE", "REJECTION_DTYPE",
           "REJECT_REASONS", "read_rig", "ID_UNKNOWN", "COLOR_RED", "COLOR_BLUE", "PIPELINE_DEPTH"]
