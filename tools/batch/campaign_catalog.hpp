#pragma once
// The SQLite catalogue of a campaign (DIR/catalog.sqlite), one row per run, typed columns:
//
//   meta(key, value)                campaign file, plan, created, ppsbed version
//   campaign_runs                   id, idx, seed, status (queued → running → done | failed),
//                                   error, exit_code, started, finished, wall_time_s, out_dir,
//                                   then every sampled parameter under its own name (REAL,
//                                   INTEGER for true/false, TEXT), then the outcome columns
//                                   of outcome.hpp
//   episodes(run_id, k, human_part, robot_part, t_enter_s, t_leave_s, onset_time_s,
//            onset_pps_d_m, onset_clearance_m, min_pps_d_m, min_clearance_m,
//            min_clearance_time_s, switches)
//   VIEW runs                       campaign_runs without the bookkeeping columns (exit_code,
//                                   started, finished): id, idx, seed, status, error,
//                                   wall_time_s, out_dir, parameters, outcomes
//
// Column names with dots (scenario keys under `parameters:`) need quoting in SQL:
// SELECT "perception.oracle.noise_m" FROM runs. Only the campaign process writes; each change
// is one transaction (a run's outcome and its episodes together), so a campaign killed at any
// moment leaves a consistent database: rows left "running" are redone on resume.
#include <sqlite3.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tools/batch/campaign.hpp"
#include "tools/batch/catalog.hpp"
#include "tools/batch/outcome.hpp"
#include "tools/batch/run_table.hpp"

namespace ppsbed::tools::batch {

// A row still to run (queued or running).
struct PendingRun {
  std::string id;
  int idx = 0;
  std::vector<std::string> overrides;
  std::string out_dir;
};

class CampaignCatalog : public RunTable {
 public:
  // Opens (creates) the database and its tables for these parameter columns.
  CampaignCatalog(const std::string& path, const std::vector<CampaignColumn>& parameters);
  // Opens an existing catalogue (collect, report): the columns are read from it.
  explicit CampaignCatalog(const std::string& path);

  // Drops every table (a new campaign in the same folder).
  void reset();

  void addSample(const CampaignSample& s, const std::string& out_dir);  // unless present
  void markDone(const std::string& id, const std::string& finished, double wall_time_s,
                const Outcome& outcome);
  std::vector<PendingRun> pending();

 private:
  void createTables(const std::vector<CampaignColumn>& parameters);
  std::vector<CampaignColumn> parameters_;
};

// "name" with embedded quotes doubled, for SQL.
std::string quoteIdentifier(const std::string& name);

}  // namespace ppsbed::tools::batch
