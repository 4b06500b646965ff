// Design calculator against hand-computed values for the paper's telescope
// (D = 0.5 m, 532 nm) and the Fresnel-number scaling rule.
#include <gtest/gtest.h>

#include <cmath>

#include "model/design.hpp"

namespace nlcwfs {
namespace {

TEST(Design, DefaultTelescope) {
  DesignInput in;  // D = 0.5 m, 532 nm, D/r0 = 8, 4 px per r0
  const Design d = design_sensor(in);
  EXPECT_DOUBLE_EQ(d.r0, 0.0625);
  EXPECT_NEAR(d.z_near, 2 * 0.0625 * 0.0625 / 532e-9, 1e-6);  // 14 685.5 m
  EXPECT_NEAR(d.z_far, 0.106 * 0.25 / 532e-9, 1e-6);         // 49 812.0 m
  EXPECT_DOUBLE_EQ(d.dx, 0.015625);
  EXPECT_DOUBLE_EQ(d.pupil_px, 32.0);
  // Far beam 0.5 + 2 * 532e-9 * 49812 / 0.0625 = 1.348 m = 86.3 px -> 88 (even).
  EXPECT_EQ(d.detector_px, 88);
  // Aliasing needs N >= lambda Z_far / dx^2 = 108.5: N = 128.
  EXPECT_EQ(d.n, 128);
  const auto p = d.planes();
  ASSERT_EQ(p.size(), 4u);
  // Loop order, far planes first (docs/results.md, "What became default").
  EXPECT_EQ(p[0], d.z_far);
  EXPECT_EQ(p[1], -d.z_far);
  EXPECT_EQ(p[2], d.z_near);
  EXPECT_EQ(p[3], -d.z_near);
  EXPECT_TRUE(d.warnings.empty());
}

TEST(Design, FresnelScaling) {
  // Equal Fresnel number: z scales with D^2 / lambda.
  const double z = scale_distance(47e3, 0.5, 532e-9, 8.0, 1.65e-6);
  EXPECT_NEAR(fresnel_number(0.5, 532e-9, 47e3), fresnel_number(8.0, 1.65e-6, z), 1e-12);
  EXPECT_NEAR(z, 47e3 * 256.0 * 532e-9 / 1.65e-6, 1e-6);
}

TEST(Design, WarnsOnCoarseSampling) {
  DesignInput in;
  in.px_per_r0 = 2.0;
  EXPECT_FALSE(design_sensor(in).warnings.empty());
}

TEST(Design, RejectsBadInput) {
  DesignInput in;
  in.wavelength = 0.0;
  EXPECT_THROW(design_sensor(in), std::invalid_argument);
  in = DesignInput{};
  in.d_r0 = -1.0;
  try {
    design_sensor(in);
    FAIL() << "D/r0 = -1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("D/r0 = -1"), std::string::npos) << e.what();
  }
}

TEST(Design, PowerOfTwo) {
  EXPECT_EQ(next_power_of_two(1), 1);
  EXPECT_EQ(next_power_of_two(88), 128);
  EXPECT_EQ(next_power_of_two(128), 128);
  EXPECT_EQ(next_power_of_two(129), 256);
}

// Even 2^a 3^b 5^c, the smallest at or above the request.
TEST(Design, SmoothSize) {
  EXPECT_EQ(next_smooth_size(1), 2);
  EXPECT_EQ(next_smooth_size(88), 90);
  EXPECT_EQ(next_smooth_size(129), 144);
  EXPECT_EQ(next_smooth_size(131), 144);  // 132 = 4 x 3 x 11, 140 = 4 x 5 x 7
  EXPECT_EQ(next_smooth_size(250), 250);
  EXPECT_EQ(next_smooth_size(257), 270);
  EXPECT_EQ(next_smooth_size(1025), 1080);
}

// The minimum is even and the power of two the calculator uses is the next at or above it.
TEST(Design, GridMinimumUnderThePowerOfTwo) {
  DesignInput in;
  in.d_r0 = 4;
  const Design d = design_sensor(in);
  for (double z : {1e3, 2e4, 47e3, 180e3}) {
    const double m = grid_minimum(d, in, z);
    EXPECT_EQ(std::fmod(m, 2.0), 0.0) << z;
    EXPECT_EQ(grid_needed(d, in, z), double(next_power_of_two(int(m)))) << z;
  }
}

}  // namespace
}  // namespace nlcwfs
