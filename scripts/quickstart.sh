#!/usr/bin/env bash
# Quick start: install what is missing, build, run the main job on its
# built-in default (D = 0.5 m, 532 nm, D/r0 = 8, four planes) into results/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
"$root/build/apps/nlcwfs/nlcwfs" run --out "${1:-$root/results}"
# The build made the Python module too when pybind11 was found (python/CMakeLists.txt).
if ls "$root"/build/python/nlcwfs.*.so > /dev/null 2>&1; then
  echo "quickstart: Python module: PYTHONPATH=$root/build/python /usr/bin/python3 -c 'import nlcwfs'"
fi
