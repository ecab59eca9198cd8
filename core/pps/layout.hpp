#pragma once
// The taxel layout of the PPS: one receptive field per row of models/pps/taxels.csv
// (written by tools/gen_taxels.py from the robot's visual geometry). Each taxel has a
// position p_LT (m) and a unit outward normal n_L, both in the frame L of its skin part,
// kSkinPartFrames[part]: l_forearm_skin, l_palm, r_forearm_skin, r_palm.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/msg/body.hpp"

namespace ppsbed::core::pps {

struct Taxel {
  int id = 0;                                      // unique within its part
  Eigen::Vector3d p_LT = Eigen::Vector3d::Zero();  // m, in the part's frame L
  Eigen::Vector3d n_L = Eigen::Vector3d::UnitZ();  // unit, in L
};

struct TaxelLayout {
  std::string source;                                   // file it was read from
  std::array<std::vector<Taxel>, kNumSkinParts> parts;  // indexed by SkinPart
  int size() const;                                     // taxels over all parts
};

// Reads the CSV (lines starting with '#' are comments; header
// "part,id,x,y,z,nx,ny,nz"). Bad input — an unknown part name, a wrong column count, a
// non-finite or unparsable number, a normal whose length differs from 1 by more than 1e-3,
// a duplicate id, a part with no taxel: config::ConfigError naming file:line and column.
// Normals are renormalised to unit length.
TaxelLayout loadTaxelLayout(const std::string& path);
// The same checks but a part may have no rows (a robot profile's taxel file of one part).
TaxelLayout readTaxelRows(const std::string& path);

// The layout as CSV, in the file's format (deterministic: %.6f).
std::string layoutCsv(const TaxelLayout& layout);

}  // namespace ppsbed::core::pps
