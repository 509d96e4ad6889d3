#!/usr/bin/env python3
"""Robustness table of issue 11: recall, precision and ID per imperfection.

For each imperfection of a real rig's optics at the levels of issue 11
(and the moderate and harsh presets, with ideal optics as the baseline), this
renders a set of frames with mrt-render, tracks it with mrt-replay
(--radius R, defaults otherwise), scores it against the rendered truth (the
same scoring as shared/tools/score.py) and prints a Markdown table with
whether each row meets the issue's target. Sample sets of shared/testdata
(arena64, optics-mix) get rows of their own when the folder is there.

Rendered sets go to --out-dir, one folder per row: frames/ with the frames
and their truth, render.json saying how they were made, and poses.jsonl,
score.json and replay.log of the last tracking. A later run reuses a set
whose command and renderer are unchanged and renders it again otherwise;
tracking always runs again.

Exit status: 0 when the table was made (whether or not every row meets its
target; the table says), 1 when something failed, 2 on a bad command line.
"""
import argparse
import concurrent.futures
import dataclasses
import datetime
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
import threading
import time
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
RENDER_RECORD = "render.json"
FRAME_FILE = re.compile(r"^\d{6}\.(pgm|json)$")


class ToolError(Exception):
    """A failure the user can act on: printed as one line, no traceback."""


@dataclasses.dataclass(frozen=True)
class Target:
    """Issue 11's target for a row; None = no bound on that figure."""
    label: str
    recall_min: float = None
    precision_min: float = None
    id_min: float = None
    wrong_max: float = None
    pos_rms_max: float = None
    heading_rms_max: float = None

    def misses(self, score):
        """Names of the figures of `score` (a row's metrics) outside the target."""
        out = []
        for key, name, bound, below_is_bad in (
                ("recall", "recall", self.recall_min, True),
                ("precision", "precision", self.precision_min, True),
                ("id", "ID", self.id_min, True),
                ("wrong", "wrong", self.wrong_max, False),
                ("pos_rms_px", "position", self.pos_rms_max, False),
                ("heading_rms_deg", "heading", self.heading_rms_max, False)):
            if bound is None:
                continue
            value = score[key]
            if value is None or (value < bound if below_is_bad else value > bound):
                out.append(name)
        return out

    def text(self):
        parts = []
        for name, bound, sign, unit in (
                ("recall", self.recall_min, ">=", " %"), ("precision", self.precision_min, ">=", " %"),
                ("ID", self.id_min, ">=", " %"), ("wrong", self.wrong_max, "<=", " %"),
                ("position RMS", self.pos_rms_max, "<=", " px"),
                ("heading RMS", self.heading_rms_max, "<=", " deg")):
            if bound is not None:
                parts.append(f"{name} {sign} {bound:g}{unit}")
        return ", ".join(parts)


# Issue 11, "Targets" (on frames at R = 13, 2048², 64 robots).
TARGETS = {
    "single": Target("single imperfection", recall_min=99.5, precision_min=99.5, id_min=99, wrong_max=0.5),
    # "a cable or glint over the cells: ID >= 95 %, wrong <= 1 %"; detection as for any single one.
    "occluder": Target("cable or glint", recall_min=99.5, precision_min=99.5, id_min=95, wrong_max=1),
    "moderate": Target("moderate mix", recall_min=99, id_min=97),
    "harsh": Target("harsh mix", recall_min=97, id_min=90, wrong_max=2),
    # "Ideal frames keep today's accuracy": a single imperfection's target
    # and position RMS <= 0.05 px, heading RMS <= 0.5 deg.
    "ideal": Target("ideal", recall_min=99.5, precision_min=99.5, id_min=99, wrong_max=0.5,
                    pos_rms_max=0.05, heading_rms_max=0.5),
}


@dataclasses.dataclass(frozen=True)
class Row:
    name: str           # what --rows selects
    group: str          # --rows also selects a whole group
    imperfection: str   # the table's first column
    level: str
    target: str         # key of TARGETS
    render_args: tuple = ()  # mrt-render options on top of size, robots, frames, seed, radius
    sample_set: str = ""     # a shared/testdata folder, tracked as it is instead of rendered
    replay_args: tuple = ()  # mrt-replay options besides --radius


def _rendered_rows():
    rows = [Row("ideal", "ideal", "none (baseline)", "ideal optics", "ideal", ("--optics", "ideal"))]
    for scale in ("0.8", "0.9", "1.1", "1.2"):
        rows.append(Row(f"radius-{scale}", "radius", "ring radius off radius_px", f"{scale} x",
                        "single", ("--radius-scale", scale)))
    for pct in (4, 8, 12):
        rows.append(Row(f"distortion-{pct}", "distortion", "barrel distortion at the tile's edge", f"{pct} %",
                        "single", ("--distortion", f"{pct / 100:g}")))
    # The issue asks for ellipses of axis ratio down to 0.85 (cos 31.8 deg).
    for deg, ratio in ((10, "0.98"), (20, "0.94"), (30, "0.87")):
        rows.append(Row(f"tilt-{deg}", "tilt", "camera tilt", f"{deg} deg (axis ratio {ratio})", "single",
                        ("--tilt", str(deg))))
    for sigma in ("1.4", "1.6", "1.8", "2.0"):
        rows.append(Row(f"blur-{sigma}", "blur", "defocus blur", f"sigma {sigma} px", "single",
                        ("--blur", sigma)))
    for px in (6, 8):
        rows.append(Row(f"motion-{px}", "motion", "motion blur", f"up to {px} px", "single",
                        ("--motion-blur", str(px))))
    for px in (2, 4):
        rows.append(Row(f"cable-{px}", "cable", "dark cable on 30 % of markers", f"{px} px wide", "occluder",
                        ("--cables", "0.3", "--cable-width", str(px))))
    rows.append(Row("glints-30", "glints", "specular glints", "on 30 % of markers", "occluder",
                    ("--glints", "0.3")))
    for gain in ("0.4", "2.0"):
        rows.append(Row(f"exposure-{gain}", "exposure", "exposure", f"{gain} x", "single",
                        ("--exposure", gain)))
    rows.append(Row("white-balance-30", "white-balance", "white balance per camera", "+-30 %", "single",
                    ("--white-balance", "0.3")))
    rows.append(Row("noise-10", "noise", "read noise", "sigma 10", "single", ("--noise", "10")))
    rows.append(Row("moderate", "moderate", "all together", "moderate preset", "moderate",
                    ("--optics", "moderate")))
    rows.append(Row("harsh", "harsh", "all together", "harsh preset", "harsh", ("--optics", "harsh")))
    return rows


# shared/testdata's own sets (an independent renderer); their README gives
# the options to run them with.
SAMPLE_ROWS = [
    Row("arena64", "samples", "sample set arena64", "ideal optics", "ideal",
        sample_set="arena64", replay_args=("--bayer", "GRBG")),
    # Milder than the moderate preset in most respects, so that preset's target.
    Row("optics-mix", "samples", "sample set optics-mix", "mild mix", "moderate",
        sample_set="optics-mix", replay_args=("--bayer", "GRBG")),
]

ROWS = _rendered_rows() + SAMPLE_ROWS


def select_rows(spec, parser):
    """Rows named by --rows (names or groups, comma-separated), in table order."""
    if spec is None:
        return list(ROWS), False
    wanted = [w.strip() for w in spec.split(",") if w.strip()]
    if not wanted:
        parser.error("--rows wants one or more row or group names, comma-separated")
    known = {r.name for r in ROWS} | {r.group for r in ROWS}
    unknown = [w for w in wanted if w not in known]
    if unknown:
        parser.error(f"--rows: unknown row or group {', '.join(repr(u) for u in unknown)}; "
                     f"rows are {', '.join(r.name for r in ROWS)}; groups are "
                     f"{', '.join(dict.fromkeys(r.group for r in ROWS))}")
    return [r for r in ROWS if r.name in wanted or r.group in wanted], True


def file_sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def tail_of(text, lines=6):
    return "\n".join(text.strip().splitlines()[-lines:])


class Runner:
    """Renders and tracks rows: at most `jobs` heavy processes at once, and
    one mrt-replay at a time (it is threaded itself)."""

    def __init__(self, args):
        self.args = args
        self.out_dir = Path(args.out_dir)
        self.renderer_sha256 = file_sha256(args.render)
        self.replay_lock = threading.Lock()
        self.print_lock = threading.Lock()

    def note(self, msg):
        with self.print_lock:
            print(msg, file=sys.stderr, flush=True)

    def render_args(self, row):
        a = self.args
        return ["--width", str(a.size), "--height", str(a.size), "--robots", str(a.robots),
                "--frames", str(a.frames), "--seed", str(a.seed), "--radius", f"{a.radius:g}",
                *row.render_args]

    def prepare_rendered(self, row, folder, frames_dir):
        """Renders `row` into `frames_dir` unless an identical render is
        there; `folder` holds the record. Returns whether it reused one."""
        args = self.render_args(row)
        record = {"render_args": args, "renderer_sha256": self.renderer_sha256, "complete": True}
        record_path = folder / RENDER_RECORD
        frames = [frames_dir / f"{i:06d}.{ext}" for i in range(self.args.frames) for ext in ("pgm", "json")]
        if record_path.is_file():
            try:
                old = json.loads(record_path.read_text())
            except (OSError, ValueError):
                old = None
            if old == record and all(f.is_file() for f in frames):
                return True
            # Ours: clear the frames we wrote before rendering anew.
            if frames_dir.is_dir():
                for f in frames_dir.iterdir():
                    if FRAME_FILE.match(f.name):
                        f.unlink()
        elif folder.exists() and any(folder.iterdir()):
            raise ToolError(f"{folder} holds files but no {RENDER_RECORD}: not a set this tool made; "
                            "remove it or pick another --out-dir")
        frames_dir.mkdir(parents=True, exist_ok=True)
        # Written first as incomplete, so that an interrupted render is known
        # to be ours and is redone.
        record_path.write_text(json.dumps(dict(record, complete=False)) + "\n")
        cmd = [self.args.render, "--out", str(frames_dir), *args]
        run = subprocess.run(cmd, capture_output=True, text=True)
        if run.returncode != 0:
            raise ToolError(f"mrt-render failed for row {row.name} (exit {run.returncode}): "
                            f"{tail_of(run.stderr) or '(no message)'}\n  command: {shlex.join(cmd)}")
        record_path.write_text(json.dumps(record) + "\n")
        return False

    def track(self, row, frames_dir, truth_dir, folder):
        score_path = folder / "score.json"
        cmd = [self.args.replay, "--radius", f"{self.args.radius:g}", *row.replay_args,
               "--truth", str(truth_dir), "--truth-json", str(score_path),
               "--output", str(folder / "poses.jsonl")]
        if self.args.device:
            cmd += ["--device", self.args.device]
        cmd.append(str(frames_dir))
        score_path.unlink(missing_ok=True)  # never read a score of an earlier run
        with self.replay_lock:
            run = subprocess.run(cmd, capture_output=True, text=True)
        (folder / "replay.log").write_text(run.stderr)
        if run.returncode != 0:
            raise ToolError(f"mrt-replay failed for row {row.name} (exit {run.returncode}): "
                            f"{tail_of(run.stderr) or '(no message)'}\n  command: {shlex.join(cmd)}")
        try:
            score = json.loads(score_path.read_text())
        except (OSError, ValueError) as e:
            raise ToolError(f"mrt-replay wrote no readable score for row {row.name} ({score_path}: {e})")
        return score, cmd

    def run_row(self, row):
        folder = self.out_dir / row.name
        t0 = time.monotonic()
        if row.sample_set:
            sample = Path(self.args.testdata) / row.sample_set
            folder.mkdir(parents=True, exist_ok=True)
            how = f"sample set {sample}"
            frames_dir = truth_dir = sample
            render_cmd = None
        else:
            # The frames apart from the record and outputs: mrt-replay --truth
            # takes every .json in the truth folder for a frame's truth.
            frames_dir = truth_dir = folder / "frames"
            reused = self.prepare_rendered(row, folder, frames_dir)
            how = "reused the rendered set" if reused else f"rendered in {time.monotonic() - t0:.1f} s"
            render_cmd = ["mrt-render", "--out", str(frames_dir), *self.render_args(row)]
        t1 = time.monotonic()
        score, replay_cmd = self.track(row, frames_dir, truth_dir, folder)
        self.note(f"  {row.name}: {how}, tracked in {time.monotonic() - t1:.1f} s")
        return row_result(row, score, render_cmd, ["mrt-replay", *replay_cmd[1:]])

    def run(self, rows):
        self.out_dir.mkdir(parents=True, exist_ok=True)
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            futures = [pool.submit(self.run_row, r) for r in rows]
            try:
                return [f.result() for f in futures]
            except BaseException:
                for f in futures:
                    f.cancel()
                raise


def row_result(row, score, render_cmd, replay_cmd):
    target = TARGETS[row.target]
    metrics = {
        # Pooled over every frame of the row: one robot counts the same wherever it is.
        "recall": score["pooled_recall"],
        "precision": score["pooled_precision"],
        "id": score["id_accuracy"],
        "unknown": score["id_unknown"],
        "wrong": score["id_wrong"],
        "pos_rms_px": score["pos_rms_px"],
        "heading_rms_deg": score["heading_rms_deg"],
    }
    misses = target.misses(metrics)
    return {
        "row": row.name, "imperfection": row.imperfection, "level": row.level,
        "robots": score["tp"] + score["fn"], "frames": score["frames"],
        **metrics,
        "tp": score["tp"], "fp": score["fp"], "fn": score["fn"],
        "target": row.target, "target_text": target.text(),
        "meets_target": not misses, "missed": misses,
        "render_command": render_cmd, "replay_command": replay_cmd,
    }


def fmt(value, digits):
    return "—" if value is None else f"{value:.{digits}f}"


def markdown_table(results):
    lines = ["| imperfection | level | robots | recall % | precision % | ID % | unknown % | wrong % "
             "| position RMS px | heading RMS deg | meets target |",
             "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in results:
        meets = "yes" if r["meets_target"] else "**no**: " + ", ".join(r["missed"])
        lines.append(f"| {r['imperfection']} | {r['level']} | {r['robots']} | {fmt(r['recall'], 2)} "
                     f"| {fmt(r['precision'], 2)} | {fmt(r['id'], 2)} | {fmt(r['unknown'], 2)} "
                     f"| {fmt(r['wrong'], 2)} | {fmt(r['pos_rms_px'], 3)} | {fmt(r['heading_rms_deg'], 2)} "
                     f"| {meets} |")
    return lines


def figures_command(args):
    """The command line that gives the same figures: every option that
    changes them, none of the paths that only say where things go."""
    cmd = ["tools/robustness/robustness_table.py", "--size", str(args.size), "--robots", str(args.robots),
           "--frames", str(args.frames), "--seed", str(args.seed), "--radius", f"{args.radius:g}"]
    if args.rows:
        cmd += ["--rows", args.rows]
    if args.device:
        cmd += ["--device", args.device]
    return shlex.join(cmd)


def git_commit():
    try:
        head = subprocess.run(["git", "-C", str(REPO_ROOT), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(REPO_ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return head + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def markdown_report(results, meta):
    a = meta["options"]
    used = sorted({r["target"] for r in results}, key=list(TARGETS).index)
    lines = [
        f"Generated by `{meta['command']}` on {meta['date']} at commit {meta['commit']}"
        f" (device: {meta['device']}).",
        f"Rendered rows: {a['frames']} frame(s) of {a['size']}² with {a['robots']} robots each, "
        f"R = {a['radius']:g} px, seed {a['seed']}; tracked with `mrt-replay --radius {a['radius']:g}`, "
        "defaults otherwise. Recall and precision are pooled over the row's frames; ID, unknown and "
        "wrong are shares of the robots found.",
        "",
        *markdown_table(results),
        "",
        "Targets (issue 11): " + "; ".join(f"{TARGETS[t].label}: {TARGETS[t].text()}" for t in used) + ".",
    ]
    return "\n".join(lines) + "\n"


def positive_int(lo, hi):
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"wants an integer, got {text!r}")
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"wants an integer in {lo}..{hi}, got {v}")
        return v
    return parse


def radius_value(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"wants a number, got {text!r}")
    if not 2 <= v <= 1000:
        raise argparse.ArgumentTypeError(f"wants a radius in px in 2..1000, got {text}")
    return v


def make_parser():
    build = REPO_ROOT / "build"
    p = argparse.ArgumentParser(
        prog="robustness_table.py", description=__doc__.split("\n\n")[0],
        epilog="Rows: " + ", ".join(r.name for r in ROWS) + ". Groups: "
               + ", ".join(dict.fromkeys(r.group for r in ROWS)) + ".")
    p.add_argument("--out-dir", default=str(build / "robustness-sets"),
                   help="folder for the rendered sets, one subfolder per row, reused when their "
                        "render command is unchanged (default build/robustness-sets)")
    p.add_argument("--size", type=positive_int(64, 32768), default=2048, help="frame width and height (2048)")
    p.add_argument("--robots", type=positive_int(1, 100000), default=64, help="robots per frame (64)")
    p.add_argument("--frames", type=positive_int(1, 10000), default=4,
                   help="frames per rendered row (4: 256 robots, so that one robot is 0.4 %%)")
    p.add_argument("--radius", type=radius_value, default=13.0, help="ring radius R in px (13)")
    p.add_argument("--seed", type=positive_int(0, 2**63 - 1), default=1, help="mrt-render's seed (1)")
    p.add_argument("--rows", help="comma-separated rows or groups to run (default all)")
    p.add_argument("--markdown", help="also write the Markdown report to this file")
    p.add_argument("--json", help="write every row's figures, target and commands as JSON to this file")
    p.add_argument("--render", default=str(build / "tools" / "mrt-render"), help="the mrt-render binary")
    p.add_argument("--replay", default=str(build / "tools" / "replay" / "mrt-replay"),
                   help="the mrt-replay binary")
    p.add_argument("--device", help="mrt-replay's --device (default: its own, $MRT_DEVICE)")
    p.add_argument("--testdata", default=os.environ.get("MRT_TESTDATA", str(REPO_ROOT.parent / "shared" / "testdata")),
                   help="shared/testdata, for the sample-set rows ($MRT_TESTDATA, else ../shared/testdata)")
    p.add_argument("--jobs", type=positive_int(1, 64), default=2,
                   help="heavy processes at once: renders run beside one mrt-replay (2)")
    return p


def main(argv):
    parser = make_parser()
    args = parser.parse_args(argv)
    if args.size % 2:
        parser.error(f"--size must be even (a Bayer mosaic), got {args.size}")
    rows, named = select_rows(args.rows, parser)

    for name, path in (("mrt-render", args.render), ("mrt-replay", args.replay)):
        if not os.path.isfile(path) or not os.access(path, os.X_OK):
            raise ToolError(f"{name} not found at {path}: build it (ninja -C build) or pass --"
                            f"{'render' if name == 'mrt-render' else 'replay'} PATH")
    # Found out now rather than after the whole run.
    for option, path in (("--markdown", args.markdown), ("--json", args.json)):
        if path and not Path(path).resolve().parent.is_dir():
            raise ToolError(f"{option} {path}: no folder {Path(path).resolve().parent} to write it in")
    samples = [r for r in rows if r.sample_set]
    missing = [r for r in samples if not (Path(args.testdata) / r.sample_set).is_dir()]
    if missing:
        if named:
            raise ToolError(f"sample set {Path(args.testdata) / missing[0].sample_set} not found "
                            "(pass --testdata DIR)")
        print(f"robustness_table: no {', '.join(r.sample_set for r in missing)} under {args.testdata}; "
              "those rows are left out", file=sys.stderr)
        rows = [r for r in rows if r not in missing]
    if not rows:
        raise ToolError("no rows to run")

    print(f"robustness_table: rows {', '.join(r.name for r in rows)} into {args.out_dir}", file=sys.stderr)
    t0 = time.monotonic()
    results = Runner(args).run(rows)
    print(f"robustness_table: done in {time.monotonic() - t0:.0f} s", file=sys.stderr)

    meta = {
        "command": figures_command(args),
        "argv": argv,
        "date": datetime.date.today().isoformat(),
        "commit": git_commit(),
        "device": args.device or os.environ.get("MRT_DEVICE") or "mrt-replay's default",
        "options": {"size": args.size, "robots": args.robots, "frames": args.frames,
                    "radius": args.radius, "seed": args.seed},
    }
    report = markdown_report(results, meta)
    sys.stdout.write(report)
    if args.markdown:
        Path(args.markdown).write_text(report)
    if args.json:
        Path(args.json).write_text(json.dumps({**meta, "rows": results}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except ToolError as e:
        print(f"robustness_table: error: {e}", file=sys.stderr)
        sys.exit(1)
    except OSError as e:
        print(f"robustness_table: error: {e.filename or ''}: {e.strerror}", file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt:
        print("robustness_table: interrupted", file=sys.stderr)
        sys.exit(130)
