// assimp's reader in a child process: a file it reads, one it refuses, one that crashes it
// (the fuzzer's glTF of issue 19), one it never finishes (a FIFO nobody writes), one that
// asks for more memory than the child may have.
#include "sim/import/isolated_read.hpp"

#include <assimp/postprocess.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/input/input_error.hpp"
#include "sim/import/checked_import.hpp"

namespace imp = ppsbed::sim::import;
namespace fs = std::filesystem;
using Kind = imp::ProbeResult::Kind;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(testing::TempDir()) / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}
const std::string kCrashingGltf =
    PPSBED_SOURCE_DIR "/tests/fuzz/corpus/rigged/assimp_gltf_skin_without_inverse_bind_segv.gltf";
}  // namespace

TEST(IsolatedRead, ReadsAGoodMesh) {
  const imp::ProbeResult r =
      imp::probeRead(write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 0);
  EXPECT_EQ(r.kind, Kind::kRead) << r.detail;
}

TEST(IsolatedRead, PassesOnAssimpsReasonForRefusing) {
  const imp::ProbeResult r = imp::probeRead(write("notgltf.gltf", "{\"asset\": 3}"), 0);
  ASSERT_EQ(r.kind, Kind::kRefused);
  EXPECT_FALSE(r.detail.empty());
}

// The child dies (SIGSEGV in assimp 5.2's glTF 2.0 skin reader; under ASan a sanitizer report
// and exit 1); the parent lives on and says so.
TEST(IsolatedRead, AReaderThatCrashesEndsOnlyTheChild) {
  const imp::ProbeResult r = imp::probeRead(kCrashingGltf, aiProcess_ValidateDataStructure);
  EXPECT_EQ(r.kind, Kind::kCrashed) << r.detail;
}

TEST(IsolatedReadBadInput, AModelThatCrashesAssimpIsOneInputError) {
  Assimp::Importer importer;
  try {
    imp::importChecked(importer, kCrashingGltf, 0, imp::riggedModelRules());
    FAIL() << "expected an InputError";
  } catch (const ppsbed::core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rigged model '"), std::string::npos) << m;
    EXPECT_NE(m.find("expected a file assimp can read, got assimp's reader failed on it in a "
                     "separate process"),
              std::string::npos)
        << m;
  }
}

TEST(IsolatedRead, AReadThatNeverEndsIsStoppedAtTheLimit) {
  const std::string fifo = (fs::path(testing::TempDir()) / "nobody_writes.obj").string();
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const imp::ProbeResult r = imp::probeRead(fifo, 0, {std::chrono::milliseconds(300)});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.kind, Kind::kTimedOut);
  EXPECT_LT(s, 5.0) << "the limit was 0.3 s";
  fs::remove(fifo);
}

// assimp-testmodels' invalid/OutOfMemory.off (353,535,235,358 vertices declared): unchecked,
// assimp took 8.5 GB in 20 s on it. In the child, limited to 256 MiB beyond the process's
// size, it fails at once. (AddressSanitizer reserves terabytes: no address-space limit there.)
TEST(IsolatedRead, AReaderThatAsksForTooMuchMemoryIsStopped) {
  if (!imp::kChildMemoryLimited) GTEST_SKIP() << "no address-space limit under AddressSanitizer";
  const std::string off = "OFF\n353535235358 6 0\n-0.5 -0.5 0.5\n0.5 -0.5 0.5\n";
  const auto t0 = std::chrono::steady_clock::now();
  const imp::ProbeResult r =
      imp::probeRead(write("OutOfMemory.off", off), 0, {std::chrono::seconds(60), 256ull << 20});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(r.kind, Kind::kRead);
  EXPECT_NE(r.kind, Kind::kTimedOut);
  EXPECT_LT(s, 10.0);
}
