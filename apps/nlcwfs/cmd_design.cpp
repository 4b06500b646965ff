// nlcwfs design: plane distances, sampling, grid and detector size for a
// telescope, and the paper's conversion of distances to other D and lambda at
// equal Fresnel number.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/design_report.hpp"

namespace nlcwfs::app {
namespace {

void run_design(const DesignOptions& o) {
  const nlohmann::json j = design_report(o);
  const std::vector<std::string> warnings = j["warnings"];
  const double r0 = j["r0_m"], z_near = j["z_near_m"], z_far = j["z_far_m"], dx = j["dx_m"];
  const double pupil_px = j["pupil_px"], far_beam_m = j["far_beam_m"];
  const int detector_px = j["detector_px"], n = j["n"];
  const auto& table = j["conversion"];

  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("nlCWFS design  D = %g m, lambda = %g m, D/r0 = %g (r0 = %g m)\n", o.diameter, o.wavelength, o.d_r0, r0);
    std::printf("  Z_near = 2 r0^2/lambda   %12.1f m   Fresnel number %.4g\n", z_near,
                j["fresnel_near"].get<double>());
    // Z_far = max(C D^2/lambda, 2 Z_T) (model/design.hpp): name the bound that set it.
    std::printf("  Z_far  = %-16s%12.1f m   Fresnel number %.4g   (0.106 D^2/lambda = %.1f m, 2 Z_T = %.1f m)\n",
                j["z_far_rule"] == "2 Z_T" ? "2 Z_T" : "0.106 D^2/lambda", z_far, j["fresnel_far"].get<double>(),
                j["z_far_paper_m"].get<double>(), j["z_far_talbot_m"].get<double>());
    std::printf("  planes (loop order P1..P4): %g, %g, %g, %g m\n", z_far, -z_far, z_near, -z_near);
    std::printf("  pitch dx = r0/%g          %12.6g m   pupil %.1f px\n", o.px_per_r0, dx, pupil_px);
    std::printf("  far-plane beam            %12.4g m   detector %d px, grid N = %d\n", far_beam_m, detector_px, n);
    std::printf("  same Fresnel numbers at lambda = %g m:\n      D (m)     Z_near (m)      Z_far (m)\n",
                o.wavelength);
    for (const auto& row : table)
      std::printf("  %9.3g %14.1f %14.1f\n", row["diameter_m"].get<double>(), row["z_near_m"].get<double>(),
                  row["z_far_m"].get<double>());
  }
  for (const auto& w : warnings) std::cerr << "nlcwfs: warning: " << w << "\n";
}

}  // namespace

void register_design(CLI::App& app) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* c = app.add_subcommand("design", "Plane distances, pitch and grid for a telescope");
  add_design_flags(c, *o);
  c->callback([o] { run_design(*o); });
}

}  // namespace nlcwfs::app
