#pragma once
// What the batch catalogue (catalog.hpp, table `runs`) and the campaign catalogue
// (campaign_catalog.hpp, table `campaign_runs`) share: the SQLite connection, the meta
// table, and the bookkeeping of a table of runs (id, idx, status, error, exit_code, started,
// finished, wall_time_s): queued → running → done | failed. Each derived catalogue makes its
// own tables and writes its own figures with markDone.
#include <sqlite3.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ppsbed::tools::batch {

enum class RunStatus { kQueued, kRunning, kDone, kFailed };
const char* runStatusName(RunStatus s);

class RunTable {
 public:
  RunTable(const RunTable&) = delete;
  RunTable& operator=(const RunTable&) = delete;

  std::optional<std::string> meta(const std::string& key);  // nullopt: no key (or no meta table)
  void setMeta(const std::string& key, const std::string& value);

  std::optional<RunStatus> status(const std::string& id);
  // Runs left "running" by a killed batch go back to "queued"; returns how many.
  int requeueRunning();
  // Failed runs too (--retry-failed); returns how many.
  int requeueFailed();
  void markRunning(const std::string& id, const std::string& started);
  void markQueued(const std::string& id);
  void markFailed(const std::string& id, const std::string& finished, double wall_time_s,
                  int exit_code, const std::string& error);
  std::map<RunStatus, int> counts();
  std::vector<std::string> idsWithStatus(RunStatus s);  // in run order (idx)
  // "ok" when the database passes PRAGMA integrity_check.
  std::string integrityCheck();

 protected:
  // Opens the database (creating it when `create`); std::runtime_error naming the file, with
  // `cannot_open` as the reason, on failure.
  RunTable(const std::string& path, std::string table, bool create, const std::string& cannot_open);
  ~RunTable();
  void exec(const std::string& sql);

  sqlite3* db_ = nullptr;
  std::string path_;
  std::string table_;
};

}  // namespace ppsbed::tools::batch
