// One output file (screen --out, propagate --out, cosim --trace) that appears
// whole or not at all (docs/usage.md, "Output files"): written inside a
// partial folder "<file>.partial-<pid>" beside the target and renamed into
// place by commit(); the folder is removed when the run fails or is
// interrupted. Being a folder, the partial cannot gain a file after a signal
// handler has removed it. The target is locked as folders are
// (output_target.hpp).
#pragma once

#include <string>

#include "apps/nlcwfs/output_target.hpp"

namespace nlcwfs::app {

class OutputFile {
 public:
  // flag names the target in messages. A target that is a folder is bad
  // input (exit 2); a missing parent folder is a failure (exit 1).
  OutputFile(const std::string& target, const std::string& flag);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Where to write now.
  const std::string& path() const { return file_; }
  // Rename into place, replacing an existing file. Throws std::runtime_error
  // with the reason.
  void commit();
  const std::string& target() const { return target_.given(); }

 private:
  OutputTarget target_;
  std::string temp_, file_;
};

}  // namespace nlcwfs::app
