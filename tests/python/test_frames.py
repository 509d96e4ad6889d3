"""Frames in every layout numpy and the buffer protocol give: strided views,
Fortran order, raw bytes, a tracker stride, and four tiles, each giving
the poses of the plain contiguous frame."""
import numpy as np
import pytest

import mrt


@pytest.fixture(scope="module")
def frame_and_poses(context, small16):
    frames, truth = small16
    frame = np.ascontiguousarray(frames[0][1])
    tracker = mrt.Tracker(width=1024, height=1024, radius=truth["radius_px"], device=context)
    poses = tracker.track(frame)
    assert len(poses) == len(truth["robots"])
    return frame, poses, tracker


def same(a, b):
    return a.dtype == b.dtype and a.tobytes() == b.tobytes()  # NaN headings compare by bits


def test_poses_are_structured(frame_and_poses):
    _, poses, _ = frame_and_poses
    assert poses.dtype == mrt.POSE_DTYPE
    assert set(poses["id"]) <= set(range(128))


def test_row_strided_view(frame_and_poses):
    frame, poses, tracker = frame_and_poses
    padded = np.full((1024, 1024 + 40), 77, np.uint8)
    padded[:, 20:1044] = frame
    view = padded[:, 20:1044]
    assert not view.flags.c_contiguous
    assert same(tracker.track(view), poses)


def test_every_other_pixel_view(frame_and_poses):
    frame, poses, tracker = frame_and_poses
    big = np.zeros((2048, 2048), np.uint8)
    big[::2, ::2] = frame
    assert same(tracker.track(big[::2, ::2]), poses)


def test_fortran_order(frame_and_poses):
    frame, poses, tracker = frame_and_poses
    assert same(tracker.track(np.asfortranarray(frame)), poses)


@pytest.mark.parametrize("wrap", [bytes, bytearray, memoryview])
def test_buffer_objects(frame_and_poses, wrap):
    frame, poses, tracker = frame_and_poses
    assert same(tracker.track(wrap(frame.tobytes())), poses)


def test_tracker_stride(context, frame_and_poses, small16):
    frame, poses, _ = frame_and_poses
    stride = 1024 + 64
    padded = np.zeros((1024, stride), np.uint8)
    padded[:, :1024] = frame
    tracker = mrt.Tracker(width=1024, height=1024, stride=stride, radius=small16[1]["radius_px"], device=context)
    assert same(tracker.track(padded[:, :1024]), poses)          # rows of `stride`: no copy
    assert same(tracker.track(padded.reshape(-1)), poses)        # the raw buffer
    assert same(tracker.track(frame), poses)                     # contiguous: copied to the stride


def test_tiles_as_views_and_copies(frame_and_poses):
    frame, poses, tracker = frame_and_poses
    views = [frame[:512, :512], frame[:512, 512:], frame[512:, :512], frame[512:, 512:]]
    assert same(tracker.track_tiles(views), poses)
    copies = [np.ascontiguousarray(v) for v in views]
    assert same(tracker.track_tiles(copies), poses)
    mixed = [copies[0], views[1], np.asfortranarray(views[2]), copies[3].tobytes()]
    assert same(tracker.track_tiles(mixed), poses)
    views_and_bytes = views[:3] + [copies[3].tobytes()]  # the bytes are rows of the tile width
    assert same(tracker.track_tiles(views_and_bytes), poses)


def test_blank_frame_finds_nothing(context):
    tracker = mrt.Tracker(width=64, height=64, device=context)
    poses = tracker.track(np.zeros((64, 64), np.uint8))
    assert len(poses) == 0 and poses.dtype == mrt.POSE_DTYPE
    assert tracker.frame_info["robots"] == 0
