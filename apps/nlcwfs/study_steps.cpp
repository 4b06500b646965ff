#include "apps/nlcwfs/study_steps.hpp"

#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/worker_pool.hpp"

namespace nlcwfs::app {

void run_study_here(const StudySteps& steps, int threads) {
  steps.prepare(threads);
  const std::vector<int> todo = steps.open();
  const std::vector<std::vector<int>> tasks = steps.tasks(todo, threads);
  {
    Progress progress("point", int(todo.size()));  // its line ends before the table
    run_parallel(int(tasks.size()), threads, [&](int worker, int k) {
      for (int i : tasks[std::size_t(k)]) {
        steps.commit(i, steps.compute(worker, i));
        progress.step();
      }
    });
  }
  steps.finish(todo.size());
}

}  // namespace nlcwfs::app
