#include "planners/dijkstra/dijkstra_params.hpp"

namespace uavca {

const ParamTable<DijkstraParams>& DijkstraParams::table() {
  static const ParamTable<DijkstraParams> table =
      ParamTable<DijkstraParams>().add(AstarParams::search_table(), "dijkstra.");
  return table;
}

}  // namespace uavca
