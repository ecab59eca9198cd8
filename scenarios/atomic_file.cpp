#include "scenarios/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace ppsbed::scenarios {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
  f_ = std::fopen(partial_.c_str(), "wb");
  if (!f_) throw std::runtime_error(partial_ + ": cannot create file: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (f_) {
    std::fclose(f_);
    std::remove(partial_.c_str());
  }
}

void AtomicFile::write(std::string_view text) {
  if (!f_) throw std::runtime_error(path_ + ": write after commit");
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw std::runtime_error(partial_ + ": write failed (disk full?): " + std::strerror(errno));
}

void AtomicFile::commit() {
  if (!f_) return;
  if (std::fflush(f_) != 0 || fsync(fileno(f_)) != 0) {
    const std::string why = std::strerror(errno);
    throw std::runtime_error(partial_ + ": write failed (disk full?): " + why);
  }
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot rename the finished file: " + ec.message());
}

void writeFileAtomically(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

}  // namespace ppsbed::scenarios
