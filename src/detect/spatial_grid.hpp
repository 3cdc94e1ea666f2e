#pragma once
// The broad phase: which pairs of points lie within a radius of each other, found with a
// uniform grid of cells at least as wide as the radius instead of by testing every pair
// (Ericson, "Real-Time Collision Detection", 2005, 7.1). Two points within the radius lie in
// the same or in neighbouring cells, so only those cells are compared: with the points spread
// out, the cost is about linear in their number, not quadratic.
//
// The grid is a sorted list of the occupied cells, not an array over the field, so points
// outside any field, coincident points and a radius wider than all of them need no special
// case, and its memory is linear in the points whatever the radius.
#include <compare>
#include <cstddef>
#include <span>
#include <vector>

#include "core/vec2.hpp"

namespace uavca {

// Two indices into a list of points, the lower first.
struct IndexPair {
  std::size_t first = 0;
  std::size_t second = 0;
  friend constexpr auto operator<=>(const IndexPair&, const IndexPair&) = default;
};

// Every pair (i, j), i < j, of `points` with norm(points[j] - points[i]) <= radius_m, sorted
// by i, then j: exactly the pairs, in exactly the order, of a loop over all pairs keeping those
// within the radius. So a narrow phase run over them gives results bit-identical to the loop.
// radius_m >= 0, and may be infinite (every pair); the points must be finite.
[[nodiscard]] std::vector<IndexPair> pairs_within(std::span<const Vec2> points, double radius_m);

}  // namespace uavca
