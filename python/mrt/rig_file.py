"""The rig calibration file (docs/calibration.md) read in plain Python.

The file is YAML as OpenCV's cv::FileStorage writes it (mrt-calibrate,
mrt-render --rig-cameras): block mappings and sequences, flow sequences of
numbers (which may run over several lines), and `!!opencv-matrix` mappings
(rows, cols, dt, data). This reads that subset, numpy only, so a Python
program needs neither OpenCV nor a YAML package for it; anything else is
refused with the file and line named.
"""
import re

import numpy as _np

_KEY = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*):(?:\s+(.*))?$")


def _scalar(text):
    text = text.strip()
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "\"'":
        return text[1:-1]
    return text


class _Reader:
    def __init__(self, path):
        self.path = str(path)
        self.lines = []  # (line number, indent, text without comment)
        for number, raw in enumerate(open(path, encoding="utf-8").read().splitlines(), 1):
            text = raw.split("#", 1)[0].rstrip() if not raw.lstrip().startswith("%") else ""
            if not text.strip() or text.strip() == "---":
                continue
            self.lines.append((number, len(text) - len(text.lstrip(" ")), text.strip()))
        self.pos = 0

    def fail(self, why, number=None):
        if number is None:
            number = self.lines[min(self.pos, len(self.lines) - 1)][0] if self.lines else 0
        raise ValueError(f"{self.path}:{number}: {why}")

    def flow(self, text, number):
        """A flow sequence [a, b, ...], continued on the next lines until it closes."""
        while text.count("[") > text.count("]"):
            if self.pos >= len(self.lines):
                self.fail("a '[' list is not closed", number)
            text += " " + self.lines[self.pos][2]
            self.pos += 1
        inner = text.strip()
        if not (inner.startswith("[") and inner.endswith("]")) or "[" in inner[1:-1]:
            self.fail("expected a flat list of numbers [ ... ]", number)
        items = [t for t in inner[1:-1].split(",") if t.strip()]
        return [_scalar(t) for t in items]

    def value(self, text, number, indent):
        """The value after 'key:' (text, possibly empty: a nested block)."""
        tag = None
        if text.startswith("!!"):
            tag, _, text = text.partition(" ")
            text = text.strip()
        if text.startswith("["):
            out = self.flow(text, number)
        elif text:
            out = _scalar(text)
        else:
            out = self.block(indent)
        if tag == "!!opencv-matrix":
            if not isinstance(out, dict) or not {"rows", "cols", "data"} <= out.keys():
                self.fail("an !!opencv-matrix needs rows, cols and data", number)
            data = out["data"]
            if not isinstance(data, list) or len(data) != out["rows"] * out["cols"]:
                self.fail(f"the matrix has {len(data) if isinstance(data, list) else 0} numbers, "
                          f"rows x cols is {out['rows']} x {out['cols']}", number)
            out = _np.array(data, dtype=float).reshape(out["rows"], out["cols"])
        elif tag is not None:
            self.fail(f"unknown tag {tag}", number)
        return out

    def block(self, parent_indent):
        """The block of lines indented deeper than parent_indent: a mapping or a sequence."""
        if self.pos >= len(self.lines) or self.lines[self.pos][1] <= parent_indent:
            return None
        indent = self.lines[self.pos][1]
        if self.lines[self.pos][2].startswith("-"):
            seq = []
            while self.pos < len(self.lines) and self.lines[self.pos][1] == indent:
                number, _, text = self.lines[self.pos]
                if not text.startswith("-"):
                    self.fail("expected '-' (a sequence item)", number)
                self.pos += 1
                rest = text[1:].strip()
                if not rest:
                    seq.append(self.block(indent))
                elif rest.startswith("["):
                    seq.append(self.flow(rest, number))
                else:
                    seq.append(_scalar(rest))
            return seq
        mapping = {}
        while self.pos < len(self.lines) and self.lines[self.pos][1] == indent:
            number, _, text = self.lines[self.pos]
            m = _KEY.match(text)
            if not m:
                self.fail(f"expected 'key: value', got {text!r}", number)
            self.pos += 1
            if m.group(1) in mapping:
                self.fail(f"'{m.group(1)}' given twice", number)
            mapping[m.group(1)] = self.value(m.group(2) or "", number, indent)
        return mapping


def read_rig(path):
    """The rig file at `path` as a dict for Tracker.set_calibration: marker_height_mm,
    marker_radius_mm and cameras (a list of dicts: id, image_width, image_height,
    camera_matrix (3 x 3 array), distortion_coefficients, rvec, tvec as arrays).
    ValueError names the file and line of anything it cannot read; the values
    themselves are checked by set_calibration (mrt_tracker_set_calibration)."""
    reader = _Reader(path)
    rig = reader.block(-1)
    if reader.pos < len(reader.lines):
        reader.fail("unexpected indentation")
    if not isinstance(rig, dict):
        raise ValueError(f"{path}: not a rig file (no top-level mapping)")
    for key in ("marker_height_mm", "marker_radius_mm", "cameras"):
        if key not in rig:
            raise ValueError(f"{path}: no '{key}'")
    if not isinstance(rig["cameras"], list) or not all(isinstance(c, dict) for c in rig["cameras"]):
        raise ValueError(f"{path}: cameras must be a sequence of camera mappings")
    return rig
