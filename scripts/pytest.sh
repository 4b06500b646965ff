#!/usr/bin/env bash
# The Python tests (CTest label python, python/CMakeLists.txt): pytest on a
# folder with a given interpreter. pytest's exit status 5, "no tests
# collected", is a failure named as such: the test exists only when the
# module was built, so an empty run means the tests were lost (a moved
# folder, a bad -k), not that there was nothing to test.
#   scripts/pytest.sh PYTHON FOLDER [pytest arguments]
set -uo pipefail
python=$1
folder=$2
shift 2
"$python" -m pytest -q -p no:cacheprovider -s "$folder" "$@"
rc=$?
if [ "$rc" -eq 5 ]; then
  echo "pytest.sh: pytest collected no tests in $folder (exit status 5); the python label needs its tests" >&2
  exit 1
fi
exit "$rc"
