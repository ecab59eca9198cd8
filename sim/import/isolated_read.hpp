#pragma once
// Reads a file once with assimp in a child process, so that a crash, a runaway allocation or a
// hang inside assimp's readers ends the child, not ppsbed. assimp 5.2's glTF 2.0 importer
// dereferences a null pointer on a skin without `inverseBindMatrices` (optional in the glTF
// 2.0 specification; assimp issue #3465) and fuzzing finds more such crashes; no check before
// the read can know every input that a third-party reader cannot take. importChecked() runs
// this probe first and reads the file in its own process only when the probe read it.
#include <chrono>
#include <cstdint>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define PPSBED_ISOLATED_READ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PPSBED_ISOLATED_READ_ASAN 1
#endif
#endif

namespace ppsbed::sim::import {

// Whether the child's address space is limited (ProbeLimits::memory_bytes): not under
// AddressSanitizer, which reserves terabytes of shadow memory.
#ifdef PPSBED_ISOLATED_READ_ASAN
inline constexpr bool kChildMemoryLimited = false;
#else
inline constexpr bool kChildMemoryLimited = true;
#endif

struct ProbeLimits {
  std::chrono::milliseconds time{std::chrono::seconds(120)};
  std::uintmax_t memory_bytes = 4ull << 30;  // beyond the process's size (not under ASan)
};

struct ProbeResult {
  enum class Kind { kRead, kRefused, kCrashed, kTimedOut, kNoProbe };
  Kind kind = Kind::kNoProbe;
  std::string detail;  // assimp's error text (kRefused), the signal or exit status (kCrashed)
};

// assimp's ReadFile(path, flags) in a fork()ed child: kRead when it returned a scene with a
// root node, kRefused with assimp's error string when it returned none, kCrashed when the
// child died (signal, sanitizer report, out of memory), kTimedOut when it took longer than
// limits.time (the child is killed). kNoProbe when no child could be started (the caller
// reads in-process, as it would without the probe).
ProbeResult probeRead(const std::string& path, unsigned flags, const ProbeLimits& limits = {});

}  // namespace ppsbed::sim::import
