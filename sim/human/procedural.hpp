#pragma once
// The built-in procedural mannequin: a skeleton with standard anthropometric proportions
// (segment lengths as fractions of the height, after Drillis & Contini / Winter,
// "Biomechanics and Motor Control of Human Movement", table 4.1), capsule colliders, and a
// body surface made of exactly those capsules (plus feet), each rigid on its joint.
// Bind pose = neutral pose (standing, arms hanging with kArmAbduction).
#include "sim/human/skeleton.hpp"

namespace ppsbed::sim::human {

SkeletonModel proceduralSkeleton(double height);

}  // namespace ppsbed::sim::human
