#pragma once
// The project's two exceptions. InputError: bad input met at a boundary (a file, a flag, a
// parameter); the command line turns it into exit status 2. WriteError: what the program was
// asked to write could not be written (a full disk, a read-only store), not the input's fault;
// exit status 1. Expected failures inside algorithms are status values, never exceptions, and a
// programming error is neither.
#include <stdexcept>
#include <string>

namespace uavca {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

class WriteError : public std::runtime_error {
 public:
  explicit WriteError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace uavca
