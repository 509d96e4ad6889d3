#!/usr/bin/env python3
"""Runs mrt-bench's quick set and checks its JSON: every field the report
promises is there, times are positive, accuracies are percentages, and the
tracker actually found the rendered robots. Also checks that bad options fail."""
import json
import math
import subprocess
import sys


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def number(obj, key, where, lo=-math.inf, hi=math.inf):
    if key not in obj:
        fail(f"{where}: missing '{key}'")
    v = obj[key]
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
        fail(f"{where}.{key}: not a finite number: {v!r}")
    if not lo <= v <= hi:
        fail(f"{where}.{key} = {v} outside [{lo}, {hi}]")
    return v


def check_accuracy(acc, where, min_pct, robots):
    """Percentages in 0..100; precision and ID accuracy (over matches) at
    least min_pct, which catches id-convention or scoring mistakes without
    making the smoke test a recall test (tests/api covers detection)."""
    for k in ("precision", "recall", "id_accuracy"):
        number(acc, k, where, 0.0, 100.0)
    for k in ("precision", "id_accuracy"):
        if acc[k] < min_pct:
            fail(f"{where}.{k} = {acc[k]} below {min_pct}")
    number(acc, "pos_rms_px", where, 0.0)
    for k in ("tp", "fp", "fn", "frames"):
        number(acc, k, where, 0)
    if acc["frames"] < 1:
        fail(f"{where}: no frame scored")
    if acc["tp"] < 1:
        fail(f"{where}: no robot found")
    if acc["tp"] + acc["fn"] != robots * acc["frames"]:
        fail(f"{where}: tp + fn = {acc['tp'] + acc['fn']}, expected {robots} robots x {acc['frames']} frames")


def main():
    exe = sys.argv[1]
    run = subprocess.run([exe, "--quick", "--sets", "1024x16", "--reps", "2", "--calibrated", "--paced", "2",
                          "--json", "-"],
                         capture_output=True, text=True, timeout=580)
    if run.returncode != 0:
        fail(f"exit {run.returncode}\n{run.stderr}")
    lines = [l for l in run.stdout.splitlines() if l.strip()]
    if len(lines) != 1:
        fail(f"stdout should be one JSON line, got {len(lines)} lines")
    doc = json.loads(lines[0])

    for k in ("tool", "library_version", "machine", "options", "sets", "ratios"):
        if k not in doc:
            fail(f"missing top-level '{k}'")
    m = doc["machine"]
    if not isinstance(m.get("device"), str) or not m["device"]:
        fail("machine.device empty")
    number(m, "cores", "machine", 1)
    number(m, "opencv_threads", "machine", 1)
    if doc["options"].get("reps") != 2:
        fail("options.reps should be 2")

    sets = doc["sets"]
    if [s.get("name") for s in sets] != ["1024x16"]:
        fail(f"sets should be exactly 1024x16, got {[s.get('name') for s in sets]}")
    s = sets[0]
    if s["size"] != 1024 or s["robots"] != 16:
        fail("set size/robots wrong")
    mrt = s["mrt"]
    st = mrt["stages_ms"]
    for k in ("upload", "segment", "sobel", "detect", "compact", "readback", "cluster", "decode", "filter"):
        number(st, k, "mrt.stages_ms", 0.0)
    # Profiling events must have measured something on the device.
    if number(mrt, "device_ms", "mrt", 0.0) <= 0:
        fail("mrt.device_ms is 0: no profiling times")
    lat = mrt["latency_ms"]
    if number(lat, "mean", "mrt.latency_ms", 0.0) <= 0 or lat["n"] != 2:
        fail("mrt.latency_ms: mean must be > 0 over 2 reps")
    if not lat["min"] <= lat["median"] <= lat["max"]:
        fail("mrt.latency_ms: min <= median <= max violated")
    tp = mrt["throughput"]
    if [t["inflight"] for t in tp] != [1, 2]:
        fail(f"throughput should be for K = 1, 2, got {tp}")
    for t in tp:
        if number(t, "fps", "throughput", 0.0) <= 0:
            fail("throughput fps must be > 0")
        if t["frames"] != 2 * t["inflight"]:
            fail("throughput frames != reps * K")
    pl = mrt.get("pipelined")
    if not isinstance(pl, dict):
        fail("mrt.pipelined (one at a time vs submit/collect) missing")
    if number(pl, "frames", "mrt.pipelined", 1) != 2 * 3:
        fail("mrt.pipelined.frames != reps * 3 blocks")
    one = number(pl, "one_at_a_time_fps", "mrt.pipelined", 0.0)
    sc = number(pl, "submit_collect_fps", "mrt.pipelined", 0.0)
    if one <= 0 or sc <= 0:
        fail("mrt.pipelined: both rates must be > 0")
    if abs(number(pl, "ratio", "mrt.pipelined", 0.0) - sc / one) > 1e-6 * max(1.0, sc / one):
        fail("mrt.pipelined.ratio is not submit_collect_fps / one_at_a_time_fps")
    for k in ("one_at_a_time_cpu_ms", "submit_collect_cpu_ms"):
        if number(pl, k, "mrt.pipelined", 0.0) <= 0:
            fail(f"mrt.pipelined.{k} must be > 0")
    check_accuracy(mrt["accuracy"], "mrt.accuracy", 90.0, 16)
    # --calibrated: the same frames through a 2 x 2 calibrated rig.
    cal = mrt.get("calibrated")
    if not isinstance(cal, dict):
        fail("mrt.calibrated (--calibrated) missing")
    if number(cal, "frames", "mrt.calibrated", 1) != 2 * 12:
        fail("mrt.calibrated.frames != reps * 12 pairs of blocks")
    pairs = cal.get("pair_ratio")
    if not isinstance(pairs, dict) or pairs.get("pairs") != 12:
        fail("mrt.calibrated.pair_ratio: 12 pairs expected")
    lo, med, hi = (number(pairs, k, "mrt.calibrated.pair_ratio", 0.0) for k in ("min", "median", "max"))
    if not 0 < lo <= med <= hi:
        fail(f"mrt.calibrated.pair_ratio: min {lo}, median {med}, max {hi} out of order")
    unc = number(cal, "uncalibrated_fps", "mrt.calibrated", 0.0)
    calf = number(cal, "calibrated_fps", "mrt.calibrated", 0.0)
    if unc <= 0 or calf <= 0:
        fail("mrt.calibrated: both rates must be > 0")
    if abs(number(cal, "ratio", "mrt.calibrated", 0.0) - calf / unc) > 1e-6 * max(1.0, calf / unc):
        fail("mrt.calibrated.ratio is not calibrated_fps / uncalibrated_fps")
    for k in ("uncalibrated_cpu_ms", "calibrated_cpu_ms"):
        if number(cal, k, "mrt.calibrated", 0.0) <= 0:
            fail(f"mrt.calibrated.{k} must be > 0")
    # The quadrants' seams cut the robots standing on them (the layout puts
    # some there), so recall is not checked; precision and IDs are.
    number(cal, "uncalibrated_robots", "mrt.calibrated", 1, 32)
    number(cal, "calibrated_robots", "mrt.calibrated", 1, 32)
    check_accuracy(cal["calibrated_accuracy"], "mrt.calibrated.calibrated_accuracy", 90.0, 16)
    if cal["calibrated_accuracy"]["recall"] < 50:
        fail(f"mrt.calibrated: recall {cal['calibrated_accuracy']['recall']} %: the quadrants lost more than the seams")

    # --paced: latency after idle pauses, cores asleep and kept awake.
    paced = mrt.get("paced")
    if not isinstance(paced, dict):
        fail("mrt.paced (--paced) missing")
    if paced.get("pause_ms") != 2 or paced.get("frames") != 2 * 4:
        fail(f"mrt.paced: pause_ms {paced.get('pause_ms')} (2 expected), frames {paced.get('frames')} (reps * 4 pairs)")
    number(paced, "keep_awake_threads", "mrt.paced", 0)
    for mode in ("asleep_ms", "awake_ms"):
        st = paced.get(mode)
        if not isinstance(st, dict) or st.get("n") != 8:
            fail(f"mrt.paced.{mode}: 8 frames expected")
        if not 0 < number(st, "min", f"mrt.paced.{mode}", 0.0) <= number(st, "mean", f"mrt.paced.{mode}", 0.0) \
                <= number(st, "max", f"mrt.paced.{mode}", 0.0):
            fail(f"mrt.paced.{mode}: min, mean, max out of order")

    cv = s["opencv"]
    if cv is None:
        fail("opencv result missing")
    for k in ("debayer", "hsv", "mask", "downscale", "sobel", "hough", "decode"):
        number(cv["stages_ms"], k, "opencv.stages_ms", 0.0)
    if number(cv["total_ms"], "mean", "opencv.total_ms", 0.0) <= 0:
        fail("opencv total must be > 0")
    # The baseline only has to be a valid measurement, not a good tracker.
    check_accuracy(cv["accuracy"], "opencv.accuracy", 0.0, 16)
    if number(s, "speedup", "set", 0.0) <= 0:
        fail("speedup must be > 0")

    # The quick set has none of the ratio sets: they must be null, not invented.
    r = doc["ratios"]
    for k in ("robots_256_over_64", "size_4096_over_2048", "fpga"):
        if k not in r:
            fail(f"ratios.{k} missing")
        if r[k] is not None:
            fail(f"ratios.{k} should be null without its sets")

    for bad in (["--reps", "0"], ["--sets", "2048y64"], ["--frobnicate"], ["--reps"]):
        b = subprocess.run([exe] + bad, capture_output=True, text=True, timeout=60)
        if b.returncode == 0 or not b.stderr.strip():
            fail(f"{bad}: should fail with a message")
    print("ok:", s["name"], "mrt", lat["mean"], "ms, OpenCV", cv["total_ms"]["mean"], "ms")


if __name__ == "__main__":
    main()
