// Output folders (output_folder.hpp): the partial folder, and the commit that
// replaces the target's files as a unit or not at all.
#include "apps/nlcwfs/output_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "apps/nlcwfs/interrupt.hpp"

namespace fs = std::filesystem;

namespace nlcwfs::app {
namespace {

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

// The target, refused when it names a file (before the lock is taken).
const std::string& as_folder(const std::string& target) {
  std::error_code ec;
  if (fs::exists(target, ec) && !fs::is_directory(target, ec))
    throw std::invalid_argument("--out '" + target + "' is a file; allowed: a folder (new or existing)");
  return target;
}

// Holds the replaced files until the commit is through (inside the partial
// folder, so a signal removes them with it).
constexpr const char* kReplaced = ".replaced-by-nlcwfs";

}  // namespace

OutputFolder::OutputFolder(const std::string& target) : target_(as_folder(target), "--out", true) {
  temp_ = target_.partial();
  auto guard = output_guard();
  std::error_code ec;
  fs::remove_all(temp_, ec);  // an earlier process of this pid
  if (!fs::create_directory(temp_, ec))
    throw std::runtime_error("cannot write --out " + in_quotes(target_.given()) + ": cannot create " + in_quotes(temp_) +
                             ": " + (ec ? ec.message() : std::string("it exists")));
  own_partial(temp_, PartialKind::tree);
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  auto guard = output_guard();
  std::error_code ec;
  fs::remove_all(temp_, ec);
  forget_partial(temp_);
}

std::string OutputFolder::file(const std::string& name) const { return temp_ + "/" + name; }

void OutputFolder::commit() {
  auto guard = output_guard();
  std::error_code ec;
  if (!fs::exists(target_.path(), ec)) {
    if (::rename(temp_.c_str(), target_.path().c_str()) != 0 && errno != EEXIST && errno != ENOTEMPTY)
      throw std::runtime_error("cannot create --out " + in_quotes(target_.given()) + ": " + std::strerror(errno));
  }
  if (fs::exists(temp_, ec)) commit_into_existing();  // the target was there, or appeared meanwhile
  forget_partial(temp_);
  target_.keep_parents();
  committed_ = true;
}

void OutputFolder::commit_into_existing() {
  const fs::path target(target_.path()), temp(temp_), replaced = temp / kReplaced;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(temp)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  const std::string left = "; " + in_quotes(target_.given()) + " is left as it was";
  auto shown = [&](const std::string& name) { return in_quotes((fs::path(target_.given()) / name).string()); };

  // A file cannot replace a folder: found before anything moves.
  std::error_code ec;
  for (const std::string& name : names)
    if (fs::is_directory(fs::symlink_status(target / name, ec)))
      throw std::runtime_error("cannot write " + shown(name) + ": a folder of that name is in the way" + left);
  if (!fs::create_directory(replaced, ec))
    throw std::runtime_error("cannot write into " + in_quotes(target_.given()) + ": cannot create " +
                             in_quotes(replaced.string()) + ": " + ec.message());

  struct Moved {
    std::string name;
    bool had_old;
  };
  std::vector<Moved> moved;
  auto undo = [&] {
    for (auto it = moved.rbegin(); it != moved.rend(); ++it) {
      const std::string t = (target / it->name).string();
      if (it->had_old)
        std::rename((replaced / it->name).c_str(), t.c_str());
      else
        ::unlink(t.c_str());
    }
  };
  for (const std::string& name : names) {
    const std::string t = (target / name).string(), keep = (replaced / name).string();
    const bool had_old = fs::exists(fs::symlink_status(target / name, ec));
    bool moved_out = false;  // the old file was renamed away (no hard links here)
    if (had_old && ::link(t.c_str(), keep.c_str()) != 0) {
      if (std::rename(t.c_str(), keep.c_str()) != 0) {
        const int err = errno;
        undo();
        throw std::runtime_error("cannot replace " + shown(name) + ": " + std::strerror(err) + left);
      }
      moved_out = true;
    }
    if (std::rename((temp / name).c_str(), t.c_str()) != 0) {
      const int err = errno;
      if (moved_out) std::rename(keep.c_str(), t.c_str());
      undo();
      throw std::runtime_error("cannot write " + shown(name) + ": " + std::strerror(err) + left);
    }
    moved.push_back({name, had_old});
  }
  fs::remove_all(temp, ec);
}

}  // namespace nlcwfs::app
