#include "apps/nlcwfs/threads_flag.hpp"

#include "apps/nlcwfs/typed_flags.hpp"
#include "apps/nlcwfs/worker_pool.hpp"

namespace nlcwfs::app {

void add_threads_flag(CLI::App* c, int& threads) {
  threads = available_cores();
  add_integer(c, "--threads", threads, "Worker threads (results are the same for every count)", 1, kMaxThreads);
}

}  // namespace nlcwfs::app
