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
