#include "core/msg/body.hpp"

namespace ppsbed::core {
namespace {
template <typename E, std::size_t N>
std::optional<E> lookup(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}
}  // namespace
std::optional<Keypoint> keypointFromName(std::string_view n) {
  return lookup<Keypoint>(kKeypointNames, n);
}
std::optional<HumanPart> humanPartFromName(std::string_view n) {
  return lookup<HumanPart>(kHumanPartNames, n);
}
std::optional<SkinPart> skinPartFromName(std::string_view n) {
  return lookup<SkinPart>(kSkinPartNames, n);
}
}  // namespace ppsbed::core
