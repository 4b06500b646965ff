#include "apps/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace nlcwfs::io {

AtomicFile::AtomicFile(std::string target)
    : target_(std::move(target)), temp_(target_ + ".partial-" + std::to_string(::getpid())) {
  std::remove(temp_.c_str());
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot write '" + target_ + "': " + std::strerror(errno));
  committed_ = true;
}

}  // namespace nlcwfs::io
