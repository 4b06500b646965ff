#include "apps/nlcwfs/study_store.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <stdexcept>

namespace nlcwfs::app {
namespace {

std::string single_quoted(const std::string& s) { return "'" + s + "'"; }

// A prepared statement, finalised on every path out.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st_, nullptr) != SQLITE_OK)
      throw std::runtime_error("store " + single_quoted(path) + ": " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(st_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return st_; }

 private:
  sqlite3* db_;
  sqlite3_stmt* st_ = nullptr;
};

const char* const kSchema =
    "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
    "CREATE TABLE IF NOT EXISTS points (config INTEGER NOT NULL, screen INTEGER NOT NULL, seed INTEGER NOT NULL,"
    " rms_wfe_nm REAL NOT NULL, rms_wfe_wrapped_nm REAL NOT NULL, strehl REAL NOT NULL,"
    " iterations INTEGER NOT NULL, converged INTEGER NOT NULL, unwrap_failed INTEGER NOT NULL,"
    " negative_pixels INTEGER NOT NULL, time_s REAL NOT NULL, PRIMARY KEY (config, screen));";

// What differs, for the refusal message: the first input (a flag), else the
// first other key (the study, its screens or its configurations).
std::string first_difference(const nlohmann::json& stored, const nlohmann::json& wanted) {
  const nlohmann::json& in = wanted.at("inputs");
  const nlohmann::json was = stored.value("inputs", nlohmann::json::object());
  for (auto it = in.begin(); it != in.end(); ++it)
    if (!was.contains(it.key()) || was[it.key()] != it.value())
      return "input " + it.key() + ": stored " + (was.contains(it.key()) ? was[it.key()].dump() : "nothing") +
             ", this run " + it.value().dump();
  for (auto it = wanted.begin(); it != wanted.end(); ++it)
    if (!stored.contains(it.key()) || stored[it.key()] != it.value())
      return it.key() == "configurations" ? "the configurations differ"
                                          : it.key() + ": stored " + stored.value(it.key(), nlohmann::json()).dump() +
                                                ", this run " + it.value().dump();
  return "the descriptions differ";
}

}  // namespace

std::string default_store_path(const std::string& out) {
  std::string o = out;
  while (o.size() > 1 && o.back() == '/') o.pop_back();
  return o + ".sqlite";
}

StudyStore::StudyStore(std::string path, sqlite3* db)
    : path_(std::move(path)), db_(db), mutex_(std::make_unique<std::mutex>()) {}

StudyStore::StudyStore(StudyStore&& other) noexcept
    : path_(std::move(other.path_)),
      db_(other.db_),
      description_(std::move(other.description_)),
      mutex_(std::move(other.mutex_)),
      wal_(other.wal_) {
  other.db_ = nullptr;
}

StudyStore::~StudyStore() {
  // Copies the log into the file and removes it, so a store at rest is one
  // file; if that fails the log stays, and the next open reads it.
  if (db_ && wal_) sqlite3_exec(db_, "PRAGMA journal_mode = DELETE;", nullptr, nullptr, nullptr);
  if (db_) sqlite3_close(db_);
}

void StudyStore::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    if (sqlite3_errcode(db_) == SQLITE_BUSY || sqlite3_errcode(db_) == SQLITE_LOCKED)
      throw std::runtime_error("store " + single_quoted(path_) + " is in use by another study; allowed: one study per store");
    throw std::runtime_error("store " + single_quoted(path_) + ": " + why);
  }
}

static sqlite3* open_db(const std::string& path, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
    const std::string why = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error("cannot open store " + single_quoted(path) + ": " + why);
  }
  return db;
}

StudyStore StudyStore::for_run(const std::string& path, const nlohmann::json& description, bool resume) {
  StudyStore s(path, open_db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE));
  // Exclusive locking mode: the first write takes the lock and keeps it until
  // the store is closed, so a second study on the same store stops here.
  s.exec("PRAGMA locking_mode = EXCLUSIVE; BEGIN EXCLUSIVE; COMMIT;");
  // The tables and the description in one transaction: a store killed while
  // it is made holds both or neither.
  s.exec(std::string("BEGIN;") + kSchema);
  std::string stored;
  {
    Statement q(s.db_, "SELECT value FROM meta WHERE key = 'study'", path);
    if (sqlite3_step(q.get()) == SQLITE_ROW) stored = reinterpret_cast<const char*>(sqlite3_column_text(q.get(), 0));
  }
  if (resume && !stored.empty() && stored != description.dump()) {
    s.exec("ROLLBACK;");
    throw std::invalid_argument("--resume: store " + single_quoted(path) + " holds another study (" +
                                first_difference(nlohmann::json::parse(stored), description) +
                                "); allowed: the flags it was started with, or a new --store");
  }
  if (!resume || stored.empty()) {
    s.exec("DELETE FROM points; DELETE FROM meta;");
    Statement put(s.db_, "INSERT INTO meta (key, value) VALUES ('study', ?1)", path);
    const std::string text = description.dump();
    sqlite3_bind_text(put.get(), 1, text.c_str(), int(text.size()), SQLITE_TRANSIENT);
    if (sqlite3_step(put.get()) != SQLITE_DONE) throw std::runtime_error("store " + single_quoted(path) + ": " + sqlite3_errmsg(s.db_));
  }
  s.exec("COMMIT;");
  // A commit per point, cheap (docs/usage.md, "The store; resuming"): a WAL
  // commit with synchronous = NORMAL appends the row to the log without
  // waiting for the disk; it survives a killed process (the kernel holds the
  // write), not a power cut, which may drop the last points. The exclusive
  // locking mode set above keeps the lock in WAL mode too (no shared-memory
  // index, the lock on the file itself), so a second study is still refused.
  // Only now: a refused --resume above leaves the store's bytes as they were.
  s.exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;");
  s.wal_ = true;
  s.description_ = description;
  return s;
}

StudyStore StudyStore::existing(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument("--store " + single_quoted(path) + ": no such file (the store a study wrote)");
  // Read-write, though export only reads: a study killed mid-commit leaves a
  // hot journal, and only a writer may roll it back before reading.
  StudyStore s(path, open_db(path, SQLITE_OPEN_READWRITE));
  std::string stored;
  bool has_meta = false;
  {
    Statement t(s.db_, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'", path);
    const int rc = sqlite3_step(t.get());
    if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED)
      throw std::runtime_error("store " + single_quoted(path) + " is in use by another study; allowed: one study per store");
    has_meta = rc == SQLITE_ROW;
  }
  if (has_meta) {
    Statement q(s.db_, "SELECT value FROM meta WHERE key = 'study'", path);
    if (sqlite3_step(q.get()) == SQLITE_ROW) stored = reinterpret_cast<const char*>(sqlite3_column_text(q.get(), 0));
  }
  if (stored.empty()) throw std::invalid_argument("--store " + single_quoted(path) + ": not a study store (no study description)");
  s.description_ = nlohmann::json::parse(stored);
  return s;
}

std::vector<std::optional<PointResult>> StudyStore::points() const {
  const int screens = description_.at("screens").get<int>();
  const std::size_t configs = description_.at("configurations").size();
  std::vector<std::optional<PointResult>> out(configs * std::size_t(screens));
  std::lock_guard<std::mutex> lock(*mutex_);
  Statement q(db_,
              "SELECT config, screen, seed, rms_wfe_nm, rms_wfe_wrapped_nm, strehl, iterations, converged,"
              " unwrap_failed, negative_pixels, time_s FROM points",
              path_);
  int rc;
  while ((rc = sqlite3_step(q.get())) == SQLITE_ROW) {
    const long long c = sqlite3_column_int64(q.get(), 0), s = sqlite3_column_int64(q.get(), 1);
    if (c < 0 || std::size_t(c) >= configs || s < 0 || s >= screens)
      throw std::runtime_error("store " + single_quoted(path_) + ": point (" + std::to_string(c) + ", " + std::to_string(s) +
                               ") is outside the study's " + std::to_string(configs) + " x " +
                               std::to_string(screens));
    PointResult p;
    p.seed = std::uint64_t(sqlite3_column_int64(q.get(), 2));
    p.rms_wfe_nm = sqlite3_column_double(q.get(), 3);
    p.rms_wfe_wrapped_nm = sqlite3_column_double(q.get(), 4);
    p.strehl = sqlite3_column_double(q.get(), 5);
    p.iterations = sqlite3_column_int(q.get(), 6);
    p.converged = sqlite3_column_int(q.get(), 7) != 0;
    p.unwrap_failed = sqlite3_column_int(q.get(), 8) != 0;
    p.negative_pixels = long(sqlite3_column_int64(q.get(), 9));
    p.time_s = sqlite3_column_double(q.get(), 10);
    out[std::size_t(c) * std::size_t(screens) + std::size_t(s)] = p;
  }
  if (rc != SQLITE_DONE) throw std::runtime_error("store " + single_quoted(path_) + ": " + sqlite3_errmsg(db_));
  return out;
}

void StudyStore::put(int config, int screen, const PointResult& p) {
  std::lock_guard<std::mutex> lock(*mutex_);
  Statement q(db_,
              "INSERT OR REPLACE INTO points (config, screen, seed, rms_wfe_nm, rms_wfe_wrapped_nm, strehl,"
              " iterations, converged, unwrap_failed, negative_pixels, time_s)"
              " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
              path_);
  sqlite3_stmt* st = q.get();
  sqlite3_bind_int(st, 1, config);
  sqlite3_bind_int(st, 2, screen);
  sqlite3_bind_int64(st, 3, static_cast<sqlite3_int64>(p.seed));
  sqlite3_bind_double(st, 4, p.rms_wfe_nm);
  sqlite3_bind_double(st, 5, p.rms_wfe_wrapped_nm);
  sqlite3_bind_double(st, 6, p.strehl);
  sqlite3_bind_int(st, 7, p.iterations);
  sqlite3_bind_int(st, 8, p.converged ? 1 : 0);
  sqlite3_bind_int(st, 9, p.unwrap_failed ? 1 : 0);
  sqlite3_bind_int64(st, 10, p.negative_pixels);
  sqlite3_bind_double(st, 11, p.time_s);
  // One statement outside a transaction is its own transaction: committed here.
  if (sqlite3_step(st) != SQLITE_DONE) throw std::runtime_error("store " + single_quoted(path_) + ": " + sqlite3_errmsg(db_));
}

}  // namespace nlcwfs::app
