#pragma once
// Procedural textures of the environment, generated on the CPU from integer hashes of the
// texel coordinates and a seed: the same (kind, size, seed) gives the same bytes on every
// machine. They tile (periodic in both directions) and carry features from ~1 texel to a
// quarter of the tile, so block matching finds texture at every distance in the room.
#include <cstdint>
#include <opencv2/core.hpp>

namespace ppsbed::sim::render {

enum class TextureKind {
  kFloorTiles,  // square tiles with grout, each tile its own tint and speckle
  kWall,        // plaster noise with scattered coloured discs and rectangles
  kWood,        // wood grain for the table
  kCeiling,     // light grey acoustic panels
};

// An RGB (CV_8UC3, R first) size × size texture; size a power of two ≥ 16 (else
// std::invalid_argument). Results are cached per process (the cache returns copies).
cv::Mat makeTexture(TextureKind kind, int size, std::uint32_t seed);
// The same without the cache.
cv::Mat generateTexture(TextureKind kind, int size, std::uint32_t seed);

}  // namespace ppsbed::sim::render
