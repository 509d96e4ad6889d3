#!/usr/bin/env python3
"""mrt-replay --track on shared/testdata/seq16, scored by shared/tools/score_tracks.py.

Usage: check_seq16_tracks.py MRT_REPLAY TESTDATA_DIR SCORE_TRACKS_PY

seq16: 30 frames, 12 robots driving, turning and bouncing off walls, 1 %
misprinted cells, 2 % hidden. Thresholds are the issue's where they can be
reached: no ID switch, every ID right. Two robots are hidden in frame 1,
when their tracks hold one pose and so no velocity: neither can follow
them, so each is counted lost (and not kept while hidden) once; that is
all the loss allowed.
"""
import json
import subprocess
import sys

LIMITS = {  # key: (comparison, limit)
    "id_switches": ("<=", 0),
    "lost": ("<=", 2),
    "covered": (">=", 99.0),
    "id_correct": (">=", 99.5),
    "hidden_kept": (">=", 66.0),
    "speed_err_median": ("<=", 0.03),
    "pos_rms_px": ("<=", 0.2),
}


def main():
    replay, testdata, scorer = sys.argv[1:4]
    seq = testdata + "/seq16"
    run = subprocess.run([replay, "--track", "--fps", "30", "--radius", "13", "--bayer", "GRBG", "--quiet", seq],
                         capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        sys.exit("mrt-replay failed (%d): %s" % (run.returncode, run.stderr))
    lines = [l for l in run.stdout.splitlines() if l.strip()]
    for l in lines:
        if "tracks" not in json.loads(l):
            sys.exit("a line without \"tracks\": " + l[:200])
    score = subprocess.run([sys.executable, scorer, seq], input=run.stdout, capture_output=True, text=True,
                           timeout=120, check=True)
    result = json.loads(score.stdout)
    print("seq16 tracks:", json.dumps(result))
    bad = []
    for key, (op, limit) in LIMITS.items():
        value = result.get(key)
        ok = value is not None and (value <= limit if op == "<=" else value >= limit)
        if not ok:
            bad.append("%s = %s, needs %s %s" % (key, value, op, limit))
    if result.get("frames") != 30:
        bad.append("frames = %s, needs 30" % result.get("frames"))
    if bad:
        sys.exit("seq16 tracks: " + "; ".join(bad))


if __name__ == "__main__":
    main()
