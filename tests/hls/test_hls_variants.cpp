// The GS variant units of the kernel (issue 9: pupil-amplitude reset and
// relaxed replacement; hls/relax.hpp, hls/tail.hpp):
//   - with both off, a kernel with the units gives the plain kernel's bits
//     (phase words, metrics, status) on the same inputs;
//   - the relaxed amplitude against its double-precision formula, on random
//     magnitudes and amplitudes, within its rounding bound; r = 1 is A itself;
//   - the host runs pupil_amplitude + amplitude_relax = 1.3 within the
//     issue's margin of the double model on the same screens.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "hls/host/host.hpp"
#include "hls/host/host_run.hpp"
#include "hls/relax.hpp"
#include "hls_test_util.hpp"
#include "model/evaluate.hpp"
#include "model/gs.hpp"

namespace nlcwfs::hls {
namespace {

KernelResult run_plain_config(bool with_units, std::uint64_t seed) {
  const test::Case c = test::make_case(4.0, 1, seed);
  const TableWords words = generate_tables(table_spec(c.setup, GsConfig(), FixedWidths()));
  const std::vector<std::uint16_t> det =
      to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &words;
  run.words = &det;
  return with_units ? run_kernel<VariantParams<32>>(run) : run_kernel<DefaultParams<32>>(run);
}

TEST(HlsVariants, UnitsOffGiveThePlainBits) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const KernelResult a = run_plain_config(false, seed), b = run_plain_config(true, seed);
    EXPECT_EQ(a.status.pack(), b.status.pack()) << "seed " << seed;
    EXPECT_EQ(a.phase, b.phase) << "seed " << seed;
    EXPECT_EQ(a.metrics, b.metrics) << "seed " << seed;
    EXPECT_EQ(a.field_re, b.field_re) << "seed " << seed;
    EXPECT_EQ(a.field_im, b.field_im) << "seed " << seed;
    // The units' pipeline stages cost clocks in every frame.
    EXPECT_EQ(b.cycles.total() - a.cycles.total(),
              VariantParams<32>::kA0GainLatency +
                  std::int64_t(a.status.iterations) * 10 * VariantParams<32>::kRelaxLatency);
  }
}

TEST(HlsVariants, RelaxedAmplitudeWithinRounding) {
  using P = VariantParams<128>;
  using Mag = fx::CordicMagnitude<P::Data>;
  const double k = static_cast<double>(fx::cordic_gain(P::kCordicIters));
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<std::int64_t> mag(0, std::int64_t(2.33 * 131072));  // K_n |U| < 2.33
  std::uniform_int_distribution<std::int64_t> amp(0, std::int64_t(0.31 * 131072));  // A / K_n <= 1/2 / K_n
  for (std::uint32_t relax : {65536u, 85197u, 32768u, 131071u}) {
    const double r = relax / 65536.0;
    SaturationCounter sat;
    double worst = 0;
    int clamped = 0;
    for (int i = 0; i < 20000; ++i) {
      const Mag m = nlcwfs::from_raw<Mag>(mag(rng));
      const P::Amp a = nlcwfs::from_raw<P::Amp>(amp(rng));
      const P::Amp out = relaxed_amplitude<P>(m, a, relax, sat);
      if (relax == 65536u) {
        ASSERT_EQ(nlcwfs::raw_bits(out), nlcwfs::raw_bits(a)) << "r = 1 must give A";
      }
      const double y = m.to_double() / (k * k);
      const double want = std::max(0.0, y + r * (a.to_double() - y));
      clamped += want == 0.0;
      // In Amp LSB: the final rounding 1/2; times |1 - r|, y's rounding
      // (2^-5) and the 1/K_n^2 word's (2^-19 times m < 2.33).
      const double bound = (0.5 + std::abs(1 - r) * (std::ldexp(1.0, -5) + 2.33 * std::ldexp(1.0, -2))) / 131072;
      worst = std::max(worst, std::abs(out.to_double() - want) / bound);
    }
    EXPECT_LE(worst, 1.0) << "r = " << r;
    EXPECT_EQ(sat.count(), 0u) << "r = " << r;
    if (r > 1.0) {
      EXPECT_GT(clamped, 0) << "the max(0, .) clamp is exercised at r = " << r;
    }
    std::printf("relax word %u (r = %.8f): worst error %.3f of the bound, %d clamped to 0\n", relax, r, worst,
                clamped);
  }
}

TEST(HlsVariants, HostRunsPupampRelaxWithinMargin) {
  GsConfig cfg;
  cfg.pupil_amplitude = true;
  cfg.amplitude_relax = 1.3;
  // At K = 1 the loop reaches 0.4-2 nm, below the default stop (6 nm of
  // change a loop), so the engines are compared where both have converged:
  // at 6 nm seed 2 stops mid-descent in both, 0.54 nm double, 1.13 fixed.
  cfg.tol = 1e-9;
  double sum_d = 0, sum_f = 0;
  const int screens = 6;
  for (int seed = 1; seed <= screens; ++seed) {
    const test::Case c = test::make_case(4.0, 1, seed);
    const GsResult rd = GsReconstructor(c.setup, cfg).run(c.truth.intensities);
    const Score sd = score_reconstruction(c.setup, rd, c.truth);
    const FixedOutcome fo = reconstruct_fixed(c.setup, cfg, c.truth.intensities);
    const Score sf = score_reconstruction(c.setup, as_gs_result(fo), c.truth);
    std::printf("seed %d: double %.3f nm (%d it), fixed %.3f nm (%d it), saturations %ld\n", seed, sd.rms_wfe_nm,
                rd.iterations, sf.rms_wfe_nm, fo.iterations, fo.saturations);
    if (rd.converged) {
      EXPECT_LE(sf.rms_wfe_nm, sd.rms_wfe_nm + std::max(0.5, 0.05 * sd.rms_wfe_nm)) << "seed " << seed;
      EXPECT_LE(std::abs(fo.iterations - rd.iterations), 2) << "seed " << seed;
    }
    EXPECT_EQ(fo.saturations, 0);
    EXPECT_EQ(fo.cycles, fo.cycles_model);
    sum_d += sd.rms_wfe_nm;
    sum_f += sf.rms_wfe_nm;
  }
  std::printf("pupamp, relax 1.3, mean over %d screens: double %.3f nm, fixed %.3f nm\n", screens,
              sum_d / screens, sum_f / screens);
}

TEST(HlsVariants, HostNamesSizesWithoutUnits) {
  const test::Case c = test::make_case(4.0, 1, 1);
  GsConfig cfg;
  cfg.pupil_amplitude = true;
  FixedWidths w;
  w.data_bits = 16;
  w.coef_bits = 16;
  try {
    reconstruct_fixed(c.setup, cfg, c.truth.intensities, w);
    FAIL() << "no error for variant units at 16 bits";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GS variant units"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nlcwfs::hls
