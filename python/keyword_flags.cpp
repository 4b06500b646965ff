// Keywords to flags (keyword_flags.hpp).
#include "python/keyword_flags.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <stdexcept>

namespace nlcwfs::py {
namespace {

namespace pyb = pybind11;

std::string flag_of(const std::string& key) {
  std::string f = "--" + key;
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

std::string keyword_of(const std::string& flag) {
  std::string k = flag.substr(2);
  std::replace(k.begin(), k.end(), '-', '_');
  return k;
}

std::string value_text(pyb::handle v) {
  if (pyb::isinstance<pyb::array>(v)) return value_text(v.attr("tolist")());
  if (pyb::isinstance<pyb::list>(v) || pyb::isinstance<pyb::tuple>(v)) {
    std::string out;
    for (pyb::handle item : v) out += (out.empty() ? "" : ",") + value_text(item);
    return out;
  }
  // Python's repr of a float is the shortest text that reads back as the same double.
  if (PyFloat_Check(v.ptr())) return pyb::repr(v).cast<std::string>();
  return pyb::str(v).cast<std::string>();
}

std::string allowed_keywords(const CLI::App& app) {
  std::string names;
  for (const CLI::Option* o : app.get_options()) {
    const std::string n = o->get_name();
    if (n.rfind("--", 0) != 0 || n == "--help") continue;
    names += (names.empty() ? "" : ", ") + keyword_of(n);
  }
  return names;
}

}  // namespace

Keywords keywords_of(const pyb::kwargs& kw) {
  Keywords out;
  for (auto item : kw) out.emplace_back(item.first.cast<std::string>(), item.second);
  return out;
}

void parse_keywords(CLI::App& app, const Keywords& given) {
  std::vector<std::string> args;
  for (const auto& [key, value] : given) {
    if (value.is_none()) continue;
    const std::string flag = flag_of(key);
    const CLI::Option* opt = key.find('-') == std::string::npos ? app.get_option_no_throw(flag) : nullptr;
    if (!opt || flag == "--help")
      throw std::invalid_argument("unknown keyword '" + key + "'; allowed: " + allowed_keywords(app));
    if (opt->get_type_name().empty()) {  // an on/off flag: the typed flags all have a kind (typed_flags.hpp)
      if (!pyb::isinstance<pyb::bool_>(value))
        throw std::invalid_argument(key + " = " + pyb::repr(value).cast<std::string>() +
                                    ": allowed: True or False");
      if (value.cast<bool>()) args.push_back(flag);
      continue;
    }
    if (pyb::isinstance<pyb::bool_>(value))
      throw std::invalid_argument(flag + " = " + pyb::repr(value).cast<std::string>() +
                                  ": allowed: a value, not True or False");
    args.push_back(flag + "=" + value_text(value));
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace nlcwfs::py
