// nlcwfs design: plane distances, sampling, grid and detector size for a
// telescope, and the paper's conversion of distances to other D and lambda at
// equal Fresnel number.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/options.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

struct DesignOptions {
  double diameter = 0.5, wavelength = 532e-9, d_r0 = 8.0, px_per_r0 = 4.0;
  std::string to_diameters = "1,2,4,8,10";
  bool json = false;
};

void run_design(const DesignOptions& o) {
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
  j["z_near_m"] = d.z_near;
  j["z_far_m"] = d.z_far;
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

  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("nlCWFS design  D = %g m, lambda = %g m, D/r0 = %g (r0 = %g m)\n", o.diameter, o.wavelength, o.d_r0,
                d.r0);
    std::printf("  Z_near = 2 r0^2/lambda   %12.1f m   Fresnel number %.4g\n", d.z_near,
                j["fresnel_near"].get<double>());
    std::printf("  Z_far  = 0.106 D^2/lambda %11.1f m   Fresnel number %.4g\n", d.z_far,
                j["fresnel_far"].get<double>());
    std::printf("  planes (loop order P1..P4): %g, %g, %g, %g m\n", -d.z_near, d.z_near, -d.z_far, d.z_far);
    std::printf("  pitch dx = r0/%g          %12.6g m   pupil %.1f px\n", o.px_per_r0, d.dx, d.pupil_px);
    std::printf("  far-plane beam            %12.4g m   detector %d px, grid N = %d\n", d.far_beam_m, d.detector_px,
                d.n);
    std::printf("  same Fresnel numbers at lambda = %g m:\n      D (m)     Z_near (m)      Z_far (m)\n",
                o.wavelength);
    for (const auto& row : table)
      std::printf("  %9.3g %14.1f %14.1f\n", row["diameter_m"].get<double>(), row["z_near_m"].get<double>(),
                  row["z_far_m"].get<double>());
  }
  for (const auto& w : d.warnings) std::cerr << "nlcwfs: warning: " << w << "\n";
}

}  // namespace

void register_design(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* c = app.add_subcommand("design", "Plane distances, pitch and grid for a telescope");
  add_real(c, "--diameter", o->diameter, "Pupil diameter D, m", Bounds::positive());
  add_real(c, "--wavelength", o->wavelength, "Wavelength, m", Bounds::positive());
  add_real(c, "--dr0", o->d_r0, "D / r0", Bounds::positive());
  add_real(c, "--px-per-r0", o->px_per_r0, "Detector pixels per r0", Bounds::positive());
  add_list(c, "--to-diameters", o->to_diameters, "Diameters (m) for the conversion table, comma-separated",
           Bounds::positive());
  c->add_flag("--json", o->json, "Print the design as JSON");
  c->callback([o] { run_design(*o); });
}

}  // namespace nlcwfs::app
