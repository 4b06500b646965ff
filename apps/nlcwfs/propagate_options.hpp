// The flags of nlcwfs propagate and the checked propagation they describe,
// shared by the command and the Python module's propagate(), so both check
// the same values with the same messages.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apps/nlcwfs/options.hpp"
#include "model/field.hpp"

namespace nlcwfs::app {

struct PropagateOptions {
  double z = 0.0, dx = 0.0, wavelength = 532e-9;
  std::string fft = kDefaultFft;
  bool band_limit = false;
};

// --z and --dx (both required), --wavelength, --fft, --band-limit.
void add_propagate_flags(CLI::App* c, PropagateOptions& o);

// z, dx and wavelength finite (dx, wavelength > 0) and the FFT backend known,
// before any field is read.
FftBackend check_propagate_flags(const PropagateOptions& o);

struct Propagated {
  Field field;
  double energy_in = 0;
  std::vector<std::string> warnings;  // aliasing, wrap-around (model/propagator.hpp)
};

// u propagated by o.z; `source` names the field in messages ("--in 'f.fits'").
// Refuses a field without energy and a distance no grid could sample.
Propagated propagate_checked(const Field& u, const PropagateOptions& o, const std::string& source);

}  // namespace nlcwfs::app
