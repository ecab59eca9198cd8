#include "tests/tools/cli_test_util.hpp"

#include <sqlite3.h>

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "tools/batch/process.hpp"

namespace ppsbed::tools_test {
namespace fs = std::filesystem;
namespace bt = ppsbed::tools::batch;

CliResult runProgram(const std::vector<std::string>& argv, const std::string& cwd) {
  static int n = 0;
  const std::string log =
      testing::TempDir() + "/cli_" + std::to_string(getpid()) + "_" + std::to_string(n++) + ".log";
  const bt::ExitStatus st = bt::runProcess({argv, log, cwd});
  CliResult r{st.code, st.signal, readFile(log)};
  fs::remove(log);
  return r;
}

CliResult runPpsbed(const std::vector<std::string>& args, const std::string& cwd) {
  std::vector<std::string> argv{PPSBED_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  return runProgram(argv, cwd);
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("tools_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string staticReach() {
  return std::string(PPSBED_SOURCE_DIR) + "/scenarios/static_reach.yaml";
}

std::vector<std::string> shortOracle(double duration_s) {
  std::ostringstream d;
  d << duration_s;
  return {"--set", "perception.keypoints=oracle", "--set", "duration_s=" + d.str()};
}

std::string writeIcubModelsPackage(const fs::path& dir) {
  const auto gen = runProgram({"/usr/bin/python3",
                               std::string(PPSBED_SOURCE_DIR) + "/tools/gen_icub_models_naming.py",
                               dir.string()});
  EXPECT_EQ(gen.code, 0) << gen.output;
  return (dir / "iCub" / "robots" / "model.urdf").string();
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::vector<std::string> sqlRows(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  std::vector<std::string> out;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr) == SQLITE_OK)
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::string r;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        const auto* t = sqlite3_column_text(s, i);
        if (i) r.push_back('|');
        r.append(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      out.push_back(r);
    }
  sqlite3_finalize(s);
  sqlite3_close(h);
  return out;
}

double minOfTimeseries(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<bool> is_d;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');)
    is_d.push_back(c.rfind("d_", 0) == 0 && c.find("__") != std::string::npos);
  double m = std::numeric_limits<double>::infinity();
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string c; std::getline(ls, c, ','); ++i)
      if (i < is_d.size() && is_d[i] && !c.empty()) m = std::min(m, std::stod(c));
  }
  return m;
}

}  // namespace ppsbed::tools_test
