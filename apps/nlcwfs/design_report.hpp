// What nlcwfs design computes (its --json contract, docs/usage.md "design"):
// its flags and the report, shared by the command and the Python module's
// design(), so both check the same flags with the same messages.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace nlcwfs::app {

struct DesignOptions {
  double diameter = 0.5, wavelength = 532e-9, d_r0 = 8.0, px_per_r0 = 4.0;
  std::string to_diameters = "1,2,4,8,10";
  bool json = false;
};

// --diameter, --wavelength, --dr0, --px-per-r0, --to-diameters, --json.
void add_design_flags(CLI::App* c, DesignOptions& o);

// The design and its conversion table; throws std::invalid_argument naming
// the flags of a bad derived value. "warnings" lists the design's warnings.
nlohmann::json design_report(const DesignOptions& o);

}  // namespace nlcwfs::app
