#include "city/height_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "city/building_spec.hpp"

namespace polis {

namespace {

uint64_t mixId(int64_t id) {
  uint64_t z = static_cast<uint64_t>(id) * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double ringArea(const Ring& ring) {
  double a = 0;
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

double weightedMedian(std::vector<std::pair<double, double>>& value_weight) {
  std::sort(value_weight.begin(), value_weight.end());
  double total = 0;
  for (const auto& [v, w] : value_weight) total += w;
  double acc = 0;
  for (const auto& [v, w] : value_weight) {
    acc += w;
    if (acc >= 0.5 * total) return v;
  }
  return value_weight.back().first;
}

}  // namespace

std::optional<double> taggedTotalHeight(const BuildingRecord& r) {
  if (r.height_m && *r.height_m > 0) return *r.height_m;
  if (r.levels && *r.levels > 0) {
    double h = *r.levels * kLevelHeightM;
    if (r.roof_levels) h += *r.roof_levels * kLevelHeightM;
    else if (r.roof_height_m) h += *r.roof_height_m;
    return h;
  }
  return std::nullopt;
}

HeightSample heightSample(const BuildingRecord& r) {
  HeightSample s;
  s.id = r.osm_id * 2 + (r.osm_type == OsmType::Relation);
  s.type = r.building_type;
  glm::dvec2 weighted{0};
  double area_sum = 0;
  for (const auto& poly : r.polygons) {
    // Area-weighted vertex mean is enough for a neighbourhood query point.
    const double a = std::abs(ringArea(poly.outer));
    glm::dvec2 mean{0};
    for (const auto& p : poly.outer) mean += p;
    if (!poly.outer.empty()) mean /= static_cast<double>(poly.outer.size());
    weighted += mean * std::max(a, 1e-6);
    area_sum += std::max(a, 1e-6);
    double holes = 0;
    for (const auto& h : poly.holes) holes += std::abs(ringArea(h));
    s.footprint_m2 += std::max(0.0, a - holes);
  }
  if (area_sum > 0) s.centroid = weighted / area_sum;
  return s;
}

std::pair<double, double> heightRangeForType(const std::string& type) {
  if (type == "garage" || type == "garages" || type == "carport" || type == "shed" || type == "hut" ||
      type == "kiosk" || type == "toilets")
    return {2.2, 6};
  if (type == "house" || type == "detached" || type == "semidetached_house" || type == "bungalow")
    return {3, 16};
  if (type == "church" || type == "cathedral" || type == "tower") return {6, 160};
  return {2.5, 120};
}

HeightEstimator::HeightEstimator(std::vector<HeightSample> known, std::vector<double> heights_m,
                                 HeightEstimatorOptions options)
    : m_known(std::move(known)), m_heights(std::move(heights_m)), m_options(options),
      m_cell_m(options.radius_m) {
  m_grid.reserve(m_known.size());
  for (uint32_t i = 0; i < m_known.size(); ++i) {
    const long cx = static_cast<long>(std::floor(m_known[i].centroid.x / m_cell_m));
    const long cy = static_cast<long>(std::floor(m_known[i].centroid.y / m_cell_m));
    m_grid.emplace_back(cellKey(cx, cy), i);
  }
  std::sort(m_grid.begin(), m_grid.end());
}

long HeightEstimator::cellKey(long cx, long cy) const { return cx * 1000003L + cy; }

double HeightEstimator::estimate(const HeightSample& q) const {
  std::vector<std::pair<double, double>> candidates;  // (distance, index)
  for (double radius = m_options.radius_m; radius <= 8 * m_options.radius_m; radius *= 2) {
    candidates.clear();
    const long reach = static_cast<long>(std::ceil(radius / m_cell_m));
    const long qx = static_cast<long>(std::floor(q.centroid.x / m_cell_m));
    const long qy = static_cast<long>(std::floor(q.centroid.y / m_cell_m));
    for (long cx = qx - reach; cx <= qx + reach; ++cx)
      for (long cy = qy - reach; cy <= qy + reach; ++cy) {
        const long key = cellKey(cx, cy);
        auto it = std::lower_bound(m_grid.begin(), m_grid.end(), std::make_pair(key, 0u));
        for (; it != m_grid.end() && it->first == key; ++it) {
          const HeightSample& k = m_known[it->second];
          if (k.id == q.id) continue;
          const double d = glm::length(k.centroid - q.centroid);
          if (d <= radius) candidates.emplace_back(d, it->second);
        }
      }
    if (candidates.size() >= m_options.min_neighbours) break;
  }

  const auto [lo, hi] = heightRangeForType(q.type);
  double h;
  if (candidates.empty()) {
    h = defaultHeightForType(q.type);
  } else {
    std::sort(candidates.begin(), candidates.end());
    // At least one neighbour stays: max_neighbours 0 would leave the median nothing to take.
    candidates.resize(std::min(candidates.size(), std::max<std::size_t>(m_options.max_neighbours, 1)));
    std::vector<std::pair<double, double>> value_weight;
    value_weight.reserve(candidates.size());
    const double q_area = std::max(q.footprint_m2, 1.0);
    for (const auto& [d, idx] : candidates) {
      const HeightSample& k = m_known[static_cast<size_t>(idx)];
      // Near neighbours, the same type and a similar footprint say most about a building:
      // a garage next to apartments is not as tall as they are.
      double w = 1.0 / (1.0 + (d / 40.0) * (d / 40.0));
      if (k.type == q.type) w *= 3.0;
      const double size_ratio = std::abs(std::log(std::max(k.footprint_m2, 1.0) / q_area));
      w *= std::exp(-0.7 * size_ratio);
      value_weight.emplace_back(m_heights[static_cast<size_t>(idx)], w);
    }
    h = weightedMedian(value_weight);
  }
  if (m_options.storey_jitter) {
    // -1, 0 or +1 storey, half of the buildings unchanged: variety without drifting the mean.
    const uint64_t r = mixId(q.id) % 4;
    h += (r == 0 ? -kLevelHeightM : r == 1 ? kLevelHeightM : 0.0);
  }
  return std::clamp(h, lo, hi);
}

std::size_t estimateMissingHeights(std::vector<BuildingRecord>& records,
                                   HeightEstimatorOptions options) {
  std::vector<HeightSample> known;
  std::vector<double> heights;
  std::vector<size_t> missing;
  for (size_t i = 0; i < records.size(); ++i) {
    if (auto h = taggedTotalHeight(records[i])) {
      known.push_back(heightSample(records[i]));
      heights.push_back(*h);
    } else {
      missing.push_back(i);
    }
  }
  if (missing.empty()) return 0;
  HeightEstimator estimator(std::move(known), std::move(heights), options);
  for (size_t i : missing) {
    records[i].height_m = estimatedHeight(estimator, records[i]);
  }
  return missing.size();
}

double estimatedHeight(const HeightEstimator& estimator, const BuildingRecord& r) {
  double h = estimator.estimate(heightSample(r));
  // An estimate must not bury a tagged base (min_height) or roof.
  if (r.min_height_m) h = std::max(h, *r.min_height_m + kLevelHeightM);
  if (r.roof_height_m) h = std::max(h, *r.roof_height_m + kLevelHeightM);
  return h;
}

}  // namespace polis
