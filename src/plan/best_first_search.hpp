#pragma once
// A* over any search space that satisfies SearchSpace (after libMultiRobotPlanning's
// Environment contract, checked as a C++20 concept). The steps follow the textbook (Hart,
// Nilsson and Raphael 1968). The heuristic may be inadmissible (the thesis's are, by design),
// so a closed node is never re-opened: the first goal popped is the answer. The budget is a
// count of expanded nodes, not seconds, so results never depend on the machine's speed.
#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "plan/node_table.hpp"
#include "plan/planner.hpp"

namespace uavca {

template <class S>
concept SearchSpace = requires(const S& space, const typename S::State& state) {
  typename S::State;
  { space.key(state) } -> std::convertible_to<std::uint64_t>;
  { space.heuristic(state) } -> std::convertible_to<double>;
  { space.is_goal(state) } -> std::convertible_to<bool>;
  // Calls visit(successor, step_cost) for each successor, in a fixed order.
  space.for_each_successor(state, [](const typename S::State&, double) {});
};

enum class SearchOutcome { kFound, kExhausted, kBudgetExhausted };

// What a search planner reports of its search: a plan, or which kind of fallback.
[[nodiscard]] constexpr PlanStatus to_plan_status(SearchOutcome outcome) {
  switch (outcome) {
    case SearchOutcome::kFound:
      return PlanStatus::kPlanned;
    case SearchOutcome::kExhausted:
      return PlanStatus::kNoPath;
    case SearchOutcome::kBudgetExhausted:
      return PlanStatus::kBudgetExhausted;
  }
  return PlanStatus::kNoPath;
}

template <class State>
struct SearchResult {
  SearchOutcome outcome = SearchOutcome::kExhausted;
  // Start first, goal last. When no goal was reached: the path to the most promising expanded
  // node (each of its moves passed the validity checks): the one of least heuristic, or of
  // least `fallback_rank` for a space that ranks its fallbacks itself.
  std::vector<State> path;
  std::size_t nodes_expanded = 0;
};

// Ties in f go to the deeper node (larger g), as is usual for A* on grids: on the plateaus of
// equal f that Manhattan heuristics make, first-in-first-out would expand the plateau
// breadth-first. Remaining ties go first-in, first-out, so the result is deterministic.
struct OpenEntry {
  double f;
  double g;
  std::uint64_t order;
  std::size_t node;
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (g != o.g) return g < o.g;
    return order > o.order;
  }
};

// The memory of a search, kept by a planner between its searches so that a re-plan does not
// allocate (and fault in) fresh pages every decision step. Holds no result between calls.
template <class State>
struct SearchWorkspace {
  struct Node {
    State state;
    double g;
    std::int64_t parent;
  };
  std::vector<Node> nodes;
  std::vector<OpenEntry> open;  // a binary heap (std::push_heap / pop_heap, greater-than)
  NodeTable seen;
};

// How a space ranks the partial paths it would fall back on (less is better): by the
// heuristic unless it says otherwise (a space whose states cannot wait may prefer the path that
// stays valid the longest).
template <class S>
auto fallback_rank(const S& space, const typename S::State& state, double h) {
  if constexpr (requires { space.fallback_rank(state); }) {
    return space.fallback_rank(state);
  } else {
    return h;
  }
}

// Whether a space's search, out of budget with a goal already generated (but not yet popped: its
// f was not yet the least), returns the cheapest such goal rather than a partial path. A space
// opts in with `static constexpr bool kKeepsGeneratedGoal = true`: a whole checked path is
// better than a partial one, but the thesis's grid search keeps its printed behaviour.
template <class S>
constexpr bool keeps_generated_goal() {
  if constexpr (requires { S::kKeepsGeneratedGoal; }) {
    return S::kKeepsGeneratedGoal;
  } else {
    return false;
  }
}

template <SearchSpace S>
[[nodiscard]] SearchResult<typename S::State> best_first_search(
    const S& space, const typename S::State& start, std::size_t node_budget,
    SearchWorkspace<typename S::State>& work) {
  using State = typename S::State;
  auto& nodes = work.nodes;
  auto& open = work.open;
  auto& seen = work.seen;
  nodes.clear();
  open.clear();
  seen.clear();
  const auto push_open = [&](const OpenEntry& e) {
    open.push_back(e);
    std::push_heap(open.begin(), open.end(), std::greater<>());
  };

  SearchResult<State> result;
  std::uint64_t order = 0;
  std::size_t most_promising = 0;
  std::optional<std::size_t> cheapest_goal;  // generated, not popped (keeps_generated_goal)
  std::optional<decltype(fallback_rank(space, start, 0.0))> best_rank;
  const auto path_to = [&](std::size_t node) {
    for (std::int64_t i = std::int64_t(node); i >= 0; i = nodes[std::size_t(i)].parent) {
      result.path.push_back(nodes[std::size_t(i)].state);
    }
    std::reverse(result.path.begin(), result.path.end());
  };

  nodes.push_back({start, 0.0, -1});
  seen.at(space.key(start)).best_g = 0.0;
  push_open({space.heuristic(start), 0.0, order++, 0});

  while (!open.empty()) {
    // 1) take the open node of least f = g + h
    std::pop_heap(open.begin(), open.end(), std::greater<>());
    const OpenEntry top = open.back();
    open.pop_back();
    const State current = nodes[top.node].state;
    const double g = nodes[top.node].g;
    const std::uint64_t key = space.key(current);
    // 2) skip stale copies of a node already expanded
    {
      NodeTable::Entry& entry = seen.at(key);
      if (entry.closed) continue;
      entry.closed = true;
    }
    // 3) the goal: walk the parents back
    if (space.is_goal(current)) {
      result.outcome = SearchOutcome::kFound;
      path_to(top.node);
      return result;
    }
    if (result.nodes_expanded >= node_budget) {
      if (cheapest_goal) {
        result.outcome = SearchOutcome::kFound;
        path_to(*cheapest_goal);
        return result;
      }
      result.outcome = SearchOutcome::kBudgetExhausted;
      path_to(most_promising);
      return result;
    }
    if (top.node != 0) {
      const auto rank = fallback_rank(space, current, top.f - g);
      if (!best_rank || rank < *best_rank) {
        best_rank = rank;
        most_promising = top.node;
      }
    }
    // 4) expand: push each successor that improves on what is known of it
    ++result.nodes_expanded;
    space.for_each_successor(current, [&](const State& next, double step_cost) {
      NodeTable::Entry& entry = seen.at(space.key(next));
      const double next_g = g + step_cost;
      if (entry.closed || entry.best_g <= next_g) return;
      entry.best_g = next_g;
      nodes.push_back({next, next_g, std::int64_t(top.node)});
      if constexpr (keeps_generated_goal<S>()) {
        if (space.is_goal(next) && (!cheapest_goal || next_g < nodes[*cheapest_goal].g)) {
          cheapest_goal = nodes.size() - 1;
        }
      }
      push_open({next_g + space.heuristic(next), next_g, order++, nodes.size() - 1});
    });
  }
  result.outcome = SearchOutcome::kExhausted;
  path_to(most_promising);
  return result;
}

template <SearchSpace S>
[[nodiscard]] SearchResult<typename S::State> best_first_search(const S& space,
                                                                const typename S::State& start,
                                                                std::size_t node_budget) {
  SearchWorkspace<typename S::State> work;
  return best_first_search(space, start, node_budget, work);
}

}  // namespace uavca
