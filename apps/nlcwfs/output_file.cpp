// Output files (output_file.hpp).
#include "apps/nlcwfs/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "apps/nlcwfs/interrupt.hpp"

namespace fs = std::filesystem;

namespace nlcwfs::app {
namespace {

const std::string& as_file(const std::string& target, const std::string& flag) {
  std::error_code ec;
  if (target.empty()) throw std::invalid_argument(flag + ": an output file name is needed");
  if (target.back() == '/' || fs::is_directory(target, ec))
    throw std::invalid_argument(flag + " '" + target + "' is a folder; allowed: a file name (new or existing)");
  return target;
}

}  // namespace

OutputFile::OutputFile(const std::string& target, const std::string& flag)
    : target_(as_file(target, flag), flag, false) {
  temp_ = target_.partial();
  file_ = temp_ + "/" + fs::path(target_.path()).filename().string();
  auto guard = output_guard();
  std::error_code ec;
  fs::remove_all(temp_, ec);
  if (!fs::create_directory(temp_, ec))
    throw std::runtime_error("cannot write " + flag + " '" + target_.given() + "': cannot create '" + temp_ +
                             "': " + (ec ? ec.message() : std::string("it exists")));
  own_partial(temp_, PartialKind::tree);
}

OutputFile::~OutputFile() {
  auto guard = output_guard();
  std::error_code ec;
  fs::remove_all(temp_, ec);
  forget_partial(temp_);
}

void OutputFile::commit() {
  auto guard = output_guard();
  if (std::rename(file_.c_str(), target_.path().c_str()) != 0)
    throw std::runtime_error("cannot write " + target_.flag() + " '" + target_.given() + "': " + std::strerror(errno));
}

}  // namespace nlcwfs::app
