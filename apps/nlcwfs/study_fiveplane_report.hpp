// The figures of a fiveplane study (docs/usage.md, "study fiveplane"), from
// study.json's rows alone, so `study export` writes them too: mean residual
// sigma (study_fiveplane_wfe.png) and mean GS loops
// (study_fiveplane_loops.png) against the extra plane's distance, each with
// the symmetric four planes' value (row 0) as a reference line.
#pragma once

#include <nlohmann/json.hpp>

#include "apps/nlcwfs/output_folder.hpp"

namespace nlcwfs::app {

// `results`: study.json's content.
void write_fiveplane_files(const OutputFolder& folder, const nlohmann::json& results);

}  // namespace nlcwfs::app
