#include "world/field.hpp"

#include <algorithm>
#include <cmath>

namespace uavca {

int Field::cells_per_side() const { return std::max(1, int(std::ceil(size_m / cell_m - 1e-9))); }

bool Field::contains(Vec2 p) const {
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= size_m && p.y <= size_m;
}

Cell Field::cell_of(Vec2 p) const {
  const int n = cells_per_side();
  return {std::clamp(int(std::floor(p.x / cell_m)), 0, n - 1),
          std::clamp(int(std::floor(p.y / cell_m)), 0, n - 1)};
}

bool Field::in_grid(Cell c) const {
  const int n = cells_per_side();
  return c.ix >= 0 && c.iy >= 0 && c.ix < n && c.iy < n;
}

Vec2 Field::center_of(Cell c) const {
  return {std::min((c.ix + 0.5) * cell_m, size_m), std::min((c.iy + 0.5) * cell_m, size_m)};
}

Vec2 Field::clamp(Vec2 p) const {
  return {std::clamp(p.x, 0.0, size_m), std::clamp(p.y, 0.0, size_m)};
}

}  // namespace uavca
