#include "scenarios/skin_taxels.hpp"

#include <stdexcept>

#include "core/config/schema.hpp"
#include "core/pps/config.hpp"
#include "sim/world/link_surface.hpp"

namespace ppsbed::scenarios {
namespace {
namespace kin = core::kinematics;
namespace pps = core::pps;

[[noreturn]] void fail(const core::robot::RobotProfile& p, const std::string& key,
                       const std::string& what) {
  throw core::config::ConfigError(p.file + ": key '" + key + "': " + what);
}

// The taxels of part s spread on its link's surface, in the part's frame F (the link L with
// the profile's offset: p_F = X_RF⁻¹ X_RL p_L, both at q = 0 since F is fixed on L).
std::vector<pps::Taxel> spreadOnLink(const core::robot::RobotProfile& p, const kin::RobotModel& m,
                                     int s) {
  const core::robot::SkinPartProfile& part = p.skin[static_cast<std::size_t>(s)];
  const std::string key = "skin." + std::string(core::kSkinPartNames[s]) + ".generate";
  // The check found the link; only a renamed root is not under its URDF name.
  const int L = m.hasLink(part.frame.link) ? m.linkIndex(part.frame.link) : 0;
  const int F = m.linkIndex(std::string(core::kSkinPartFrames[s]));
  std::vector<Eigen::Isometry3d> X_RL;
  kin::linkPoses(m, Eigen::VectorXd::Zero(m.numPositions()), X_RL);
  const Eigen::Isometry3d X_FL =
      X_RL[static_cast<std::size_t>(F)].inverse() * X_RL[static_cast<std::size_t>(L)];
  pps::SurfaceMesh surface =
      sim::world::linkSurface(m.links[static_cast<std::size_t>(L)], part.geometry == "visual");
  for (Eigen::Vector3d& v : surface.vertices) v = X_FL * v;
  for (Eigen::Vector3d& n : surface.normals) n = X_FL.linear() * n;
  pps::SpreadRequest r;
  r.density_per_m2 = part.density_per_m2;
  r.max_taxels = part.max_taxels;
  r.region = part.region;
  try {
    return pps::spreadTaxels(surface, r);
  } catch (const std::invalid_argument& e) {
    fail(p, key,
         "expected taxels on the " + part.geometry + " surface of link '" + part.frame.link +
             "', got none: " + e.what());
  }
}

std::vector<pps::Taxel> fromFile(const core::robot::RobotProfile& p, int s) {
  const std::string name(core::kSkinPartNames[s]);
  const std::string key = "skin." + name + ".taxels";
  const std::string& file = p.skin[static_cast<std::size_t>(s)].taxels;
  pps::TaxelLayout rows;
  try {
    rows = pps::readTaxelRows(file);
  } catch (const core::config::ConfigError& e) {
    fail(p, key, e.what());
  }
  if (rows.parts[static_cast<std::size_t>(s)].empty())
    fail(p, key, "expected rows of part '" + name + "' in '" + file + "', got none");
  return rows.parts[static_cast<std::size_t>(s)];
}

}  // namespace

core::pps::PpsModel runPpsModel(const Scenario& sc, const kin::RobotModel& robot) {
  pps::PpsModel m = pps::loadPpsModelFromConfig(section(sc, "pps"), sc.file);
  for (const auto& part : sc.profile.skin)
    if (part.generate || !part.taxels.empty())
      return pps::makePpsModel(skinLayout(sc.profile, robot, m.layout), m.profile, m.threshold);
  return m;  // every part from the folder (the shipped profiles): the model as it was
}

pps::TaxelLayout skinLayout(const core::robot::RobotProfile& p, const kin::RobotModel& m,
                            const pps::TaxelLayout& folder) {
  pps::TaxelLayout out = folder;
  out.source = folder.source + " with the taxels of " + p.file;
  for (int s = 0; s < core::kNumSkinParts; ++s) {
    const auto& part = p.skin[static_cast<std::size_t>(s)];
    if (part.generate)
      out.parts[static_cast<std::size_t>(s)] = spreadOnLink(p, m, s);
    else if (!part.taxels.empty())
      out.parts[static_cast<std::size_t>(s)] = fromFile(p, s);
  }
  return out;
}

}  // namespace ppsbed::scenarios
