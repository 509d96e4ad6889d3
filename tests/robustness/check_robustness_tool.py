#!/usr/bin/env python3
"""tools/robustness/robustness_table.py's command line, on tiny frames: bad
input gets one clear error line and the right exit status, never a
traceback; a rendered set is reused while its command is unchanged and
rendered anew when it changes or was left unfinished; a foreign folder is
never overwritten; the Markdown and JSON outputs agree with the score.

usage: check_robustness_tool.py ROBUSTNESS_TABLE_PY MRT_RENDER MRT_REPLAY
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

TOOL = RENDER = REPLAY = None
# Small enough for a fraction of a second per row.
TINY = ["--size", "256", "--robots", "4", "--frames", "2"]


def run_tool(*args, binaries=True):
    cmd = [sys.executable, TOOL, *args]
    if binaries:
        cmd += ["--render", RENDER, "--replay", REPLAY, "--device", os.environ.get("MRT_TEST_DEVICE", "pocl")]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300)


class BadInput(unittest.TestCase):
    def assert_error(self, run, status, says):
        self.assertEqual(run.returncode, status, run.stderr)
        self.assertEqual(run.stdout, "")
        self.assertNotIn("Traceback", run.stderr)
        self.assertIn(says, run.stderr)

    def test_unknown_row_lists_the_rows(self):
        run = run_tool("--rows", "ideal,no-such-row")
        self.assert_error(run, 2, "unknown row or group 'no-such-row'")
        self.assertIn("blur-2.0", run.stderr)

    def test_empty_rows(self):
        self.assert_error(run_tool("--rows", ","), 2, "--rows wants one or more")

    def test_numbers_out_of_range(self):
        self.assert_error(run_tool("--frames", "0"), 2, "--frames: wants an integer in 1..")
        self.assert_error(run_tool("--size", "two"), 2, "--size: wants an integer")
        self.assert_error(run_tool("--size", "257"), 2, "--size must be even")
        self.assert_error(run_tool("--radius", "1"), 2, "--radius: wants a radius")
        self.assert_error(run_tool("--jobs", "0"), 2, "--jobs: wants an integer in 1..")

    def test_missing_binary(self):
        run = run_tool("--rows", "ideal", "--render", "/no/such/mrt-render", binaries=False)
        self.assert_error(run, 1, "mrt-render not found at /no/such/mrt-render")

    def test_output_folder_missing(self):
        self.assert_error(run_tool("--rows", "ideal", "--json", "/no/such/folder/t.json"), 1,
                          "--json /no/such/folder/t.json: no folder")

    def test_named_sample_set_missing(self):
        self.assert_error(run_tool("--rows", "arena64", "--testdata", "/no/such/testdata"), 1,
                          "sample set /no/such/testdata/arena64 not found")

    def test_render_failure_passes_the_reason(self):
        with tempfile.TemporaryDirectory() as out:
            run = run_tool("--rows", "ideal", "--size", "64", "--robots", "200", "--out-dir", out)
            self.assert_error(run, 1, "mrt-render failed for row ideal")
            self.assertIn("use fewer robots or a bigger frame", run.stderr)

    def test_foreign_folder_is_left_alone(self):
        with tempfile.TemporaryDirectory() as out:
            os.makedirs(os.path.join(out, "ideal"))
            keep = os.path.join(out, "ideal", "notes.txt")
            with open(keep, "w") as f:
                f.write("mine\n")
            self.assert_error(run_tool("--rows", "ideal", *TINY, "--out-dir", out), 1, "not a set this tool made")
            with open(keep) as f:
                self.assertEqual(f.read(), "mine\n")


class Runs(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.tmp.name, "sets")
        self.frame = os.path.join(self.out, "ideal", "frames", "000000.pgm")
        self.record = os.path.join(self.out, "ideal", "render.json")

    def tearDown(self):
        self.tmp.cleanup()

    def run_ideal(self, *extra):
        md = os.path.join(self.tmp.name, "t.md")
        js = os.path.join(self.tmp.name, "t.json")
        run = run_tool("--rows", "ideal", *TINY, "--out-dir", self.out, "--markdown", md, "--json", js, *extra)
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(md) as f:
            self.assertEqual(f.read(), run.stdout)
        with open(js) as f:
            return run, json.load(f)

    def test_outputs_agree_with_the_score(self):
        run, result = self.run_ideal()
        [row] = result["rows"]
        self.assertEqual(row["row"], "ideal")
        self.assertEqual(row["robots"], 8)
        self.assertEqual(row["frames"], 2)
        self.assertEqual(row["tp"] + row["fn"], 8)
        # The row's figures are mrt-replay's score of the set, as written.
        with open(os.path.join(self.out, "ideal", "score.json")) as f:
            score = json.load(f)
        self.assertEqual(row["recall"], score["pooled_recall"])
        self.assertEqual(row["wrong"], score["id_wrong"])
        self.assertEqual(row["meets_target"], not row["missed"])
        table = [line for line in run.stdout.splitlines() if line.startswith("| none (baseline) | ideal optics |")]
        self.assertEqual(len(table), 1, run.stdout)
        self.assertIn(f"| {row['recall']:.2f} |", table[0])
        self.assertIn("Targets (issue 11): ideal:", run.stdout)

    def test_set_reused_until_its_command_changes(self):
        run, _ = self.run_ideal()
        self.assertIn("ideal: rendered in", run.stderr)
        first = os.stat(self.frame).st_mtime_ns
        run, _ = self.run_ideal()
        self.assertIn("ideal: reused the rendered set", run.stderr)
        self.assertEqual(os.stat(self.frame).st_mtime_ns, first)
        run, _ = self.run_ideal("--seed", "2")
        self.assertIn("ideal: rendered in", run.stderr)
        with open(self.record) as f:
            render_args = json.load(f)["render_args"]
        self.assertEqual(render_args[render_args.index("--seed") + 1], "2")

    def test_unfinished_render_is_redone(self):
        self.run_ideal()
        with open(self.record) as f:
            record = json.load(f)
        record["complete"] = False
        with open(self.record, "w") as f:
            json.dump(record, f)
        run, _ = self.run_ideal()
        self.assertIn("ideal: rendered in", run.stderr)
        with open(self.record) as f:
            self.assertTrue(json.load(f)["complete"])


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    TOOL, RENDER, REPLAY = sys.argv[1:]
    unittest.main(argv=sys.argv[:1], verbosity=2)
