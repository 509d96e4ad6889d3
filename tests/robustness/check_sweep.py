#!/usr/bin/env python3
"""Sweep of issue 11's imperfections at CI size: one case per imperfection
(the issue's hardest level), the moderate and harsh presets, and ideal optics
as the control, each rendered by mrt-render and tracked by mrt-replay through
tools/robustness/robustness_table.py. Every case holds recall, precision, ID,
unknown and wrong IDs to the thresholds in THRESHOLDS.

usage: check_sweep.py ROBUSTNESS_TABLE_PY MRT_RENDER MRT_REPLAY
"""
import collections
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile

# 8 frames of 32 robots: 256 robots per case, so that one robot is 0.39 %,
# finer than the 0.5 % bounds, for about a second of tracking a case.
SIZE, ROBOTS, FRAMES, SEED = 1024, 32, 8, 1

Thresholds = collections.namedtuple("Thresholds", "recall_min precision_min id_min unknown_max wrong_max")

# All in %. Each is what the code achieved when it was set (the comment's
# "measured": recall, precision, ID, unknown, wrong, on PoCL at commit
# 16615b1: IDs by elimination and automatic white balance) with about one robot
# of slack, rounded outward to half a percent, so that any lost or misread
# robot beyond that fails. Where today's code is below issue 11's target,
# the threshold guards today's level and the comment gives the target
# ("target ..."); raise it as the code gets there. Recall and precision are
# over all 256 robots, ID, unknown and wrong over those found.
THRESHOLDS = {
    # The control: if this fails too, the optics are not what broke.
    "ideal": Thresholds(99.5, 99.5, 99.5, 0.5, 0.5),          # measured 100, 100, 100, 0, 0
    # Ring radius 0.8 x radius_px, the low end of the default radius range.
    "radius-0.8": Thresholds(98.0, 99.5, 99.0, 1.0, 0.5),     # measured 98.83, 100, 99.61, 0.40, 0; target recall 99.5
    # The tiles' corners squash rings to axis ratio ~0.7 at ~0.7 R. With the
    # default radius range down to 0.68 R (it was 0.75 R: 95.70, 100, 100,
    # 0, 0) all are found, the corners' squashed cells not always read.
    "distortion-12": Thresholds(99.5, 99.5, 98.5, 1.5, 0.5),  # measured 100, 100, 99.22, 0.78, 0; target ID 99
    "tilt-30": Thresholds(99.5, 99.5, 99.5, 0.5, 0.5),        # measured 100, 100, 100, 0, 0
    "blur-2.0": Thresholds(99.5, 99.5, 90.5, 9.0, 1.0),       # measured 100, 100, 91.02, 8.59, 0.39; target ID 99, wrong 0.5
    "motion-8": Thresholds(99.5, 99.5, 98.0, 1.5, 1.5),       # measured 100, 100, 98.44, 0.78, 0.78; target ID 99, wrong 0.5
    # Raised when cables were found on the floor beyond the ring (80.86,
    # 18.75, 0.39 before).
    "cable-4": Thresholds(99.5, 99.5, 82.0, 17.5, 1.0),       # measured 100, 100, 82.81, 16.80, 0.39; target ID 95
    "glints-30": Thresholds(99.5, 99.5, 95.5, 4.0, 1.5),      # measured 100, 100, 96.48, 2.73, 0.78; target wrong 1
    "exposure-0.4": Thresholds(99.5, 99.5, 99.5, 0.5, 0.5),   # measured 100, 100, 100, 0, 0
    # Raised when markers across a camera seam were read on each camera's
    # levels, a scale re-read no longer traded an ID for a better fit, and
    # an all-white barcode was read where every cell pixel clips.
    "exposure-2.0": Thresholds(99.5, 99.5, 99.0, 1.0, 0.5),   # measured 100, 100, 99.61, 0.39, 0
    # With automatic white balance (mrt_params.white_balance; without it:
    # 76.17, 100, 96.92, 3.08, 0, 195 found). The recovered camera's
    # robots are found, some of its white-clipped discs unread.
    # Raised with the seam levels as exposure-2.0 (16 frames of 64 robots
    # at 2048^2: 99.41 % ID).
    "white-balance-30": Thresholds(99.5, 99.5, 98.0, 1.5, 0.5),  # measured 100, 100, 98.83, 1.17, 0; target ID 99
    "noise-10": Thresholds(99.5, 99.5, 99.5, 0.5, 0.5),       # measured 100, 100, 100, 0, 0
    # Raised with the floor test of cables (93.36, 6.25, 0.39 before).
    "moderate": Thresholds(99.5, 99.5, 93.5, 6.5, 1.0),       # measured 100, 100, 94.53, 5.47, 0; target ID 97
    # Blur 1.6 px with motion up to 8 px smears the 2.6 px cells away; the
    # rest of the mix then takes what evidence is left (see the note of
    # issue 11).
    "harsh": Thresholds(70.5, 99.0, 7.5, 92.5, 1.0),          # measured 72.27, 100, 8.11, 91.89, 0 (185 found); target recall 97, ID 90
}

# (figure in the tool's JSON, its name, threshold field, whether it is a floor)
CHECKS = (
    ("recall", "recall", "recall_min", True),
    ("precision", "precision", "precision_min", True),
    ("id", "ID", "id_min", True),
    ("unknown", "unknown", "unknown_max", False),
    ("wrong", "wrong", "wrong_max", False),
)


def load_tool(path):
    spec = importlib.util.spec_from_file_location("robustness_table", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def uncovered_imperfections(tool):
    """The tool's rendered groups (one per imperfection of issue 11, and the
    presets) that no case here exercises: each must have one."""
    covered = {row.group for row in tool.ROWS if row.name in THRESHOLDS}
    return sorted({row.group for row in tool.ROWS if not row.sample_set} - covered)


def check_row(row, limits):
    """The failures of one row of the tool's JSON against its thresholds."""
    failures = []
    expected = ROBOTS * FRAMES
    if row["robots"] != expected or row["frames"] != FRAMES:
        failures.append(f"scored {row['robots']} robots in {row['frames']} frames, rendered {expected} in {FRAMES}")
    for key, name, field, is_floor in CHECKS:
        value, bound = row[key], getattr(limits, field)
        if value is None or (value < bound if is_floor else value > bound):
            failures.append(f"{name} {value} % {'<' if is_floor else '>'} {bound} %")
    return failures


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    tool_path, render, replay = argv
    tool = load_tool(tool_path)
    missing = uncovered_imperfections(tool)
    unknown = sorted(set(THRESHOLDS) - {row.name for row in tool.ROWS})
    if missing or unknown:
        print(f"FAIL: imperfections without a case: {missing}; cases the tool has no row for: {unknown}")
        return 1

    work = tempfile.mkdtemp(prefix="mrt-robustness-sweep-")
    results_path = os.path.join(work, "results.json")
    cmd = [sys.executable, tool_path, "--render", render, "--replay", replay,
           "--device", os.environ.get("MRT_TEST_DEVICE", "pocl"),
           "--size", str(SIZE), "--robots", str(ROBOTS), "--frames", str(FRAMES), "--seed", str(SEED),
           "--rows", ",".join(THRESHOLDS), "--out-dir", os.path.join(work, "sets"), "--json", results_path]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    sys.stdout.write(run.stdout)
    sys.stdout.write(run.stderr)
    if run.returncode != 0:
        print(f"FAIL: the robustness tool exited {run.returncode}; sets kept in {work}")
        return 1
    with open(results_path) as f:
        rows = {r["row"]: r for r in json.load(f)["rows"]}

    failures = []
    for name, limits in THRESHOLDS.items():
        if name not in rows:
            failures.append(f"{name}: no result")
            continue
        failures += [f"{name}: {why}" for why in check_row(rows[name], limits)]
    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        print("A regression, or a change that moved these figures on purpose: then re-measure and set "
              f"THRESHOLDS in {__file__} anew (see its comment). Sets kept in {work}")
        return 1
    shutil.rmtree(work, ignore_errors=True)
    print(f"ok: {len(THRESHOLDS)} cases within their thresholds")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
