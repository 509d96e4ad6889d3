"""Tracker.submit / Tracker.collect (mrt_tracker_submit / _collect): two
frames in flight give track()'s poses in order; out-of-order calls raise
mrt.Error with the library's status; a tracker dropped with frames in
flight goes cleanly."""
import numpy as np
import pytest

import mrt
from conftest import sample_set


def small16_tracker(context):
    frames, truth = sample_set("small16")
    height, width = frames[0][1].shape
    tracker = mrt.Tracker(width=width, height=height, radius=truth["radius_px"], bayer=truth["bayer"],
                          device=context)
    return tracker, [frame for _, frame in frames]


def test_two_in_flight_give_the_poses_of_track(context):
    tracker, frames = small16_tracker(context)
    reference, _ = small16_tracker(context)
    # A strided view (copied into the slot's staging) and plain arrays (read in place).
    order = frames + [np.asfortranarray(frames[0])] + frames[::-1]
    assert mrt.PIPELINE_DEPTH == 2
    tracker.submit(order[0])
    for i, frame in enumerate(order):
        if i + 1 < len(order):
            tracker.submit(order[i + 1])
        poses = tracker.collect()
        want = reference.track(frame)
        assert len(poses) > 0
        assert poses.tobytes() == want.tobytes(), f"frame {i}"
        assert tracker.frame_info == reference.frame_info
        assert tracker.rejections().tobytes() == reference.rejections().tobytes()
        assert tracker.timings["total_ms"] > 0


def test_out_of_order_calls_raise_the_library_status(context):
    tracker, frames = small16_tracker(context)
    with pytest.raises(mrt.Error) as e:
        tracker.collect()
    assert e.value.status == "MRT_PIPELINE_EMPTY"
    tracker.submit(frames[0])
    tracker.submit(frames[1])
    with pytest.raises(mrt.Error) as e:
        tracker.submit(frames[2])
    assert e.value.status == "MRT_PIPELINE_FULL"
    with pytest.raises(mrt.Error) as e:
        tracker.track(frames[2])
    assert e.value.status == "MRT_FRAMES_IN_FLIGHT"
    with pytest.raises(TypeError):
        tracker.submit(frames[2].astype(np.uint16))  # refused before the pipeline is touched
    first = tracker.collect()
    assert len(first) > 0
    tracker.collect()
    with pytest.raises(mrt.Error) as e:
        tracker.collect()
    assert e.value.status == "MRT_PIPELINE_EMPTY"


def test_dropped_with_frames_in_flight(context):
    tracker, frames = small16_tracker(context)
    tracker.submit(frames[0].copy())  # its only reference is the tracker's
    tracker.submit(frames[1])
    del tracker  # waits for the device, then lets the frames go
