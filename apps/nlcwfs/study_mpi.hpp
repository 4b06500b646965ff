// A study over mpirun ranks (docs/architecture.md, "The study runner", and
// docs/usage.md, "Studies on a cluster"); built only with -DNLCWFS_MPI=ON.
// Every rank prepares the same configurations from the same flags; rank 0
// alone opens the output folder and the store, and hands every rank the
// points still to do. The tasks are dealt out in a static interleave (task k
// to rank k mod K), each rank runs its share on its own --threads workers
// and sends each finished point to rank 0, which commits it as it arrives.
// A failure on any rank stops the others, and every rank ends with the
// failure of the lowest rank that had one, so one message is printed.
#pragma once

#include "apps/nlcwfs/study_steps.hpp"

namespace nlcwfs::app {

// This process's rank as the launcher (mpirun, or a PMI/PMIx launcher such
// as srun) put it in the environment, read before MPI starts; -1 when the
// process was not started by one, and then the study runs on threads alone.
int launched_rank();

// Under a launcher, before anything is printed: ranks other than 0 write
// nothing (their stdout and stderr go to /dev/null); rank 0, when the
// launcher that started it (mpirun, its parent) has a terminal on stderr,
// writes its stderr to that terminal itself, so that its progress line is
// drawn there (mpirun would pass it on through a pipe, where progress is
// not drawn: docs/usage.md, "Progress"). A no-op outside a launcher.
void route_rank_output();

// Before a failing exit on a rank other than 0 (main.cpp): wait 2 s. Every
// rank fails alike (bad input, or a failure the ranks agreed on), but only
// rank 0 prints it, and mpirun ends the whole job as soon as any rank exits
// non-zero: a rank 1 that exits first can get rank 0 killed before it has
// printed (seen once in about 15 runs of the mpi tests). Rank 0 exiting
// first ends the job with its own status and message; mpirun then stops the
// waiting rank. A no-op on rank 0 and outside a launcher.
void let_rank_0_speak_first();

// The study on every rank of MPI_COMM_WORLD, `threads` workers each. Starts
// and ends MPI. Throws, on every rank, the lowest failing rank's error.
void run_study_over_ranks(const StudySteps& steps, int threads);

}  // namespace nlcwfs::app
