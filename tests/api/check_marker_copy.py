#!/usr/bin/env python3
"""docs/marker.md, the marker contract installed with mrt.h, says what
../shared/MARKER.md (the project's contract) says: the two are equal but for
the copy's note on where it comes from.

usage: check_marker_copy.py DOCS_MARKER_MD SHARED_MARKER_MD"""
import re
import sys


def body(path: str) -> str:
    with open(path) as f:
        return re.sub(r"\n<!--.*?-->\n", "", f.read(), flags=re.DOTALL)


copy, shared = sys.argv[1], sys.argv[2]
if body(copy) != body(shared):
    print(f"{copy} differs from {shared}: copy the contract again (cp {shared} {copy}) "
          "and keep the note at its top", file=sys.stderr)
    sys.exit(1)
print(f"{copy} is {shared}")
