#!/usr/bin/env python3
"""mrt-replay --track on a driving sequence, scored by shared/tools/score_tracks.py.

Usage: check_seq16_tracks.py MRT_REPLAY SET_DIR SCORE_TRACKS_PY [--rendered]

Without --rendered SET_DIR is shared/testdata/seq16 (the independent
renderer's); with it, the project renderer's `small` preset
(scripts/render-sequence.sh, the render-seq-small target).

seq16: 30 frames, 12 robots driving, turning and bouncing off walls, 1 %
misprinted cells, 2 % hidden. Thresholds are the issue's where they can be
reached: no ID switch, every ID right. Two robots are hidden in frame 1,
when their tracks hold one pose and so no velocity: neither can follow
them, so each is counted lost (and not kept while hidden) once; that is
all the loss allowed.

The rendered set hides robot 2 for 0.3 s (frames 10..18). It is reversed
by the wall between frames 8 and 9 (hidden in 8 by the set's 2 % random
hiding), so the one pose it shows after the bump gives its track no
velocity to coast on: its eight hidden frames after the first are lost,
and nothing can follow them. What the issue asks of it holds and is
checked here: it comes back on the track it had before (every truth robot
hidden for 5 frames or more must).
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
RENDERED_LIMITS = dict(LIMITS, lost=("<=", 8), covered=(">=", 97.5), hidden_kept=(">=", 50.0),
                       pos_rms_px=("<=", 0.4))


def track_numbers(seq, lines):
    """Per frame: truth id -> (visible, matched track number or None), matched
    as score_tracks.py does (nearest first, one to one, <= 0.5 R)."""
    import math
    import os
    out = []
    for line in lines:
        rec = json.loads(line)
        name = os.path.splitext(os.path.basename(rec.get("source", "")))[0]
        with open(os.path.join(seq, name + ".json")) as f:
            gt = json.load(f)
        tracks = rec.get("tracks") or []
        pairs = sorted((math.hypot(g["x"] - t["x"], g["y"] - t["y"]), i, j)
                       for i, g in enumerate(gt["robots"]) for j, t in enumerate(tracks))
        used_g, used_t, match = set(), set(), {}
        for d, i, j in pairs:
            if d <= 0.5 * gt["radius_px"] and i not in used_g and j not in used_t:
                used_g.add(i), used_t.add(j)
                match[i] = tracks[j]["track"]
        out.append({g["id"]: (g.get("visible", True), match.get(i)) for i, g in enumerate(gt["robots"])})
    return out


def hidden_robots_return(per_frame, min_hidden=5):
    """Problems with robots hidden min_hidden frames or more: each must come
    back on the track it had when last seen."""
    bad, last_seen, hidden_run, returned = [], {}, {}, 0
    for k, robots in enumerate(per_frame):
        for rid, (visible, number) in robots.items():
            if not visible:
                hidden_run[rid] = hidden_run.get(rid, 0) + 1
                continue
            run = hidden_run.pop(rid, 0)
            if run >= min_hidden:
                before = last_seen.get(rid)
                if before is None or number != before:
                    bad.append("robot %d hidden %d frames came back in frame %d on track %s, had %s"
                               % (rid, run, k, number, before))
                else:
                    returned += 1
                    print("robot %d hidden %d frames came back in frame %d on its track %d" % (rid, run, k, number))
            if number is not None:
                last_seen[rid] = number
    if returned == 0 and not bad:
        bad.append("no robot was hidden %d frames or more and came back: the set does not test it" % min_hidden)
    return bad


def main():
    replay, seq, scorer = sys.argv[1:4]
    rendered = "--rendered" in sys.argv[4:]
    limits = RENDERED_LIMITS if rendered else LIMITS
    label = "rendered sequence" if rendered else "seq16"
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
    print(label, "tracks:", json.dumps(result))
    bad = []
    for key, (op, limit) in limits.items():
        value = result.get(key)
        ok = value is not None and (value <= limit if op == "<=" else value >= limit)
        if not ok:
            bad.append("%s = %s, needs %s %s" % (key, value, op, limit))
    if rendered:
        bad += hidden_robots_return(track_numbers(seq, lines))
    if result.get("frames") != 30:
        bad.append("frames = %s, needs 30" % result.get("frames"))
    if bad:
        sys.exit(label + " tracks: " + "; ".join(bad))


if __name__ == "__main__":
    main()
