#pragma once
// The taxels of a run's skin parts, from its robot profile (core/robot/profile.hpp, `skin:`):
// per part, the rows of that part in the profile's taxel file, taxels spread on the link's
// collision or visual surface (core/pps/surface_taxels.hpp), or — neither given — the rows of
// the PPS model folder's taxels.csv (pps.models_dir), as every shipped profile does.
#include "core/kinematics/robot_model.hpp"
#include "core/pps/pps.hpp"
#include "core/robot/profile.hpp"
#include "scenarios/scenario.hpp"

namespace ppsbed::scenarios {

// `folder` is the PPS model folder's layout; `robot` the model with the profile applied (the
// taxels are in the frames kSkinPartFrames). Bad input — a taxel file that cannot be read or
// has no row of its part, a region with no surface in it: config::ConfigError naming the
// profile file and key.
core::pps::TaxelLayout skinLayout(const core::robot::RobotProfile& profile,
                                  const core::kinematics::RobotModel& robot,
                                  const core::pps::TaxelLayout& folder);

// The run's PPS model: the `pps:` section's, with skinLayout() where the profile gives
// taxels of its own (`ppsbed run` and `ppsbed pps layout --scenario`).
core::pps::PpsModel runPpsModel(const Scenario& sc, const core::kinematics::RobotModel& robot);

}  // namespace ppsbed::scenarios
