// The Z_near x Z_far maps of a zmap study (docs/usage.md, "study zmap"),
// from its description and study.json's rows alone, so `study export`
// writes them too: study.json's "zmap" (maps indexed [Z_far][Z_near], null
// where Z_near >= Z_far was not computed, and the best cell), study_map.csv
// (one line per cell, the empty ones marked) and two heat maps,
// study_zmap_wfe.png and study_zmap_loops.png.
#pragma once

#include <nlohmann/json.hpp>

#include "apps/nlcwfs/output_folder.hpp"

namespace nlcwfs::app {

nlohmann::json zmap_json(const nlohmann::json& description, const nlohmann::json& rows);

// `results`: study.json's content, with its "zmap".
void write_zmap_files(const OutputFolder& folder, const nlohmann::json& results);

void print_zmap_best(const nlohmann::json& zmap);

}  // namespace nlcwfs::app
