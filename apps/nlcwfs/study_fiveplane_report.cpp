#include "apps/nlcwfs/study_fiveplane_report.hpp"

#include <string>
#include <vector>

#include "apps/io/png_plot.hpp"

namespace nlcwfs::app {
namespace {

// One metric of rows 1.. against the extra plane (km), and row 0's value
// (the four planes) as a flat line across the same span.
void picture(const std::string& path, const nlohmann::json& results, const char* key, const std::string& what,
             const std::string& ylabel) {
  const nlohmann::json& rows = results["rows"];
  io::Series five{"five planes", {}, {}}, four{"four planes (symmetric)", {}, {}};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    five.x.push_back(rows[i]["x"].get<double>() / 1e3);
    five.y.push_back(rows[i]["metrics"][key].get<double>());
  }
  const double ref = rows[0]["metrics"][key].get<double>();
  four.x = {five.x.front(), five.x.size() > 1 ? five.x.back() : five.x.front() + 1.0};
  four.y = {ref, ref};
  io::line_plot(path, {five, four},
                {what + ", five planes (D/r0 = " + std::to_string(int(results["d_r0"].get<double>())) + ", " +
                     std::to_string(results["screens"].get<int>()) + " screens)",
                 "extra plane z (km)", ylabel, ""});
}

}  // namespace

void write_fiveplane_files(const OutputFolder& folder, const nlohmann::json& results) {
  picture(folder.file("study_fiveplane_wfe.png"), results, "rms_wfe_nm", "Mean residual sigma", "residual WFE (nm RMS)");
  picture(folder.file("study_fiveplane_loops.png"), results, "iterations", "Mean GS loops", "GS loops");
}

}  // namespace nlcwfs::app
