// The escape relaxation in the C model (KernelConfig::relax_escape and
// escape_shift, hls/reconstruct.hpp; docs/results.md, "The tilt start and
// the escape relaxation"): at the loop's own relaxation it is the kernel
// without it, bit for bit; it changes the frame exactly from the first loop whose
// last metric failed to fall to a quarter (q = 0.5); the host maps only
// ratios q = 2^(-s/2) (bad words: test_hls_config.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hls/host/host.hpp"
#include "hls/host/host_run.hpp"
#include "hls_test_util.hpp"
#include "model/gs.hpp"

namespace nlcwfs::hls {
namespace {

KernelResult run_escape(const test::Case& c, const GsConfig& gs) {
  const TableWords words = host_tables(c.setup, gs, FixedWidths());
  const std::vector<std::uint16_t> det =
      to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &words;
  run.words = &det;
  return run_kernel<VariantParams<32>>(run);
}

GsConfig free_run() {
  GsConfig g;  // the default method without its escape, no tolerance stop
  g.escape_ratio = 0.0;
  g.tol = 0.0;
  g.max_iter = 12;
  return g;
}

TEST(HlsEscape, AtTheLoopsOwnRelaxationItIsTheKernelWithoutItBitForBit) {
  const test::Case c = test::make_case(4.0, 4, 7);
  GsConfig same = free_run();
  same.escape_ratio = 0.5;
  same.escape_relax = same.amplitude_relax;
  const KernelResult a = run_escape(c, free_run()), b = run_escape(c, same);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_EQ(a.status.pack(), b.status.pack());
  EXPECT_EQ(a.cycles.total(), b.cycles.total());  // no clock added
}

TEST(HlsEscape, ChangesTheFrameFromTheFirstLoopWhoseMetricFailedToFallToAQuarter) {
  int escaped = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const test::Case c = test::make_case(4.0, 4, seed);
    GsConfig esc = free_run();
    esc.escape_ratio = 0.5;
    const KernelResult off = run_escape(c, free_run()), on = run_escape(c, esc);
    ASSERT_EQ(off.metrics.size(), 12u);
    ASSERT_EQ(on.metrics.size(), 12u);
    // The first loop k >= 2 (0-based) with metric(k - 1) > metric(k - 2) >> 2.
    std::size_t first = off.metrics.size();
    for (std::size_t k = 2; k < off.metrics.size() && first == off.metrics.size(); ++k)
      if (off.metrics[k - 1] > (off.metrics[k - 2] >> 2)) first = k;
    for (std::size_t k = 0; k < first; ++k) EXPECT_EQ(on.metrics[k], off.metrics[k]) << "seed " << seed << " loop " << k;
    if (first < off.metrics.size()) {
      ++escaped;
      EXPECT_NE(on.metrics[first], off.metrics[first]) << "seed " << seed << " loop " << first;
    } else {
      EXPECT_EQ(on.phase, off.phase) << "seed " << seed;
    }
    EXPECT_EQ(on.cycles.total(), off.cycles.total()) << "seed " << seed;  // no clock added
  }
  EXPECT_GT(escaped, 0);  // the test ran the escape at least once
}

TEST(HlsEscape, TheHostMapsRatiosThatAreAShiftOnly) {
  EXPECT_EQ(KernelConfig::escape_shift_of(1.0), 0);
  EXPECT_EQ(KernelConfig::escape_shift_of(std::sqrt(0.5)), 1);
  EXPECT_EQ(KernelConfig::escape_shift_of(0.5), 2);
  EXPECT_EQ(KernelConfig::escape_shift_of(0.25), 4);
  for (double q : {0.9, 0.0, 1.5, -0.5}) {
    try {
      KernelConfig::escape_shift_of(q);
      FAIL() << "q = " << q << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("allowed q = 2^(-s/2)"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace nlcwfs::hls
