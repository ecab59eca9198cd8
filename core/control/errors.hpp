#pragma once
// Bad controller input (parameters, targets, chains): the message names the parameter
// and what was expected. Thrown at configuration time only, never from the control step.
#include <stdexcept>

namespace ppsbed::core::control {

class ControlError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace ppsbed::core::control
