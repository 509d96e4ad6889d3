"""Calibrated cameras from Python (issue 12): mrt.read_rig reads the rig file
of docs/calibration.md, Tracker.set_calibration gives it to the tracker and
track_cameras tracks one frame per camera to field millimetres, each robot
once; bad rigs and frames raise, naming what is wrong."""
import json
import math

import numpy as np
import pytest

import mrt
from conftest import TESTDATA, read_pgm

RIG4 = TESTDATA / "rig4"


def rig4_frames(name):
    return [read_pgm(RIG4 / f"cam{c}" / f"{name}.pgm") for c in range(4)]


@pytest.fixture(scope="module")
def rig4_tracker(context):
    tracker = mrt.Tracker(width=1024, height=1024, device=context)
    tracker.set_calibration(mrt.read_rig(RIG4 / "rig.yaml"))
    return tracker


def test_read_rig_reads_rig4_exactly():
    rig = mrt.read_rig(RIG4 / "rig.yaml")
    assert rig["marker_height_mm"] == 100.0
    assert rig["marker_radius_mm"] == 50.0
    assert [c["id"] for c in rig["cameras"]] == [0, 1, 2, 3]
    cam = rig["cameras"][0]
    assert cam["camera_matrix"].shape == (3, 3)
    # Every digit the file holds (a multi-line flow list included).
    assert cam["camera_matrix"][0, 0] == 817.27070070442664
    assert cam["tvec"].ravel().tolist() == [1526.3285041143986, 1777.2967816979437, 3192.0529068263145]
    assert cam["distortion_coefficients"].size == 5


def test_track_cameras_gives_every_robot_once_in_field_mm(rig4_tracker):
    sum2, matched = 0.0, 0
    for name in ("000000", "000001"):
        poses = rig4_tracker.track_cameras(rig4_frames(name))
        truth = json.loads((RIG4 / "truth" / f"{name}.json").read_text())
        radius = truth["marker_radius_mm"]
        hits = np.zeros(len(poses), int)
        for robot in truth["robots"]:
            gx, gy = robot["field"]["x"], robot["field"]["y"]
            d = np.hypot(poses["field_x"] - gx, poses["field_y"] - gy)
            near = np.flatnonzero(d < 0.5 * radius)
            assert len(near) == 1, f"robot {robot['id']} at {gx}, {gy}: {len(near)} poses"
            hits[near] += 1
            p = poses[near[0]]
            assert p["id"] == robot["id"]
            assert 0 <= p["camera"] <= 3
            sum2 += float(d[near[0]]) ** 2
            matched += 1
        assert (hits == 1).all(), "a pose matched no robot or two"
        info = rig4_tracker.frame_info
        assert info["robots"] == len(poses)
        assert info["overlap_merged"] > 0
        # Robots seen by two cameras: more than one bit of camera_mask.
        assert any(bin(int(m)).count("1") > 1 for m in poses["camera_mask"])
    assert matched == 128
    assert math.sqrt(sum2 / matched) <= 1.0


def test_views_into_one_buffer_track_as_copies(rig4_tracker):
    frames = rig4_frames("000000")
    # The four frames side by side in one buffer: views with a row stride
    # of 4096 bytes, read in place.
    wide = np.concatenate(frames, axis=1)
    views = [wide[:, 1024 * c:1024 * (c + 1)] for c in range(4)]
    assert not views[1].flags["C_CONTIGUOUS"]
    a = rig4_tracker.track_cameras(frames)
    b = rig4_tracker.track_cameras(views)
    c = rig4_tracker.track_cameras([np.ascontiguousarray(f[::-1][::-1]) for f in frames])
    assert a.tobytes() == b.tobytes() == c.tobytes()


def test_track_cameras_refuses_what_does_not_fit(context, rig4_tracker):
    plain = mrt.Tracker(width=1024, height=1024, device=context)
    with pytest.raises(mrt.Error) as e:
        plain.track_cameras(rig4_frames("000000"))
    assert e.value.status == "MRT_INVALID_VALUE"
    assert "set_calibration" in e.value.message
    frames = rig4_frames("000000")
    with pytest.raises(TypeError, match="rig has 4 cameras"):
        rig4_tracker.track_cameras(frames[:3])
    with pytest.raises((TypeError, mrt.Error), match=r"frames\[2\]"):
        rig4_tracker.track_cameras(frames[:2] + [frames[2][:512]] + frames[3:])


def test_set_calibration_names_the_bad_member(context):
    tracker = mrt.Tracker(width=1024, height=1024, device=context)
    rig = mrt.read_rig(RIG4 / "rig.yaml")
    missing = dict(rig, cameras=[dict(rig["cameras"][0])])
    del missing["cameras"][0]["tvec"]
    with pytest.raises(KeyError, match=r"cameras\[0\] has no 'tvec'"):
        tracker.set_calibration(missing)
    short = dict(rig, cameras=[dict(rig["cameras"][0], rvec=[1.0, 2.0])])
    with pytest.raises(TypeError, match=r"cameras\[0\]\.rvec has 2 numbers, needs 3"):
        tracker.set_calibration(short)
    zero_fx = dict(rig, cameras=[dict(rig["cameras"][0], camera_matrix=np.diag([0.0, 800.0, 1.0]))])
    with pytest.raises(mrt.Error) as e:
        tracker.set_calibration(zero_fx)
    assert e.value.status == "MRT_INVALID_PARAMETER"
    assert "camera_matrix" in e.value.message
    # A failed call leaves the tracker without a rig, as it was.
    with pytest.raises(mrt.Error):
        tracker.track_cameras(rig4_frames("000000"))


def test_read_rig_names_the_line_it_cannot_read(tmp_path):
    text = (RIG4 / "rig.yaml").read_text().splitlines()
    # Cut the file inside camera 0's first multi-line list.
    cut = next(i for i, line in enumerate(text) if "data: [" in line and not line.rstrip().endswith("]"))
    bad = tmp_path / "cut.yaml"
    bad.write_text("\n".join(text[:cut + 1]) + "\n")
    with pytest.raises(ValueError, match=rf"cut.yaml:{cut + 1}: a '\[' list is not closed"):
        mrt.read_rig(bad)
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text("%YAML:1.0\n---\nmarker_height_mm: 1.\nmarker_radius_mm 50\n")
    with pytest.raises(ValueError, match=r"wrong.yaml:4: expected 'key: value'"):
        mrt.read_rig(wrong)


def test_set_calibration_takes_any_mapping(context):
    """A mapping that makes each value when asked (not a dict holding it):
    the values must live while they are read."""
    from collections.abc import Mapping

    rig = mrt.read_rig(RIG4 / "rig.yaml")

    class Fresh(Mapping):
        def __init__(self, d):
            self.d = d

        def __getitem__(self, key):
            v = self.d[key]
            if key == "cameras":
                return [Fresh(c) for c in v]
            return np.array(v, dtype=float).tolist() if isinstance(v, np.ndarray) else v

        def __iter__(self):
            return iter(self.d)

        def __len__(self):
            return len(self.d)

    tracker = mrt.Tracker(width=1024, height=1024, device=context)
    tracker.set_calibration(Fresh(rig))
    assert len(tracker.track_cameras(rig4_frames("000000"))) == 64
