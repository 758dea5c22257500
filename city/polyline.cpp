#include "city/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace polis {
namespace {

constexpr double kMinSegmentM = 1e-3;
// Mitre length cap: beyond this a sharp bend gets a shorter (bevel-like) offset.
constexpr double kMaxMiterScale = 2.0;

// Index of the segment containing arc length s (clamped).
std::size_t segmentAt(const Polyline& line, double s) {
  const auto it = std::upper_bound(line.s.begin(), line.s.end(), s);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - line.s.begin() - 1, 0));
  return std::min(i, line.points.size() - 2);
}

glm::dvec2 segmentDirection(const Polyline& line, std::size_t i) {
  return (line.points[i + 1] - line.points[i]) / (line.s[i + 1] - line.s[i]);
}

// Mitred left normal at interior vertex i.
glm::dvec2 vertexNormal(const Polyline& line, std::size_t i) {
  const glm::dvec2 n0 = leftOf(segmentDirection(line, i - 1));
  const glm::dvec2 n1 = leftOf(segmentDirection(line, i));
  glm::dvec2 n = n0 + n1;
  const double len = glm::length(n);
  // Opposite directions (a spike): fall back to the incoming normal.
  n = len < 1e-9 ? n0 : n / len;
  const double cos_half = std::max(glm::dot(n, n0), 1.0 / kMaxMiterScale);
  return n / cos_half;
}

}  // namespace

Polyline makePolyline(const std::vector<glm::dvec2>& points) {
  Polyline line;
  line.points.reserve(points.size());
  line.s.reserve(points.size());
  for (const auto& p : points) {
    if (!line.points.empty()) {
      const double d = glm::length(p - line.points.back());
      if (d < kMinSegmentM) continue;
      line.s.push_back(line.s.back() + d);
    } else {
      line.s.push_back(0.0);
    }
    line.points.push_back(p);
  }
  if (line.points.size() < 2) return {};
  return line;
}

glm::dvec2 pointAt(const Polyline& line, double s) {
  if (line.points.size() < 2) return line.points.empty() ? glm::dvec2(0) : line.points.front();
  s = std::clamp(s, 0.0, line.length());
  const std::size_t i = segmentAt(line, s);
  return line.points[i] + segmentDirection(line, i) * (s - line.s[i]);
}

glm::dvec2 tangentAt(const Polyline& line, double s) {
  if (line.points.size() < 2) return {1, 0};
  return segmentDirection(line, segmentAt(line, std::clamp(s, 0.0, line.length())));
}

std::vector<glm::dvec2> offsetSection(const Polyline& line, double s0, double s1, double lateral,
                                      std::vector<double>* s_out) {
  std::vector<glm::dvec2> out;
  if (s_out) s_out->clear();
  if (line.points.size() < 2) return out;
  s0 = std::clamp(s0, 0.0, line.length());
  s1 = std::clamp(s1, 0.0, line.length());
  if (s1 <= s0) return out;
  auto emit = [&](glm::dvec2 p, double s) {
    out.push_back(p);
    if (s_out) s_out->push_back(s);
  };
  const std::size_t first = segmentAt(line, s0);
  emit(pointAt(line, s0) + leftOf(segmentDirection(line, first)) * lateral, s0);
  for (std::size_t i = first + 1; i + 1 < line.points.size() && line.s[i] < s1; ++i) {
    if (line.s[i] <= s0) continue;
    emit(line.points[i] + vertexNormal(line, i) * lateral, line.s[i]);
  }
  emit(pointAt(line, s1) + leftOf(segmentDirection(line, segmentAt(line, s1))) * lateral, s1);
  return out;
}

std::vector<LineFrame> sampleFrames(const Polyline& line, double max_step) {
  std::vector<LineFrame> frames;
  const std::size_t n = line.points.size();
  if (n < 2) return frames;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const glm::dvec2 left = leftOf(segmentDirection(line, i));
    frames.push_back({line.s[i], line.points[i], i == 0 ? left : vertexNormal(line, i)});
    const auto cuts = splitRange(line.s[i], line.s[i + 1], max_step);
    for (std::size_t k = 1; k + 1 < cuts.size(); ++k) {
      frames.push_back({cuts[k], pointAt(line, cuts[k]), left});
    }
  }
  frames.push_back({line.s[n - 1], line.points[n - 1], leftOf(segmentDirection(line, n - 2))});
  return frames;
}

std::vector<double> splitRange(double s0, double s1, double max_length) {
  std::vector<double> out{s0};
  if (s1 <= s0) return out;
  const auto pieces = static_cast<int>(std::ceil((s1 - s0) / std::max(max_length, 1e-3)));
  for (int i = 1; i < pieces; ++i) out.push_back(s0 + (s1 - s0) * i / pieces);
  out.push_back(s1);
  return out;
}

std::optional<glm::dvec2> segmentIntersection(glm::dvec2 a0, glm::dvec2 a1, glm::dvec2 b0,
                                              glm::dvec2 b1) {
  const glm::dvec2 r = a1 - a0;
  const glm::dvec2 q = b1 - b0;
  const double denom = r.x * q.y - r.y * q.x;
  if (std::abs(denom) < 1e-12) return std::nullopt;  // parallel
  const glm::dvec2 w = b0 - a0;
  const double t = (w.x * q.y - w.y * q.x) / denom;
  const double u = (w.x * r.y - w.y * r.x) / denom;
  if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
  return glm::dvec2(t, u);
}

}  // namespace polis
