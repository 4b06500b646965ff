// The tilt start in the C model (hls/tilt.hpp; docs/architecture.md section
// 4, "The tilt start"): the rotation-mode direction bits reach the angle,
// the centroid division is the exact truncated quotient, the slope words
// are the double model's centroid tilt, the frame's clocks are the cycle
// model's with the tilt (2 P kTiltStepClocks at load, kTiltLatency = 8 + 4
// in the first pass), the fixed engine stays within the double one's margin, and
// bad words are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>

#include "fixedpoint/cordic.hpp"
#include "hls/host/host.hpp"
#include "hls/host/host_run.hpp"
#include "hls/tilt.hpp"
#include "hls_test_util.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"
#include "model/tilt_start.hpp"

namespace nlcwfs::hls {
namespace {

using P = VariantParams<32>;
constexpr int kB = P::kAngleBits + P::kAngleGuard;

TEST(HlsTilt, DirectionBitsOfAnAngleRebuildIt) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> any(-(std::int64_t(1) << (kB - 1)), (std::int64_t(1) << (kB - 1)) - 1);
  const auto amp = nlcwfs::from_raw<P::Amp>(std::int64_t(1) << (P::Wa - 3));  // a0 / K_n of about 1/8
  constexpr int kI = P::kTiltIters;
  static_assert(kI == 8, "the rotator takes half the tail's 16 steps");
  const double k = double(fx::cordic_gain(kI));
  double worst_angle = 0, worst_field = 0;
  for (int n = 0; n < 20000; ++n) {
    const std::int64_t z = n < 4 ? std::int64_t(n) << (kB - 2) : any(rng);  // the quarter turns, then any
    const auto dirs = fx::cordic_directions_of<kI, kB>(z);
    const double got = double(nlcwfs::raw_bits(fx::cordic_angle<nlcwfs::fixed<kB, 0>, kI, 0>(dirs))) /
                       std::ldexp(1.0, kB);
    const double want = double(z) / std::ldexp(1.0, kB);  // turns
    double d = got - want;
    d -= std::nearbyint(d);
    worst_angle = std::max(worst_angle, std::abs(d));
    // The rotation by the angle the bits encode: the replay's own rounding.
    const auto u = fx::cordic_rotate<kI, P::kCordicGuard, P::Data>(amp, dirs);
    const double a = amp.to_double() * k, t = 2 * M_PI * got;
    worst_field = std::max(worst_field, std::hypot(u.re.to_double() - a * std::cos(t), u.im.to_double() - a * std::sin(t)));
  }
  // The last step's angle: the residual of 8 steps is within atan(2^-7)
  // / 2 pi = 0.00124 turn (the table's words rounded to 2^-20).
  EXPECT_LT(worst_angle, std::atan(std::ldexp(1.0, -(kI - 1))) / (2 * M_PI) + kI * std::ldexp(1.0, -kB));
  EXPECT_GT(worst_angle, 0.5 * std::atan(std::ldexp(1.0, -(kI - 1))) / (2 * M_PI)) << "the bound is not loose";
  // In Data LSB (2^-17): the rotation's rounding (fx::CordicBounds, under 2 LSB).
  EXPECT_LT(worst_field, 3 * std::ldexp(1.0, -17));
}

TEST(HlsTilt, CentroidIsTheTruncatedQuotientWithItsSign) {
  std::mt19937_64 rng(11);
  constexpr int kQ = P::kTiltQuotientBits, kF = P::kTiltCentroidFrac;
  std::uniform_int_distribution<std::uint64_t> sums(1, std::uint64_t(1) << 30);
  for (int n = 0; n < 5000; ++n) {
    const std::uint64_t s = sums(rng);
    const std::int64_t lim = std::int64_t(s) * (P::N / 2);
    const std::int64_t m = std::uniform_int_distribution<std::int64_t>(-lim, lim)(rng);
    const std::int64_t mag = std::int64_t((std::uint64_t(m < 0 ? -m : m) << kF) / s);
    ASSERT_EQ((tilt_centroid<kQ, kF>(m, s)), m < 0 ? -mag : mag) << "m = " << m << ", s = " << s;
  }
  // The window's edge: |m| = (N/2) s, the largest quotient.
  EXPECT_EQ((tilt_centroid<kQ, kF>(std::int64_t(999) * 16, 999)), std::int64_t(16) << kF);
  EXPECT_EQ((tilt_centroid<kQ, kF>(-std::int64_t(999) * 16, 999)), -(std::int64_t(16) << kF));
  EXPECT_EQ((tilt_centroid<kQ, kF>(12345, 0)), 0) << "a dark plane has no centroid: 0";
}

// The slope words of a measured case against model/tilt_start.cpp's tilt
// on the same detector words.
TEST(HlsTilt, SlopeWordsAreTheCentroidTiltOfTheDoubleModel) {
  for (std::uint64_t seed : {3u, 4u, 5u}) {
    const test::Case c = test::make_case(4.0, 4, seed);
    GsConfig gs;
    gs.start = GsStart::centroid_tilt;
    const TableWords words = host_tables(c.setup, gs, FixedWidths());
    ASSERT_TRUE(words.config.tilt_start);
    const std::vector<std::uint16_t> det =
        to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
    const int n = c.setup.grid.n, np = int(c.setup.planes.size());
    TiltSums sums;
    std::vector<Image> as_images(np, Image::Zero(n, n));
    for (int p = 0; p < np; ++p)
      for (int r = 0; r < n; ++r)
        for (int col = 0; col < n; ++col) {
          const std::uint16_t w = det[std::size_t(p) * n * n + std::size_t(r) * n + col];
          as_images[p](r, col) = w;
          if (r >= words.config.crop_lo && r < words.config.crop_hi && col >= words.config.crop_lo &&
              col < words.config.crop_hi)
            sums.add(p, w, r - n / 2, col - n / 2);
        }
    NoProbe none;
    const TiltSlope g = tilt_slope<P>(sums, words.config, none);
    const CentroidTilt t = centroid_tilt(c.setup, as_images);
    const double gx = double(std::int32_t(g.gx)) / std::ldexp(1.0, 32), gy = double(std::int32_t(g.gy)) / std::ldexp(1.0, 32);
    const double want_x = c.setup.grid.dx * t.x / c.setup.grid.wavelength;  // turns per pixel
    const double want_y = c.setup.grid.dx * t.y / c.setup.grid.wavelength;
    // The centroid's 2^-16 pixel and the weight's 2^-40 words: 1e-6 of a
    // slope of 1e-2 turn per pixel, plus 1e-9 turn per pixel of rounding.
    const double tol = 1e-5 * std::hypot(want_x, want_y) + 1e-9;
    EXPECT_NEAR(gx, want_x, tol) << "seed " << seed;
    EXPECT_NEAR(gy, want_y, tol) << "seed " << seed;
    EXPECT_GT(std::hypot(want_x, want_y), 1e-4) << "seed " << seed << ": a tilt worth the test";
  }
}

TEST(HlsTilt, FrameClocksAreTheCycleModelsWithTheTilt) {
  const test::Case c = test::make_case(4.0, 4, 2);
  GsConfig gs;
  gs.start = GsStart::centroid_tilt;
  const TableWords words = host_tables(c.setup, gs, FixedWidths());
  const std::vector<std::uint16_t> det =
      to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &words;
  run.words = &det;
  const KernelResult r = run_kernel<P>(run);
  ASSERT_TRUE(r.model.tilt);
  const CycleModel flat = CycleModel::of<P>(4);
  EXPECT_EQ(r.model.load() - flat.load(), 2 * 4 * (5 + 16 + 2));  // log2 32 + 16 quotient bits, + 2
  EXPECT_EQ(r.cycles.pass_max, flat.pass() + P::kCordicIters / 2 + 4);
  EXPECT_EQ(r.cycles.pass_min, flat.pass());
  EXPECT_EQ(r.cycles.load, r.model.load());
  EXPECT_EQ(r.cycles.total(), r.model.frame(r.status.iterations));
}

// Paper-rule N = 32 sensor, K = 4: the fixed tilt start within the double
// one's margin (issue 4: max(0.5 nm, 5%)) and within a loop of it.
TEST(HlsTilt, FixedEngineFollowsTheDoubleTiltStart) {
  GsConfig gs;
  gs.start = GsStart::centroid_tilt;
  for (int seed = 1; seed <= 4; ++seed) {
    const test::Case c = test::make_case(4.0, 4, seed);
    const GsResult rd = GsReconstructor(c.setup, gs).run(c.truth.intensities);
    const Score sd = score_reconstruction(c.setup, rd, c.truth);
    const FixedOutcome fo = reconstruct_fixed(c.setup, gs, c.truth.intensities);
    const Score sf = score_reconstruction(c.setup, as_gs_result(fo), c.truth);
    std::printf("seed %d: double %.3f nm (%d loops), fixed %.3f nm (%d loops)\n", seed, sd.rms_wfe_nm, rd.iterations,
                sf.rms_wfe_nm, fo.iterations);
    ASSERT_TRUE(rd.converged) << "seed " << seed;
    EXPECT_TRUE(fo.converged) << "seed " << seed;
    EXPECT_LE(sf.rms_wfe_nm, sd.rms_wfe_nm + std::max(0.5, 0.05 * sd.rms_wfe_nm)) << "seed " << seed;
    EXPECT_LE(std::abs(fo.iterations - rd.iterations), 1) << "seed " << seed;
    EXPECT_EQ(fo.saturations, 0) << "seed " << seed;
    EXPECT_EQ(fo.cycles, fo.cycles_model) << "seed " << seed;
  }
}

TEST(HlsTilt, BadWordsAndMissingUnitsAreRefusedByName) {
  KernelConfig c;
  c.planes = 4;
  c.crop_lo = 1;
  c.crop_hi = 31;
  c.n_pupil = 100;
  c.inv_npupil = 1;
  c.tilt_start = true;
  c.tilt_weight[2] = std::int64_t(1) << KernelConfig::kTiltWeightBits;
  EXPECT_EQ(c.check(32, 8, 20, true), ConfigRule::tilt);
  try {
    c.validate(32, 8, 20, true);
    FAIL() << "a weight of 2^38 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tilt weight 2 = 274877906944"), std::string::npos) << e.what();
  }
  c.tilt_weight[2] = 0;
  EXPECT_EQ(c.check(32, 8, 20, true), ConfigRule::ok);
  EXPECT_EQ(c.check(32, 8, 20, false), ConfigRule::no_variant_units);
  try {
    c.validate(32, 8, 20, false);
    FAIL() << "the tilt start accepted without the variant units";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tilt start"), std::string::npos) << e.what();
  }
  EXPECT_THROW(KernelConfig::tilt_weight_word(0.25), std::invalid_argument);
  EXPECT_EQ(KernelConfig::tilt_weight_word(std::ldexp(1.0, -40)), 1);
  // One distance: no line through the centroids.
  SensorSetup s = test::design_setup(4.0);
  for (double& z : s.planes) z = 47e3;
  try {
    tilt_weights(s);
    FAIL() << "planes at one distance accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("two distances"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nlcwfs::hls
