// The C simulation test bench of the synthesis top (hls/top.cpp): reads one
// frame's inputs and the expected outputs from the vector file that the test
// HlsTopCxx14.WritesVitisVectors (tests/hls/test_hls_top_cxx14.cpp) writes,
// runs nlcwfs_top, and compares every phase word, its TLAST, every metric
// word and the status word. Exit status 0 when all are equal, 1 otherwise
// (the first difference printed). C++14 and <cstdio> only, so that Vitis
// HLS's csim and this project's host build (CTest: vitis_tb_top, label hls)
// run the same file.
//
//   vitis_tb_top [VECTOR_FILE]   (default: NLCWFS_VITIS_VECTORS/frame.txt)
//
// Vector file (text, one record per line, numbers in decimal):
//   config planes max_iter crop_lo crop_hi n_pupil tol_sq_n inv_npupil
//   variants pupil_amplitude relax   the GS variants: 0 or 1, the Q1.16 word
//   escape relax_escape escape_shift the escape relaxation: its Q1.16 word (0: off), the shift
//   tilt on w0 .. w7              the tilt start: 0 or 1, the eight weight words
//   twiddle k re im            N/2 lines, raw words of fixed<18, 2>
//   transfer s i re im         (planes + 1) N lines, bit-reversed bins
//   pupil a bit                N^2 lines
//   word data last             planes N^2 lines
//   expect_status word
//   expect_metric word         one line per loop
//   expect_phase data last     N^2 lines
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "hls/top.hpp"

#ifndef NLCWFS_VITIS_VECTORS
#define NLCWFS_VITIS_VECTORS "."
#endif

namespace {

using P = nlcwfs::hls::TopParams;

TopCoefC coef(long long re, long long im) {
  return TopCoefC(nlcwfs::from_raw<P::Coef>(re), nlcwfs::from_raw<P::Coef>(im));
}

// Static: megabytes at N = 128, too large for a stack.
TopCoefC g_twiddle[kTopN / 2];
TopCoefC g_transfer[kTopMaxPlanes + 1][kTopN];
std::uint8_t g_pupil[kTopN * kTopN];
TopIntensityStream g_in("intensity");
TopPhaseStream g_out("phase");
TopMetricStream g_metric("metric");
std::uint16_t g_expect_phase[kTopN * kTopN];
bool g_expect_last[kTopN * kTopN];
unsigned long long g_expect_metric[P::kMaxIterations];

}  // namespace

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : NLCWFS_VITIS_VECTORS "/frame.txt";
  std::FILE* f = std::fopen(path, "r");
  if (!f) {
    std::fprintf(stderr, "vitis_tb_top: cannot read %s\n", path);
    return 1;
  }
  nlcwfs::hls::KernelConfig cfg;
  unsigned long long expect_status = 0;
  int metrics = 0, phases = 0, words = 0;
  char key[32];
  while (std::fscanf(f, "%31s", key) == 1) {
    long long a = 0, b = 0, c = 0, d = 0;
    if (!std::strcmp(key, "config")) {
      unsigned long long tol = 0, inv = 0;
      if (std::fscanf(f, "%d %d %d %d %d %llu %llu", &cfg.planes, &cfg.max_iter, &cfg.crop_lo, &cfg.crop_hi,
                      &cfg.n_pupil, &tol, &inv) != 7)
        break;
      cfg.tol_sq_n = tol;
      cfg.inv_npupil = inv;
    } else if (!std::strcmp(key, "variants")) {
      int pupamp = 0;
      unsigned relax = 0;
      if (std::fscanf(f, "%d %u", &pupamp, &relax) != 2) break;
      cfg.pupil_amplitude = pupamp != 0;
      cfg.relax = relax;
    } else if (!std::strcmp(key, "escape")) {
      unsigned word = 0;
      if (std::fscanf(f, "%u %d", &word, &cfg.escape_shift) != 2) break;
      cfg.relax_escape = word;
    } else if (!std::strcmp(key, "tilt")) {
      int on = 0;
      if (std::fscanf(f, "%d", &on) != 1) break;
      cfg.tilt_start = on != 0;
      bool ok = true;
      for (int p = 0; p < nlcwfs::hls::KernelConfig::kTiltWeights && ok; ++p) {
        long long w = 0;
        ok = std::fscanf(f, "%lld", &w) == 1;
        cfg.tilt_weight[p] = w;
      }
      if (!ok) break;
    } else if (!std::strcmp(key, "twiddle") && std::fscanf(f, "%lld %lld %lld", &a, &b, &c) == 3) {
      g_twiddle[a] = coef(b, c);
    } else if (!std::strcmp(key, "transfer") && std::fscanf(f, "%lld %lld %lld %lld", &a, &b, &c, &d) == 4) {
      g_transfer[a][b] = coef(c, d);
    } else if (!std::strcmp(key, "pupil") && std::fscanf(f, "%lld %lld", &a, &b) == 2) {
      g_pupil[a] = static_cast<std::uint8_t>(b);
    } else if (!std::strcmp(key, "word") && std::fscanf(f, "%lld %lld", &a, &b) == 2) {
      nlcwfs::hls::AxisWord w;
      w.data = static_cast<std::uint16_t>(a);
      w.last = b != 0;
      g_in.write(w);
      ++words;
    } else if (!std::strcmp(key, "expect_status") && std::fscanf(f, "%llu", &expect_status) == 1) {
    } else if (!std::strcmp(key, "expect_metric") && metrics < P::kMaxIterations &&
               std::fscanf(f, "%llu", &g_expect_metric[metrics]) == 1) {
      ++metrics;
    } else if (!std::strcmp(key, "expect_phase") && phases < kTopN * kTopN && std::fscanf(f, "%lld %lld", &a, &b) == 2) {
      g_expect_phase[phases] = static_cast<std::uint16_t>(a);
      g_expect_last[phases] = b != 0;
      ++phases;
    } else {
      std::fprintf(stderr, "vitis_tb_top: %s: bad record '%s'\n", path, key);
      std::fclose(f);
      return 1;
    }
  }
  std::fclose(f);
  if (phases != kTopN * kTopN || words != cfg.planes * kTopN * kTopN) {
    std::fprintf(stderr, "vitis_tb_top: %s: %d phase and %d input words; need %d and %d\n", path, phases, words,
                 kTopN * kTopN, cfg.planes * kTopN * kTopN);
    return 1;
  }

  std::uint64_t status = 0;
  nlcwfs_top(g_in, g_out, g_metric, cfg, g_twiddle, g_transfer, g_pupil, status);

  int bad = 0;
  if (status != expect_status) {
    std::fprintf(stderr, "vitis_tb_top: status 0x%llx, expected 0x%llx\n", static_cast<unsigned long long>(status),
                 expect_status);
    ++bad;
  }
  for (int i = 0; i < metrics && !bad; ++i) {
    const unsigned long long m = g_metric.empty() ? ~0ull : g_metric.read();
    if (m != g_expect_metric[i]) {
      std::fprintf(stderr, "vitis_tb_top: metric of loop %d is %llu, expected %llu\n", i + 1, m, g_expect_metric[i]);
      ++bad;
    }
  }
  for (int i = 0; i < phases && !bad; ++i) {
    if (g_out.empty()) {
      std::fprintf(stderr, "vitis_tb_top: only %d phase words\n", i);
      ++bad;
      break;
    }
    const nlcwfs::hls::AxisWord w = g_out.read();
    const std::uint16_t data = static_cast<std::uint16_t>(w.data);
    if (data != g_expect_phase[i] || (w.last != 0) != g_expect_last[i]) {
      std::fprintf(stderr, "vitis_tb_top: phase word %d (row %d, column %d) is 0x%04x last %d, expected 0x%04x last %d\n",
                   i, i / kTopN, i % kTopN, data, int(w.last), g_expect_phase[i], int(g_expect_last[i]));
      ++bad;
    }
  }
  if (!bad && (!g_out.empty() || !g_metric.empty())) {
    std::fprintf(stderr, "vitis_tb_top: the top wrote more words than expected\n");
    ++bad;
  }
  std::printf("vitis_tb_top: %s (%d loops, %d phase words)\n", bad ? "MISMATCH" : "all words equal", metrics, phases);
  return bad ? 1 : 0;
}
