#include "option_checks.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "core/params.hpp"

namespace uavca::app {
namespace {

std::string given_as(const std::string& text) { return ", got '" + text + "'"; }

// The whole text as a finite number, or nothing.
bool finite_number_of(const std::string& text, double& v) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, v);
  return !text.empty() && ec == std::errc() && end == last && std::isfinite(v);
}

}  // namespace

CLI::Validator whole_number(long long min, long long max) {
  const std::string expected =
      "expected a whole number from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        long long v = 0;
        const char* first = text.data();
        const char* last = text.data() + text.size();
        if (first != last && *first == '+') ++first;
        const auto [end, ec] = std::from_chars(first, last, v);
        if (text.empty() || ec != std::errc() || end != last || v < min || v > max) {
          return expected + given_as(text);
        }
        return {};
      },
      "INT in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!finite_number_of(text, v) || !(v > 0.0)) {
          return "expected a number greater than 0" + given_as(text);
        }
        return {};
      },
      "POSITIVE");
}

CLI::Validator number_in(double min, double max) {
  const std::string range = "[" + format_number(min) + ", " + format_number(max) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        if (!finite_number_of(text, v) || v < min || v > max) {
          return "expected a number in " + range + given_as(text);
        }
        return {};
      },
      "NUMBER in " + range);
}

}  // namespace uavca::app
