// The steps of a study run (docs/architecture.md, "The study runner"), as a
// runner sees them. One process with threads (run_study_here) and mpirun
// ranks (study_mpi.hpp) call the same steps in the same order, so a point's
// result cannot depend on where it ran; only the writer (the one process,
// or rank 0) opens the store and the output folder.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "apps/nlcwfs/study_point.hpp"

namespace nlcwfs::app {

struct StudySteps {
  // Every process: the configurations and their screen sources, for up to
  // `threads` workers of its own. Throws on bad input.
  std::function<void(int threads)> prepare;
  // The writer: the output folder and the store; returns the points still
  // to do, in index order.
  std::function<std::vector<int>()> open;
  // The writer under MPI, before any other rank computes: makes every FFT
  // plan the points need (docs/architecture.md, "The study runner"), so the
  // ranks can share its plans instead of measuring their own.
  std::function<void()> plan;
  // The points to do grouped into tasks for `workers` workers in all (the
  // grouping changes speed, never results).
  std::function<std::vector<std::vector<int>>(const std::vector<int>& todo, int workers)> tasks;
  // Any process, on worker `worker` of its own: one point.
  std::function<PointResult(int worker, int point)> compute;
  // The writer: commits a finished point to the store (any thread).
  std::function<void(int point, const PointResult& result)> commit;
  // The writer, once every point is stored: the output files and the summary.
  std::function<void(std::size_t computed)> finish;
};

// One process: the tasks on `threads` workers, each point committed as it is done.
void run_study_here(const StudySteps& steps, int threads);

}  // namespace nlcwfs::app
