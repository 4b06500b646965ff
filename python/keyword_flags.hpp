// Python keyword arguments as the command's flags: keyword px_per_r0=4 is
// the flag --px-per-r0=4, parsed by the same CLI11 options (typed_flags.hpp),
// so a bad value is refused with the command's message (a ValueError here).
#pragma once

#include <CLI/CLI.hpp>
#include <pybind11/pybind11.h>
#include <string>
#include <utility>
#include <vector>

namespace nlcwfs::py {

// Keywords and their values; a None value is a keyword not given.
using Keywords = std::vector<std::pair<std::string, pybind11::handle>>;

Keywords keywords_of(const pybind11::kwargs& kw);

// Parses the keywords into the flags registered on `app`. On/off flags take
// True or False; numbers their shortest round-trip text (so the parsed double
// is the Python float); lists, tuples and numpy arrays become comma-separated
// text. Throws
// std::invalid_argument for an unknown keyword or a bad value.
void parse_keywords(CLI::App& app, const Keywords& given);

}  // namespace nlcwfs::py
