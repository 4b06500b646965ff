// Bad parameters are rejected with a message naming the value and what is
// allowed: the kernel's run-time configuration (KernelConfig), the table
// generator's spec, the tables given to a kernel of other sizes, and the host
// entry (unsupported n, widths, iteration count, plane count). Compile-time
// Params errors are static_asserts (hls/params.hpp) and cannot run here.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "hls/host/host.hpp"
#include "hls_test_util.hpp"

namespace nlcwfs::hls {
namespace {

template <class F>
void expect_error(F f, const std::string& needle) {
  try {
    f();
    FAIL() << "no error; expected one mentioning '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

KernelConfig good() {
  KernelConfig c;
  c.planes = 4;
  c.max_iter = 20;
  c.crop_lo = 2;
  c.crop_hi = 30;
  c.n_pupil = 200;
  c.inv_npupil = 1;
  return c;
}

TEST(HlsConfig, EscapeWordsAndMissingUnitsAreRefused) {
  KernelConfig k = good();
  k.relax_escape = KernelConfig::kRelaxMax + 1;
  EXPECT_EQ(k.check(32, 8, 255, true), ConfigRule::escape);
  k.relax_escape = KernelConfig::kRelaxOne;
  k.escape_shift = 64;
  EXPECT_EQ(k.check(32, 8, 255, true), ConfigRule::escape);
  expect_error([&] { k.validate(32, 8, 255, true); }, "escape shift = 64");
  k.escape_shift = 2;
  EXPECT_EQ(k.check(32, 8, 255, true), ConfigRule::ok);
  EXPECT_EQ(k.check(32, 8, 255, false), ConfigRule::no_variant_units);
  expect_error([&] { k.validate(32, 8, 255, false); }, "escape relax word");
}

TEST(HlsConfig, KernelConfigRejectsBadValues) {
  using P = DefaultParams<32>;
  EXPECT_NO_THROW(good().validate_for<P>());
  auto with = [](auto mod) {
    KernelConfig c = good();
    mod(c);
    return [c] { c.validate_for<P>(); };
  };
  expect_error(with([](KernelConfig& c) { c.planes = 0; }), "planes = 0");
  expect_error(with([](KernelConfig& c) { c.planes = 9; }), "allowed 1..8");
  expect_error(with([](KernelConfig& c) { c.max_iter = 256; }), "max_iter = 256");
  expect_error(with([](KernelConfig& c) { c.crop_hi = 33; }), "detector window");
  expect_error(with([](KernelConfig& c) { c.crop_lo = 30; }), "detector window");
  expect_error(with([](KernelConfig& c) { c.n_pupil = 0; }), "n_pupil = 0");
  expect_error(with([](KernelConfig& c) { c.inv_npupil = 0; }), "inv_npupil");
  expect_error(with([](KernelConfig& c) { c.relax = 0; }), "relax word = 0");
  expect_error(with([](KernelConfig& c) { c.relax = 1u << 17; }), "allowed 1..2^17-1");
  // Without the variant units a frame cannot ask for them.
  expect_error(with([](KernelConfig& c) { c.pupil_amplitude = true; }), "no GS variant units");
  expect_error(with([](KernelConfig& c) { c.relax = 85197; }), "relax word = 85197");
  KernelConfig v = good();
  v.pupil_amplitude = true;
  v.relax = KernelConfig::relax_word(1.3);
  EXPECT_NO_THROW(v.validate_for<VariantParams<32>>());
}

TEST(HlsConfig, RelaxWordIsQ1_16) {
  EXPECT_EQ(KernelConfig::relax_word(1.0), 65536u);
  EXPECT_EQ(KernelConfig::relax_word(1.3), 85197u);  // 1.30000305
  EXPECT_EQ(KernelConfig::relax_word(0.5), 32768u);
  expect_error([] { KernelConfig::relax_word(2.0); }, "amplitude relaxation = 2");
  expect_error([] { KernelConfig::relax_word(0.0); }, "allowed (0, 2)");
  expect_error([] { KernelConfig::relax_word(1e-6); }, "allowed (0, 2)");
}

TEST(HlsConfig, TableSpecRejectsBadValues) {
  TableSpec t;
  t.setup = test::design_setup(4.0);
  EXPECT_NO_THROW(t.validate());
  TableSpec bad = t;
  bad.setup.grid.n = 48;
  bad.setup.detector_px = 30;
  expect_error([&] { bad.validate(); }, "n = 48");
  bad = t;
  bad.coef_bits = 30;
  expect_error([&] { bad.validate(); }, "coef_bits = 30");
  bad = t;
  bad.cordic_iters = 2;
  expect_error([&] { bad.validate(); }, "cordic_iters = 2");
  bad = t;
  bad.tol_m = -1;
  expect_error([&] { bad.validate(); }, "tol");
}

TEST(HlsConfig, TablesForAnotherKernelAreRejected) {
  TableSpec t;
  t.setup = test::design_setup(4.0);  // N = 32
  const TableWords w = generate_tables(t);
  auto k64 = std::make_unique<Tables<DefaultParams<64>>>();
  expect_error([&] { load_tables(w, *k64); }, "N = 32");
  auto k32c = std::make_unique<Tables<WordParams<32, 18, 20>>>();
  expect_error([&] { load_tables(w, *k32c); }, "CoefBits = 20");
  auto k32i = std::make_unique<Tables<CordicSweepParams<32, 12>>>();
  expect_error([&] { load_tables(w, *k32i); }, "CordicIters = 12");
}

TEST(HlsConfig, HostRejectsUnsupportedRuns) {
  const test::Case c = test::make_case(4.0, 1, 1);
  const GsConfig cfg;
  FixedWidths w;
  w.data_bits = 17;
  expect_error([&] { reconstruct_fixed(c.setup, cfg, c.truth.intensities, w); }, "data 17, coef 18");
  GsConfig many = cfg;
  many.max_iter = 300;
  expect_error([&] { reconstruct_fixed(c.setup, many, c.truth.intensities); }, "max-iter = 300");
  std::vector<Image> three(c.truth.intensities.begin(), c.truth.intensities.begin() + 3);
  expect_error([&] { reconstruct_fixed(c.setup, cfg, three); }, "got 3 intensity planes");
  SensorSetup big = c.setup;
  big.grid.n = 1024;
  std::vector<Image> im(4, Image::Zero(1024, 1024));
  expect_error([&] { reconstruct_fixed(big, cfg, im); }, "n = 1024");
  FixedWidths g;
  g.gain = -1;
  expect_error([&] { reconstruct_fixed(c.setup, cfg, c.truth.intensities, g); }, "gain");
}

// The kernel runs the plain loop only: a GS variant is refused by name, never
// ignored (model/gs.hpp).
TEST(HlsConfig, HostRejectsGsVariants) {
  const test::Case c = test::make_case(4.0, 1, 1);
  GsConfig order;
  order.order = {3, 2, 1, 0};
  expect_error([&] { reconstruct_fixed(c.setup, order, c.truth.intensities); }, "variant 'order'");
  GsConfig momentum;
  momentum.momentum = 0.5;
  expect_error([&] { reconstruct_fixed(c.setup, momentum, c.truth.intensities); }, "variant 'momentum'");
  // The kernel's own variants do not hide another one.
  GsConfig mixed;
  mixed.pupil_amplitude = true;
  mixed.amplitude_relax = 1.3;
  mixed.replace_whole_grid = true;
  expect_error([&] { reconstruct_fixed(c.setup, mixed, c.truth.intensities); }, "variant 'replace_whole_grid'");
  GsConfig step;
  step.change_of_gs_step = true;
  expect_error([&] { reconstruct_fixed(c.setup, step, c.truth.intensities); }, "variant 'change_of_gs_step'");
  GsConfig tilt;  // the tilt start is in the kernel (test_hls_tilt.cpp); it does not hide another variant
  tilt.start = GsStart::centroid_tilt;
  tilt.heavy_ball = 0.3;
  expect_error([&] { reconstruct_fixed(c.setup, tilt, c.truth.intensities); }, "variant 'heavy_ball'");
  GsConfig escape;  // in the kernel, but only at q = 2^(-s/2)
  escape.escape_ratio = 0.9;
  expect_error([&] { reconstruct_fixed(c.setup, escape, c.truth.intensities); }, "allowed q = 2^(-s/2)");
  EXPECT_EQ(GsConfig::plain_loop().variant_in_use(), "");
  EXPECT_EQ(GsConfig{}.variant_in_use(), "pupil_amplitude");  // the default method (model/gs.hpp)
}

TEST(HlsConfig, SupportedSetsAreConsistent) {
  const auto sizes = supported_sizes();
  for (int n : {32, 64, 128, 256, 512}) EXPECT_NE(std::find(sizes.begin(), sizes.end(), n), sizes.end()) << n;
  EXPECT_TRUE(supported(128, FixedWidths{}));
  for (const FixedWidths& w : supported_widths()) {
    EXPECT_TRUE(supported(64, w)) << w.data_bits << "/" << w.coef_bits << "/" << w.cordic_iters;
    EXPECT_TRUE(supported(128, w)) << w.data_bits << "/" << w.coef_bits << "/" << w.cordic_iters;
  }
  FixedWidths odd;
  odd.cordic_iters = 15;
  EXPECT_FALSE(supported(128, odd));
}

}  // namespace
}  // namespace nlcwfs::hls
