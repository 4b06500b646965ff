// Text shared by the study's report files: numbers that read back to the same
// double, and a text file that appears whole or not at all (docs/usage.md,
// "Guarantees").
#pragma once

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "apps/io/atomic_file.hpp"

namespace nlcwfs::app {

inline std::string exact_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline void write_text_file(const std::string& path, const std::string& text) {
  io::AtomicFile f(path);
  std::ofstream os(f.temp_path());
  os << text;
  os.close();
  if (!os) throw std::runtime_error("cannot write '" + path + "'");
  f.commit();
}

}  // namespace nlcwfs::app
