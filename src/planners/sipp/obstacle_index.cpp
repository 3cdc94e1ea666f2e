#include "planners/sipp/obstacle_index.hpp"

#include <algorithm>
#include <cmath>

namespace uavca {

int ObstacleIndex::cell(double v) const {
  return std::clamp(int(std::floor(v / cell_m_)), 0, cells_ - 1);
}

void ObstacleIndex::build(std::span<const MovingObstacle> obstacles, double field_m,
                          double reach_m) {
  // Cells about the size of what a segment sweeps (one decision step of flight plus the
  // radius), so that each segment sits in a few cells.
  cell_m_ = 25.0;
  cells_ = std::max(1, int(std::ceil(field_m / cell_m_)));
  refs_.clear();
  // Each segment's cells, as a rectangle of the field-wide grid.
  struct Span {
    int x_lo, x_hi, y_lo, y_hi;
  };
  const auto span_of = [&](const MovingObstacle& ob, std::uint32_t s) {
    Vec2 lo, hi;
    const double grow = ob.segment_box(s, lo, hi) + reach_m;
    return Span{cell(lo.x - grow), cell(hi.x + grow), cell(lo.y - grow), cell(hi.y + grow)};
  };
  int x_lo = cells_, x_hi = -1, y_lo = cells_, y_hi = -1;
  for (const MovingObstacle& ob : obstacles) {
    for (std::uint32_t s = 0; s < ob.segments(); ++s) {
      const Span sp = span_of(ob, s);
      x_lo = std::min(x_lo, sp.x_lo);
      x_hi = std::max(x_hi, sp.x_hi);
      y_lo = std::min(y_lo, sp.y_lo);
      y_hi = std::max(y_hi, sp.y_hi);
    }
  }
  x0_ = x_lo;
  y0_ = y_lo;
  nx_ = std::max(0, x_hi - x_lo + 1);
  ny_ = std::max(0, y_hi - y_lo + 1);
  const auto cell_count = std::size_t(nx_) * std::size_t(ny_);
  start_.assign(cell_count + 1, 0);
  // Two passes: count per cell, then fill.
  std::vector<std::uint32_t> fill;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t c = 0; c < cell_count; ++c) start_[c + 1] += start_[c];
      refs_.resize(start_[cell_count]);
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (std::uint32_t o = 0; o < obstacles.size(); ++o) {
      const MovingObstacle& ob = obstacles[o];
      for (std::uint32_t s = 0; s < ob.segments(); ++s) {
        const Span sp = span_of(ob, s);
        for (int x = sp.x_lo; x <= sp.x_hi; ++x) {
          for (int y = sp.y_lo; y <= sp.y_hi; ++y) {
            const auto c = std::size_t(x - x0_) * std::size_t(ny_) + std::size_t(y - y0_);
            if (pass == 0) {
              ++start_[c + 1];
            } else {
              refs_[fill[c]++] = {o, s};
            }
          }
        }
      }
    }
  }
}

std::span<const SegmentRef> ObstacleIndex::near(Vec2 p) const {
  const int x = cell(p.x) - x0_;
  const int y = cell(p.y) - y0_;
  if (x < 0 || x >= nx_ || y < 0 || y >= ny_) return {};
  const auto c = std::size_t(x) * std::size_t(ny_) + std::size_t(y);
  return std::span<const SegmentRef>(refs_).subspan(start_[c], start_[c + 1] - start_[c]);
}

}  // namespace uavca
