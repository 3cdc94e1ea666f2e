#pragma once
// The one exception of the project: bad input met at a boundary (a file, a flag, a parameter).
// The command line turns it into exit status 2; expected failures inside algorithms are status
// values, never exceptions.
#include <stdexcept>
#include <string>

namespace uavca {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace uavca
