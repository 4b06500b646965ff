#include "apps/nlcwfs/study_report.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "apps/io/atomic_file.hpp"
#include "apps/io/png_plot.hpp"
#include "apps/nlcwfs/study_fiveplane_report.hpp"
#include "apps/nlcwfs/study_zmap_report.hpp"
#include "apps/nlcwfs/study_text.hpp"

namespace nlcwfs::app {
namespace {

// A CSV field: quoted, as the names hold spaces, signs and commas.
std::string csv_text(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string plane_cell(const nlohmann::json& planes) {
  std::string s;
  for (const auto& z : planes) s += (s.empty() ? "" : ";") + exact_number(z.get<double>());
  return s;
}

const PointResult& point(const std::vector<std::optional<PointResult>>& points, std::size_t i) {
  if (!points[i]) throw std::runtime_error("study store: point " + std::to_string(i) + " is missing");
  return *points[i];
}

// One configuration's means over its screens, the sums in screen order (as
// metrics.json's, apps/nlcwfs/job.cpp).
nlohmann::json config_metrics(const nlohmann::json& config, const std::vector<std::optional<PointResult>>& points,
                              std::size_t first, int screens) {
  double wfe = 0, wrapped = 0, strehl = 0, iters = 0;
  long negative = 0;
  int converged = 0, unwrap_failures = 0;
  const double n = double(screens);
  for (int s = 0; s < screens; ++s) {
    const PointResult& p = point(points, first + std::size_t(s));
    wfe += p.rms_wfe_nm / n;
    wrapped += p.rms_wfe_wrapped_nm / n;
    strehl += p.strehl / n;
    unwrap_failures += p.unwrap_failed ? 1 : 0;
    iters += p.iterations / n;
    negative += p.negative_pixels;
    converged += p.converged ? 1 : 0;
  }
  return {{"engine", "double"},
          {"screens", screens},
          {"rms_wfe_nm", wfe},
          {"rms_wfe_wrapped_nm", wrapped},
          {"strehl", strehl},
          {"iterations", iters},
          {"converged", converged},
          {"not_converged", screens - converged},
          {"unwrap_failures", unwrap_failures},
          {"negative_pixels", negative},
          {"n", config.at("n")},
          {"dx_m", config.at("dx_m")},
          {"planes_m", config.at("planes_m")}};
}

void write_picture(const OutputFolder& folder, const nlohmann::json& j) {
  const std::string kind = j["study"];
  const nlohmann::json& rows = j["rows"];
  io::Series wfe{"residual WFE", {}, {}};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    wfe.x.push_back(kind == "sampling" ? rows[i]["x"].get<double>() : double(i));
    wfe.y.push_back(rows[i]["metrics"]["rms_wfe_nm"].get<double>());
  }
  std::vector<io::Series> series{wfe};
  std::string xlabel = kind == "sampling" ? "detector pixels per r0" : "configuration (see study.json rows)";
  if (kind == "placement") {  // random sets sorted against the symmetric line
    std::vector<double> y(wfe.y.begin() + 1, wfe.y.end());
    std::sort(y.begin(), y.end());
    io::Series rank{"random sets, sorted", {}, y}, sym{"symmetric design", {}, {}};
    for (std::size_t i = 0; i < y.size(); ++i) rank.x.push_back(double(i + 1));
    sym.x = {1.0, double(std::max<std::size_t>(y.size(), 2))};
    sym.y = {wfe.y[0], wfe.y[0]};
    series = {rank, sym};
    xlabel = "rank of random four-plane set";
  }
  io::LinePlotOptions lp;
  lp.log_y = true;
  io::line_plot(folder.file("study.png"), series,
                {"Study: " + kind + " (D/r0 = " + std::to_string(int(j["d_r0"].get<double>())) + ", " +
                     std::to_string(j["screens"].get<int>()) + " screens)",
                 xlabel, "residual WFE (nm RMS)", ""},
                lp);
}

}  // namespace

nlohmann::json study_json(const nlohmann::json& description, const std::vector<std::optional<PointResult>>& points) {
  const std::string kind = description.at("study");
  const int screens = description.at("screens");
  const nlohmann::json& configs = description.at("configurations");
  nlohmann::json j{{"study", kind}, {"screens", screens}, {"d_r0", description.at("d_r0")}, {"rows", nlohmann::json::array()}};
  for (std::size_t c = 0; c < configs.size(); ++c)
    j["rows"].push_back({{"name", configs[c].at("name")},
                         {"planes_m", configs[c].at("planes_m")},
                         {"x", configs[c].at("x")},
                         {"metrics", config_metrics(configs[c], points, c * std::size_t(screens), screens)}});
  if (kind == "placement") {
    const nlohmann::json& rows = j["rows"];
    const double s0 = rows[0]["metrics"]["rms_wfe_nm"], n0 = rows[0]["metrics"]["iterations"];
    int better = 0, better_both = 0;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double s = rows[i]["metrics"]["rms_wfe_nm"], n = rows[i]["metrics"]["iterations"];
      better += s < s0;
      better_both += s < s0 && n < n0;
    }
    j["fraction_better_wfe"] = double(better) / double(rows.size() - 1);
    j["fraction_better_both"] = double(better_both) / double(rows.size() - 1);
  }
  if (kind == "zmap") j["zmap"] = zmap_json(description, j["rows"]);
  return j;
}

void write_study_files(const OutputFolder& folder, const nlohmann::json& description,
                       const std::vector<std::optional<PointResult>>& points, const nlohmann::json& results) {
  const int screens = description.at("screens");
  const nlohmann::json& configs = description.at("configurations");
  std::string rows = "config,name,x,planes_m,n,dx_m,rms_wfe_nm,rms_wfe_wrapped_nm,strehl,iterations,converged,unwrap_failures\n";
  for (std::size_t c = 0; c < configs.size(); ++c) {
    const nlohmann::json& m = results["rows"][c]["metrics"];
    rows += std::to_string(c) + "," + csv_text(configs[c]["name"]) + "," + exact_number(configs[c]["x"]) + "," +
            plane_cell(configs[c]["planes_m"]) + "," + std::to_string(configs[c]["n"].get<int>()) + "," +
            exact_number(configs[c]["dx_m"]) + "," + exact_number(m["rms_wfe_nm"]) + "," + exact_number(m["rms_wfe_wrapped_nm"]) + "," +
            exact_number(m["strehl"]) + "," + exact_number(m["iterations"]) + "," + std::to_string(m["converged"].get<int>()) +
            "," + std::to_string(m["unwrap_failures"].get<int>()) + "\n";
  }
  std::string per = "config,screen,seed,rms_wfe_nm,rms_wfe_wrapped_nm,strehl,iterations,converged,unwrap_failed,negative_pixels\n";
  for (std::size_t c = 0; c < configs.size(); ++c)
    for (int s = 0; s < screens; ++s) {
      const PointResult& p = point(points, c * std::size_t(screens) + std::size_t(s));
      per += std::to_string(c) + "," + std::to_string(s) + "," + std::to_string(p.seed) + "," + exact_number(p.rms_wfe_nm) +
             "," + exact_number(p.rms_wfe_wrapped_nm) + "," + exact_number(p.strehl) + "," + std::to_string(p.iterations) + "," +
             (p.converged ? "1" : "0") + "," + (p.unwrap_failed ? "1" : "0") + "," +
             std::to_string(p.negative_pixels) + "\n";
    }
  write_text_file(folder.file("study.json"), results.dump(2) + "\n");
  write_text_file(folder.file("study.csv"), rows);
  write_text_file(folder.file("study_points.csv"), per);
  write_picture(folder, results);
  if (results.contains("zmap")) write_zmap_files(folder, results);
  if (results["study"] == "fiveplane") write_fiveplane_files(folder, results);
}

void print_study_table(const nlohmann::json& j, const std::string& target) {
  const std::string kind = j["study"];
  const nlohmann::json& rows = j["rows"];
  std::printf("study %s: D/r0 = %g, %d screen(s) per configuration\n", kind.c_str(), j["d_r0"].get<double>(),
              j["screens"].get<int>());
  std::printf("  %-24s %12s %10s %10s\n", "configuration", "WFE (nm)", "Strehl", "iter");
  const std::size_t shown = kind == "placement" ? std::min<std::size_t>(rows.size(), 11) : rows.size();
  for (std::size_t i = 0; i < shown; ++i) {
    const nlohmann::json& m = rows[i]["metrics"];
    std::printf("  %-24s %12.3f %10.4f %10.2f\n", rows[i]["name"].get<std::string>().c_str(),
                m["rms_wfe_nm"].get<double>(), m["strehl"].get<double>(), m["iterations"].get<double>());
  }
  if (kind == "placement")
    std::printf("  random sets better than symmetric: %.2f%% on WFE, %.2f%% on WFE and iterations\n",
                100 * j["fraction_better_wfe"].get<double>(), 100 * j["fraction_better_both"].get<double>());
  if (kind == "zmap") print_zmap_best(j["zmap"]);
  std::printf("results in %s/\n", target.c_str());
}

}  // namespace nlcwfs::app
