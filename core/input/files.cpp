#include "core/input/files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input/input_error.hpp"
#include "core/input/text.hpp"

namespace ppsbed::core::input {
namespace fs = std::filesystem;

namespace {
bool printable(std::string_view s) {
  if (firstInvalidUtf8(s) != std::string_view::npos) return false;
  for (char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

std::string describeKind(const fs::file_status& st) {
  switch (st.type()) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::not_found:
      return "nothing (no such file)";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    default:
      return "something that is not a regular file";
  }
}
}  // namespace

std::string shortPath(std::string_view path) {
  if (path.size() <= kMaxNameBytes && printable(path)) return std::string(path);
  const std::string head = quote(path.substr(0, 60)),
                    tail = quote(path.substr(path.size() > 60 ? path.size() - 60 : 0));
  return fmt::format("{}…{} ({} bytes)", head.substr(0, head.size() - 1), tail.substr(1),
                     path.size());
}

void checkPathLength(std::string_view path, std::string_view what) {
  if (path.find('\0') != std::string_view::npos)
    fail(fmt::format("{} {}", what, shortPath(path)), "a path without NUL bytes", "a NUL byte");
  if (path.size() > kMaxPathBytes)
    fail(fmt::format("{} {}", what, shortPath(path)),
         fmt::format("a path of at most {} bytes", kMaxPathBytes),
         fmt::format("{} bytes", path.size()));
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    const std::size_t end = slash == std::string_view::npos ? path.size() : slash;
    if (end - start > kMaxNameBytes)
      fail(fmt::format("{} {}", what, shortPath(path)),
           fmt::format("folder and file names of at most {} bytes", kMaxNameBytes),
           fmt::format("a name of {} bytes", end - start));
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
}

bool pathExists(const std::string& path) {
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (ec) {
    checkPathLength(path, "path");
    fail(shortPath(path), "a path that can be looked up", ec.message());
  }
  return exists;
}

std::uintmax_t checkInputFile(const std::string& path, std::string_view what,
                              std::uintmax_t max_bytes) {
  checkPathLength(path, what);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::is_regular_file(st))
    fail(shortPath(path), fmt::format("a {} (a regular file)", what), describeKind(st));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(shortPath(path), fmt::format("a readable {}", what), ec.message());
  auto bytes = [](std::uintmax_t n) {
    return n % kMiB == 0 ? fmt::format("{} MiB", n / kMiB)
           : n < kMiB    ? fmt::format("{} bytes", n)
                         : fmt::format("{:.1f} MiB", static_cast<double>(n) / kMiB);
  };
  if (size > max_bytes)
    fail(shortPath(path), fmt::format("a {} of at most {}", what, bytes(max_bytes)), bytes(size));
  return size;
}

std::string readInputFile(const std::string& path, std::string_view what,
                          std::uintmax_t max_bytes) {
  checkInputFile(path, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail(shortPath(path), fmt::format("a readable {}", what), "a file that cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(shortPath(path), fmt::format("a readable {}", what), "a read error");
  return ss.str();
}

bool isSafeName(std::string_view name) {
  if (name.empty() || name.size() > kMaxSafeNameBytes || name[0] == '.' || name[0] == '-')
    return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '+' || c == '=';
    if (!ok) return false;
  }
  return true;
}

void checkSafeName(std::string_view name, std::string_view where) {
  check(isSafeName(name), where, kSafeNameRule, [&] { return quote(name); });
}

}  // namespace ppsbed::core::input
