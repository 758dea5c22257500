#include "city/street_graph.hpp"

#include <algorithm>

namespace polis {

StreetGraph buildStreetGraph(const std::vector<StreetWay>& streets, std::size_t node_count) {
  StreetGraph graph;
  graph.offsets.assign(node_count + 1, 0);
  graph.road_degree.assign(node_count, 0);
  graph.road_half_width_m.assign(node_count, 0.0f);
  auto valid = [node_count](const StreetWay& way) {
    return std::all_of(way.nodes.begin(), way.nodes.end(),
                       [node_count](uint32_t n) { return n < node_count; });
  };
  for (const auto& way : streets) {
    if (!valid(way)) continue;
    for (uint32_t n : way.nodes) ++graph.offsets[n + 1];
  }
  for (std::size_t i = 0; i < node_count; ++i) graph.offsets[i + 1] += graph.offsets[i];
  graph.incidences.resize(graph.offsets[node_count]);
  std::vector<uint32_t> fill(graph.offsets.begin(), graph.offsets.end() - 1);
  for (uint32_t w = 0; w < streets.size(); ++w) {
    const StreetWay& way = streets[w];
    if (!valid(way)) continue;
    const bool road = isVehicleRoad(way.road_class) && !way.tunnel;
    for (uint32_t i = 0; i < way.nodes.size(); ++i) {
      const uint32_t n = way.nodes[i];
      graph.incidences[fill[n]++] = {w, i};
      if (!road) continue;
      // A closed way's first and last node are one node with two segment ends.
      const bool end = i == 0 || i + 1 == way.nodes.size();
      const int ends = end ? 1 : 2;
      graph.road_degree[n] = static_cast<uint8_t>(std::min(255, graph.road_degree[n] + ends));
      graph.road_half_width_m[n] =
          std::max(graph.road_half_width_m[n], static_cast<float>(way.width_m * 0.5));
    }
  }
  return graph;
}

}  // namespace polis
