"""Trackers from several Python threads: two trackers on two threads give
what one gives alone; one tracker shared by two threads takes turns."""
import threading

import mrt


def track_all(tracker, frames, rounds):
    return [tracker.track(frame).tobytes() for _ in range(rounds) for _, frame in frames]


def run_threads(targets):
    results, errors = [None] * len(targets), []

    def run(i, fn):
        try:
            results[i] = fn()
        except BaseException as e:  # reported below, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=run, args=(i, fn)) for i, fn in enumerate(targets)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return results


def new_tracker(context, truth):
    return mrt.Tracker(width=1024, height=1024, radius=truth["radius_px"], device=context)


def test_two_trackers_two_threads_match_one(context, small16):
    frames, truth = small16
    alone = track_all(new_tracker(context, truth), frames, 2)
    a, b = new_tracker(context, truth), new_tracker(context, truth)
    together = run_threads([lambda: track_all(a, frames, 2), lambda: track_all(b, frames, 2)])
    assert together == [alone, alone]


def test_one_tracker_shared_by_two_threads_takes_turns(context, small16):
    frames, truth = small16
    tracker = new_tracker(context, truth)
    alone = track_all(tracker, frames, 1)
    together = run_threads([lambda: track_all(tracker, frames, 2)] * 2)
    assert together == [alone * 2, alone * 2]


def test_context_outlives_a_tracker_made_on_a_temporary_one(small16):
    frames, truth = small16
    tracker = mrt.Tracker(width=1024, height=1024, radius=truth["radius_px"], device="pocl")
    context = tracker.context
    del context  # the tracker holds its own reference
    assert len(tracker.track(frames[0][1])) == len(truth["robots"])


def test_tracking_releases_the_gil(context):
    """With a switch interval far longer than the test, a thread running
    Python code keeps the GIL until it releases it itself: the main thread
    gets to run (and stop the worker) only if track() releases it."""
    import numpy as np
    import sys

    tracker = mrt.Tracker(width=64, height=64, device=context)
    frame = np.zeros((64, 64), np.uint8)
    calls, state = 200, {"stop": False, "done": 0}

    def worker():
        for _ in range(calls):
            if state["stop"]:
                break
            tracker.track(frame)
            state["done"] += 1

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=worker)
        t.start()
        state["stop"] = True  # runs while the worker is inside track(), or after all its calls
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert state["done"] < calls
