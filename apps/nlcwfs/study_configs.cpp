#include "apps/nlcwfs/study_configs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "apps/nlcwfs/distance_range.hpp"
#include "apps/nlcwfs/study_grid.hpp"
#include "apps/nlcwfs/typed_flags.hpp"
#include "model/random.hpp"

namespace nlcwfs::app {
namespace {

// Z_near and Z_far: the design's, or those of a given symmetric four-plane set
// (the paper's 47 km and 180 km at D/r0 = 4, say).
std::pair<double, double> near_far(const SensorOptions& base) {
  if (base.planes.empty()) {
    const Design d = base.design();
    return {d.z_near, d.z_far};
  }
  const std::vector<double> z = parse_number_list("planes", base.planes);
  if (z.size() != 4)
    throw std::invalid_argument("planes '" + base.planes + "': a study takes none (the design's) or four planes (-Zn, +Zn, -Zf, +Zf)");
  double lo = std::fabs(z[0]), hi = lo;
  for (double v : z) lo = std::min(lo, std::fabs(v)), hi = std::max(hi, std::fabs(v));
  return {lo, hi};
}

// One detector for every configuration of a study, the crop that holds
// planes out to |z| = z_max (a configuration with far planes would otherwise
// also get a larger detector for its near ones, and the comparison would be
// the detectors'); each configuration on the grid of its own farthest plane
// that holds that crop (study_grid.hpp), its screens cut from the widest
// (study_point.hpp).
int shared_detector_px(const SensorOptions& base, double z_max) {
  if (base.detector_px >= 0) return base.detector_px;
  SensorOptions widest = base;
  widest.planes = plane_list({-z_max, z_max});
  return widest.setup().detector_px;
}

SensorOptions with_planes(const SensorOptions& base, const std::vector<double>& z, int detector_px) {
  SensorOptions o = base;
  o.planes = plane_list(z);
  o.detector_px = detector_px;
  return with_own_grid(o);
}

std::string km_text(double z) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", z / 1e3);
  return buf;
}

}  // namespace

std::string plane_list(const std::vector<double>& z) {
  std::string s;
  char buf[32];
  for (double v : z) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    s += (s.empty() ? "" : ",") + std::string(buf);
  }
  return s;
}

std::vector<StudyConfig> plane_set_configs(const SensorOptions& base) {
  const auto [zn, zf] = near_far(base);
  const double zm = 0.5 * (zn + zf);
  const std::vector<std::pair<std::string, std::vector<double>>> sets{
      {"3: -Zn +Zn +Zf", {-zn, zn, zf}},
      {"3: -Zn +Zn -Zf", {-zn, zn, -zf}},
      {"4: -Zn +Zn -Zf +Zf", {-zn, zn, -zf, zf}},
      {"5: 4 + +(Zn+Zf)/2", {-zn, zn, -zf, zf, zm}},
      {"5: 4 + -(Zn+Zf)/2", {-zn, zn, -zf, zf, -zm}},
  };
  std::vector<StudyConfig> out;
  for (const auto& [name, z] : sets) {
    SensorOptions o = base;
    o.planes = plane_list(z);
    out.push_back({name, z, double(z.size()), with_own_grid(o)});
  }
  return out;
}

// Random four-plane sets: two planes before and two after the pupil, each
// |z| uniform in [Z_near / 4, 1.5 Z_far], in a random loop order; the
// symmetric design first.
std::vector<StudyConfig> placement_configs(const SensorOptions& base, int trials) {
  if (trials < 1 || trials > 100000)
    throw std::invalid_argument("trials = " + std::to_string(trials) + ": must be from 1 to 100000");
  const auto [zn, zf] = near_far(base);
  const std::vector<double> symmetric{-zn, zn, -zf, zf};
  GaussianRng rng(base.seed ^ 0x5eedULL);
  const double lo = 0.25 * zn, hi = 1.5 * zf;
  const int detector_px = shared_detector_px(base, hi);
  auto with_planes = [&](const std::vector<double>& z) { return app::with_planes(base, z, detector_px); };
  std::vector<StudyConfig> out{{"symmetric", symmetric, 0, with_planes(symmetric)}};
  for (int t = 1; t <= trials; ++t) {
    std::vector<double> z;
    for (int k = 0; k < 4; ++k) z.push_back((k < 2 ? -1.0 : 1.0) * (lo + (hi - lo) * rng.uniform()));
    for (int k = 3; k > 0; --k) std::swap(z[k], z[int(rng.uniform() * (k + 1))]);  // Fisher-Yates
    out.push_back({"random " + std::to_string(t), z, double(t), with_planes(z)});
  }
  return out;
}

// Default axes: 6 values from Z / 4 to 4 Z about the design's (or the given
// set's) Z_near and Z_far (docs/usage.md, "study zmap").
ZmapAxes zmap_axes(const SensorOptions& base, const std::string& znear, const std::string& zfar) {
  const auto [zn, zf] = near_far(base);
  auto axis = [](const std::string& flag, const std::string& text, double z) {
    return (text.empty() ? DistanceRange{Spacing::log, 0.25 * z, 4 * z, 6} : parse_distance_range(flag, text, Spacing::log)).values();
  };
  return {axis("--znear", znear, zn), axis("--zfar", zfar, zf)};
}

std::vector<StudyConfig> zmap_configs(const SensorOptions& base, const ZmapAxes& axes) {
  const int detector_px = shared_detector_px(base, axes.z_far.back());
  std::vector<StudyConfig> out;
  for (std::size_t f = 0; f < axes.z_far.size(); ++f)
    for (std::size_t n = 0; n < axes.z_near.size(); ++n) {
      const double zn = axes.z_near[n], zf = axes.z_far[f];
      if (zn >= zf) continue;  // the paper's maps leave Z_near >= Z_far empty
      const std::vector<double> z = symmetric_planes(zn, zf);  // the design's loop order, far planes first
      out.push_back({"Zn " + km_text(zn) + " km, Zf " + km_text(zf) + " km", z, zn, with_planes(base, z, detector_px),
                     int(n), int(f)});
    }
  if (out.empty())
    throw std::invalid_argument("--znear, --zfar: every cell has Z_near >= Z_far; allowed: axes with some Z_near < Z_far");
  return out;
}

std::vector<StudyConfig> fiveplane_configs(const SensorOptions& base, const std::string& extra) {
  const auto [zn, zf] = near_far(base);
  const std::vector<double> four{-zn, zn, -zf, zf};
  const std::string text = extra.empty() ? kFiveplaneExtra : extra;
  const std::vector<double> zs = parse_distance_range("--extra", text, Spacing::linear).values();
  double z_max = zf;
  for (double z : zs) {
    if (z == 0.0 || std::find(four.begin(), four.end(), z) != four.end())
      throw std::invalid_argument("--extra '" + text + "': the extra plane z = " + km_text(z) + " km is " +
                                  (z == 0.0 ? "the pupil" : "one of the four planes") +
                                  "; allowed: ranges that miss 0 and +-" + km_text(zn) + ", +-" + km_text(zf) +
                                  " km (an even K for a range symmetric about 0)");
    z_max = std::max(z_max, std::fabs(z));
  }
  const int detector_px = shared_detector_px(base, z_max);
  std::vector<StudyConfig> out{{"4: -Zn +Zn -Zf +Zf", four, 0, with_planes(base, four, detector_px)}};
  for (double z : zs) {
    std::vector<double> five = four;
    five.push_back(z);
    out.push_back({"5: 4 + " + km_text(z) + " km", five, z, with_planes(base, five, detector_px)});
  }
  return out;
}

std::vector<StudyConfig> sampling_configs(const SensorOptions& base, const std::string& list) {
  std::vector<StudyConfig> out;
  for (double p : parse_number_list("sampling", list)) {
    SensorOptions o = base;
    o.px_per_r0 = p;
    o.n = 0;  // the grid follows each sampling's pitch
    o.detector_px = -1;
    o = with_own_grid(o);
    char name[32];
    std::snprintf(name, sizeof name, "%g px/r0", p);
    out.push_back({name, o.setup().planes, p, o});
  }
  return out;
}

}  // namespace nlcwfs::app
