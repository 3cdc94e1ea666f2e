#pragma once
// What a search knows of each node it has seen, by 64-bit key: the cheapest g found and whether
// it is closed. Open addressing with linear probing: searches touch thousands of nodes per
// decision, and std::unordered_map's node allocations were most of a re-plan's time.
#include <cstdint>
#include <limits>
#include <vector>

namespace uavca {

class NodeTable {
 public:
  struct Entry {
    std::uint64_t key = kEmpty;
    double best_g = std::numeric_limits<double>::infinity();
    bool closed = false;
  };

  explicit NodeTable(std::size_t expected) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.resize(capacity);
  }

  // The entry for `key`, created (open, g infinite) if new. The reference is valid until the
  // next call.
  Entry& at(std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    Entry& e = probe(slots_, key);
    if (e.key == kEmpty) {
      e.key = key;
      ++size_;
    }
    return e;
  }

  [[nodiscard]] bool is_closed(std::uint64_t key) const {
    const Entry& e = probe(slots_, key);
    return e.key == key && e.closed;
  }

 private:
  static constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();

  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return std::size_t(k);
  }

  template <class Slots>
  static auto probe(Slots& slots, std::uint64_t key) -> decltype(slots[0]) {
    const std::size_t mask = slots.size() - 1;
    std::size_t i = hash(key) & mask;
    while (slots[i].key != kEmpty && slots[i].key != key) i = (i + 1) & mask;
    return slots[i];
  }

  void grow() {
    std::vector<Entry> bigger(slots_.size() * 2);
    for (const Entry& e : slots_) {
      if (e.key != kEmpty) probe(bigger, e.key) = e;
    }
    slots_.swap(bigger);
  }

  std::vector<Entry> slots_;
  std::size_t size_ = 0;
};

}  // namespace uavca
