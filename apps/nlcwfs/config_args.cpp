// Config files to arguments (config_args.hpp). Each key's value must be of
// its flag's kind (typed_flags.hpp): a number for NUMBER and INT flags (or a
// string holding one, as on the command line), a string for TEXT, a list of
// numbers (or a comma-separated string) for LIST, true or false for an on/off
// flag. Anything else is refused here, before it could be read as something
// else ("dr0": true would take the next argument as its value).
#include "apps/nlcwfs/config_args.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "apps/io/config_file.hpp"
#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/typed_flags.hpp"

namespace nlcwfs::app {
namespace {

using nlohmann::json;

std::string number_text(const json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
  return buf;
}

std::string kind_of(const json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) return "the real number " + number_text(v);
  if (v.is_number()) return "the integer " + number_text(v);
  if (v.is_string()) return "a string";
  if (v.is_array()) return "a list";
  if (v.is_null()) return "null";
  return "an object";
}

[[noreturn]] void wrong_kind(const std::string& file, const std::string& key, const json& v, const std::string& allowed) {
  throw std::invalid_argument("config '" + file + "': key '" + key + "' is " + kind_of(v) + "; allowed: " + allowed);
}

// The argument for one key, "" for an on/off flag that is off.
std::string argument(const std::string& file, const std::string& key, const CLI::Option& opt, const json& v) {
  const std::string flag = "--" + key;
  const std::string kind = opt.get_type_size() == 0 ? "" : opt.get_type_name();
  if (kind.empty()) {  // on/off
    if (!v.is_boolean()) wrong_kind(file, key, v, "true or false (an on/off flag)");
    return v.get<bool>() ? flag : "";
  }
  if (kind == kKindNumber || kind == kKindInteger) {
    // An integer flag takes an integer: 8.0 or 1e3 in a file is refused as "8.0" is on the command line.
    if (kind == kKindInteger && v.is_number_float()) wrong_kind(file, key, v, "an integer");
    if (v.is_number()) return flag + "=" + number_text(v);
    if (v.is_string()) return flag + "=" + v.get<std::string>();
    wrong_kind(file, key, v, kind == kKindInteger ? "an integer" : "a number");
  }
  if (kind == kKindList) {
    if (v.is_string()) return flag + "=" + v.get<std::string>();
    if (!v.is_array() || v.empty()) wrong_kind(file, key, v, "a non-empty list of numbers, or a comma-separated string");
    std::string joined;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number())
        throw std::invalid_argument("config '" + file + "': key '" + key + "' item " + std::to_string(i + 1) + " is " +
                                    kind_of(v[i]) + "; allowed: a number");
      joined += (i == 0 ? "" : ",") + number_text(v[i]);
    }
    return flag + "=" + joined;
  }
  if (!v.is_string()) wrong_kind(file, key, v, "a string");
  return flag + "=" + v.get<std::string>();
}

bool on_command_line(const std::vector<std::string>& args, const std::string& flag) {
  for (const std::string& a : args)
    if (a == flag || a.rfind(flag + "=", 0) == 0) return true;
  return false;
}

}  // namespace

std::vector<std::string> expand_config(const CLI::App& app, const std::vector<std::string>& args) {
  std::size_t at = args.size();
  for (std::size_t i = 0; i < args.size(); ++i)
    if (args[i] == "--config" || args[i].rfind("--config=", 0) == 0) at = i;
  if (at == args.size()) return args;

  std::string file;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i == at) {
      if (args[i] == "--config") {
        if (i + 1 >= args.size()) throw std::invalid_argument("--config needs a file name");
        file = args[++i];
      } else {
        file = args[i].substr(9);
      }
      if (file.empty()) throw std::invalid_argument("--config is empty; allowed: a .json or .toml file name");
      continue;
    }
    rest.push_back(args[i]);
  }
  if (rest.empty() || rest[0].rfind("-", 0) == 0)
    throw std::invalid_argument("--config must follow a subcommand (nlcwfs reconstruct --config f.json)");
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
    if (s->get_name() == rest[0]) sub = s;
  if (!sub) throw std::invalid_argument("unknown subcommand '" + rest[0] + "'");

  const json cfg = io::load_config(file);
  std::vector<std::string> flags;
  for (auto it = cfg.begin(); it != cfg.end(); ++it) {
    const std::string& key = it.key();
    const std::string flag = "--" + key;
    const CLI::Option* opt = key.empty() ? nullptr : sub->get_option_no_throw(flag);
    if (!opt || key == "config" || key == "help")
      throw std::invalid_argument("config '" + file + "': key '" + key + "' is not a flag of 'nlcwfs " + rest[0] +
                                  "' (see nlcwfs " + rest[0] + " --help)");
    const std::string a = argument(file, key, *opt, it.value());
    if (!a.empty()) flags.push_back(a);
    if (!on_command_line(rest, flag)) set_config_origin(flag, file);
  }
  std::vector<std::string> out{rest[0]};
  out.insert(out.end(), flags.begin(), flags.end());
  out.insert(out.end(), rest.begin() + 1, rest.end());
  return out;
}

}  // namespace nlcwfs::app
