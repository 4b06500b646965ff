// The design report (design_report.hpp).
#include "apps/nlcwfs/design_report.hpp"

#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {

void add_design_flags(CLI::App* c, DesignOptions& o) {
  add_real(c, "--diameter", o.diameter, "Pupil diameter D, m", Bounds::positive());
  add_real(c, "--wavelength", o.wavelength, "Wavelength, m", Bounds::positive());
  add_real(c, "--dr0", o.d_r0, "D / r0", Bounds::positive());
  add_real(c, "--px-per-r0", o.px_per_r0, "Detector pixels per r0", Bounds::positive());
  add_list(c, "--to-diameters", o.to_diameters, "Diameters (m) for the conversion table, comma-separated",
           Bounds::positive());
  c->add_flag("--json", o.json, "Print the design as JSON");
}

nlohmann::json design_report(const DesignOptions& o) {
  // The sensor flags' checks, so a bad derived value is named by its flags.
  SensorOptions so;
  so.diameter = o.diameter;
  so.wavelength = o.wavelength;
  so.d_r0 = o.d_r0;
  so.px_per_r0 = o.px_per_r0;
  const Design d = so.design();
  const std::vector<double> to_d = parse_number_list(flag_label("--to-diameters"), o.to_diameters);

  nlohmann::json j;
  j["diameter_m"] = o.diameter;
  j["wavelength_m"] = o.wavelength;
  j["d_r0"] = o.d_r0;
  j["r0_m"] = d.r0;
  j["z_talbot_m"] = d.z_talbot;
  j["z_near_m"] = d.z_near;
  j["z_near_rule"] = near_rule(d);
  j["z_far_m"] = d.z_far;
  // Z_far's two lower bounds and the one that set it (model/design.hpp).
  const double paper = DesignInput{}.c_far * o.diameter * o.diameter / o.wavelength, talbot = 2.0 * d.z_talbot;
  j["z_far_paper_m"] = paper;
  j["z_far_talbot_m"] = talbot;
  j["z_far_rule"] = talbot > paper ? "2 Z_T" : "C D^2/lambda";
  j["fresnel_near"] = fresnel_number(o.diameter, o.wavelength, d.z_near);
  j["fresnel_far"] = fresnel_number(o.diameter, o.wavelength, d.z_far);
  j["dx_m"] = d.dx;
  j["pupil_px"] = d.pupil_px;
  j["far_beam_m"] = d.far_beam_m;
  j["detector_px"] = d.detector_px;
  j["n"] = d.n;
  j["planes_m"] = d.planes();
  nlohmann::json table = nlohmann::json::array();
  for (double dd : to_d)
    table.push_back({{"diameter_m", dd},
                     {"z_near_m", scale_distance(d.z_near, o.diameter, o.wavelength, dd, o.wavelength)},
                     {"z_far_m", scale_distance(d.z_far, o.diameter, o.wavelength, dd, o.wavelength)}});
  j["conversion"] = table;
  j["warnings"] = d.warnings;
  return j;
}

}  // namespace nlcwfs::app
