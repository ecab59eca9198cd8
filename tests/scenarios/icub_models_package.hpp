#pragma once
// Helpers of the tests that run scenarios from the repository's iCub written as an
// icub-models package (tools/gen_icub_models_naming.py): the package, the overrides that
// select it, and the columns of a run's timeseries.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ppsbed::test {

// The package folder (OUT/iCub/...), written once per test binary under the test temp dir.
inline const std::string& icubModelsPackage() {
  static const std::string dir = [] {
    const std::string d = testing::TempDir() + "/icub_models_pkgs";
    const std::string cmd = "/usr/bin/python3 " + std::string(PPSBED_SOURCE_DIR) +
                            "/tools/gen_icub_models_naming.py " + d + " > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return d;
  }();
  return dir;
}

// --set overrides that run a scenario from the package with `profile` (a name or a file).
inline std::vector<std::string> icubModelsSets(const std::string& profile = "icub_models") {
  return {"robot.urdf=" + icubModelsPackage() + "/iCub/robots/model.urdf",
          "robot.profile=" + profile, "robot.package_path=" + icubModelsPackage()};
}

// The columns of DIR/timeseries.csv whose name starts with `prefix`: name → one value per
// row (NaN where the cell is empty).
inline std::map<std::string, std::vector<double>> timeseriesColumns(const std::string& dir,
                                                                    const std::string& prefix) {
  std::ifstream in(dir + "/timeseries.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(ss, cell, ','); ++i)
      if (names[i].rfind(prefix, 0) == 0)
        out[names[i]].push_back(cell.empty() ? NAN : std::stod(cell));
  }
  return out;
}

}  // namespace ppsbed::test
