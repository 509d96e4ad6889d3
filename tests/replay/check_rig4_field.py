#!/usr/bin/env python3
"""mrt-replay --calibration on rig4, scored by shared/tools/score.py on the field.

Usage: check_rig4_field.py MRT_REPLAY RIG4_DIR SCORE_PY

rig4: one field scene through four calibrated 1024² cameras (tilted up to
3 deg, k1 about -0.17, overlapping about 1 m; markers 100 mm high, R = 50
mm), replayed with its true calibration. Issue 12's targets: recall and
precision 100 %, field position RMS <= 1 mm, heading RMS <= 0.5 deg, every
robot in an overlap reported once (no truth robot matched twice, no pose
left unmatched: 0 duplicates). The worst robot's field error, which the RMS
hides, is checked here against the truth (score.py gives only the RMS).
"""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile


def main():
    replay, rig4, score_py = sys.argv[1:4]
    cams = [os.path.join(rig4, "cam%d" % c) for c in range(4)]
    overlay = tempfile.mkdtemp(prefix="rig4-overlay-")
    run = subprocess.run([replay, "--device", "pocl", "--calibration", os.path.join(rig4, "rig.yaml"),
                          "--overlay", overlay, "--tiles"] + cams, capture_output=True, text=True, timeout=240)
    sys.stderr.write(run.stderr)
    if run.returncode != 0:
        print("mrt-replay failed:", run.returncode)
        return 1
    lines = [json.loads(l) for l in run.stdout.splitlines() if l.strip()]
    score = subprocess.run([sys.executable, score_py, os.path.join(rig4, "truth"), "-"], input=run.stdout,
                           capture_output=True, text=True, timeout=60)
    if score.returncode != 0:
        print("score.py failed:", score.stderr)
        return 1
    s = json.loads(score.stdout.splitlines()[0])
    print(json.dumps(s))

    # The worst robot, and duplicates, matched on the field as score.py does
    # (nearest first within 0.5 marker radius).
    worst = 0.0
    duplicates = 0
    overlaps = 0
    for line in lines:
        with open(os.path.join(rig4, "truth", line["source"].replace(".pgm", ".json"))) as f:
            truth = json.load(f)
        reach = 0.5 * truth["marker_radius_mm"]
        for pose in line["robots"]:
            if len(pose.get("seen_by", [])) > 1:
                overlaps += 1
        for g in truth["robots"]:
            near = [math.hypot(p["field"]["x"] - g["field"]["x"], p["field"]["y"] - g["field"]["y"]) for p in line["robots"]]
            near = sorted(d for d in near if d <= reach)
            if near:
                worst = max(worst, near[0])
            duplicates += max(0, len(near) - 1)
    print("field max %.3f mm, %d duplicates, %d robots seen by two or more cameras" % (worst, duplicates, overlaps))

    failures = []
    def need(ok, what):
        if not ok:
            failures.append(what)
    # The overlay: each of the four 1024² views in a 2 x 2 grid.
    pngs = sorted(os.listdir(overlay))
    need(pngs == ["000000.png", "000001.png"], "an overlay PNG per frame")
    for name in pngs:
        with open(os.path.join(overlay, name), "rb") as f:
            head = f.read(24)
        os.remove(os.path.join(overlay, name))
        need(struct.unpack(">II", head[16:24]) == (2048, 2048), name + " holds the four views, 2 x 2")
    os.rmdir(overlay)
    need(s["precision"] == 100.0 and s["pooled_precision"] == 100.0, "precision 100 %")
    need(s["recall"] == 100.0 and s["pooled_recall"] == 100.0, "recall 100 %")
    need(s["fp"] == 0 and s["fn"] == 0 and s["tp"] == 128, "128 robots found, none extra")
    need(s["id_accuracy"] == 100.0, "every ID right")
    need(s.get("field_rms_mm") is not None and s["field_rms_mm"] <= 1.0, "field RMS <= 1 mm")
    need(s["heading_rms_deg"] is not None and s["heading_rms_deg"] <= 0.5, "heading RMS <= 0.5 deg")
    need(worst <= 3.0, "worst robot within 3 mm")
    need(duplicates == 0, "no robot reported twice")
    need(overlaps > 0, "robots in overlaps reported (seen_by)")
    need("duplicate sightings merged" in run.stderr, "the summary counts the merged sightings")
    # --track on a calibrated rig tracks on the field: each frame's tracks
    # carry "field" {x, y, heading, vx, vy, omega} in mm (no pixel x, y: a
    # track's pixels would belong to several cameras), and every robot has
    # a track at its field pose (rig4's two frames are two scenes: the
    # second frame's robots start new tracks beside the first's coasting).
    tracked = subprocess.run([replay, "--device", "pocl", "--quiet", "--track", "--fps", "30", "--calibration",
                              os.path.join(rig4, "rig.yaml"), "--tiles"] + cams,
                             capture_output=True, text=True, timeout=240)
    need(tracked.returncode == 0, "--calibration --track runs")
    tlines = [json.loads(l) for l in tracked.stdout.splitlines() if l.strip()]
    need(len(tlines) == 2, "--track: two lines")
    for n, line in enumerate(tlines):
        tracks = line.get("tracks", [])
        need(all("field" in t and "x" not in t for t in tracks), "--track: tracks in field units only")
        if n == 0:
            need(len(tracks) == len(line["robots"]), "--track: one track per robot of the first frame")
        for r in line["robots"]:
            near = [t for t in tracks if math.hypot(t["field"]["x"] - r["field"]["x"],
                                                    t["field"]["y"] - r["field"]["y"]) < 1.0]
            need(len(near) == 1, "--track: frame %d robot %d has one track at its field pose" % (n, r["id"]))
    for f in failures:
        print("FAILED:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
