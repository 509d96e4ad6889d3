#!/usr/bin/env python3
"""Checks a rendered sequence set (mrt-render --sequence) against a reference
set (shared/testdata/seq16) in kind: the same truth keys at the top and per
robot, the same fps, IDs that stay with their robot, hidden robots kept in the
truth (visible false), no two centres under 2 R, speeds within the maximum,
and positions that advance by the mean of two frames' velocities / fps
(most steps; bounces and convoys joining are the rest). Prints one JSON line
of what it measured; exits 1 naming the first failed check."""
import argparse, glob, json, math, os, sys


def load(folder):
    names = sorted(glob.glob(os.path.join(folder, "*.json")))
    if not names:
        sys.exit(f"check_sequence_set: no truth files in {folder}")
    for n in names:
        if not os.path.exists(n[:-5] + ".pgm"):
            sys.exit(f"check_sequence_set: {n} has no frame {n[:-5]}.pgm")
    return [json.load(open(n)) for n in names]


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("set")
    p.add_argument("reference")
    p.add_argument("--frames", type=int, required=True)
    p.add_argument("--robots", type=int, required=True)
    p.add_argument("--max-speed", type=float, required=True)
    a = p.parse_args()
    ours, ref = load(a.set), load(a.reference)
    fails = []

    def check(ok, what):
        if not ok and len(fails) < 10:
            fails.append(what)

    check(len(ours) == a.frames, f"{len(ours)} frames, want {a.frames}")
    check(set(ours[0]) == set(ref[0]), f"top-level keys {sorted(ours[0])} differ from {sorted(ref[0])}")
    ref_robot_keys = set(ref[0]["robots"][0])
    check(ours[0]["fps"] == ref[0]["fps"], f"fps {ours[0]['fps']} differs from {ref[0]['fps']}")
    ids = [r["id"] for r in ours[0]["robots"]]
    check(len(ids) == a.robots and len(set(ids)) == len(ids), f"robots {ids}: want {a.robots} unique IDs")
    fps, R = ours[0]["fps"], ours[0]["radius_px"]
    closest, hidden, steps, smooth, fastest = 1e9, 0, 0, 0, 0.0
    for k, t in enumerate(ours):
        check([r["id"] for r in t["robots"]] == ids, f"frame {k}: IDs changed")
        for r in t["robots"]:
            check(set(r) == ref_robot_keys, f"frame {k} robot {r['id']}: keys {sorted(r)}")
            hidden += not r["visible"]
            fastest = max(fastest, math.hypot(r["vx"], r["vy"]))
        rs = t["robots"]
        for i in range(len(rs)):
            for j in range(i):
                closest = min(closest, math.hypot(rs[i]["x"] - rs[j]["x"], rs[i]["y"] - rs[j]["y"]))
        if k:
            for q, r in zip(ours[k - 1]["robots"], rs):
                ex = q["x"] + 0.5 * (q["vx"] + r["vx"]) / fps
                ey = q["y"] + 0.5 * (q["vy"] + r["vy"]) / fps
                steps += 1
                smooth += math.hypot(r["x"] - ex, r["y"] - ey) < 0.1
    check(hidden > 0, "no hidden robot in the truth")
    check(closest >= 2 * R - 1e-3, f"two centres {closest:.4f} px apart, under 2 R = {2 * R}")
    check(fastest <= a.max_speed + 0.01, f"a robot at {fastest:.3f} px/s, over {a.max_speed}")
    check(smooth >= 0.9 * steps, f"only {smooth} of {steps} steps advance by velocity / fps within 0.1 px")
    print(json.dumps({"frames": len(ours), "robots": len(ids), "hidden": hidden, "closest_px": round(closest, 4),
                      "fastest_px_s": round(fastest, 3), "steps_by_velocity": smooth, "steps": steps}))
    for f in fails:
        print("check_sequence_set: " + f, file=sys.stderr)
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
