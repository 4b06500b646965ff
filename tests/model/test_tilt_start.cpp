// The tilt start (model/tilt_start.hpp, GsConfig::start; docs/results.md,
// "The tilt start and the escape relaxation"): the centroids measure a known tilt, the start is a
// tilt the loop then refines, and what it cannot do is refused by name.
#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/constants.hpp"
#include "model/design.hpp"
#include "model/gs.hpp"
#include "model/measurement.hpp"
#include "model/pupil.hpp"
#include "model/sensor.hpp"
#include "model/tilt_start.hpp"
#include "tests/model/gs_test_case.hpp"

namespace nlcwfs {
namespace {

// A pure tilt of (ax, ay) rad on the K = 1 grid, as simulate_measurement places its pixels.
Image tilt_screen(const SensorSetup& s, double ax, double ay) {
  const CentroidTilt t{ax, ay};
  return tilt_phase(s.grid, t);
}

TEST(TiltStart, CentroidsMeasureAPureTilt) {
  const SensorSetup& s = k1_case().setup;
  // 1 urad and -0.5 urad: at 49.8 km the beam moves 50 mm and 25 mm (3.2
  // and 1.6 px), so the light stays in the window.
  const double ax = 1.0e-6, ay = -0.5e-6;
  const Measurement m = simulate_measurement(s, 1, tilt_screen(s, ax, ay));
  const CentroidTilt t = centroid_tilt(s, m.intensities);
  EXPECT_NEAR(t.x, ax, 0.02 * std::abs(ax));
  EXPECT_NEAR(t.y, ay, 0.02 * std::abs(ax));
}

TEST(TiltStart, TiltPhaseIsZeroAtTheCentreAndLinear) {
  const Grid g{16, 0.01, 500e-9};
  const Image ph = tilt_phase(g, CentroidTilt{2e-6, 0.0});
  const double k = 2.0 * kPi / g.wavelength;
  EXPECT_EQ(ph(8, 8), 0.0);
  EXPECT_NEAR(ph(8, 9), k * 0.01 * 2e-6, 1e-15);
  EXPECT_NEAR(ph(3, 0), -8.0 * k * 0.01 * 2e-6, 1e-15);
}

TEST(TiltStart, StartsNearTheBestTiltOnTheDefaultCase) {
  // The start against the truth over the pupil, piston removed, next to the
  // least-squares tilt of the truth (the best any tilt start can do). The
  // centroids give the intensity-weighted mean gradient, not the
  // least-squares tilt, so they come close to it, not onto it.
  const GsCase& c = k1_case();
  const GsReconstructor gs(c.setup, GsConfig{});
  const Mask& p = gs.pupil();
  const int n = c.setup.grid.n;
  Eigen::MatrixXd a(count(p), 3);
  Eigen::VectorXd v(count(p));
  Eigen::Index row = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (p(y, x)) {
        a.row(row) << 1.0, double(x), double(y);
        v(row++) = c.truth.true_phase(y, x);
      }
  const double best = std::sqrt((v - a * a.colPivHouseholderQr().solve(v)).squaredNorm() / double(row));
  const Image start = tilt_phase(c.setup.grid, centroid_tilt(c.setup, c.truth.intensities));
  auto rms_piston_removed = [&](const Image& e) {
    double s1 = 0, s2 = 0, m = 0;
    for (Eigen::Index i = 0; i < e.size(); ++i)
      if (p(i)) {
        s1 += e(i);
        s2 += e(i) * e(i);
        ++m;
      }
    return std::sqrt(s2 / m - (s1 / m) * (s1 / m));
  };
  const double flat = rms_piston_removed(c.truth.true_phase);
  const double tilted = rms_piston_removed(c.truth.true_phase - start);
  EXPECT_LT(tilted, flat);
  EXPECT_LT(tilted, 1.1 * best) << "flat " << flat << " rad, tilt start " << tilted << " rad, best tilt " << best;
}

TEST(TiltStart, ReachesTheTruthAtKOne) {
  const GsCase& c = k1_case();
  GsConfig g;
  g.start = GsStart::centroid_tilt;
  g.tol = 1e-9;
  const GsResult r = GsReconstructor(c.setup, g).run(c.truth.intensities, nullptr, &c.truth.true_phase);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.history.back().residual_m, 2e-9);
}

TEST(TiltStart, IsNamedAsAVariantOfTheLoop) {
  GsConfig g = GsConfig::plain_loop();
  EXPECT_EQ(g.variant_in_use(), "");
  g.start = GsStart::centroid_tilt;
  EXPECT_EQ(g.variant_in_use(), "start");
}

TEST(TiltStart, PlanesAtOneDistanceAreRefused) {
  SensorSetup s = k1_case().setup;
  s.planes = {s.planes[0]};  // one plane: no line through the centroids
  GsConfig g;
  g.start = GsStart::centroid_tilt;
  try {
    GsReconstructor gs(s, g);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("two distances"), std::string::npos) << e.what();
  }
}

TEST(TiltStart, ADarkPlaneIsNamed) {
  const GsCase& c = k1_case();
  std::vector<Image> im = c.truth.intensities;
  im[2].setZero();
  try {
    centroid_tilt(c.setup, im);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plane 3 holds no light"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nlcwfs
