#include "scene/lane_fit.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "importers/street_lanes.hpp"

namespace polis {
namespace {

struct Projection {
  double distance = std::numeric_limits<double>::infinity();
  double lateral = 0;       // left of the way's direction
  glm::dvec2 tangent{0};
  bool beyond_end = false;  // the nearest point is an end of the way
  uint32_t near_node = 0;   // the way's node nearest to that point
  double to_near_node = 0;
};

Projection project(const OsmImportResult& streets, const StreetWay& way, glm::dvec2 p) {
  Projection best;
  for (std::size_t k = 0; k + 1 < way.nodes.size(); ++k) {
    const glm::dvec2 a = streets.street_nodes[way.nodes[k]].position;
    const glm::dvec2 b = streets.street_nodes[way.nodes[k + 1]].position;
    const glm::dvec2 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    if (len2 < 1e-6) continue;
    const double t_raw = glm::dot(p - a, ab) / len2;
    const double t = std::clamp(t_raw, 0.0, 1.0);
    const glm::dvec2 q = a + t * ab;
    const double d = glm::length(p - q);
    if (d >= best.distance) continue;
    best.distance = d;
    best.tangent = ab / std::sqrt(len2);
    best.lateral = glm::dot(p - q, glm::dvec2(-best.tangent.y, best.tangent.x));
    best.beyond_end = (k == 0 && t_raw < 0) || (k + 2 == way.nodes.size() && t_raw > 1);
    best.near_node = t < 0.5 ? way.nodes[k] : way.nodes[k + 1];
    best.to_near_node = glm::length(p - streets.street_nodes[best.near_node].position);
  }
  return best;
}

}  // namespace

LaneFit::LaneFit(const OsmImportResult& streets, const NetEdges& net)
    : m_streets(streets), m_net(net), m_junction_radius(streets.street_nodes.size(), 0.0) {
  for (uint32_t w = 0; w < streets.streets.size(); ++w) {
    const StreetWay& way = streets.streets[w];
    m_way_index.emplace(way.osm_id, w);
    if (!isVehicleRoad(way.road_class)) continue;
    for (uint32_t n : way.nodes)
      if (streets.street_nodes[n].way_count >= 2)
        m_junction_radius[n] = std::max(m_junction_radius[n], 0.5 * way.width_m);
  }
}

std::optional<double> LaneFit::add(const VehicleState& v) {
  const auto edge = m_net.edges.find(v.edge);
  if (v.edge.empty() || v.edge[0] == ':' || edge == m_net.edges.end()) {
    ++m_counts.in_junction;
    return std::nullopt;
  }
  const double h = v.heading_deg * M_PI / 180.0;
  const glm::dvec2 ahead(std::sin(h), std::cos(h));
  const StreetWay* way = nullptr;
  Projection at;
  for (int64_t id : edge->second.osm_ways) {
    const auto w = m_way_index.find(id);
    if (w == m_way_index.end()) continue;
    const Projection p = project(m_streets, m_streets.streets[w->second], v.centre);
    if (p.distance < at.distance) at = p, way = &m_streets.streets[w->second];
  }
  if (!way) {
    ++m_counts.unknown_way;
    return std::nullopt;
  }
  // A vehicle whose centre is within a junction's area (half the widest road there, plus the
  // half length by which its front is ahead) is turning, not following a lane.
  const double radius = m_junction_radius[at.near_node];
  if (at.beyond_end || (radius > 0 && at.to_near_node < radius + 0.5 * v.length_m)) {
    ++m_counts.in_junction;
    return std::nullopt;
  }
  const bool against = glm::dot(ahead, at.tangent) < 0;
  const std::optional<int> index = edge->second.roadLaneIndex(v.lane_index);
  const std::optional<double> lateral = index ? laneCentreLateral(*way, against, *index) : std::nullopt;
  if (!lateral) {
    ++m_counts.extra_lane;
    return std::nullopt;
  }
  const double d = std::abs(at.lateral - *lateral);
  m_distances.push_back(float(d));
  if (d > 1.0) {
    Off& off = m_off[v.edge];
    ++off.count;
    off.sum += d;
    off.way = uint32_t(way - m_streets.streets.data());
  }
  return d;
}

LaneFitReport LaneFit::report() const {
  LaneFitReport r = m_counts;
  r.measured = m_distances.size();
  if (m_distances.empty()) return r;
  std::vector<float> sorted = m_distances;
  std::sort(sorted.begin(), sorted.end());
  auto quantile = [&](double q) { return double(sorted[std::size_t(q * double(sorted.size() - 1))]); };
  r.median_m = quantile(0.5);
  r.p99_m = quantile(0.99);
  r.max_m = sorted.back();
  for (const auto& [edge, off] : m_off) {
    const StreetWay& way = m_streets.streets[off.way];
    const NetEdge& net = m_net.edges.at(edge);
    char why[256];
    std::snprintf(why, sizeof why, "way %lld %s: %d+%d lanes%s, %.1f m%s; SUMO: %d road lanes of %d, %.2f m, %s",
                  static_cast<long long>(way.osm_id), way.highway.c_str(), way.lanes_forward, way.lanes_backward,
                  way.lanes <= 1 ? " shared" : "", way.width_m, way.oneway != Oneway::No ? ", one way" : "",
                  net.roadLanes(), int(net.lanes.size()), net.lanes.empty() ? 0.0 : net.lanes.back().width_m,
                  net.spread.c_str());
    r.worst.push_back({edge, off.count, off.sum / double(off.count), why});
  }
  std::sort(r.worst.begin(), r.worst.end(), [](const OffLaneEdge& a, const OffLaneEdge& b) {
    return a.positions != b.positions ? a.positions > b.positions : a.edge < b.edge;
  });
  if (r.worst.size() > 20) r.worst.resize(20);
  return r;
}

NetworkAgreement LaneFit::agreement() const {
  NetworkAgreement a;
  a.joined_junctions = m_net.joined_junctions;
  for (const auto& [id, edge] : m_net.edges) {
    const int cars = edge.roadLanes();
    if (cars == 0 || edge.osm_ways.empty()) continue;
    const auto w = m_way_index.find(edge.osm_ways.front());
    if (w == m_way_index.end()) continue;
    const StreetWay& way = m_streets.streets[w->second];
    if (!isVehicleRoad(way.road_class)) continue;
    const LaneLayout l = layoutOf(way);
    const int ours = l.shared ? 1 : (edge.against_way ? l.backward : l.forward);
    ++a.edges;
    if (ours != cars) ++a.lane_count_differs;
  }
  return a;
}

}  // namespace polis
