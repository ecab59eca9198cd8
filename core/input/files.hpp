#pragma once
// Checks on the files and names a user gives, before anything opens or creates them.
//
// - paths: at most kMaxPathBytes bytes, no folder or file name over kMaxNameBytes (Linux's
//   PATH_MAX and NAME_MAX), no NUL byte;
// - input files: a regular file (not a folder, a device or a FIFO) of at most the reader's
//   size limit;
// - names that become a folder or file name (scenario, sweep, baseline names, run ids): one
//   path component that cannot climb out of its folder.
// Every failure is an InputError naming the path and what was expected.
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

namespace ppsbed::core::input {

inline constexpr std::size_t kMaxPathBytes = 4095;
inline constexpr std::size_t kMaxNameBytes = 255;
inline constexpr std::size_t kMaxSafeNameBytes = 100;
inline constexpr std::uintmax_t kMiB = 1024 * 1024;

// A path for a message: as it is when short and printable, else its first and last 60
// characters around "…" with its length.
std::string shortPath(std::string_view path);

// Throws unless `path` is within the lengths above; `what` names it ("output folder").
void checkPathLength(std::string_view path, std::string_view what);

// std::filesystem::exists() for a path a user gave, without its filesystem_error: a name too
// long for the file system (or a path beyond the lengths above) is an InputError naming it,
// another failure to look (permissions) an InputError with the system's reason.
bool pathExists(const std::string& path);

// Throws unless `path` is a regular file of at most max_bytes; returns its size. `what`
// names the kind of file expected ("URDF file").
std::uintmax_t checkInputFile(const std::string& path, std::string_view what,
                              std::uintmax_t max_bytes);

// checkInputFile(), then the whole file.
std::string readInputFile(const std::string& path, std::string_view what, std::uintmax_t max_bytes);

// readInputFile() with its errors thrown as E (a subclass of InputError: ModelError, ...).
template <class E>
std::string readInputFileAs(const std::string& path, std::string_view what,
                            std::uintmax_t max_bytes) {
  try {
    return readInputFile(path, what, max_bytes);
  } catch (const E&) {
    throw;
  } catch (const std::exception& e) {
    throw E(e.what());
  }
}

// 1–kMaxSafeNameBytes bytes of ASCII letters, digits and . _ - + = , not starting with '.' or
// '-': a name that stays one folder name inside its parent, whatever the shell.
bool isSafeName(std::string_view name);
void checkSafeName(std::string_view name, std::string_view where);
inline constexpr std::string_view kSafeNameRule =
    "a name of letters, digits and . _ - + = (at most 100 characters, not starting with '.' or "
    "'-')";

}  // namespace ppsbed::core::input
