#pragma once
// The scratch memory of planners' searches: one of each kind per thread, shared by every planner
// instance that runs on it. A planner instance serves one UAV, and a run of 10,000 UAVs holds
// 10,000 of them; each keeping its own search memory (a node table, a heap, an obstacle grid:
// a few hundred kilobytes once warm) cost gigabytes and made every re-plan touch cold memory.
// Planners on one thread never search at the same time, and the scratch holds no result
// between calls, so sharing it changes nothing a planner answers.
namespace uavca {

template <class Scratch>
[[nodiscard]] Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace uavca
