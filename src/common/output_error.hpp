#pragma once
// A result that could not be written (read-only directory, full disk, a path that is not a
// directory): the run stops with exit status 4 and this message, never with a truncated file that
// reads as complete.
#include <stdexcept>
#include <string>

namespace lcmsph {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lcmsph
