// Work spread over threads (docs/architecture.md, "The study runner"): items
// 0..count-1 are handed out in index order to `threads` workers; what an item
// computes must depend on its index only, never on which worker ran it or
// when, so results are the same for every thread count. Callers put each
// item's result in a slot of its own and reduce the slots in index order.
#pragma once

#include <functional>

namespace nlcwfs::app {

// The machine's cores (at least 1): the default of --threads.
int available_cores();

// body(worker, item) for every item, worker in [0, threads). An exception
// stops the hand-out; after every worker has returned, the one thrown by the
// lowest item is rethrown, so the error does not depend on scheduling.
void run_parallel(int count, int threads, const std::function<void(int worker, int item)>& body);

}  // namespace nlcwfs::app
