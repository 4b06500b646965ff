// The synthesis top, hls/top.cpp, as compiled for a tool (C++14, pedantic:
// the object library nlcwfs_hls_top) against the C++17 build of the same
// kernel (hls::run_kernel of the host's instances), on a simulated screen of
// the default sensor (D/r0 = 8, N = 128) with the default GS method (the top
// has the variant units; GsConfig()'s pupil amplitude reset and relaxed
// replacement are in the kernel config): every phase word, every metric word
// and the status word equal. The same frame is written as the vector file of
// the Vitis C simulation bench (hls/vitis/tb_top.cpp), which CTest then runs
// as vitis_tb_top against the same top.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "hls/host/host_run.hpp"
#include "hls/top.hpp"
#include "hls_test_util.hpp"

namespace nlcwfs {
namespace hls {
namespace {

struct Frame {
  TableWords tables;
  std::vector<std::uint16_t> words;
  KernelResult expect;
};

Frame default_frame() {
  const test::Case c = test::make_case(8.0, 4, 21);
  Frame f;
  f.tables = host_tables(c.setup, GsConfig(), FixedWidths());
  f.words = to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &f.tables;
  run.words = &f.words;
  f.expect = run_kernel<TopParams>(run);
  return f;
}

TEST(HlsTopCxx14, EqualsTheKernelBitForBit) {
  const Frame f = default_frame();
  ASSERT_EQ(f.tables.n, kTopN);
  ASSERT_TRUE(TopParams::kVariantUnits);
  ASSERT_TRUE(f.tables.config.variant_in_use()) << "the default method uses the variant units";
  auto tab = std::make_unique<Tables<TopParams>>();
  load_tables(f.tables, *tab);
  auto in = std::make_unique<TopIntensityStream>("intensity");
  auto out = std::make_unique<TopPhaseStream>("phase");
  auto metric = std::make_unique<TopMetricStream>("metric");
  push_planes<TopParams>(f.words, *in);
  std::uint64_t status = 0;
  nlcwfs_top(*in, *out, *metric, tab->config, tab->twiddle, tab->transfer, tab->pupil, status);
  EXPECT_EQ(status, f.expect.status.pack());
  for (std::size_t i = 0; i < f.expect.metrics.size(); ++i) {
    ASSERT_FALSE(metric->empty()) << "metric of loop " << i + 1 << " missing";
    EXPECT_EQ(metric->read(), f.expect.metrics[i]) << "metric of loop " << i + 1;
  }
  EXPECT_TRUE(metric->empty());
  for (int a = 0; a < TopParams::kPixels; ++a) {
    const AxisWord w = out->read();
    ASSERT_EQ(w.data, f.expect.phase[a]) << "phase word " << a << " (row " << a / kTopN << ", column " << a % kTopN
                                         << ")";
    ASSERT_EQ(w.last, a == TopParams::kPixels - 1) << "TLAST of phase word " << a;
  }
  EXPECT_TRUE(out->empty());
  EXPECT_GT(f.expect.status.iterations, 0);
}

TEST(HlsTopCxx14, WritesVitisVectors) {
  const Frame f = default_frame();
  const std::string dir = std::string(NLCWFS_BINARY_DIR) + "/hls/vitis";
  std::system(("mkdir -p '" + dir + "'").c_str());
  const std::string path = dir + "/frame.txt", tmp = path + ".tmp";
  std::FILE* o = std::fopen(tmp.c_str(), "w");
  ASSERT_NE(o, nullptr) << "cannot write " << tmp;
  const KernelConfig& c = f.tables.config;
  std::fprintf(o, "config %d %d %d %d %d %llu %llu\n", c.planes, c.max_iter, c.crop_lo, c.crop_hi, c.n_pupil,
               static_cast<unsigned long long>(c.tol_sq_n), static_cast<unsigned long long>(c.inv_npupil));
  std::fprintf(o, "variants %d %u\n", c.pupil_amplitude ? 1 : 0, static_cast<unsigned>(c.relax));
  std::fprintf(o, "escape %u %d\n", static_cast<unsigned>(c.relax_escape), c.escape_shift);
  std::fprintf(o, "tilt %d", c.tilt_start ? 1 : 0);
  for (int p = 0; p < KernelConfig::kTiltWeights; ++p) std::fprintf(o, " %lld", static_cast<long long>(c.tilt_weight[p]));
  std::fprintf(o, "\n");
  for (std::size_t k = 0; k < f.tables.twiddle_re.size(); ++k)
    std::fprintf(o, "twiddle %zu %lld %lld\n", k, static_cast<long long>(f.tables.twiddle_re[k]),
                 static_cast<long long>(f.tables.twiddle_im[k]));
  for (std::size_t s = 0; s < f.tables.transfer_re.size(); ++s)
    for (int i = 0; i < f.tables.n; ++i)
      std::fprintf(o, "transfer %zu %d %lld %lld\n", s, i, static_cast<long long>(f.tables.transfer_re[s][i]),
                   static_cast<long long>(f.tables.transfer_im[s][i]));
  for (std::size_t a = 0; a < f.tables.pupil.size(); ++a) std::fprintf(o, "pupil %zu %d\n", a, f.tables.pupil[a]);
  const std::size_t plane = std::size_t(f.tables.n) * f.tables.n;
  for (std::size_t i = 0; i < f.words.size(); ++i) std::fprintf(o, "word %u %d\n", f.words[i], (i + 1) % plane == 0);
  std::fprintf(o, "expect_status %llu\n", static_cast<unsigned long long>(f.expect.status.pack()));
  for (std::uint64_t m : f.expect.metrics) std::fprintf(o, "expect_metric %llu\n", static_cast<unsigned long long>(m));
  for (std::size_t a = 0; a < f.expect.phase.size(); ++a)
    std::fprintf(o, "expect_phase %u %d\n", f.expect.phase[a], a + 1 == f.expect.phase.size());
  ASSERT_EQ(std::fclose(o), 0);
  ASSERT_EQ(std::rename(tmp.c_str(), path.c_str()), 0);
  std::printf("wrote %s: %d loops, status 0x%llx\n", path.c_str(), f.expect.status.iterations,
              static_cast<unsigned long long>(f.expect.status.pack()));
}

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
