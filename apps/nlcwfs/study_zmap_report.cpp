#include "apps/nlcwfs/study_zmap_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "apps/io/atomic_file.hpp"
#include "apps/io/png_plot.hpp"
#include "apps/nlcwfs/study_text.hpp"

namespace nlcwfs::app {
namespace {

std::string km(double z_m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", z_m / 1e3);
  return buf;
}

// The cells sit evenly in log z, so the pictures are drawn on log10(km) axes:
// one block per cell, ticks at the cells labelled with their km.
struct LogAxis {
  double x0, x1;
  io::AxisTicks ticks;
};

LogAxis log_axis(const nlohmann::json& z_m) {
  std::vector<double> u;
  for (const auto& z : z_m) u.push_back(std::log10(z.get<double>() / 1e3));
  const double half = u.size() > 1 ? 0.5 * (u.back() - u.front()) / double(u.size() - 1) : 0.05;
  LogAxis a{u.front() - half, u.back() + half, {}};
  for (std::size_t i = 0; i < u.size(); ++i) a.ticks.at.push_back(u[i]), a.ticks.labels.push_back(km(z_m[i]));
  return a;
}

void picture(const std::string& path, const nlohmann::json& results, const std::string& key,
             const std::string& what, const std::string& bar) {
  const nlohmann::json& z = results["zmap"];
  const nlohmann::json& map = z[key];
  const std::size_t nf = z["z_far_m"].size(), nn = z["z_near_m"].size();
  Image data = Image::Zero(Eigen::Index(nf), Eigen::Index(nn));
  Mask valid = Mask::Constant(Eigen::Index(nf), Eigen::Index(nn), false);
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t n = 0; n < nn; ++n)
      if (!map[f][n].is_null()) data(Eigen::Index(f), Eigen::Index(n)) = map[f][n], valid(Eigen::Index(f), Eigen::Index(n)) = true;
  const LogAxis x = log_axis(z["z_near_m"]), y = log_axis(z["z_far_m"]);
  io::HeatmapOptions o;
  o.extent = io::Extent{x.x0, x.x1, y.x0, y.x1};
  o.x_ticks = x.ticks, o.y_ticks = y.ticks;
  char far[48];
  std::snprintf(far, sizeof far, "C D^2/lambda (C = %g)", z["c_far"].get<double>());
  o.marks = {{true, std::log10(z["talbot_m"].get<double>() / 1e3), "Z_T"},
             {false, std::log10(z["far_rule_m"].get<double>() / 1e3), far}};
  char title[96];
  std::snprintf(title, sizeof title, "%s, D/r0 = %g, %d screens", what.c_str(), results["d_r0"].get<double>(),
                results["screens"].get<int>());
  io::heatmap(path, data, &valid, {title, "Z_near (km, log scale)", "Z_far (km, log scale)", bar}, o);
}

}  // namespace

nlohmann::json zmap_json(const nlohmann::json& description, const nlohmann::json& rows) {
  nlohmann::json z = description.at("zmap");
  const std::size_t nf = z["z_far_m"].size(), nn = z["z_near_m"].size();
  nlohmann::json wfe = nlohmann::json::array(), loops = nlohmann::json::array();
  nlohmann::json empty_row = nlohmann::json::array();
  for (std::size_t n = 0; n < nn; ++n) empty_row.push_back(nullptr);
  for (std::size_t f = 0; f < nf; ++f) wfe.push_back(empty_row), loops.push_back(empty_row);
  const nlohmann::json& configs = description.at("configurations");
  std::size_t best = 0;
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const std::size_t n = configs[c]["cell"][0], f = configs[c]["cell"][1];
    const nlohmann::json& m = rows[c]["metrics"];
    wfe[f][n] = m["rms_wfe_nm"], loops[f][n] = m["iterations"];
    if (m["rms_wfe_nm"].get<double>() < rows[best]["metrics"]["rms_wfe_nm"].get<double>()) best = c;
  }
  z["rms_wfe_nm"] = wfe, z["iterations"] = loops;
  const nlohmann::json& m = rows[best]["metrics"];
  z["best"] = {{"name", rows[best]["name"]},
               {"z_near_m", z["z_near_m"][configs[best]["cell"][0].get<std::size_t>()]},
               {"z_far_m", z["z_far_m"][configs[best]["cell"][1].get<std::size_t>()]},
               {"rms_wfe_nm", m["rms_wfe_nm"]},
               {"iterations", m["iterations"]}};
  return z;
}

void write_zmap_files(const OutputFolder& folder, const nlohmann::json& results) {
  const nlohmann::json& z = results["zmap"];
  std::string csv = "z_near_m,z_far_m,cell,rms_wfe_nm,iterations\n";
  for (std::size_t f = 0; f < z["z_far_m"].size(); ++f)
    for (std::size_t n = 0; n < z["z_near_m"].size(); ++n) {
      const nlohmann::json& w = z["rms_wfe_nm"][f][n];
      csv += exact_number(z["z_near_m"][n]) + "," + exact_number(z["z_far_m"][f]) + "," +
             (w.is_null() ? std::string("empty: Z_near >= Z_far,,")
                          : "computed," + exact_number(w) + "," + exact_number(z["iterations"][f][n])) +
             "\n";
    }
  write_text_file(folder.file("study_map.csv"), csv);
  picture(folder.file("study_zmap_wfe.png"), results, "rms_wfe_nm", "Mean residual sigma", "residual WFE (nm RMS)");
  picture(folder.file("study_zmap_loops.png"), results, "iterations", "Mean GS loops", "GS loops");
}

void print_zmap_best(const nlohmann::json& z) {
  const nlohmann::json& b = z["best"];
  std::printf("  best cell: Z_near %s km, Z_far %s km: %.3f nm, %.2f loops (Z_T %s km, C D^2/lambda %s km)\n",
              km(b["z_near_m"]).c_str(), km(b["z_far_m"]).c_str(), b["rms_wfe_nm"].get<double>(),
              b["iterations"].get<double>(), km(z["talbot_m"]).c_str(), km(z["far_rule_m"]).c_str());
}

}  // namespace nlcwfs::app
