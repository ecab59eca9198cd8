#pragma once
// The SQLite catalogue of a batch (DIR/catalog.sqlite): one row per run with its
// parameters, seed, status (queued → running → done | failed), error text, times and the
// main figures of its summary.json. Only the batch process writes it, one statement per
// change (each its own transaction), so a batch killed at any moment leaves a consistent
// database; runs left "running" are redone when the batch is resumed.
//
//   meta(key TEXT PRIMARY KEY, value TEXT)           sweep file, plan, created
//   runs(id TEXT PRIMARY KEY, idx, parameters JSON, overrides JSON, seed, status, error,
//        exit_code, started, finished, wall_time_s, out_dir, min_clearance_m,
//        min_clearance_pair, min_clearance_pairs JSON, contacts, contact_time_s,
//        ee_error_median_m, real_time_factor)
#include <sqlite3.h>

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/batch/run_table.hpp"
#include "tools/batch/sweep.hpp"

namespace ppsbed::tools::batch {

// The figures of summary.json the catalogue keeps.
struct SummaryFigures {
  double min_clearance_m = 0.0;
  std::string min_clearance_pair;
  nlohmann::ordered_json min_clearance_pairs;  // {"robot/human": m}
  int contacts = 0;
  double contact_time_s = 0.0;
  double ee_error_median_m = 0.0;
  double real_time_factor = 0.0;
};
// Reads them from a summary.json file (std::runtime_error naming the file and key).
SummaryFigures readSummaryFigures(const std::string& summary_path);

class Catalog : public RunTable {
 public:
  // Opens (creates) the database; std::runtime_error naming the file on failure.
  explicit Catalog(const std::string& path);

  // Empties the runs and meta tables (a new batch in the same folder).
  void reset();
  // Adds the run as queued unless a row with its id exists.
  void addRun(const SweepRun& run, const std::string& out_dir);
  void markDone(const std::string& id, const std::string& finished, double wall_time_s,
                const SummaryFigures& f);
};

// The current time as "YYYY-MM-DDTHH:MM:SSZ" (UTC), for the catalogue's times.
std::string utcNow();

}  // namespace ppsbed::tools::batch
