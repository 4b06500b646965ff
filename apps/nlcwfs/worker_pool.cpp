#include "apps/nlcwfs/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace nlcwfs::app {

int available_cores() { return std::max(1, int(std::thread::hardware_concurrency())); }

void run_parallel(int count, int threads, const std::function<void(int worker, int item)>& body) {
  threads = std::max(1, std::min(threads, count));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  int error_item = count;
  std::exception_ptr error;
  auto work = [&](int worker) {
    while (!failed.load()) {
      const int item = next.fetch_add(1);
      if (item >= count) return;
      try {
        body(worker, item);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (item < error_item) error_item = item, error = std::current_exception();
        failed = true;
      }
    }
  };
  if (threads == 1) {
    work(0);  // no thread to start: the one-core path is the plain loop
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w) pool.emplace_back(work, w);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace nlcwfs::app
