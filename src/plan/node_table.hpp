#pragma once
// What a search knows of each node it has seen, by 64-bit key: the cheapest g found and whether
// it is closed. Open addressing with linear probing: searches touch thousands of nodes per
// decision, and std::unordered_map's node allocations were most of a re-plan's time. clear()
// is O(1) (a generation count), so one table serves every search of a planner.
#include <cstdint>
#include <limits>
#include <vector>

namespace uavca {

class NodeTable {
 public:
  struct Entry {
    std::uint64_t key = 0;
    double best_g = std::numeric_limits<double>::infinity();
    std::uint32_t generation = 0;  // the entry is in use only in its own generation
    bool closed = false;
  };

  explicit NodeTable(std::size_t expected = 1024) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.resize(capacity);
  }

  // Forgets every entry.
  void clear() {
    size_ = 0;
    if (++generation_ == 0) {  // wrapped: stale entries could look current again
      slots_.assign(slots_.size(), Entry{});
      generation_ = 1;
    }
  }

  // The entry for `key`, created (open, g infinite) if new. The reference is valid until the
  // next call.
  Entry& at(std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Entry& e = probe(slots_, key, generation_);
    if (e.generation != generation_) {
      e = {key, std::numeric_limits<double>::infinity(), generation_, false};
      ++size_;
    }
    return e;
  }

 private:
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return std::size_t(k);
  }

  static Entry& probe(std::vector<Entry>& slots, std::uint64_t key, std::uint32_t generation) {
    const std::size_t mask = slots.size() - 1;
    std::size_t i = hash(key) & mask;
    while (slots[i].generation == generation && slots[i].key != key) i = (i + 1) & mask;
    return slots[i];
  }

  void grow() {
    std::vector<Entry> bigger(slots_.size() * 2);
    for (const Entry& e : slots_) {
      if (e.generation == generation_) probe(bigger, e.key, generation_) = e;
    }
    slots_.swap(bigger);
  }

  std::vector<Entry> slots_;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 1;
};

}  // namespace uavca
