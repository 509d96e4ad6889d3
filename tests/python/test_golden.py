"""Golden end-to-end: the shared sample sets tracked through the binding and
scored by shared/tools/score.py, held to what the C golden tests hold."""
import pytest

import mrt
from conftest import TESTDATA, sample_set, score


@pytest.mark.parametrize("name", ["small16", "arena64"])
def test_sample_set_all_found_with_ids(name, context, tmp_path):
    frames, truth = sample_set(name)
    height, width = frames[0][1].shape
    tracker = mrt.Tracker(width=width, height=height, radius=truth["radius_px"], bayer=truth["bayer"],
                          device=context)
    results = [(source, tracker.track(frame)) for source, frame in frames]
    summary = score(TESTDATA / name, results, tmp_path)
    assert summary["pooled_recall"] == 100.0, summary
    assert summary["pooled_precision"] == 100.0, summary
    assert summary["id_accuracy"] == 100.0, summary
    info = tracker.frame_info
    assert info["robots"] == len(results[-1][1])
    assert sum(info["rejected"].values()) == len(tracker.rejections())
    assert tracker.timings["total_ms"] > 0


def test_warm_up_then_the_same_poses(context):
    """warm_up() runs the kernels on a blank frame: it reports nothing of its
    own and the next real frame gives exactly the poses a fresh tracker gives."""
    frames, truth = sample_set("small16")
    source, frame = frames[0]
    height, width = frame.shape
    args = dict(width=width, height=height, radius=truth["radius_px"], bayer=truth["bayer"], device=context)
    warmed = mrt.Tracker(**args)
    warmed.warm_up()
    assert warmed.frame_info is None  # nothing tracked yet
    fresh = mrt.Tracker(**args)
    a, b = warmed.track(frame), fresh.track(frame)
    assert len(a) == len(truth["robots"])
    assert a.tobytes() == b.tobytes()


def test_devices_lists_the_context_device(context):
    """devices() is mrt_device_list: the PoCL device the tests run on is in it,
    and its spec opens a context on the same device."""
    found = mrt.devices()
    assert found, "no OpenCL device listed"
    for d in found:
        assert set(d) == {"spec", "platform", "device", "kind", "platform_index", "device_index"}
        assert d["spec"] == "%d:%d" % (d["platform_index"], d["device_index"])
        assert d["kind"] in ("cpu", "gpu", "accelerator", "other")
    pocl = [d for d in found if "portable" in d["platform"].lower() or "pocl" in d["platform"].lower()]
    assert pocl, found
    ctx = mrt.Context(device=pocl[0]["spec"])
    assert pocl[0]["device"] in ctx.device_name
