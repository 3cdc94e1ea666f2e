#pragma once
// Checks of numeric command-line options with messages a user can act on: CLI11's own name a
// range of 300 digits (PositiveNumber's upper bound is the largest double) or only say "Could not
// convert". Each says what is expected and what was given: "--uavs: expected a whole number from
// 1 to 2147483647, got '0'".
#include <CLI/CLI.hpp>

namespace uavca::app {

// A whole number in [min, max] (limits such as UAVCA_LIMITS's are checked after, with their own
// message).
[[nodiscard]] CLI::Validator whole_number(long long min, long long max);
// A finite number greater than zero.
[[nodiscard]] CLI::Validator positive_number();
// A finite number in [min, max].
[[nodiscard]] CLI::Validator number_in(double min, double max);

}  // namespace uavca::app
