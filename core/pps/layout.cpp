#include "core/pps/layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/config/schema.hpp"

namespace ppsbed::core::pps {
namespace {

constexpr std::array<const char*, 8> kColumns = {"part", "id", "x", "y", "z", "nx", "ny", "nz"};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

int TaxelLayout::size() const {
  int n = 0;
  for (const auto& p : parts) n += static_cast<int>(p.size());
  return n;
}

TaxelLayout readTaxelRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path + ": cannot open the PPS taxel layout");
  TaxelLayout layout;
  layout.source = path;
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (!header_seen) {
      const bool ok = cells.size() == kColumns.size() &&
                      std::equal(cells.begin(), cells.end(), kColumns.begin());
      if (!ok) throw config::ConfigError(where + "expected the header 'part,id,x,y,z,nx,ny,nz'");
      header_seen = true;
      continue;
    }
    if (cells.size() != kColumns.size())
      throw config::ConfigError(where + "expected 8 columns (part,id,x,y,z,nx,ny,nz), got " +
                                std::to_string(cells.size()));
    const auto part = skinPartFromName(cells[0]);
    if (!part) {
      std::vector<std::string> names(kSkinPartNames.begin(), kSkinPartNames.end());
      std::string msg = where + "column 'part': unknown skin part '" + cells[0] + "'";
      if (auto m = config::closestMatch(cells[0], names)) msg += " (did you mean '" + *m + "'?)";
      throw config::ConfigError(msg);
    }
    double v[7];
    for (int c = 1; c < 8; ++c) {
      std::size_t used = 0;
      bool ok = !cells[c].empty();
      try {
        if (ok) v[c - 1] = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        ok = false;
      }
      if (!ok || used != cells[c].size() || !std::isfinite(v[c - 1]))
        throw config::ConfigError(where + "column '" + kColumns[c] +
                                  "': expected a finite number, got '" + cells[c] + "'");
    }
    Taxel t;
    t.id = static_cast<int>(v[0]);
    if (t.id != v[0] || t.id < 0)
      throw config::ConfigError(where + "column 'id': expected a non-negative integer, got '" +
                                cells[1] + "'");
    t.p_LT = Eigen::Vector3d(v[1], v[2], v[3]);
    const Eigen::Vector3d n(v[4], v[5], v[6]);
    if (std::abs(n.norm() - 1.0) > 1e-3)
      throw config::ConfigError(where +
                                "columns 'nx,ny,nz': the normal must have unit length, got " +
                                std::to_string(n.norm()));
    t.n_L = n.normalized();
    auto& list = layout.parts[static_cast<int>(*part)];
    if (std::any_of(list.begin(), list.end(), [&](const Taxel& o) { return o.id == t.id; }))
      throw config::ConfigError(where + "column 'id': duplicate id " + std::to_string(t.id) +
                                " in part " + cells[0]);
    list.push_back(t);
  }
  if (!header_seen) throw config::ConfigError(path + ": empty PPS taxel layout (no header)");
  return layout;
}

TaxelLayout loadTaxelLayout(const std::string& path) {
  TaxelLayout layout = readTaxelRows(path);
  for (int i = 0; i < kNumSkinParts; ++i)
    if (layout.parts[i].empty())
      throw config::ConfigError(path + ": skin part '" + std::string(kSkinPartNames[i]) +
                                "' has no taxel");
  return layout;
}

std::string layoutCsv(const TaxelLayout& layout) {
  std::string out = "part,id,x,y,z,nx,ny,nz\n";
  char buf[256];
  for (int i = 0; i < kNumSkinParts; ++i)
    for (const Taxel& t : layout.parts[i]) {
      std::snprintf(buf, sizeof buf, "%s,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                    std::string(kSkinPartNames[i]).c_str(), t.id, t.p_LT.x(), t.p_LT.y(),
                    t.p_LT.z(), t.n_L.x(), t.n_L.y(), t.n_L.z());
      out += buf;
    }
  return out;
}

}  // namespace ppsbed::core::pps
