#pragma once
// The posed body surface of the mannequin, as the renderer draws it.
// Frame: world W (z up, floor at z = 0), metres. Topology (indices, part, colors) is fixed
// once the model is loaded; only positions and normals change when the pose changes, so a
// renderer uploads indices once and re-uploads positions/normals per frame.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ppsbed::sim::human {

struct SkinnedMesh {
  std::vector<Eigen::Vector3f> positions;  // per vertex, p_W (m)
  std::vector<Eigen::Vector3f> normals;    // per vertex, unit, in W
  std::vector<Eigen::Vector3f>
      colors;  // per vertex albedo RGB in [0,1] (skin/clothes; deterministic)
  std::vector<std::uint32_t> indices;  // triangles, 3 per face; constant over a run
  std::vector<std::uint8_t> part;      // per vertex: core::HumanPart index (label pass)
};

}  // namespace ppsbed::sim::human
