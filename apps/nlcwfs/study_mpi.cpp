#include "apps/nlcwfs/study_mpi.hpp"

#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>

#include "apps/nlcwfs/interrupt.hpp"
#include "apps/nlcwfs/progress.hpp"
#include "apps/nlcwfs/worker_pool.hpp"
#include "model/fft.hpp"

namespace nlcwfs::app {
namespace {

enum Tag : int { kPoint = 1, kDone = 2, kStop = 3, kFinish = 4 };

// A finished point on its way to rank 0, as plain bytes: the ranks run one
// binary on one kind of machine (docs/usage.md, "Studies on a cluster"), so
// the doubles arrive bit for bit.
struct PointPacket {
  int point = -1;
  PointResult result;
};
static_assert(std::is_trivially_copyable<PointPacket>::value, "a point is sent as bytes");

// How a step ended on one rank, in a form that crosses ranks: enough for
// main() to print the same message with the same exit code.
struct Failure {
  enum Kind : char { none = '0', bad_input = 'i', failed = 'f', out_of_memory = 'm', stopped = 's' };
  Kind kind = none;
  std::string message;

  bool real() const { return kind != none && kind != stopped; }
  std::string encode() const { return std::string(1, char(kind)) + message; }
  static Failure decode(const std::string& text) {
    Failure f;
    if (!text.empty()) f.kind = Kind(text[0]), f.message = text.substr(1);
    return f;
  }
  [[noreturn]] void raise() const {
    if (kind == bad_input) throw std::invalid_argument(message);
    if (kind == out_of_memory) throw std::bad_alloc();
    throw std::runtime_error(message);
  }
};

// Thrown in a worker told to stop because another rank failed.
struct Stopped {};

template <class F>
Failure attempt(F&& f) {
  try {
    f();
    return {};
  } catch (const Stopped&) {
    return {Failure::stopped, ""};
  } catch (const std::invalid_argument& e) {
    return {Failure::bad_input, e.what()};
  } catch (const std::bad_alloc&) {
    return {Failure::out_of_memory, ""};
  } catch (const std::exception& e) {
    return {Failure::failed, e.what()};
  }
}

// MPI from MPI_Init to MPI_Finalize. Only the thread that made it calls MPI
// (MPI_THREAD_FUNNELED); the workers hand their points to it. Every rank
// calls end() at the same step; an exception that leaves a rank before that
// (one the ranks did not agree on) skips MPI_Finalize, which would wait for
// the others forever: the rank exits, and mpirun then ends the job (rank 0
// removes its partial folder on the SIGTERM it gets).
class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("MPI did not start (MPI_Init_thread)");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() {
    if (!ended_ && std::uncaught_exceptions() == 0) end();
  }
  void end() {
    // The ranks end together from here: a rank that exits first (a failure
    // every rank agreed on) makes mpirun send SIGCONT to the others, which
    // must then still print and write what they have (interrupt.hpp).
    end_on_parents_continue(false);
    if (!ended_) MPI_Finalize();
    ended_ = true;
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
  bool ended_ = false;
};

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), int(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// The next message from `from` (any tag), whatever its length; its tag in *tag.
std::string receive_text(int from, int* tag) {
  MPI_Status st;
  MPI_Probe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(std::size_t(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  *tag = st.MPI_TAG;
  return text;
}

// After a step every rank took: every rank gets the lowest failing rank's failure.
Failure agree(const Failure& mine, const MpiSession& mpi) {
  const int candidate = mine.real() ? mpi.rank() : mpi.size();
  int lowest = mpi.size();
  MPI_Allreduce(&candidate, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (lowest == mpi.size()) return {};
  std::string text = mpi.rank() == lowest ? mine.encode() : std::string();
  int n = int(text.size());
  MPI_Bcast(&n, 1, MPI_INT, lowest, MPI_COMM_WORLD);
  text.resize(std::size_t(n));
  MPI_Bcast(text.data(), n, MPI_CHAR, lowest, MPI_COMM_WORLD);
  return Failure::decode(text);
}

// This rank's tasks (k = rank, rank + K, ...) on its workers, on a thread of
// its own so that the MPI thread stays free to talk. `deliver` runs on the
// worker that computed the point.
class Share {
 public:
  Share(const StudySteps& steps, const std::vector<std::vector<int>>& tasks, const MpiSession& mpi, int threads,
        std::function<void(int, const PointResult&)> deliver)
      : thread_([this, &steps, &tasks, &mpi, threads, deliver] {
          const int rank = mpi.rank(), size = mpi.size();
          const int mine = (int(tasks.size()) - rank + size - 1) / size;
          failure_ = attempt([&] {
            run_parallel(mine, threads, [&](int worker, int k) {
              for (int i : tasks[std::size_t(rank + k * size)]) {
                if (stop_.load()) throw Stopped{};
                deliver(i, steps.compute(worker, i));
              }
            });
          });
          done_.store(true);
        }) {}
  ~Share() {
    if (thread_.joinable()) thread_.join();
  }
  bool done() const { return done_.load(); }
  void stop() { stop_.store(true); }
  // Once done(): how the share ended (written before done() turns true).
  const Failure& failure() const { return failure_; }
  Failure finish() {
    if (thread_.joinable()) thread_.join();
    return failure_;
  }

 private:
  std::atomic<bool> stop_{false}, done_{false};
  Failure failure_;
  std::thread thread_;  // last: it starts once the members above exist
};

void pause_briefly() { std::this_thread::sleep_for(std::chrono::milliseconds(1)); }

// Rank 0: commit its own points and the others' as they arrive, until every
// rank is done; on the first failure, stop every rank. Returns the failure
// of the lowest rank that had one.
Failure serve(const StudySteps& steps, const std::vector<std::vector<int>>& tasks, const MpiSession& mpi,
              int threads, Progress& progress) {
  std::vector<Failure> by_rank(std::size_t(mpi.size()));
  std::unique_ptr<Share> share;
  by_rank[0] = attempt([&] {
    share = std::make_unique<Share>(steps, tasks, mpi, threads, [&](int i, const PointResult& p) {
      steps.commit(i, p);
      progress.step();
    });
  });
  std::vector<bool> done(std::size_t(mpi.size()), false);
  int waiting = mpi.size() - 1;
  bool stopped = false, store_failed = false;
  auto failed = [&] {
    for (const Failure& f : by_rank)
      if (f.real()) return true;
    return false;
  };
  bool own_done = !share;  // its workers did not start
  while (waiting > 0 || !own_done) {
    if (!own_done && share->done()) {
      own_done = true;
      if (share->failure().real()) by_rank[0] = share->failure();
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag && st.MPI_TAG == kPoint) {
      PointPacket p;
      MPI_Recv(&p, int(sizeof p), MPI_BYTE, st.MPI_SOURCE, kPoint, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      // Committed even after another rank failed (a finished point is good
      // for --resume), unless the store itself failed.
      if (!store_failed) {
        const Failure f = attempt([&] {
          steps.commit(p.point, p.result);
          progress.step();
        });
        if (f.real()) by_rank[0] = f, store_failed = true;  // the store is rank 0's
      }
    } else if (flag) {
      int tag = 0;
      const Failure f = Failure::decode(receive_text(st.MPI_SOURCE, &tag));
      if (tag == kDone) {
        if (f.real()) by_rank[std::size_t(st.MPI_SOURCE)] = f;
        done[std::size_t(st.MPI_SOURCE)] = true;
        --waiting;
      }
    } else {
      pause_briefly();
    }
    if (failed() && !stopped) {
      if (share) share->stop();
      for (int r = 1; r < mpi.size(); ++r)
        if (!done[std::size_t(r)]) send_text("", r, kStop);
      stopped = true;
    }
  }
  if (share) share->finish();
  for (const Failure& f : by_rank)
    if (f.real()) return f;
  return {};
}

// Ranks other than 0: send each point to rank 0 as the workers finish it,
// then how the share ended; then wait for rank 0's word on the whole run.
Failure feed(const StudySteps& steps, const std::vector<std::vector<int>>& tasks, const MpiSession& mpi,
             int threads) {
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<PointPacket> queue;
  std::unique_ptr<Share> share;
  // Whatever fails here, on this thread or on a worker, is told to rank 0.
  Failure mine = attempt([&] {
    share = std::make_unique<Share>(steps, tasks, mpi, threads, [&](int i, const PointResult& p) {
      PointPacket packet;
      packet.point = i;
      packet.result = p;
      std::lock_guard<std::mutex> lock(mutex);
      queue.push_back(packet);
      ready.notify_one();
    });
    for (;;) {
      const bool finished = share->done();  // before the drain: its last points are queued by then
      std::deque<PointPacket> batch;
      {
        std::unique_lock<std::mutex> lock(mutex);
        if (queue.empty() && !finished) ready.wait_for(lock, std::chrono::milliseconds(2));
        batch.swap(queue);
      }
      for (PointPacket& p : batch) MPI_Send(&p, int(sizeof p), MPI_BYTE, 0, kPoint, MPI_COMM_WORLD);
      int flag = 0;
      MPI_Iprobe(0, kStop, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
      if (flag) {
        MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        share->stop();
      }
      if (finished && batch.empty()) break;
    }
  });
  if (share) {
    share->stop();  // a no-op once its workers are done; else (this thread failed) they stop
    const Failure workers = share->finish();
    if (!mine.real()) mine = workers;
  }
  send_text(mine.encode(), 0, kDone);
  for (;;) {  // a stop sent before rank 0 saw our end is read and dropped here
    int tag = 0;
    const std::string text = receive_text(0, &tag);
    if (tag == kFinish) return Failure::decode(text);
  }
}

// A measured FFTW plan depends on timings: ranks measuring at the same time
// could choose different plans and differ in the last bits. Rank 0 makes
// every plan the points need (reading the wisdom file first, as any run
// does) and gives its wisdom to the others, which then measure none, so the
// ranks compute with one process's plans (docs/usage.md, "Studies on a cluster").
Failure share_plans(const StudySteps& steps, bool nothing_to_do, const MpiSession& mpi) {
  std::string wisdom;
  Failure f;
  if (mpi.rank() == 0 && !nothing_to_do) f = attempt([&] {
      steps.plan();
      wisdom = export_fft_wisdom();
    });
  f = agree(f, mpi);
  if (f.real()) return f;
  unsigned long long n = wisdom.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  wisdom.resize(std::size_t(n));
  MPI_Bcast(wisdom.data(), int(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (mpi.rank() != 0) f = attempt([&] { import_fft_wisdom(wisdom); });
  return agree(f, mpi);
}

}  // namespace

int launched_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return -1;
}

void let_rank_0_speak_first() {
  if (launched_rank() > 0) std::this_thread::sleep_for(std::chrono::seconds(2));
}

void route_rank_output() {
  const int rank = launched_rank();
  if (rank < 0) return;
  if (rank > 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null < 0) return;  // then the rank still speaks: noisier, not wrong
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::close(null);
    return;
  }
  if (::isatty(2)) return;
  // The parent's stderr, if it is a terminal (Linux's /proc names it).
  char target[256] = {0};
  const std::string link = "/proc/" + std::to_string(::getppid()) + "/fd/2";
  const ssize_t n = ::readlink(link.c_str(), target, sizeof target - 1);
  if (n <= 0) return;
  const std::string device(target, std::size_t(n));
  if (device.rfind("/dev/pts/", 0) != 0 && device.rfind("/dev/tty", 0) != 0) return;
  const int tty = ::open(device.c_str(), O_WRONLY | O_NOCTTY);
  if (tty < 0) return;
  if (::isatty(tty)) ::dup2(tty, 2);
  ::close(tty);
}

void run_study_over_ranks(const StudySteps& steps, int threads) {
  // mpirun ending the job (SIGTERM to it, or a failed rank) sends SIGCONT a
  // second before SIGTERM: every rank stops at the first (interrupt.hpp).
  // A rank blocked in MPI is no matter: the signal thread ends the process.
  end_on_parents_continue(true);
  MpiSession mpi;
  // A failure every rank agreed on ends MPI on every rank, then is thrown.
  auto stop_if = [&mpi](const Failure& f) {
    if (!f.real()) return;
    mpi.end();
    f.raise();
  };
  // Every rank prepares (bad input is found alike everywhere, memory per
  // node); rank 0 then opens the folder and the store, and only if all
  // ranks are ready, so a failing rank leaves the store as it was.
  stop_if(agree(attempt([&] { steps.prepare(threads); }), mpi));
  std::vector<int> todo;
  Failure f;
  if (mpi.rank() == 0) f = attempt([&] { todo = steps.open(); });
  stop_if(agree(f, mpi));
  // The points to do and the grouping are rank 0's, so every rank deals the
  // same tasks even if their --threads defaults (the cores) differ.
  int header[2] = {int(todo.size()), threads * mpi.size()};
  MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
  todo.resize(std::size_t(header[0]));
  MPI_Bcast(todo.data(), header[0], MPI_INT, 0, MPI_COMM_WORLD);
  const std::vector<std::vector<int>> tasks = steps.tasks(todo, header[1]);
  stop_if(share_plans(steps, todo.empty(), mpi));

  if (mpi.rank() == 0) {
    {
      Progress progress("point", int(todo.size()));  // every rank's points; its line ends before the table
      f = serve(steps, tasks, mpi, threads, progress);
    }
    for (int r = 1; r < mpi.size(); ++r) send_text(f.encode(), r, kFinish);
  } else {
    f = feed(steps, tasks, mpi, threads);
  }
  // Every point is in the store, or every rank knows the failure: MPI ends
  // here on all, and rank 0 writes the files with MPI behind it.
  stop_if(f);
  mpi.end();
  if (mpi.rank() == 0) steps.finish(todo.size());
}

}  // namespace nlcwfs::app
