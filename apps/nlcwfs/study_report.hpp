// What a study writes, made from its store alone (so `nlcwfs study` and
// `nlcwfs study export` write the same bytes): study.json, study.csv (one
// line per configuration), study_points.csv (one line per configuration and
// screen) and study.png; and the table on stdout. Means are summed over the
// screens in screen order, so they do not depend on the order points were
// done in. No timings: they are not results, and the files are the same for
// every --threads and after --resume (docs/usage.md, "study").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/nlcwfs/output_folder.hpp"
#include "apps/nlcwfs/study_point.hpp"

namespace nlcwfs::app {

// study.json's content; `points` complete, indexed [config * screens + screen].
nlohmann::json study_json(const nlohmann::json& description, const std::vector<std::optional<PointResult>>& points);

// The files into `folder` (not committed here).
void write_study_files(const OutputFolder& folder, const nlohmann::json& description,
                       const std::vector<std::optional<PointResult>>& points, const nlohmann::json& results);

void print_study_table(const nlohmann::json& results, const std::string& target);

}  // namespace nlcwfs::app
