#!/usr/bin/env bash
# Install what scripts/bench-solver-vs-petsc.py needs, on Debian/Ubuntu:
# PETSc with petsc4py (Debian's python3-petsc4py, for the system python /usr/bin/python3),
# and Debian's scipy + pyamg for the same python. Run as root (or with sudo).
#
#   scripts/install-bench-deps.sh
#
# Afterwards run the comparison with the system python:
#   /usr/bin/python3 scripts/bench-solver-vs-petsc.py
set -euo pipefail

PY=/usr/bin/python3
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi

$SUDO apt-get update
$SUDO apt-get install -y python3-petsc4py python3-scipy python3-numpy python3-pip

# pyamg for the system python, without its dependencies: a plain `pip install pyamg` pulls
# numpy 2 and a new scipy into /usr/local, and Debian's petsc4py (built against Debian's numpy
# 1.24) then fails to import ("numpy.dtype size changed"). pyamg 5.4 needs a newer scipy than
# Debian 12's 1.10 (scipy.sparse.eye_array); 5.0.1 works with it.
if ! $PY -c 'import pyamg' 2>/dev/null; then
    $PY -m pip install --break-system-packages --no-deps "pyamg==5.0.1"
fi

# petsc4py may live under /usr/lib/petscdir/<version>/.../python3/dist-packages only.
if ! $PY -c 'import petsc4py' 2>/dev/null; then
    dir=$(dirname "$(find /usr/lib/petscdir -type d -name petsc4py -path '*python3*' | head -n 1)")
    echo "petsc4py is in $dir: export PYTHONPATH=$dir (the bench script finds it by itself)"
fi
$PY - <<'PY'
import sys
sys.path += __import__("glob").glob("/usr/lib/petscdir/*/*/lib/python3/dist-packages")
import numpy, scipy, pyamg, petsc4py
petsc4py.init()
from petsc4py import PETSc
print("numpy", numpy.__version__, "scipy", scipy.__version__, "pyamg", pyamg.__version__,
      "petsc4py", petsc4py.__version__, "PETSc", "%d.%d.%d" % PETSc.Sys.getVersion())
PY
