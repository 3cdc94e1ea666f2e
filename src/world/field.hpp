#pragma once
// The square field of the thesis (500 m or 1000 m a side) split into square cells (5 m): the
// south-west corner is (0, 0), x east, y north.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/vec2.hpp"

namespace uavca {

struct Cell {
  int ix = 0;
  int iy = 0;
  friend constexpr bool operator==(Cell, Cell) = default;
};

struct Field {
  double size_m = 500.0;
  double cell_m = 5.0;

  [[nodiscard]] int cells_per_side() const {
    return std::max(1, int(std::ceil(size_m / cell_m - 1e-9)));
  }
  [[nodiscard]] bool contains(Vec2 p) const;
  // The cell holding p; points outside are mapped to the nearest edge cell.
  [[nodiscard]] Cell cell_of(Vec2 p) const;
  [[nodiscard]] bool in_grid(Cell c) const {
    const int n = cells_per_side();
    return c.ix >= 0 && c.iy >= 0 && c.ix < n && c.iy < n;
  }
  [[nodiscard]] Vec2 center_of(Cell c) const;
  // Keeps a point inside the field.
  [[nodiscard]] Vec2 clamp(Vec2 p) const;
};

// Refuses a field beyond the limits in force (core/limits.hpp): too large a side, or more cells
// on a side than grid coordinates can hold. `what` names the field in the message.
void check_field_limits(const Field& field, std::string_view what);

}  // namespace uavca
