#pragma once
// Arc-length parametrised 2D polylines (local metres) for street centrelines: points at a
// distance along the line, tangents, and laterally offset sections for lanes and markings.
#include <glm/vec2.hpp>
#include <optional>
#include <vector>

namespace polis {

struct Polyline {
  std::vector<glm::dvec2> points;  // no two consecutive points closer than 1 mm
  std::vector<double> s;           // cumulative arc length at each point; s[0] = 0
  double length() const { return s.empty() ? 0.0 : s.back(); }
};

// Drops repeated points; fewer than 2 points left gives an empty polyline (length 0).
Polyline makePolyline(const std::vector<glm::dvec2>& points);

// Point and unit tangent at arc length `s` (clamped to [0, length]).
glm::dvec2 pointAt(const Polyline& line, double s);
glm::dvec2 tangentAt(const Polyline& line, double s);
// Unit vector to the left of `tangent`.
inline glm::dvec2 leftOf(glm::dvec2 tangent) { return {-tangent.y, tangent.x}; }

// The section [s0, s1] shifted `lateral` metres to the left (negative: right). Interior
// vertices use mitred normals (capped at 2x so hairpins do not shoot out); `s_out`, when
// given, receives the centreline arc length of each returned point.
std::vector<glm::dvec2> offsetSection(const Polyline& line, double s0, double s1, double lateral,
                                      std::vector<double>* s_out = nullptr);

// A sample along the line with the mitred left normal (length >= 1 at bends, so that points
// at `point + left * d` keep distance d from both adjoining segments).
struct LineFrame {
  double s = 0;
  glm::dvec2 point{0};
  glm::dvec2 left{0};
};
// Frames at every vertex and in between, no further apart than `max_step` (> 0).
std::vector<LineFrame> sampleFrames(const Polyline& line, double max_step);

// Splits [s0, s1] into pieces no longer than `max_length` (> 0) and returns the boundaries,
// s0 first and s1 last.
std::vector<double> splitRange(double s0, double s1, double max_length);

// Intersection of segments [a0, a1] and [b0, b1]: parameters (t along a, u along b) in [0, 1].
std::optional<glm::dvec2> segmentIntersection(glm::dvec2 a0, glm::dvec2 a1, glm::dvec2 b0,
                                              glm::dvec2 b1);

}  // namespace polis
