#include "detect/spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace uavca {

namespace {

// The cell is this much wider than the radius (relative), so that the rounding of the
// divisions below can never put two points within the radius two cells apart.
constexpr double kCellMargin = 1e-6;
// Cells are never narrower than this fraction of the points' extent: the cell coordinates stay
// below about 1e9, where a division's rounding (1e-7 of a cell) is well inside kCellMargin.
constexpr double kMinCellOfExtent = 1e-9;
// Cell coordinates are clamped here before the cast so that nothing overflows (and a
// neighbour's coordinate, one more, still fits). Clamping is monotone and moves neighbouring
// coordinates at most together, so it can merge cells but never separate neighbours.
constexpr double kMaxCellIndex = 4.0e18;
// Squared distances this close (relative) to the squared radius are decided by the exact norm;
// the rest by the squared distance alone, which is far cheaper than std::hypot and agrees with
// it outside this band (both are within a few ulp of the true distance).
constexpr double kExactBand = 1e-9;

struct Entry {
  std::int64_t cx = 0;
  std::int64_t cy = 0;
  std::size_t index = 0;
};

struct CellRun {
  std::int64_t cx = 0;
  std::int64_t cy = 0;
  std::size_t begin = 0;  // into the sorted entries
  std::size_t end = 0;
};

[[nodiscard]] std::int64_t cell_coordinate(double coordinate_m, double cell_m) {
  const double c = std::floor(coordinate_m / cell_m);
  return std::int64_t(std::clamp(c, -kMaxCellIndex, kMaxCellIndex));
}

[[nodiscard]] bool before(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) {
  return ax < bx || (ax == bx && ay < by);
}

// Sorts the entries, made in index order, by cell and then index. Many are sorted by a stable
// LSD radix sort on one 64-bit key per cell, in linear time (a comparison sort, run at every
// tick, was a fifth of a 10,000-UAV run's time). The key fits: cells are at least
// kMinCellOfExtent of the points' extent wide, so their coordinates span at most about
// 2e9 < 2^31 on each axis.
void sort_by_cell(std::vector<Entry>& entries) {
  // Below this many, a comparison sort beats the radix sort's passes over its buckets (the
  // same order either way: cell, then index, is a total order).
  constexpr std::size_t kRadixFrom = 512;
  if (entries.size() < kRadixFrom) {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return before(a.cx, a.cy, b.cx, b.cy) || (a.cx == b.cx && a.cy == b.cy && a.index < b.index);
    });
    return;
  }
  std::int64_t x_lo = entries[0].cx, x_hi = x_lo, y_lo = entries[0].cy, y_hi = y_lo;
  for (const Entry& e : entries) {
    x_lo = std::min(x_lo, e.cx);
    x_hi = std::max(x_hi, e.cx);
    y_lo = std::min(y_lo, e.cy);
    y_hi = std::max(y_hi, e.cy);
  }
  const auto y_span = std::uint64_t(y_hi) - std::uint64_t(y_lo);
  struct Keyed {
    std::uint64_t key;
    Entry entry;
  };
  std::vector<Keyed> keyed(entries.size());
  std::uint64_t max_key = 0;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::uint64_t key = (std::uint64_t(entries[k].cx) - std::uint64_t(x_lo)) * (y_span + 1) +
                              (std::uint64_t(entries[k].cy) - std::uint64_t(y_lo));
    keyed[k] = {key, entries[k]};
    max_key = std::max(max_key, key);
  }
  // 11-bit digits: two passes for up to 4 million cells, three for up to 8 billion.
  constexpr int kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t(1) << kDigitBits;
  std::vector<Keyed> other(keyed.size());
  std::vector<std::size_t> count(kBuckets);
  for (int shift = 0; shift < 64 && (max_key >> shift) != 0; shift += kDigitBits) {
    std::fill(count.begin(), count.end(), 0);
    for (const Keyed& k : keyed) ++count[(k.key >> shift) & (kBuckets - 1)];
    std::size_t sum = 0;
    for (std::size_t& c : count) sum += std::exchange(c, sum);
    for (const Keyed& k : keyed) other[count[(k.key >> shift) & (kBuckets - 1)]++] = k;
    keyed.swap(other);
  }
  for (std::size_t k = 0; k < entries.size(); ++k) entries[k] = keyed[k].entry;
}

class PairCollector {
 public:
  PairCollector(std::span<const Vec2> points, double radius_m)
      : points_(points),
        radius_m_(radius_m),
        low2_(radius_m * radius_m * (1.0 - kExactBand)),
        high2_(radius_m * radius_m * (1.0 + kExactBand)) {}

  void test(std::size_t a, std::size_t b) {
    const Vec2 d = points_[b] - points_[a];
    const double d2 = norm2(d);
    if (d2 > high2_) return;
    if (d2 >= low2_ && !(norm(d) <= radius_m_)) return;
    pairs_.push_back(a < b ? IndexPair{a, b} : IndexPair{b, a});
  }

  [[nodiscard]] std::vector<IndexPair> sorted() && {
    std::sort(pairs_.begin(), pairs_.end());
    return std::move(pairs_);
  }

 private:
  std::span<const Vec2> points_;
  double radius_m_;
  double low2_;
  double high2_;
  std::vector<IndexPair> pairs_;
};

}  // namespace

std::vector<IndexPair> pairs_within(std::span<const Vec2> points, double radius_m) {
  if (points.size() < 2) return {};
  double extent_m = 0.0;
  for (const Vec2 p : points) extent_m = std::max({extent_m, std::abs(p.x), std::abs(p.y)});
  double cell_m = std::max(radius_m, extent_m * kMinCellOfExtent) * (1.0 + kCellMargin);
  if (!(cell_m > 0.0)) cell_m = 1.0;  // every point at the origin and a zero radius

  // 1) Bin: each point's cell, sorted by cell (then index), so each cell is one run.
  std::vector<Entry> entries(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    entries[i] = {cell_coordinate(points[i].x, cell_m), cell_coordinate(points[i].y, cell_m), i};
  }
  sort_by_cell(entries);
  std::vector<CellRun> cells;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (cells.empty() || cells.back().cx != entries[k].cx || cells.back().cy != entries[k].cy) {
      cells.push_back({entries[k].cx, entries[k].cy, k, k});
    }
    cells.back().end = k + 1;
  }

  // 2) Compare each cell with itself and with the half of its 8 neighbours that come after it
  // in the cells' order: (cx, cy + 1) and the column cx + 1, rows cy - 1 to cy + 1. Each pair
  // of neighbouring cells is visited once. The column's first cell is found by a pointer that
  // only moves forward, since the cells are sorted.
  PairCollector collector(points, radius_m);
  const auto compare_runs = [&](const CellRun& a, const CellRun& b) {
    for (std::size_t p = a.begin; p < a.end; ++p) {
      for (std::size_t q = b.begin; q < b.end; ++q)
        collector.test(entries[p].index, entries[q].index);
    }
  };
  std::size_t next_column = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const CellRun& cell = cells[c];
    for (std::size_t p = cell.begin; p < cell.end; ++p) {
      for (std::size_t q = p + 1; q < cell.end; ++q)
        collector.test(entries[p].index, entries[q].index);
    }
    if (c + 1 < cells.size() && cells[c + 1].cx == cell.cx && cells[c + 1].cy == cell.cy + 1) {
      compare_runs(cell, cells[c + 1]);
    }
    const std::int64_t column = cell.cx + 1;
    while (next_column < cells.size() &&
           before(cells[next_column].cx, cells[next_column].cy, column, cell.cy - 1)) {
      ++next_column;
    }
    for (std::size_t n = next_column;
         n < cells.size() && cells[n].cx == column && cells[n].cy <= cell.cy + 1; ++n) {
      compare_runs(cell, cells[n]);
    }
  }
  return std::move(collector).sorted();
}

}  // namespace uavca
