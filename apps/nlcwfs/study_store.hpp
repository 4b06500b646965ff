// The results store of a study (docs/usage.md, "Resuming a study"): an
// SQLite file with the study's description and one row per (configuration,
// screen), each committed as soon as its point is done, so a study killed
// at any moment keeps every point it finished (while it runs in SQLite's WAL
// journal, which a commit appends to without waiting for the disk). One
// process holds a store at a time (SQLite's exclusive locking mode, taken
// when the store is opened and kept in WAL mode); within the process the
// rows are written by one connection under a mutex.
#pragma once

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/nlcwfs/study_point.hpp"

struct sqlite3;

namespace nlcwfs::app {

class StudyStore {
 public:
  // For a study run: a new store, or with `resume` the existing one if it
  // describes the same study (else std::invalid_argument naming what
  // differs). Without `resume` an existing store is emptied first.
  static StudyStore for_run(const std::string& path, const nlohmann::json& description, bool resume);
  // For export: an existing store, as it is.
  static StudyStore existing(const std::string& path);

  StudyStore(StudyStore&& other) noexcept;
  StudyStore& operator=(StudyStore&&) = delete;
  ~StudyStore();

  const nlohmann::json& description() const { return description_; }
  const std::string& path() const { return path_; }

  // Every stored point, indexed [config * screens + screen]; empty where not done.
  std::vector<std::optional<PointResult>> points() const;
  // Commits one point (any thread).
  void put(int config, int screen, const PointResult& p);

 private:
  StudyStore(std::string path, sqlite3* db);
  void exec(const std::string& sql) const;
  std::string path_;
  sqlite3* db_ = nullptr;
  nlohmann::json description_;
  std::unique_ptr<std::mutex> mutex_;
  bool wal_ = false;  // in WAL mode while a study runs; back to a rollback journal at close
};

// Where a study keeps its store without --store: next to the --out folder,
// "<out>.sqlite", outside the folder that is replaced whole at the end.
std::string default_store_path(const std::string& out);

}  // namespace nlcwfs::app
