#include "tools/batch/campaign_catalog.hpp"

#include <nlohmann/json.hpp>

#include "tools/batch/sqlite_stmt.hpp"

namespace ppsbed::tools::batch {
namespace {
const char* kBookkeeping = R"sql(
  id TEXT PRIMARY KEY,
  idx INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  overrides TEXT NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('queued', 'running', 'done', 'failed')),
  error TEXT,
  exit_code INTEGER,
  started TEXT,
  finished TEXT,
  wall_time_s REAL,
  out_dir TEXT NOT NULL)sql";

void bind(Stmt& s, const std::optional<Value>& v) {
  if (!v) {
    s.null();
  } else if (v->type == Value::Type::kText) {
    s.text(v->text);
  } else if (v->type == Value::Type::kReal) {
    s.real(v->number);
  } else {
    s.integer(static_cast<long long>(v->number));
  }
}

void bindOpt(Stmt& s, const std::optional<double>& x) {
  if (x)
    s.real(*x);
  else
    s.null();
}
}  // namespace

std::string quoteIdentifier(const std::string& name) {
  std::string q = "\"";
  for (char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

CampaignCatalog::CampaignCatalog(const std::string& path,
                                 const std::vector<CampaignColumn>& parameters)
    : RunTable(path, "campaign_runs", true, "cannot open the SQLite catalogue"),
      parameters_(parameters) {
  // WAL with synchronous=NORMAL: every committed change survives the process being killed
  // (SIGKILL), and a commit costs no fsync (a power cut may lose the last few, which the
  // resume redoes); a FULL fsync per run cost ~50 ms of the campaign's loop under load.
  exec("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  createTables(parameters_);
}

CampaignCatalog::CampaignCatalog(const std::string& path)
    : RunTable(path, "campaign_runs", false, "not a campaign catalogue (cannot open it)") {
  if (!meta("parameter_columns"))
    throw std::runtime_error(path + ": not a campaign catalogue (no parameter_columns in meta)");
  for (const auto& c : nlohmann::json::parse(*meta("parameter_columns")))
    parameters_.push_back({c[0].get<std::string>(), static_cast<Value::Type>(c[1].get<int>())});
}

void CampaignCatalog::createTables(const std::vector<CampaignColumn>& parameters) {
  std::string cols = kBookkeeping, view = "id, idx, seed, status, error, wall_time_s, out_dir";
  for (const auto& p : parameters) {
    cols += ",\n  " + quoteIdentifier(p.name) + " " + sqlType(p.type);
    view += ", " + quoteIdentifier(p.name);
  }
  for (const auto& o : outcomeColumns()) {
    cols += ",\n  " + quoteIdentifier(o.name) + " " + sqlType(o.type);
    view += ", " + quoteIdentifier(o.name);
  }
  exec(
      "BEGIN;"
      "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS campaign_runs(" +
      cols +
      ");"
      "CREATE TABLE IF NOT EXISTS episodes(run_id TEXT NOT NULL, k INTEGER NOT NULL, "
      "human_part TEXT, robot_part TEXT, t_enter_s REAL, t_leave_s REAL, onset_time_s REAL, "
      "onset_pps_d_m REAL, onset_clearance_m REAL, min_pps_d_m REAL, min_clearance_m REAL, "
      "min_clearance_time_s REAL, switches INTEGER, PRIMARY KEY (run_id, k));"
      "CREATE VIEW IF NOT EXISTS runs AS SELECT " +
      view +
      " FROM campaign_runs;"
      "COMMIT;");
  nlohmann::json pc = nlohmann::json::array();
  for (const auto& p : parameters) pc.push_back({p.name, static_cast<int>(p.type)});
  setMeta("parameter_columns", pc.dump());
}

void CampaignCatalog::reset() {
  exec(
      "BEGIN; DROP VIEW IF EXISTS runs; DROP TABLE IF EXISTS episodes; "
      "DROP TABLE IF EXISTS campaign_runs; DROP TABLE IF EXISTS meta; COMMIT;");
  createTables(parameters_);
}

void CampaignCatalog::addSample(const CampaignSample& s, const std::string& out_dir) {
  std::string names = "id, idx, seed, overrides, status, out_dir",
              marks = "?, ?, ?, ?, 'queued', ?";
  for (const auto& [n, v] : s.values) {
    names += ", " + quoteIdentifier(n);
    marks += ", ?";
  }
  Stmt st(db_, "INSERT OR IGNORE INTO campaign_runs(" + names + ") VALUES (" + marks + ")", path_);
  st.text(s.id)
      .integer(s.index)
      .integer(s.seed)
      .text(nlohmann::json(s.overrides).dump())
      .text(out_dir);
  for (const auto& [n, v] : s.values) bind(st, v);
  st.step();
}

void CampaignCatalog::markDone(const std::string& id, const std::string& finished,
                               double wall_time_s, const Outcome& o) {
  std::string sql =
      "UPDATE campaign_runs SET status = 'done', finished = ?, wall_time_s = ?, "
      "exit_code = 0, error = NULL";
  for (const auto& c : outcomeColumns()) sql += ", " + quoteIdentifier(c.name) + " = ?";
  sql += " WHERE id = ?";
  exec("BEGIN;");
  try {
    Stmt up(db_, sql, path_);
    up.text(finished).real(wall_time_s);
    for (const auto& v : o.values) bind(up, v);
    up.text(id).step();
    Stmt(db_, "DELETE FROM episodes WHERE run_id = ?", path_).text(id).step();
    for (std::size_t k = 0; k < o.episodes.size(); ++k) {
      const Episode& e = o.episodes[k];
      Stmt ins(db_, "INSERT INTO episodes VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", path_);
      ins.text(id).integer(static_cast<long long>(k)).text(e.human_part).text(e.robot_part);
      for (const auto& x :
           {e.t_enter_s, e.t_leave_s, e.onset_time_s, e.onset_pps_d_m, e.onset_clearance_m,
            e.min_pps_d_m, e.min_clearance_m, e.min_clearance_time_s})
        bindOpt(ins, x);
      if (e.switches)
        ins.integer(*e.switches);
      else
        ins.null();
      ins.step();
    }
    exec("COMMIT;");
  } catch (...) {
    exec("ROLLBACK;");
    throw;
  }
}

std::vector<PendingRun> CampaignCatalog::pending() {
  std::vector<PendingRun> out;
  Stmt s(db_,
         "SELECT id, idx, overrides, out_dir FROM campaign_runs WHERE status IN ('queued', "
         "'running') ORDER BY idx",
         path_);
  while (s.step())
    out.push_back({s.columnText(0), static_cast<int>(s.columnInt(1)),
                   nlohmann::json::parse(s.columnText(2)).get<std::vector<std::string>>(),
                   s.columnText(3)});
  return out;
}

}  // namespace ppsbed::tools::batch
