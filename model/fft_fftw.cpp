// FFTW backend, compiled only when FFTW3 was found.
//
// Plans: FFTW_ESTIMATE is 10x slower than a measured plan for 2-D transforms
// here (N = 1024: 50 ms against 4.4 ms), so aligned plans are FFTW_MEASURE.
// A measured plan depends on timings, and another plan may round differently;
// to keep "same seed, same bits" across runs, the plans are kept as FFTW
// wisdom in a file (NLCWFS_FFTW_WISDOM, default ~/.cache/nlcwfs/fftw-wisdom)
// that every run imports first: the first run on a machine measures, every
// later run reuses those plans. NLCWFS_FFTW_WISDOM=none plans with
// FFTW_ESTIMATE instead (deterministic everywhere, slower).
//
// fftw_execute_dft needs data with the alignment the plan was made for, so
// each object holds an aligned plan and an FFTW_UNALIGNED (estimated)
// fallback and picks one per call.
#ifdef NLCWFS_HAVE_FFTW
#include <fftw3.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "model/fft.hpp"

namespace nlcwfs {
namespace {

// The FFTW planner is not thread-safe; plan creation and destruction hold this.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// Where wisdom lives; empty: do not measure.
std::string wisdom_path() {
  const char* env = std::getenv("NLCWFS_FFTW_WISDOM");
  if (env) return std::string(env) == "none" ? std::string() : std::string(env);
  const char* cache = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (cache && *cache) return std::string(cache) + "/nlcwfs/fftw-wisdom";
  if (home && *home) return std::string(home) + "/.cache/nlcwfs/fftw-wisdom";
  return std::string();
}

// Called with the planner mutex held. Imports the wisdom file once per process.
void import_wisdom_once(const std::string& path) {
  static bool done = false;
  if (done || path.empty()) return;
  done = true;
  fftw_import_wisdom_from_filename(path.c_str());  // a missing file is fine
}

// Called with the planner mutex held, after new plans were measured. Written
// to a temporary and renamed, so a concurrent run never reads half a file.
void export_wisdom(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  if (fftw_export_wisdom_to_filename(tmp.c_str())) std::rename(tmp.c_str(), path.c_str());
  std::remove(tmp.c_str());
}

fftw_complex* as_fftw(cplx* p) { return reinterpret_cast<fftw_complex*>(p); }

class PlanPair {
 public:
  // make(buffer, sign, flags) returns a plan for the given buffer.
  template <class Make>
  PlanPair(std::size_t count, Make make) {
    std::lock_guard<std::mutex> lock(planner_mutex());
    const std::string wisdom = wisdom_path();
    import_wisdom_once(wisdom);
    fftw_complex* buf = fftw_alloc_complex(count);
    bool measured = false;
    for (int s = 0; s < 2; ++s) {
      const int sign = s == 0 ? FFTW_FORWARD : FFTW_BACKWARD;
      if (!wisdom.empty()) {
        // Wisdom only: no measuring if this plan is already known.
        aligned_[s] = make(buf, sign, FFTW_MEASURE | FFTW_WISDOM_ONLY);
        // Not known here: another run may have measured it since this process
        // imported the file (a long-lived one, such as the Python module's):
        // its plan, not a second measurement, keeps the two runs' bits equal.
        if (!aligned_[s]) {
          fftw_import_wisdom_from_filename(wisdom.c_str());
          aligned_[s] = make(buf, sign, FFTW_MEASURE | FFTW_WISDOM_ONLY);
        }
        if (!aligned_[s]) {
          aligned_[s] = make(buf, sign, FFTW_MEASURE);
          measured = true;
        }
      } else {
        aligned_[s] = make(buf, sign, FFTW_ESTIMATE);
      }
      unaligned_[s] = make(buf, sign, FFTW_ESTIMATE | FFTW_UNALIGNED);
    }
    if (measured) export_wisdom(wisdom);
    alignment_ = fftw_alignment_of(reinterpret_cast<double*>(buf));
    fftw_free(buf);
  }
  ~PlanPair() {
    std::lock_guard<std::mutex> lock(planner_mutex());
    for (int s = 0; s < 2; ++s) {
      fftw_destroy_plan(aligned_[s]);
      fftw_destroy_plan(unaligned_[s]);
    }
  }
  PlanPair(const PlanPair&) = delete;
  PlanPair& operator=(const PlanPair&) = delete;

  void run(cplx* data, bool inverse) const {
    const int s = inverse ? 1 : 0;
    const bool aligned = fftw_alignment_of(reinterpret_cast<double*>(data)) == alignment_;
    fftw_execute_dft(aligned ? aligned_[s] : unaligned_[s], as_fftw(data), as_fftw(data));
  }

 private:
  fftw_plan aligned_[2]{};
  fftw_plan unaligned_[2]{};
  int alignment_ = 0;
};

class FftwFft1 final : public Fft1 {
 public:
  explicit FftwFft1(int n) : n_(n) {}
  void forward(cplx* d, long stride) override { plan(stride).run(d, false); }
  void inverse(cplx* d, long stride) override { plan(stride).run(d, true); }
  int n() const override { return n_; }

 private:
  // Plans are cached per stride (rows use 1, columns use N).
  const PlanPair& plan(long stride) {
    if (!plan_ || stride != stride_) {
      plan_.reset();
      const int n = n_;
      const int st = static_cast<int>(stride);
      plan_ = std::make_unique<PlanPair>(std::size_t(n) * stride, [n, st](fftw_complex* b, int sign, unsigned fl) {
        fftw_iodim dim{n, st, st};
        return fftw_plan_guru_dft(1, &dim, 0, nullptr, b, b, sign, fl);
      });
      stride_ = stride;
    }
    return *plan_;
  }
  int n_;
  long stride_ = 0;
  std::unique_ptr<PlanPair> plan_;
};

class FftwFft2 final : public Fft2 {
 public:
  explicit FftwFft2(int n)
      : n_(n), plans_(std::size_t(n) * n, [n](fftw_complex* b, int sign, unsigned fl) {
          return fftw_plan_dft_2d(n, n, b, b, sign, fl);
        }) {}
  void forward(Field& f) override { run(f, false); }
  void inverse(Field& f) override { run(f, true); }
  int n() const override { return n_; }

 private:
  void run(Field& f, bool inv) {
    if (f.rows() != n_ || f.cols() != n_)
      throw std::invalid_argument("fft2: field is " + std::to_string(f.rows()) + " x " + std::to_string(f.cols()) +
                                  ", plan is " + std::to_string(n_) + " x " + std::to_string(n_));
    plans_.run(f.data(), inv);
  }
  int n_;
  PlanPair plans_;
};

}  // namespace

std::string export_fft_wisdom() {
  std::lock_guard<std::mutex> lock(planner_mutex());
  const std::string wisdom = wisdom_path();
  if (wisdom.empty()) return std::string();
  import_wisdom_once(wisdom);
  char* text = fftw_export_wisdom_to_string();
  if (!text) throw std::runtime_error("FFTW could not export its wisdom");
  std::string out(text);
  std::free(text);  // fftw_export_wisdom_to_string allocates with malloc
  return out;
}

void import_fft_wisdom(const std::string& text) {
  if (text.empty()) return;
  std::lock_guard<std::mutex> lock(planner_mutex());
  const std::string wisdom = wisdom_path();
  if (wisdom.empty()) return;  // estimated plans: nothing to share
  import_wisdom_once(wisdom);  // first, so the imported plans win
  if (!fftw_import_wisdom_from_string(text.c_str()))
    throw std::runtime_error("FFTW refused the imported wisdom (" + std::to_string(text.size()) + " bytes)");
}

std::unique_ptr<Fft1> make_fftw_fft1(int n) { return std::make_unique<FftwFft1>(n); }
std::unique_ptr<Fft2> make_fftw_fft2(int n) { return std::make_unique<FftwFft2>(n); }

}  // namespace nlcwfs
#else
#include <string>

#include "model/fft.hpp"

namespace nlcwfs {
std::string export_fft_wisdom() { return std::string(); }
void import_fft_wisdom(const std::string&) {}
}  // namespace nlcwfs
#endif
