#!/usr/bin/env python3
"""What the Python binding costs per frame above the C call.

Each tracker.track() is timed from Python (perf_counter_ns around the call)
and from inside the C call (mrt_timings.total_ms, the C API's own steady
clock from entry to return); their difference is the binding's overhead:
argument checks, the frame view, the tracker lock, GIL release and
re-acquire, and the result array. Prints one line per case, medians and
90th percentiles in microseconds. c_call_overhead.c beside it times the
same blank frames from C the same way, as the baseline (what the C call
itself spends outside its own clock).

    python python/bench/bench_overhead.py   # with mrt installed (pip install .) [--reps 2000] [--device pocl]
"""
import argparse
import statistics
import time

import numpy as np

import mrt


def measure(tracker, frame, reps, track):
    for _ in range(20):  # warm: kernels launched, buffers touched
        track(frame)
    wall, inside = [], []
    for _ in range(reps):
        t0 = time.perf_counter_ns()
        track(frame)
        t1 = time.perf_counter_ns()
        wall.append((t1 - t0) / 1000.0)
        inside.append(tracker.timings["total_ms"] * 1000.0)
    over = sorted(w - c for w, c in zip(wall, inside))
    return statistics.median(wall), statistics.median(inside), statistics.median(over), over[int(0.9 * len(over))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=2000)
    ap.add_argument("--device", default="pocl")
    args = ap.parse_args()
    ctx = mrt.Context(args.device)
    print(f"mrt {mrt.version()} on {ctx.device_name}, {args.reps} calls per case")
    print(f"{'case':44s} {'python us':>10s} {'C us':>10s} {'overhead us':>12s} {'p90 us':>8s}")
    small = mrt.Tracker(width=64, height=64, device=ctx)
    blank64 = np.zeros((64, 64), np.uint8)
    big = mrt.Tracker(width=1024, height=1024, device=ctx)
    blank1k = np.zeros((1024, 1024), np.uint8)
    padded1k = np.zeros((1024, 1088), np.uint8)[:, :1024]
    cases = [
        ("64x64 blank, contiguous (no copy)", small, blank64, small.track),
        ("64x64 blank, bytes object", small, blank64.tobytes(), small.track),
        ("1024x1024 blank, contiguous (no copy)", big, blank1k, big.track),
        ("1024x1024 blank, row-strided view (copied)", big, padded1k, big.track),
        ("1024x1024 blank, four tile views", big,
         [blank1k[:512, :512], blank1k[:512, 512:], blank1k[512:, :512], blank1k[512:, 512:]], big.track_tiles),
    ]
    for name, tracker, frame, track in cases:
        wall, inside, over, over90 = measure(tracker, frame, args.reps, track)
        print(f"{name:44s} {wall:10.1f} {inside:10.1f} {over:12.2f} {over90:8.2f}")


if __name__ == "__main__":
    main()
