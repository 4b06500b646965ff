// Screen-file headers (screen_header.hpp).
#include "apps/nlcwfs/screen_header.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "apps/io/fits.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/plane_checks.hpp"
#include "apps/nlcwfs/strict_number.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

std::string key_label(const std::string& file, const std::string& key) {
  return "'" + file + "': header key '" + key + "'";
}

// A length or count that must be finite and within [lo, hi].
double read_real(const std::string& file, const std::string& key, double lo, double hi, const std::string& allowed) {
  const double v = io::read_key_double(file, key);
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    throw std::invalid_argument(key_label(file, key) + " = " + number_text(v) + "; allowed: " + allowed);
  return v;
}

// All the digits: two values that differ must not print alike.
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

long read_integer(const std::string& file, const std::string& key, long lo, long hi, const std::string& allowed) {
  const long v = io::read_key_long(file, key);
  if (v < lo || v > hi)
    throw std::invalid_argument(key_label(file, key) + " = " + std::to_string(v) + "; allowed: " + allowed);
  return v;
}

}  // namespace

ScreenHeader read_screen_header(const std::string& file) {
  ScreenHeader h;
  SensorSetup& s = h.setup;
  const std::vector<long> axes = io::data_shape(file);
  if (axes.size() != 3 || axes[0] != axes[1] || axes[0] < 8 || axes[0] > kMaxGrid || axes[0] % 2 != 0)
    throw std::invalid_argument("'" + file + "': data of " + std::to_string(axes.size()) +
                                " axes; allowed: a cube of P planes of N x N px, N even from 8 to " +
                                std::to_string(kMaxGrid));
  s.grid.n = int(axes[0]);
  h.planes_in_data = axes[2];
  const std::string length = "a finite length > 0, in m";
  s.grid.dx = read_real(file, "DX", DBL_MIN, DBL_MAX, length);
  s.grid.wavelength = read_real(file, "WAVELEN", DBL_MIN, DBL_MAX, length);
  s.diameter = read_real(file, "DIAM", DBL_MIN, DBL_MAX, length);
  s.photons = read_real(file, "PHOTONS", kMinPhotons, kMaxPhotons,
                        "photons from " + number_text(kMinPhotons) + " to " + number_text(kMaxPhotons));
  s.detector_px = int(read_integer(file, "DETPX", 0, s.grid.n, "0 (the whole grid) or an even side up to N = " +
                                                                   std::to_string(s.grid.n)));
  if (s.detector_px % 2 != 0)
    throw std::invalid_argument(key_label(file, "DETPX") + " = " + std::to_string(s.detector_px) +
                                "; allowed: 0 (the whole grid) or an even side up to N");
  const long p = read_integer(file, "NPLANES", 1, kMaxPlanes, "1 to " + std::to_string(kMaxPlanes));
  if (p != h.planes_in_data)
    throw std::invalid_argument(key_label(file, "NPLANES") + " = " + std::to_string(p) + ", but the data hold " +
                                std::to_string(h.planes_in_data) + " planes; allowed: NPLANES = the data's planes");
  for (long k = 1; k <= p; ++k) s.planes.push_back(io::read_key_double(file, "Z" + std::to_string(k)));
  const PlaneLabel label = [&](std::size_t k) { return key_label(file, "Z" + std::to_string(k + 1)); };
  check_plane_values(s.planes, "'" + file + "': header key 'NPLANES'", label);
  // As for --planes with --n: the unreachable refused, the aliased warned about
  // (r0 is not recorded: the beam's spread by turbulence is left out).
  h.warnings = plane_warnings(s.grid, s.planes, s.diameter, INFINITY, label);
  h.seed = std::uint64_t(read_integer(file, "SEED", 0, kMaxSeed, "0 to " + std::to_string(kMaxSeed)));
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("'" + file + "': header: " + std::string(e.what()));
  }
  return h;
}

void require_same_setup(const ScreenHeader& first, const std::string& first_file, const ScreenHeader& h,
                        const std::string& file) {
  const SensorSetup &a = first.setup, &b = h.setup;
  auto differ = [&](const std::string& key, const std::string& mine, const std::string& theirs) {
    throw std::invalid_argument(key_label(file, key) + " = " + mine + ", but '" + first_file + "' has " + theirs +
                                "; allowed: every screen of a folder recorded with one setup");
  };
  if (a.grid.n != b.grid.n) differ("NAXIS1", std::to_string(b.grid.n), std::to_string(a.grid.n));
  if (a.grid.dx != b.grid.dx) differ("DX", exact(b.grid.dx), exact(a.grid.dx));
  if (a.grid.wavelength != b.grid.wavelength)
    differ("WAVELEN", exact(b.grid.wavelength), exact(a.grid.wavelength));
  if (a.diameter != b.diameter) differ("DIAM", exact(b.diameter), exact(a.diameter));
  if (a.photons != b.photons) differ("PHOTONS", exact(b.photons), exact(a.photons));
  if (a.detector_px != b.detector_px) differ("DETPX", std::to_string(b.detector_px), std::to_string(a.detector_px));
  if (a.planes.size() != b.planes.size())
    differ("NPLANES", std::to_string(b.planes.size()), std::to_string(a.planes.size()));
  for (std::size_t k = 0; k < a.planes.size(); ++k)
    if (a.planes[k] != b.planes[k])
      differ("Z" + std::to_string(k + 1), exact(b.planes[k]), exact(a.planes[k]));
}

}  // namespace nlcwfs::app
