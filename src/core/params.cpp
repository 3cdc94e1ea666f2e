#include "core/params.hpp"

#include <charconv>
#include <cstdio>

namespace uavca {

ParamOverride parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError("--set expects key=value, got '" + std::string(text) + "'");
  }
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

void throw_param_error(std::string_view key, std::string_view what) {
  std::string message = "parameter '";
  message += key;
  message += "': ";
  message += what;
  throw InputError(message);
}

double parse_finite_double(std::string_view key, std::string_view text) {
  double v = 0.0;
  const auto* first = text.data();
  const auto* last = text.data() + text.size();
  if (!text.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (text.empty() || ec != std::errc() || ptr != last || !std::isfinite(v)) {
    throw_param_error(key, "'" + std::string(text) + "' is not a finite number");
  }
  return v;
}

std::string format_number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", value);
  return buf;
}

}  // namespace uavca
