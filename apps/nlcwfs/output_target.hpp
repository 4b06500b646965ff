// Where an output (a folder of OutputFolder, a file of OutputFile) goes, made
// ready before any work (docs/usage.md, "Output files"):
//   - missing parent folders are created, and removed again (when still
//     empty) if the run ends without committing;
//   - the target is locked: a lock file "<target>.nlcwfs-lock" beside it,
//     flock()ed for the life of the run, so a second nlcwfs writing the same
//     target fails at once (exit 1) naming the first one's process;
//   - partials of the target left by runs whose process is gone
//     ("<target>.partial-<pid>") are removed.
// A target that is a symbolic link is resolved, so that the partial sits
// beside what it replaces (a rename cannot cross file systems) and two links
// to one folder share a lock.
#pragma once

#include <string>
#include <vector>

namespace nlcwfs::app {

class OutputTarget {
 public:
  // flag: the flag that named it ("--out", "--trace"), for messages.
  // create_parents: make missing parent folders (else a missing one is a
  // failure, exit 1). Throws std::runtime_error when the target cannot be
  // written or is locked by another run.
  OutputTarget(const std::string& given, const std::string& flag, bool create_parents);
  ~OutputTarget();
  OutputTarget(const OutputTarget&) = delete;
  OutputTarget& operator=(const OutputTarget&) = delete;

  const std::string& given() const { return given_; }  // as the user wrote it, without a trailing '/'
  const std::string& path() const { return path_; }    // resolved
  const std::string& flag() const { return flag_; }
  // "<path>.partial-<pid>": this run's partial.
  std::string partial() const;
  // The run committed: the parent folders it created stay.
  void keep_parents();

 private:
  void acquire(bool create_parents);
  void release();

  std::string given_, path_, flag_, lock_path_;
  int lock_fd_ = -1;
  std::vector<std::string> created_parents_;  // outermost first
};

}  // namespace nlcwfs::app
