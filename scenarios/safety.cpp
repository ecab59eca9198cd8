#include "scenarios/safety.hpp"

namespace ppsbed::scenarios {

double protectiveSeparation(const SafetyParams& p, double robot_speed) {
  const double S_h = p.human_speed * (p.reaction_time + p.stopping_time);
  const double S_r = robot_speed * p.reaction_time;
  const double S_s = 0.5 * robot_speed * p.stopping_time;
  const double C = 8.0 * (p.detection_capability - 0.014);
  return S_h + S_r + S_s + C + p.sensing_uncertainty + p.robot_uncertainty;
}

}  // namespace ppsbed::scenarios
