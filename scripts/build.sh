#!/usr/bin/env bash
# Configures and builds nlcwfs in build/ (Release). Extra arguments go to cmake.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NLCWFS_BUILD_DIR:-$root/build}
# With OpenMPI installed (scripts/install-deps.sh installs it) the one build
# is the MPI build, so the mpi test label runs in it; without, it is not.
# A -DNLCWFS_MPI=... among the arguments comes later and wins.
mpi=OFF
if command -v mpirun > /dev/null && command -v mpicxx > /dev/null; then mpi=ON; fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DNLCWFS_MPI=$mpi "$@" > /dev/null
cmake --build "$build" -j "$(nproc)"
