#include "world/field.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/limits.hpp"

namespace uavca {

void check_field_limits(const Field& field, std::string_view what) {
  std::string size(what), cells(what);
  check_limit(Limit::kFieldM, field.size_m, size.append(" size (m)"));
  check_limit(Limit::kCellsPerSide, std::ceil(field.size_m / field.cell_m),
              cells.append(" cells per side (size / cell_m)"));
}

bool Field::contains(Vec2 p) const {
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= size_m && p.y <= size_m;
}

Cell Field::cell_of(Vec2 p) const {
  const int n = cells_per_side();
  return {std::clamp(int(std::floor(p.x / cell_m)), 0, n - 1),
          std::clamp(int(std::floor(p.y / cell_m)), 0, n - 1)};
}

Vec2 Field::center_of(Cell c) const {
  return {std::min((c.ix + 0.5) * cell_m, size_m), std::min((c.iy + 0.5) * cell_m, size_m)};
}

Vec2 Field::clamp(Vec2 p) const {
  return {std::clamp(p.x, 0.0, size_m), std::clamp(p.y, 0.0, size_m)};
}

}  // namespace uavca
