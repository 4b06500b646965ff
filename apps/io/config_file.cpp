// JSON and TOML configuration files into nlohmann::json (see config_file.hpp).
//
// The file is read into memory first, so "cannot open" is reported the same
// way for both formats and the parsers only see text.
#include "apps/io/config_file.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>
#include <vector>

namespace nlcwfs::io {
namespace {

using nlohmann::json;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read config file " + quoted(path) + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::invalid_argument("cannot read config file " + quoted(path) + ": read error");
  return text.str();
}

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

json load_json(const std::string& path, const std::string& text) {
  // nlohmann keeps the last of two equal keys silently; a typo'd duplicate
  // would then override a setting unseen, so duplicates are refused (as TOML
  // does). One key set per open object.
  std::vector<std::set<std::string>> open_objects;
  const json::parser_callback_t refuse_duplicates = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      open_objects.emplace_back();
    } else if (event == json::parse_event_t::object_end) {
      open_objects.pop_back();
    } else if (event == json::parse_event_t::key) {
      const std::string key = parsed.get<std::string>();
      if (!open_objects.back().insert(key).second)
        throw std::invalid_argument("config file " + quoted(path) + ": duplicate key " + quoted(key));
    }
    return true;
  };
  json config;
  try {
    config = json::parse(text, refuse_duplicates, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line 3,
    // column 5: ..."; the bracketed id means nothing to a user.
    std::string what = e.what();
    const size_t id_end = what.find("] ");
    if (id_end != std::string::npos) what.erase(0, id_end + 2);
    throw std::invalid_argument("config file " + quoted(path) + ": JSON " + what);
  } catch (const json::exception& e) {
    // out_of_range.406: a number past the range of a double (1e999).
    std::string what = e.what();
    const size_t id_end = what.find("] ");
    if (id_end != std::string::npos) what.erase(0, id_end + 2);
    throw std::invalid_argument("config file " + quoted(path) + ": " + what +
                                "; allowed: numbers within the range of a double");
  }
  if (!config.is_object())
    throw std::invalid_argument("config file " + quoted(path) + ": the top level is a JSON " +
                                std::string(config.type_name()) + "; it must be an object of settings");
  return config;
}

std::string toml_where(const std::string& path, const std::string& key, const toml::node& node) {
  const toml::source_position at = node.source().begin;
  return "config file " + quoted(path) + ": key " + quoted(key) +
         (at.line > 0 ? " (line " + std::to_string(at.line) + ")" : "");
}

json toml_to_json(const std::string& path, const std::string& key, const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: {
      json out = json::object();
      for (const auto& [k, child] : *node.as_table()) {
        const std::string name(k.str());
        out[name] = toml_to_json(path, key.empty() ? name : key + "." + name, child);
      }
      return out;
    }
    case toml::node_type::array: {
      json out = json::array();
      const toml::array& a = *node.as_array();
      for (size_t i = 0; i < a.size(); ++i) out.push_back(toml_to_json(path, key + "[" + std::to_string(i) + "]", a[i]));
      return out;
    }
    case toml::node_type::string:
      return node.as_string()->get();
    case toml::node_type::integer: {
      const std::int64_t v = node.as_integer()->get();
      return v >= 0 ? json(static_cast<std::uint64_t>(v)) : json(v);
    }
    case toml::node_type::floating_point: {
      const double v = node.as_floating_point()->get();
      if (!std::isfinite(v))
        throw std::invalid_argument(toml_where(path, key, node) + ": value " + (std::isnan(v) ? "nan" : "inf") +
                                    "; settings must be finite numbers");
      return v;
    }
    case toml::node_type::boolean:
      return node.as_boolean()->get();
    default:  // date, time, date-time
      throw std::invalid_argument(toml_where(path, key, node) +
                                  ": dates and times are not supported; use a number or a string");
  }
}

json load_toml(const std::string& path, const std::string& text) {
  try {
    const toml::table table = toml::parse(text, path);
    return toml_to_json(path, "", table);
  } catch (const toml::parse_error& e) {
    const toml::source_position at = e.source().begin;
    throw std::invalid_argument("config file " + quoted(path) + ": TOML parse error at line " +
                                std::to_string(at.line) + ", column " + std::to_string(at.column) + ": " +
                                std::string(e.description()));
  }
}

}  // namespace

nlohmann::json load_config(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".json" && ext != ".toml")
    throw std::invalid_argument("config file " + quoted(path) + ": " +
                                (ext.empty() ? "no extension" : "unknown extension " + quoted(ext)) +
                                "; allowed: .json, .toml");
  const std::string text = read_text(path);
  return ext == ".json" ? load_json(path, text) : load_toml(path, text);
}

}  // namespace nlcwfs::io
