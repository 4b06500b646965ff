// Design calculator against hand-computed values for the paper's telescope
// (D = 0.5 m, 532 nm) and the Fresnel-number scaling rule.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/design.hpp"

namespace nlcwfs {
namespace {

TEST(Design, DefaultTelescope) {
  DesignInput in;  // D = 0.5 m, 532 nm, D/r0 = 8, 4 px per r0
  const Design d = design_sensor(in);
  EXPECT_DOUBLE_EQ(d.r0, 0.0625);
  EXPECT_NEAR(d.z_talbot, 2 * 0.0625 * 0.0625 / 532e-9, 1e-6);  // 14 685.2 m
  EXPECT_NEAR(d.z_far, 0.106 * 0.25 / 532e-9, 1e-6);           // 49 812.0 m
  EXPECT_NEAR(d.z_near, 49812.030075 / std::pow(2.0, 1.5), 1e-3);  // 17 611.3 m
  EXPECT_STREQ(near_rule(d), "Z_far/2^(3/2)");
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

// Z_far = max(C D^2/lambda, 2 Z_T) (model/design.hpp): the far planes beyond
// the near ones for every D/r0 the studies cover, and the grid and crop hold
// the far-plane beam and its unaliased transfer function.
TEST(Design, FarPlanesBeyondNearFromDr0Two) {
  for (double dr0 = 2.0; dr0 <= 64.0; dr0 += 0.125) {
    DesignInput in;
    in.d_r0 = dr0;
    const Design d = design_sensor(in);
    EXPECT_LT(d.z_near, d.z_far) << "D/r0 = " << dr0;
    EXPECT_GE(d.z_far, 0.106 * 0.25 / 532e-9 * (1 - 1e-15)) << "D/r0 = " << dr0;  // the paper's lower bound
    EXPECT_GE(d.z_far, 2.0 * d.z_near) << "D/r0 = " << dr0;
    EXPECT_GE(d.z_near, d.z_talbot) << "D/r0 = " << dr0;
    EXPECT_LE(d.z_near, 4.0 * d.z_talbot) << "D/r0 = " << dr0;
    EXPECT_LE(grid_minimum(d, in, d.z_far), d.n) << "D/r0 = " << dr0;
    EXPECT_GE(d.detector_px * d.dx, d.far_beam_m) << "D/r0 = " << dr0;
    EXPECT_LE(d.detector_px, d.n) << "D/r0 = " << dr0;
  }
}

// D/r0 = 4 by hand: r0 = 0.125 m, Z_T = 2 r0^2/lambda = 58 740.6 m above
// C D^2/lambda = 49 812.0 m, so Z_far = 2 Z_T = 117 481.2 m; dx = r0/4.
TEST(Design, Dr0FourFarPlaneIsTwiceTalbot) {
  DesignInput in;
  in.d_r0 = 4;
  const Design d = design_sensor(in);
  EXPECT_DOUBLE_EQ(d.r0, 0.125);
  EXPECT_DOUBLE_EQ(d.z_near, 2 * 0.125 * 0.125 / 532e-9);
  EXPECT_DOUBLE_EQ(d.z_far, 4 * 0.125 * 0.125 / 532e-9);
  EXPECT_NEAR(d.z_far, 117481.203, 1e-3);
  EXPECT_DOUBLE_EQ(d.dx, 0.03125);
  EXPECT_DOUBLE_EQ(d.pupil_px, 16.0);
  // Far beam 0.5 + 2 lambda (4 r0^2/lambda) / r0 = D + 8 r0 = 1.5 m = 48 px;
  // the transfer function needs lambda Z_far / dx^2 = 4 (r0/dx)^2 = 64 px.
  EXPECT_DOUBLE_EQ(d.far_beam_m, 1.5);
  EXPECT_EQ(d.detector_px, 48);
  EXPECT_EQ(d.n, 64);
  const auto p = d.planes();
  EXPECT_EQ(p, (std::vector<double>{d.z_far, -d.z_far, d.z_near, -d.z_near}));
}

// D/r0 = 2: Z_far = 2 Z_T = 469 925 m = D^2/lambda; beam D + 8 r0 = 2.5 m = 40 px, N = 64.
TEST(Design, Dr0Two) {
  DesignInput in;
  in.d_r0 = 2;
  const Design d = design_sensor(in);
  EXPECT_DOUBLE_EQ(d.z_far, 4 * 0.25 * 0.25 / 532e-9);
  EXPECT_EQ(d.detector_px, 40);
  EXPECT_EQ(d.n, 64);
}

// The 2 Z_T bound binds below D/r0 = sqrt(4 / C) = 6.14 only; from there
// Z_far, the grid and the crop are the paper's rule, D/r0 = 8 (the default
// configuration) included.
TEST(Design, PapersFarPlaneFromDr0SixPointTwo) {
  for (double dr0 : {6.2, 8.0, 16.0, 32.0, 64.0}) {
    DesignInput in;
    in.d_r0 = dr0;
    const Design d = design_sensor(in), p = paper_rule_design(in);
    EXPECT_EQ(d.z_far, 0.106 * 0.5 * 0.5 / 532e-9) << dr0;
    EXPECT_EQ(d.z_far, p.z_far) << dr0;
    EXPECT_EQ(d.z_talbot, p.z_near) << dr0;
    EXPECT_EQ(d.n, p.n) << dr0;
    EXPECT_EQ(d.detector_px, p.detector_px) << dr0;
    EXPECT_EQ(d.far_beam_m, p.far_beam_m) << dr0;
  }
  DesignInput in;
  in.d_r0 = 6.1;
  EXPECT_EQ(design_sensor(in).z_far, 2 * design_sensor(in).z_talbot);
}

// Z_near = Z_far / 2^(3/2) within [Z_T, 4 Z_T]: Z_T up to D/r0 = 7.3 (where
// Z_far / 2^(3/2) = 17.6 km reaches Z_T), 4 Z_T from D/r0 = 14.6 (where 4 Z_T
// falls to 17.6 km), Z_far / 2^(3/2) between.
TEST(Design, NearPlaneRuleAndItsBounds) {
  const double zf = 0.106 * 0.5 * 0.5 / 532e-9, between = zf / std::pow(2.0, 1.5);
  struct Row {
    double dr0;
    const char* rule;
  };
  for (const Row r : {Row{2, "Z_T"}, Row{4, "Z_T"}, Row{6.2, "Z_T"}, Row{7.25, "Z_T"}, Row{7.375, "Z_far/2^(3/2)"},
                      Row{8, "Z_far/2^(3/2)"}, Row{14.5, "Z_far/2^(3/2)"}, Row{14.75, "4 Z_T"}, Row{16, "4 Z_T"},
                      Row{64, "4 Z_T"}}) {
    DesignInput in;
    in.d_r0 = r.dr0;
    const Design d = design_sensor(in);
    const double zt = 2 * (0.5 / r.dr0) * (0.5 / r.dr0) / 532e-9;
    EXPECT_DOUBLE_EQ(d.z_talbot, zt) << r.dr0;
    EXPECT_STREQ(near_rule(d), r.rule) << r.dr0;
    const double want = std::string(r.rule) == "Z_T" ? zt : std::string(r.rule) == "4 Z_T" ? 4 * zt : between;
    EXPECT_DOUBLE_EQ(d.z_near, want) << r.dr0;
  }
}

// The N = 32 hardware configuration (hls/gen/nlcwfs_gen_tables.cpp,
// default_dr4): the calculator before the bound, its inverted planes kept.
TEST(Design, PaperRuleAtDr0FourIsTheN32Configuration) {
  DesignInput in;
  in.d_r0 = 4;
  const Design p = paper_rule_design(in);
  EXPECT_EQ(p.z_far, 0.106 * 0.5 * 0.5 / 532e-9);
  EXPECT_DOUBLE_EQ(p.z_near, 2 * 0.125 * 0.125 / 532e-9);
  EXPECT_GT(p.z_near, p.z_far);
  // Far beam 0.5 + 2 * 532e-9 * 49812 / 0.125 = 0.924 m = 29.6 px -> 30;
  // aliasing at Z_near = 58.7 km needs exactly 32.
  EXPECT_EQ(p.detector_px, 30);
  EXPECT_EQ(p.n, 32);
  EXPECT_LE(grid_minimum(p, in, p.z_near), p.n);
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
