// An output folder that appears whole or not at all (docs/usage.md, "Output
// files"): files are written into "<folder>.partial-<pid>" and moved into the
// folder by commit(). If the command fails or is interrupted first, the
// partial folder is removed and the target is left as it was.
//
// commit() into a new folder renames the partial folder into place, one step.
// Into an existing folder it moves the files one by one, each replacing its
// namesake, after checking that none would replace a folder; should a move
// fail, the files already moved are put back (a hard link to each replaced
// file is kept until the end), so the folder keeps its old contents, and the
// message names the file that failed. Files of the folder that the run does
// not write stay.
#pragma once

#include <string>

#include "apps/nlcwfs/output_target.hpp"

namespace nlcwfs::app {

class OutputFolder {
 public:
  // Locks the target and starts the partial folder (output_target.hpp).
  explicit OutputFolder(const std::string& target);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Path to write `name` at now.
  std::string file(const std::string& name) const;
  // Move everything into the target folder (created if missing). Throws
  // std::runtime_error naming the file that could not be moved; the target
  // is then as it was.
  void commit();
  const std::string& target() const { return target_.given(); }

 private:
  void commit_into_existing();
  OutputTarget target_;
  std::string temp_;
  bool committed_ = false;
};

}  // namespace nlcwfs::app
