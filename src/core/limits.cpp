#include "core/limits.hpp"

#include <cstdlib>

#include "core/error.hpp"
#include "core/params.hpp"

namespace uavca {
namespace {

struct Entry {
  Limit which;
  std::string_view name;
  double Limits::*member;
  double ceiling;            // beyond this the code itself cannot go
  std::string_view instead;  // what to change instead of raising it past the ceiling
};

constexpr Entry kTable[] = {
    {Limit::kUavs, "uavs", &Limits::uavs, kUnbounded, ""},
    {Limit::kFieldM, "field_m", &Limits::field_m, kUnbounded, ""},
    // The A* closed list packs a cell's coordinates into 16 bits each.
    {Limit::kCellsPerSide, "cells_per_side", &Limits::cells_per_side, 65'535,
     "the grid planners key a cell in 16 bits a side: use larger cells (cell_m)"},
    {Limit::kTimeS, "time_s", &Limits::time_s, kUnbounded, ""},
    {Limit::kTicks, "ticks", &Limits::ticks, kUnbounded, ""},
    {Limit::kTraceSamples, "trace_samples", &Limits::trace_samples, kUnbounded, ""},
    {Limit::kRuns, "runs", &Limits::runs, kUnbounded, ""},
};

const Entry& entry(Limit which) {
  for (const Entry& e : kTable) {
    if (e.which == which) return e;
  }
  return kTable[0];  // every enumerator is in the table
}

}  // namespace

double Limits::of(Limit which) const { return this->*entry(which).member; }

std::string_view limit_name(Limit which) { return entry(which).name; }

Limits parse_limits(std::string_view text) {
  Limits out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    const std::string_view item = text.substr(pos, comma - pos);
    pos = comma + 1;
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const Entry* found = nullptr;
    for (const Entry& e : kTable) {
      if (e.name == item.substr(0, eq)) found = &e;
    }
    if (eq == std::string_view::npos || found == nullptr) {
      std::string message("UAVCA_LIMITS: '");
      message.append(item).append("' is not NAME=VALUE with NAME one of");
      for (const Entry& e : kTable) message.append(" ").append(e.name);
      throw InputError(message);
    }
    const double v = parse_finite_double("UAVCA_LIMITS", item.substr(eq + 1));
    if (!(v > 0.0)) {
      throw InputError("UAVCA_LIMITS: " + std::string(found->name) + " must be positive");
    }
    if (v > found->ceiling) {
      throw InputError("UAVCA_LIMITS: " + std::string(found->name) + " can be at most " +
                       format_number(found->ceiling) + " (" + std::string(found->instead) + ")");
    }
    out.*found->member = v;
  }
  return out;
}

namespace {
Limits& in_force() {
  static Limits limits;
  return limits;
}
}  // namespace

const Limits& limits() { return in_force(); }
void install_limits(const Limits& limits) { in_force() = limits; }

void check_limit(Limit which, double value, std::string_view what) {
  const double limit = limits().of(which);
  if (value <= limit) return;
  // Messages are appended piece by piece: GCC 12's LTO warns falsely (-Wstringop-overflow) on
  // chains of operator+ in this file.
  const Entry& e = entry(which);
  std::string message(what);
  message.append(": ").append(format_number(value)).append(" is over the limit of ");
  message.append(format_number(limit)).append(" (").append(e.name).append("; ");
  if (value > e.ceiling) {
    message.append(e.instead);
  } else {
    message.append("raise it with UAVCA_LIMITS=").append(e.name).append("=");
    message.append(format_number(value));
  }
  message.append(")");
  throw InputError(message);
}

}  // namespace uavca
