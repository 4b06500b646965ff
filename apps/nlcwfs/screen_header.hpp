// The setup a simulation folder's screen file records in its header
// (setup_cards, job.hpp), each key checked as the flag it stands for would be
// (docs/usage.md, "Limits"), and every screen's setup checked against the
// first one's: a folder whose screens were recorded with other planes, DX or
// N is refused naming the file and the key, never reconstructed with the
// first file's setup.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/sensor.hpp"

namespace nlcwfs::app {

struct ScreenHeader {
  SensorSetup setup;  // grid.n from the data's shape
  long planes_in_data = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> warnings;  // propagation warnings of its planes
};

// Reads and checks the header and data shape of one intensities file.
ScreenHeader read_screen_header(const std::string& file);

// Throws std::invalid_argument naming `file` and the first key whose value
// differs from the one `first_file` has.
void require_same_setup(const ScreenHeader& first, const std::string& first_file, const ScreenHeader& h,
                        const std::string& file);

}  // namespace nlcwfs::app
