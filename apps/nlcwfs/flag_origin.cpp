// Origins of flag values (flag_origin.hpp): one table for the process, filled
// before parsing and read by the messages.
#include "apps/nlcwfs/flag_origin.hpp"

#include <cstdlib>
#include <map>

#include "apps/nlcwfs/strict_number.hpp"

namespace nlcwfs::app {
namespace {

std::map<std::string, std::string>& config_files() {
  static std::map<std::string, std::string> files;  // flag -> config file
  return files;
}

std::map<std::string, std::string>& given_texts() {
  static std::map<std::string, std::string> texts;  // flag -> text as given
  return texts;
}

}  // namespace

void set_config_origin(const std::string& flag, const std::string& file) { config_files()[flag] = file; }

std::string flag_label(const std::string& flag) {
  const auto it = config_files().find(flag);
  if (it == config_files().end()) return flag;
  return "config '" + it->second + "': " + flag.substr(flag.find_first_not_of('-'));
}

void set_given_text(const std::string& flag, const std::string& text) { given_texts()[flag] = text; }

std::string flag_value(const std::string& flag, double v) {
  const auto it = given_texts().find(flag);
  const bool as_given = it != given_texts().end() && std::strtod(it->second.c_str(), nullptr) == v;
  return flag_label(flag) + " = " + (as_given ? it->second : number_text(v));
}

}  // namespace nlcwfs::app
