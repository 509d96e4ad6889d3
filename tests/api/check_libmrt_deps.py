#!/usr/bin/env python3
"""libmrt loads no OpenCV, nor what OpenCV drags in (X11, GLX, LAPACK, BLAS,
TBB), and its pkg-config file needs no opencv4.pc (issue 14): an embedder
gets the C API, OpenCL and the C++ runtime, nothing else.

usage: check_libmrt_deps.py LIBMRT_SO MRT_PC
Checks the library's NEEDED entries (readelf -d), everything ldd resolves
for it, and every Requires/Libs line of the .pc file, and that
`pkg-config --cflags --libs mrt` resolves with that .pc file."""
import os
import re
import subprocess
import sys

FORBIDDEN = re.compile(r"opencv|libX11|libxcb|libGL|lapack|blas|tbb|gfortran", re.IGNORECASE)


def main() -> int:
    lib, pc = sys.argv[1], sys.argv[2]
    bad = []
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                        subprocess.run(["readelf", "-d", lib], check=True, capture_output=True, text=True).stdout)
    if not needed:
        bad.append(f"readelf found no NEEDED entries in {lib}")
    bad += [f"NEEDED {n}" for n in needed if FORBIDDEN.search(n)]
    loaded = [line.split()[0] for line in
              subprocess.run(["ldd", lib], check=True, capture_output=True, text=True).stdout.splitlines() if line.strip()]
    bad += [f"ldd loads {n}" for n in loaded if FORBIDDEN.search(n)]
    with open(pc) as f:
        for line in f:
            if re.match(r"(Requires|Libs)", line) and FORBIDDEN.search(line):
                bad.append(f"{os.path.basename(pc)}: {line.strip()}")
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.dirname(pc))
    flags = subprocess.run(["pkg-config", "--cflags", "--libs", "mrt"], env=env, capture_output=True, text=True)
    if flags.returncode != 0:
        bad.append(f"pkg-config --cflags --libs mrt failed: {flags.stderr.strip()}")
    elif FORBIDDEN.search(flags.stdout):
        bad.append(f"pkg-config --cflags --libs mrt gives {flags.stdout.strip()}")
    print(f"{os.path.basename(lib)} NEEDED: {' '.join(needed)}")
    print(f"ldd: {' '.join(loaded)}")
    print(f"pkg-config: {flags.stdout.strip()}")
    for b in bad:
        print(f"FAIL: {b}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
