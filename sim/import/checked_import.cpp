#include "sim/import/checked_import.hpp"

#include <assimp/postprocess.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

#include "core/input/files.hpp"
#include "core/input/input_error.hpp"
#include "core/input/text.hpp"
#include "sim/import/isolated_read.hpp"

namespace ppsbed::sim::import {
namespace {
namespace in = core::input;

std::string extensionOf(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  if (!e.empty()) e.erase(0, 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Every count="N" of a Collada file: N values cannot take fewer than N bytes.
void checkColladaCounts(std::string_view xml, std::uintmax_t size, const std::string& where) {
  for (std::size_t i = xml.find("count=\""); i != std::string_view::npos;
       i = xml.find("count=\"", i + 7)) {
    const char* b = xml.data() + i + 7;
    std::uintmax_t n = 0;
    const auto r = std::from_chars(b, xml.data() + xml.size(), n);
    if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && n > size))
      in::fail(
          fmt::format("{}: line {}", where, in::lineOf(xml, i)),
          fmt::format("a count of at most the file's {} bytes", size),
          in::quote(std::string_view(b, std::min<std::size_t>(24, xml.data() + xml.size() - b))));
  }
}

// The element counts of a PLY header ("element vertex N") and of an OFF header
// ("OFF\nNV NF NE"): assimp reserves memory for them before it reads a value, and no count
// can exceed the file's size in bytes (each value takes at least one).
void checkHeaderCounts(const std::string& path, const std::string& ext, std::uintmax_t size,
                       const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::istringstream lines(head);
  auto checkCount = [&](const std::string& token, std::size_t line) {
    std::uintmax_t n = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), n);
    if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && n > size))
      in::fail(fmt::format("{}: line {}", where, line),
               fmt::format("a count of at most the file's {} bytes", size), in::quote(token));
  };
  std::size_t line_no = 0, counts = 0;
  bool header_seen = false;
  for (std::string line; std::getline(lines, line) && line_no < 1000;) {
    ++line_no;
    std::istringstream words(line);
    std::string w;
    if (!(words >> w) || w[0] == '#') continue;
    if (ext == "ply") {
      if (w == "end_header") return;
      std::string name, count;
      if (w == "element" && words >> name >> count) checkCount(count, line_no);
      continue;
    }
    // OFF: the keyword (OFF, COFF, NOFF, STOFF, ...), then NV NF NE on its line or the next.
    if (!header_seen && w.size() >= 3 && w.compare(w.size() - 3, 3, "OFF") == 0) {
      header_seen = true;
    } else {
      checkCount(w, line_no);
      ++counts;
    }
    for (std::string c; counts < 3 && words >> c; ++counts) checkCount(c, line_no);
    if (counts >= 3) return;
  }
}

void checkBefore(const std::string& path, const ImportRules& rules, const std::string& where) {
  const std::string ext = extensionOf(path);
  const std::uintmax_t size = in::checkInputFile(path, rules.what, rules.max_bytes);
  if (std::find(rules.extensions.begin(), rules.extensions.end(), ext) == rules.extensions.end())
    in::fail(where, fmt::format("one of the formats {}", fmt::join(rules.extensions, ", ")),
             ext.empty() ? "a file without an extension" : fmt::format("a .{} file", ext));
  if (ext == "ply" || ext == "off") return checkHeaderCounts(path, ext, size, where);
  if (ext != "dae" && ext != "gltf" && ext != "x" && ext != "obj") return;
  const std::string text = in::readInputFile(path, rules.what, rules.max_bytes);
  const std::size_t depth =
      ext == "dae" ? in::xmlNestingDepth(text) : in::bracketNestingDepth(text);
  if (depth > in::kMaxNesting)
    in::fail(where, fmt::format("elements nested at most {} levels deep", in::kMaxNesting),
             "a deeper nesting");
  if (ext == "dae") checkColladaCounts(text, size, where);
}

std::size_t nodeDepth(const aiNode* root) {
  std::vector<std::pair<const aiNode*, std::size_t>> stack{{root, 1}};
  std::size_t deepest = 0;
  while (!stack.empty()) {
    const auto [n, d] = stack.back();
    stack.pop_back();
    deepest = std::max(deepest, d);
    if (deepest > in::kMaxNesting) return deepest;
    for (unsigned i = 0; i < n->mNumChildren; ++i)
      if (n->mChildren[i]) stack.push_back({n->mChildren[i], d + 1});
  }
  return deepest;
}

void checkAfter(const aiScene* scene, const std::string& where) {
  std::size_t vertices = 0, faces = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    vertices += m->mNumVertices;
    faces += m->mNumFaces;
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        in::fail(where, "finite vertex coordinates",
                 fmt::format("({}, {}, {}) in mesh {}", in::number(p.x), in::number(p.y),
                             in::number(p.z), i));
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f)
      for (unsigned k = 0; k < m->mFaces[f].mNumIndices; ++k)
        if (m->mFaces[f].mIndices[k] >= m->mNumVertices)
          in::fail(where,
                   fmt::format("face indices below mesh {}'s {} vertices", i, m->mNumVertices),
                   std::to_string(m->mFaces[f].mIndices[k]));
    for (unsigned b = 0; b < m->mNumBones; ++b)
      for (unsigned w = 0; w < m->mBones[b]->mNumWeights; ++w)
        if (m->mBones[b]->mWeights[w].mVertexId >= m->mNumVertices)
          in::fail(where, fmt::format("bone weights on mesh {}'s {} vertices", i, m->mNumVertices),
                   fmt::format("vertex {}", m->mBones[b]->mWeights[w].mVertexId));
  }
  if (vertices > kMaxVertices)
    in::fail(where, fmt::format("at most {} vertices", kMaxVertices), std::to_string(vertices));
  if (faces > kMaxFaces)
    in::fail(where, fmt::format("at most {} faces", kMaxFaces), std::to_string(faces));
  if (scene->mRootNode && nodeDepth(scene->mRootNode) > in::kMaxNesting)
    in::fail(where, fmt::format("a node tree at most {} levels deep", in::kMaxNesting),
             "a deeper one");
}
// A file that the probe read is not probed again while it is unchanged (size and time of its
// last change): a robot's meshes are read once for collision and once for rendering.
ProbeResult probeOnce(const std::string& path, unsigned flags) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
  const std::string key = fmt::format("{}|{}|{}|{}", path, flags, size, time);
  static std::mutex mutex;
  static std::set<std::string> read;
  {
    const std::lock_guard lock(mutex);
    if (!ec && read.count(key)) return {ProbeResult::Kind::kRead, ""};
  }
  ProbeResult r = probeRead(path, flags);
  if (!ec && r.kind == ProbeResult::Kind::kRead) {
    const std::lock_guard lock(mutex);
    read.insert(key);
  }
  return r;
}
}  // namespace

ImportRules robotMeshRules() {
  return {"robot mesh",
          {"stl", "obj", "dae", "gltf", "glb", "fbx", "x", "ply", "off", "3ds"},
          64ull << 20};
}
ImportRules riggedModelRules() {
  return {"rigged model", {"gltf", "glb", "dae", "zae", "fbx", "x"}, 256ull << 20};
}
ImportRules humanMeshRules() { return {"human mesh", {"zae", "dae"}, 256ull << 20}; }

const aiScene* importChecked(Assimp::Importer& importer, const std::string& path, unsigned flags,
                             const ImportRules& rules) {
  const std::string where = fmt::format("{} '{}'", rules.what, in::shortPath(path));
  checkBefore(path, rules, where);
  flags |= aiProcess_ValidateDataStructure;
  const ProbeResult probe = probeOnce(path, flags);
  using Kind = ProbeResult::Kind;
  if (probe.kind == Kind::kRefused)
    in::fail(where, "a file assimp can read", in::quote(probe.detail));
  if (probe.kind == Kind::kCrashed)
    in::fail(where, "a file assimp can read",
             fmt::format("assimp's reader failed on it in a separate process ({})", probe.detail));
  if (probe.kind == Kind::kTimedOut)
    in::fail(
        where,
        fmt::format("a file assimp reads within {} s",
                    std::chrono::duration_cast<std::chrono::seconds>(ProbeLimits{}.time).count()),
        "a longer read (the reader was stopped)");
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene || !scene->mRootNode)
    in::fail(where, "a file assimp can read", in::quote(importer.GetErrorString()));
  checkAfter(scene, where);
  return scene;
}

}  // namespace ppsbed::sim::import
