#pragma once
// Input errors: thrown by parsing, validation and builders before anything is written;
// the application prints the message and exits non-zero.
#include <stdexcept>
#include <string>

namespace sf {

struct InputError : std::runtime_error {
  explicit InputError(const std::string &what) : std::runtime_error(what) {}
};

} // namespace sf
