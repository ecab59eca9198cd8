#include "tools/batch/catalog.hpp"

#include "tools/batch/sqlite_stmt.hpp"

#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace ppsbed::tools::batch {

namespace {
// A prepared statement with its parameters bound in order; step() runs it once.

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs(
  id TEXT PRIMARY KEY,
  idx INTEGER NOT NULL,
  parameters TEXT NOT NULL,
  overrides TEXT NOT NULL,
  seed INTEGER,
  status TEXT NOT NULL CHECK (status IN ('queued', 'running', 'done', 'failed')),
  error TEXT,
  exit_code INTEGER,
  started TEXT,
  finished TEXT,
  wall_time_s REAL,
  out_dir TEXT NOT NULL,
  min_clearance_m REAL,
  min_clearance_pair TEXT,
  min_clearance_pairs TEXT,
  contacts INTEGER,
  contact_time_s REAL,
  ee_error_median_m REAL,
  real_time_factor REAL);
)sql";

}  // namespace

SummaryFigures readSummaryFigures(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the run's summary");
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
    SummaryFigures f;
    f.min_clearance_pairs = j.at("min_clearance_m");
    f.min_clearance_m = std::numeric_limits<double>::infinity();
    for (const auto& [pair, d] : f.min_clearance_pairs.items())
      if (d.get<double>() < f.min_clearance_m) {
        f.min_clearance_m = d.get<double>();
        f.min_clearance_pair = pair;
      }
    f.contacts = j.at("contacts").at("count").get<int>();
    f.contact_time_s = j.at("contacts").at("time_s").get<double>();
    f.ee_error_median_m = j.at("ee_error_m").at("median").get<double>();
    f.real_time_factor = j.value("real_time_factor", 0.0);
    return f;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": unexpected summary: " + e.what());
  }
}

Catalog::Catalog(const std::string& path)
    : RunTable(path, "runs", true, "cannot open the SQLite catalogue") {
  exec("PRAGMA synchronous=FULL;");
  exec(kSchema);
}

void Catalog::reset() { exec("BEGIN; DELETE FROM runs; DELETE FROM meta; COMMIT;"); }

void Catalog::addRun(const SweepRun& r, const std::string& out_dir) {
  Stmt s(db_,
         "INSERT OR IGNORE INTO runs(id, idx, parameters, overrides, seed, status, out_dir) "
         "VALUES (?, ?, ?, ?, ?, 'queued', ?)",
         path_);
  s.text(r.id).integer(r.index).text(r.parameters.dump()).text(nlohmann::json(r.overrides).dump());
  if (r.seed >= 0)
    s.integer(r.seed);
  else
    s.real(std::numeric_limits<double>::quiet_NaN());  // NULL: the scenario's seed
  s.text(out_dir).step();
}

void Catalog::markDone(const std::string& id, const std::string& finished, double wall_time_s,
                       const SummaryFigures& f) {
  Stmt(db_,
       "UPDATE runs SET status = 'done', finished = ?, wall_time_s = ?, exit_code = 0, error = "
       "NULL, "
       "min_clearance_m = ?, min_clearance_pair = ?, min_clearance_pairs = ?, contacts = ?, "
       "contact_time_s = ?, ee_error_median_m = ?, real_time_factor = ? WHERE id = ?",
       path_)
      .text(finished)
      .real(wall_time_s)
      .real(f.min_clearance_m)
      .text(f.min_clearance_pair)
      .text(f.min_clearance_pairs.dump())
      .integer(f.contacts)
      .real(f.contact_time_s)
      .real(f.ee_error_median_m)
      .real(f.real_time_factor)
      .text(id)
      .step();
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace ppsbed::tools::batch
