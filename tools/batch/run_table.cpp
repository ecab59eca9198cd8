#include "tools/batch/run_table.hpp"

#include <stdexcept>

#include "tools/batch/sqlite_stmt.hpp"

namespace ppsbed::tools::batch {
namespace {
RunStatus parseStatus(const std::string& s) {
  if (s == "queued") return RunStatus::kQueued;
  if (s == "running") return RunStatus::kRunning;
  if (s == "done") return RunStatus::kDone;
  return RunStatus::kFailed;
}
}  // namespace

const char* runStatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kQueued:
      return "queued";
    case RunStatus::kRunning:
      return "running";
    case RunStatus::kDone:
      return "done";
    case RunStatus::kFailed:
      return "failed";
  }
  return "?";
}

RunTable::RunTable(const std::string& path, std::string table, bool create,
                   const std::string& cannot_open)
    : path_(path), table_(std::move(table)) {
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path + ": " + cannot_open + (create ? ": " + why : ""));
  }
  sqlite3_busy_timeout(db_, 5000);
}

RunTable::~RunTable() { sqlite3_close(db_); }

void RunTable::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error(path_ + ": SQLite: " + why);
  }
}

std::optional<std::string> RunTable::meta(const std::string& key) {
  try {
    Stmt s(db_, "SELECT value FROM meta WHERE key = ?", path_);
    s.text(key);
    if (!s.step()) return std::nullopt;
    return s.columnText(0);
  } catch (const std::runtime_error&) {
    return std::nullopt;  // no meta table (a file that is not a catalogue)
  }
}

void RunTable::setMeta(const std::string& key, const std::string& value) {
  Stmt(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)", path_)
      .text(key)
      .text(value)
      .step();
}

std::optional<RunStatus> RunTable::status(const std::string& id) {
  Stmt s(db_, "SELECT status FROM " + table_ + " WHERE id = ?", path_);
  s.text(id);
  if (!s.step()) return std::nullopt;
  return parseStatus(s.columnText(0));
}

int RunTable::requeueRunning() {
  Stmt(db_, "UPDATE " + table_ + " SET status = 'queued', started = NULL WHERE status = 'running'",
       path_)
      .step();
  return sqlite3_changes(db_);
}

int RunTable::requeueFailed() {
  Stmt(db_,
       "UPDATE " + table_ +
           " SET status = 'queued', error = NULL, exit_code = NULL WHERE status = 'failed'",
       path_)
      .step();
  return sqlite3_changes(db_);
}

void RunTable::markRunning(const std::string& id, const std::string& started) {
  Stmt(db_,
       "UPDATE " + table_ +
           " SET status = 'running', started = ?, finished = NULL, error = NULL WHERE id = ?",
       path_)
      .text(started)
      .text(id)
      .step();
}

void RunTable::markQueued(const std::string& id) {
  Stmt(db_, "UPDATE " + table_ + " SET status = 'queued', started = NULL WHERE id = ?", path_)
      .text(id)
      .step();
}

void RunTable::markFailed(const std::string& id, const std::string& finished, double wall_time_s,
                          int exit_code, const std::string& error) {
  Stmt(db_,
       "UPDATE " + table_ +
           " SET status = 'failed', finished = ?, wall_time_s = ?, exit_code = ?, error = ? "
           "WHERE id = ?",
       path_)
      .text(finished)
      .real(wall_time_s)
      .integer(exit_code)
      .text(error)
      .text(id)
      .step();
}

std::map<RunStatus, int> RunTable::counts() {
  std::map<RunStatus, int> c;
  Stmt s(db_, "SELECT status, COUNT(*) FROM " + table_ + " GROUP BY status", path_);
  while (s.step()) c[parseStatus(s.columnText(0))] = static_cast<int>(s.columnInt(1));
  return c;
}

std::vector<std::string> RunTable::idsWithStatus(RunStatus st) {
  std::vector<std::string> ids;
  Stmt s(db_, "SELECT id FROM " + table_ + " WHERE status = ? ORDER BY idx", path_);
  s.text(runStatusName(st));
  while (s.step()) ids.push_back(s.columnText(0));
  return ids;
}

std::string RunTable::integrityCheck() {
  Stmt s(db_, "PRAGMA integrity_check", path_);
  std::string out;
  while (s.step()) out += (out.empty() ? "" : "; ") + s.columnText(0);
  return out;
}

}  // namespace ppsbed::tools::batch
