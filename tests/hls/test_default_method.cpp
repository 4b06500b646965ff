// The default GS method is the same in every layer (docs/results.md, "What
// became default, and what did not"): the double model's GsConfig, the
// design calculator's plane list, the host's kernel config and instance, the
// synthesis top and the RTL top's parameter default; and so is the stopping
// tolerance, 6 nm (docs/results.md, "The stopping rule"). And the opt-out
// (GsConfig::plain_loop()) runs the plain kernel, bit for bit and clock for
// clock, as before the method became the default.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hls/generated/default_dr8.hpp"
#include "hls/host/host.hpp"
#include "hls/host/host_run.hpp"
#include "hls/top.hpp"
#include "hls_test_util.hpp"
#include "model/design.hpp"
#include "model/gs.hpp"

namespace nlcwfs {
namespace hls {
namespace {

TEST(DefaultMethod, DoubleModelDefaultsArePupilAmplitudeRelaxEscapeAndTilt) {
  const GsConfig g;
  EXPECT_TRUE(g.pupil_amplitude);
  EXPECT_EQ(g.amplitude_relax, GsConfig::kDefaultRelax);
  EXPECT_NE(GsConfig::kDefaultRelax, 1.0);
  EXPECT_EQ(g.escape_ratio, 0.5);
  EXPECT_EQ(g.start, GsStart::centroid_tilt);
  // Only the kernel's four variants: the fixed engine can run the default.
  GsConfig others = g;
  others.pupil_amplitude = false;
  others.amplitude_relax = 1.0;
  others.escape_ratio = 0.0;
  others.start = GsStart::flat;
  EXPECT_EQ(others.variant_in_use(), "");
  const GsConfig plain = GsConfig::plain_loop();
  EXPECT_FALSE(plain.pupil_amplitude);
  EXPECT_EQ(plain.amplitude_relax, 1.0);
  EXPECT_EQ(plain.escape_ratio, 0.0);
  EXPECT_EQ(plain.start, GsStart::flat);
  EXPECT_EQ(plain.variant_in_use(), "");
}

TEST(DefaultMethod, ToleranceIsSixNanometresInEveryLayer) {
  EXPECT_EQ(GsConfig::kDefaultTol, 6e-9);
  EXPECT_EQ(GsConfig().tol, GsConfig::kDefaultTol);
  EXPECT_EQ(GsConfig::plain_loop().tol, GsConfig::kDefaultTol) << "the plain loop is a method, not a stop";
  EXPECT_EQ(TableSpec().tol_m, GsConfig::kDefaultTol);
  // The default tables' word, compiled in: ceil((6 nm / 532 nm 2^16)^2 797
  // pupil pixels) = ceil(739.128^2 797); 4 nm gave 193515119, 1 nm 12094695.
  EXPECT_EQ(generated::default_dr8::kTolSqN, 435409018u);
  // The host's, made at run time for the same setup, is the same word.
  const TableWords t = host_tables(test::design_setup(8.0), GsConfig(), FixedWidths());
  EXPECT_EQ(t.config.n_pupil, 797);
  EXPECT_EQ(t.config.tol_sq_n, generated::default_dr8::kTolSqN);
}

TEST(DefaultMethod, DesignPlanesAreFarFirst) {
  const Design d = design_sensor(DesignInput{});
  const std::vector<double> p = d.planes();
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p, (std::vector<double>{d.z_far, -d.z_far, d.z_near, -d.z_near}));
}

TEST(DefaultMethod, KernelConfigCarriesTheDefault) {
  const SensorSetup s = test::design_setup(4.0);
  const TableWords t = host_tables(s, GsConfig(), FixedWidths());
  EXPECT_TRUE(t.config.pupil_amplitude);
  EXPECT_EQ(t.config.relax, KernelConfig::relax_word(GsConfig::kDefaultRelax));
  EXPECT_TRUE(t.config.variant_in_use());
  const TableWords plain = host_tables(s, GsConfig::plain_loop(), FixedWidths());
  EXPECT_FALSE(plain.config.variant_in_use());
  // Every size the host builds at the default widths has the variant units.
  for (int n : supported_sizes()) EXPECT_NE(find_instance(n, FixedWidths(), true), nullptr) << "n = " << n;
}

TEST(DefaultMethod, SynthesisTopHasTheVariantUnits) {
  EXPECT_TRUE(TopParams::kVariantUnits);
  EXPECT_EQ(TopParams::N, 128);
}

// The RTL top's parameter default, read from its source: a Verilated or
// synthesised top without an explicit VariantUnits runs the default method.
TEST(DefaultMethod, RtlTopDefaultHasTheVariantUnits) {
  std::ifstream f(std::string(NLCWFS_SOURCE_DIR) + "/rtl/nlcwfs_top.sv");
  ASSERT_TRUE(f) << "cannot read rtl/nlcwfs_top.sv";
  std::stringstream text;
  text << f.rdbuf();
  // A token scan rather than std::regex: GCC 12's <regex> trips
  // -Werror=maybe-uninitialized in the sanitizer job's -O1 build.
  std::vector<std::string> tokens;
  for (std::string t; text >> t;) tokens.push_back(t);
  std::string value;
  for (std::size_t i = 0; i + 4 < tokens.size(); ++i)
    if (tokens[i] == "parameter" && tokens[i + 1] == "bit" && tokens[i + 2] == "VariantUnits" && tokens[i + 3] == "=")
      value = tokens[i + 4].substr(0, 4);
  EXPECT_EQ(value, "1'b1") << "rtl/nlcwfs_top.sv: parameter bit VariantUnits = 1'b1 expected";
}

// The default job on the fixed engine runs the variant kernel (its passes
// are the variant units' 8 clocks longer) and differs from the plain loop.
TEST(DefaultMethod, FixedEngineRunsTheDefaultOnTheVariantKernel) {
  const test::Case c = test::make_case(4.0, 1, 3);
  const FixedOutcome d = reconstruct_fixed(c.setup, GsConfig(), c.truth.intensities);
  const FixedOutcome p = reconstruct_fixed(c.setup, GsConfig::plain_loop(), c.truth.intensities);
  EXPECT_EQ(d.cycles, d.cycles_model);
  EXPECT_EQ(p.cycles, p.cycles_model);
  const CycleModel vm = CycleModel::of<VariantParams<32>>(4).with_tilt(true);  // the default starts from the tilt
  const CycleModel pm = CycleModel::of<DefaultParams<32>>(4);
  EXPECT_EQ(d.cycles, vm.frame(d.iterations));
  EXPECT_EQ(p.cycles, pm.frame(p.iterations));
  EXPECT_EQ(vm.pass(), pm.pass() + 8);
  EXPECT_FALSE((d.phase == p.phase).all()) << "the default method gave the plain loop's phase";
}

// The opt-out is the plain kernel's frame, word for word: reconstruct_fixed
// with GsConfig::plain_loop() against DefaultParams<32> run directly on the
// generator's tables (no variant words), as the host ran every frame before.
TEST(DefaultMethod, OptOutIsThePlainKernelBitForBit) {
  const test::Case c = test::make_case(4.0, 1, 3);
  const GsConfig plain = GsConfig::plain_loop();
  const FixedOutcome f = reconstruct_fixed(c.setup, plain, c.truth.intensities);
  const TableWords t = generate_tables(table_spec(c.setup, plain, FixedWidths()));
  const std::vector<std::uint16_t> words =
      to_detector_words(c.setup, c.truth.intensities, auto_gain(c.setup, c.truth.intensities), nullptr);
  KernelRun run;
  run.tables = &t;
  run.words = &words;
  const KernelResult k = run_kernel<DefaultParams<32>>(run);
  EXPECT_EQ(f.iterations, k.status.iterations);
  EXPECT_EQ(f.cycles, k.cycles.total());
  EXPECT_TRUE((f.phase == phase_from_words(c.setup, k.phase)).all());
}

}  // namespace
}  // namespace hls
}  // namespace nlcwfs
