#pragma once
// Shared helpers of the human tests.
#include <gtest/gtest.h>
#include <filesystem>

#include "sim/human/mannequin.hpp"

namespace ppsbed::sim::human::test {

inline bool haveMakeHuman() {
  return std::filesystem::exists("/usr/share/assimp/models/Collada/human.zae");
}
inline const Mannequin& makeHuman() {
  static const Mannequin m = Mannequin::load({ModelKind::kMakeHuman, 1.75, "", "", ""});
  return m;
}
#define REQUIRE_MAKEHUMAN()                         \
  if (!::ppsbed::sim::human::test::haveMakeHuman()) \
  GTEST_SKIP() << "assimp-testmodels not installed"

}  // namespace ppsbed::sim::human::test
