#include "sim/human/rigged_file.hpp"

#include <stdexcept>

namespace ppsbed::sim::human {
Mannequin loadRiggedFile(const std::string& path, const std::string&, double) {
  throw std::runtime_error("human.model 'file' (" + path +
                           "): rigged user models are not implemented yet");
}
}  // namespace ppsbed::sim::human
