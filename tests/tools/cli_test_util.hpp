#pragma once
// Helpers of the command-line tests: run the built ppsbed binary (PPSBED_EXE) and read its
// exit status and output.
#include <filesystem>
#include <string>
#include <vector>

namespace ppsbed::tools_test {

struct CliResult {
  int code = -1;  // exit code, -1 when killed by a signal
  int signal = 0;
  std::string output;  // stdout and stderr together
};

// Runs `ppsbed args...` (in `cwd` if given) to the end.
CliResult runPpsbed(const std::vector<std::string>& args, const std::string& cwd = "");
// Runs any program.
CliResult runProgram(const std::vector<std::string>& argv, const std::string& cwd = "");

// An empty folder under the test temp dir.
std::filesystem::path freshDir(const std::string& name);

// scenarios/static_reach.yaml of the source tree.
std::string staticReach();
// Overrides that make a short oracle run (no rendering).
std::vector<std::string> shortOracle(double duration_s);

std::string readFile(const std::filesystem::path& p);
// tools/gen_icub_models_naming.py DIR: the repository's iCub as the icub-models package
// DIR/iCub; returns its URDF (a test failure if the tool failed).
std::string writeIcubModelsPackage(const std::filesystem::path& dir);
// Rows of an SQLite query, each row's columns joined by '|' (NULL as "NULL").
std::vector<std::string> sqlRows(const std::filesystem::path& db, const std::string& sql);
bool contains(const std::string& s, const std::string& part);
// The minimum over every d_* column (`d_<robot part>__<human part>`) of a timeseries.csv:
// the reference the catalogues' figures are checked against.
double minOfTimeseries(const std::filesystem::path& csv);

}  // namespace ppsbed::tools_test
