#pragma once
// Files of a run are written to "<name>.partial" and renamed when complete, so a killed
// run never leaves a half file that looks whole. Write errors (a full disk) throw
// std::runtime_error naming the file.
#include <cstdio>
#include <string>
#include <string_view>

namespace ppsbed::scenarios {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the partial file if commit() was not called
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);
  // Flushes, syncs and renames the partial file to its final name.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, partial_;
  std::FILE* f_ = nullptr;
};

// Writes a whole file atomically.
void writeFileAtomically(const std::string& path, std::string_view text);

}  // namespace ppsbed::scenarios
