#pragma once
// Trees mapped in OSM (natural=tree nodes, natural=tree_row ways) as records in the local frame.
// city/vegetation turns them, and forest areas, into placed tree instances.
#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
#include <string>
#include <vector>

namespace polis {

enum class LeafType : uint8_t { Unknown, Broadleaved, Needleleaved };

// What the tags say about a tree; a tree row's tags apply to every tree in it.
struct TreeTags {
  std::optional<double> height_m;         // height=*
  std::optional<double> circumference_m;  // circumference=* (trunk, at breast height)
  LeafType leaf_type = LeafType::Unknown;  // leaf_type=broadleaved|needleleaved
  std::string genus;                       // genus=* (e.g. "Pinus"), or from species=*
};

struct TreeRecord {
  int64_t osm_id = 0;
  glm::dvec2 position{0};  // local metres
  TreeTags tags;
};

struct TreeRowRecord {
  int64_t osm_id = 0;
  std::vector<glm::dvec2> points;  // local metres, >= 2
  TreeTags tags;
};

}  // namespace polis
