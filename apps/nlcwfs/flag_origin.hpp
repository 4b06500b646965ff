// Where a flag's value came from, for messages: the command line ("--dr0")
// or a config file ("config 'job.json': dr0"), so an error names the input
// the user has to change (docs/usage.md, "Exit status").
#pragma once

#include <string>

namespace nlcwfs::app {

// The value of `flag` ("--dr0") comes from config file `file` (expand_config
// records this for the keys the command line does not override).
void set_config_origin(const std::string& flag, const std::string& file);

// "--dr0", or "config 'job.json': dr0" when the value came from a config.
std::string flag_label(const std::string& flag);

// The text a value flag was given as (typed_flags.hpp records it).
void set_given_text(const std::string& flag, const std::string& text);

// "--diameter = 1e308": the label and the value as the user wrote it (or %g
// of v when the flag was not given, or the value was since changed, as a
// study does for each of its configurations).
std::string flag_value(const std::string& flag, double v);

}  // namespace nlcwfs::app
