"""Shared fixtures of the Python binding's tests: the sample frames of
../shared/testdata (read by a tiny PGM reader, numpy only), the scorer, and
one mrt.Context for the whole run (each context loads the kernels)."""
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
# As meson's test_env: the program cache in the build tree, not ~/.cache.
os.environ.setdefault("MRT_PROGRAM_CACHE", str(REPO / "build" / "program-cache"))
os.environ.setdefault("POCL_CACHE_DIR", str(REPO / "build" / "pocl-cache"))

import mrt  # noqa: E402  (after the cache settings, which PoCL reads once)

TESTDATA = pathlib.Path(os.environ.get("MRT_TESTDATA", REPO.parent / "shared" / "testdata"))
SCORER = TESTDATA.parent / "tools" / "score.py"


def read_pgm(path):
    """A binary PGM (P5, maxval 255) as a 2-D uint8 array: the Bayer mosaic as is."""
    data = pathlib.Path(path).read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; '#' comments between
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    magic, width, height, maxval = fields[0], int(fields[1]), int(fields[2]), int(fields[3])
    if magic != b"P5" or maxval != 255:
        raise ValueError(f"{path}: not an 8-bit binary PGM ({magic!r}, maxval {maxval})")
    pos += 1  # the one whitespace byte after maxval
    return np.frombuffer(data, np.uint8, width * height, pos).reshape(height, width)


def sample_set(name):
    """[(frame name, frame)] of a sample set, with its truth's radius and Bayer pattern."""
    folder = TESTDATA / name
    frames = sorted(folder.glob("*.pgm"))
    assert frames, f"no frames in {folder} (MRT_TESTDATA?)"
    truth = json.loads(frames[0].with_suffix(".json").read_text())
    return [(p.name, read_pgm(p)) for p in frames], truth


def poses_to_json_lines(results):
    """[(source, poses)] as the JSON lines of shared/MARKER.md."""
    lines = []
    for i, (source, poses) in enumerate(results):
        robots = [{"id": int(p["id"]), "x": float(p["x"]), "y": float(p["y"]),
                   "heading": None if np.isnan(p["heading"]) else float(p["heading"])} for p in poses]
        lines.append(json.dumps({"frame": i, "source": source, "robots": robots}))
    return "\n".join(lines) + "\n"


def score(truth_dir, results, tmp_path):
    """shared/tools/score.py's summary of the poses against the set's truth."""
    poses = tmp_path / "poses.jsonl"
    poses.write_text(poses_to_json_lines(results))
    out = subprocess.run([sys.executable, str(SCORER), str(truth_dir), str(poses)], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="session")
def context():
    return mrt.Context("pocl")


@pytest.fixture(scope="session")
def small16():
    return sample_set("small16")
