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
