// Memory estimates and the limit (memory_limit.hpp).
//
// Per-pixel costs, from the peak resident size of the runs (GNU time, %M):
//   simulating a screen: ~56 bytes per fine pixel ((K N)^2: the screen, the
//     pupil field, its propagated copy, the FFT's scratch) plus the P
//     detector planes; taken as 64 B;
//   reconstructing: ~170-200 bytes per pixel at P = 4 (amplitudes, fields,
//     unwrapping, scores); taken as (16 P + 160) B;
//   screen: ~34 B per pixel, taken as 40; propagate: 80.
// Plus 32 MB for the program itself.
#include "apps/nlcwfs/memory_limit.hpp"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/strict_number.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

constexpr double kBase = 32.0 * 1024 * 1024;

double& given_limit() {
  static double bytes = 0;  // 0: the default
  return bytes;
}

// A control group's limit ("max" or missing: none).
double cgroup_limit() {
  for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(f);
    double v = 0;
    if (in >> v && v > 0) return v;
  }
  return INFINITY;
}

double physical_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
  const double phys = pages > 0 && size > 0 ? double(pages) * double(size) : INFINITY;
  return std::min(phys, cgroup_limit());
}

double parse_size(const std::string& text) {
  const std::string label = flag_label("--max-memory");
  std::string number = text;
  double unit = 1.0;
  auto strip = [&](const char* tail) {
    const std::string t(tail);
    if (number.size() > t.size() && number.compare(number.size() - t.size(), t.size(), t) == 0) {
      number.erase(number.size() - t.size());
      return true;
    }
    return false;
  };
  if (!strip("iB")) strip("B");
  if (!number.empty()) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(number.back())));
    const std::string units = "KMGT";
    const std::size_t at = units.find(c);
    if (at != std::string::npos) {
      unit = std::pow(1024.0, double(at + 1));
      number.pop_back();
    }
  }
  const std::string allowed = "allowed: a size > 0 in bytes, or with K, M, G or T (8G, 512M)";
  double v = 0;
  try {
    v = parse_real(label, number);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(label + " = '" + text + "': not a size; " + allowed);
  }
  if (!(v > 0) || !std::isfinite(v * unit)) throw std::invalid_argument(label + " = " + text + ": " + allowed);
  return v * unit;
}

}  // namespace

void add_memory_flag(CLI::App* c) {
  c->add_option_function<std::string>(
       "--max-memory", [](const std::string& text) { given_limit() = parse_size(text); },
       "Refuse a run estimated to need more memory than this (bytes, or K/M/G/T; default: 75% of physical memory)")
      ->type_name(kKindText);
}

double memory_limit_bytes() { return given_limit() > 0 ? given_limit() : 0.75 * physical_bytes(); }

std::string bytes_text(double b) {
  const char* units[] = {"bytes", "KB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1024.0 && u < 6) b /= 1024.0, ++u;
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", b, units[u]);
  return buf;
}

void check_memory(double bytes, const std::string& what) {
  const double limit = memory_limit_bytes();
  if (bytes <= limit) return;
  const std::string source = given_limit() > 0 ? flag_label("--max-memory") + " = " + bytes_text(limit)
                                               : "the limit " + bytes_text(limit) +
                                                     " (75% of the physical memory; --max-memory sets another)";
  throw std::invalid_argument(what + " needs about " + bytes_text(bytes) + " of memory, above " + source +
                              "; allowed: a smaller grid, oversampling or plane count, or a larger --max-memory");
}

double simulation_bytes(const SensorSetup& s, int oversample) {
  const double n = s.grid.n, fine = n * oversample;
  return kBase + 64.0 * fine * fine + (8.0 * double(s.planes.size()) + 32.0) * n * n;
}

double reconstruction_bytes(const SensorSetup& s) {
  const double n = s.grid.n;
  return kBase + (16.0 * double(s.planes.size()) + 160.0) * n * n;
}

double screen_bytes(long n) { return kBase + 40.0 * double(n) * double(n); }
double propagation_bytes(long n) { return kBase + 80.0 * double(n) * double(n); }

void check_run_memory(const SensorSetup& s, int oversample, bool reconstructs) {
  // Screen 0's planes and phases are kept for the pictures while the others stream.
  const double kept = (8.0 * double(s.planes.size()) + 32.0) * s.grid.n * double(s.grid.n);
  const double sim = oversample > 0 ? simulation_bytes(s, oversample) : 0.0;
  const double rec = reconstructs ? reconstruction_bytes(s) : 0.0;
  char what[160];
  std::snprintf(what, sizeof what, "%s at n = %d%s, %zu planes", reconstructs ? "reconstructing" : "simulating",
                s.grid.n, oversample > 1 ? (", oversampling " + std::to_string(oversample)).c_str() : "",
                s.planes.size());
  check_memory(std::max(sim, rec) + (reconstructs ? kept : 0.0), what);
}

}  // namespace nlcwfs::app
