#include "importers/osm_tree_handler.hpp"

#include <cstring>
#include <utility>

#include "importers/tag_values.hpp"

namespace polis {
namespace {

bool isTag(const char* value, const char* wanted) {
  return value && std::strcmp(value, wanted) == 0;
}

// Heights beyond the tallest trees on record and girths beyond any trunk are mapping errors.
constexpr double kMaxTreeHeightM = 120;
constexpr double kMaxCircumferenceM = 40;

}  // namespace

OsmTreeHandler::OsmTreeHandler(std::string file_label, Diagnostics& diagnostics)
    : m_file_label(std::move(file_label)), m_diagnostics(diagnostics) {}

TreeTags OsmTreeHandler::tagsOf(const osmium::TagList& tags, const std::string& where) {
  TreeTags out;
  auto length = [&](const char* key, double max) -> std::optional<double> {
    const char* value = tags.get_value_by_key(key);
    if (!value) return std::nullopt;
    const std::optional<double> parsed = parseLength(value);
    if (!parsed) {
      m_diagnostics.warn("bad-tag", where, std::string(key) + "=\"" + value + "\" is not a length");
      return std::nullopt;
    }
    if (*parsed <= 0 || *parsed > max) {
      m_diagnostics.warn("implausible-tag", where,
                         std::string(key) + "=\"" + value + "\" is out of range; ignored");
      return std::nullopt;
    }
    return parsed;
  };
  out.height_m = length("height", kMaxTreeHeightM);
  out.circumference_m = length("circumference", kMaxCircumferenceM);
  const char* leaf = tags.get_value_by_key("leaf_type");
  if (isTag(leaf, "broadleaved")) out.leaf_type = LeafType::Broadleaved;
  if (isTag(leaf, "needleleaved")) out.leaf_type = LeafType::Needleleaved;
  if (const char* genus = tags.get_value_by_key("genus")) {
    out.genus = genus;
  } else if (const char* species = tags.get_value_by_key("species")) {
    // A binomial starts with its genus: "Pinus sylvestris" -> "Pinus".
    const std::string s = species;
    out.genus = s.substr(0, s.find(' '));
  }
  return out;
}

void OsmTreeHandler::node(const osmium::Node& node) {
  if (!isTag(node.tags().get_value_by_key("natural"), "tree")) return;
  if (!node.location().valid()) return;
  TreeRecord tree;
  tree.osm_id = node.id();
  tree.position = {node.location().lat(), node.location().lon()};
  tree.tags = tagsOf(node.tags(), m_file_label + " node " + std::to_string(node.id()));
  m_trees.push_back(std::move(tree));
}

void OsmTreeHandler::way(const osmium::Way& way) {
  if (!isTag(way.tags().get_value_by_key("natural"), "tree_row")) return;
  const std::string where = m_file_label + " way " + std::to_string(way.id());
  TreeRowRecord row;
  row.osm_id = way.id();
  for (const osmium::NodeRef& ref : way.nodes()) {
    if (!ref.location().valid()) {
      m_diagnostics.warn("missing-nodes", where, "tree row has nodes without locations; skipped");
      return;
    }
    row.points.push_back({ref.location().lat(), ref.location().lon()});
  }
  if (row.points.size() < 2) {
    m_diagnostics.warn("bad-geometry", where, "tree row with fewer than 2 nodes; skipped");
    return;
  }
  row.tags = tagsOf(way.tags(), where);
  m_rows.push_back(std::move(row));
}

void OsmTreeHandler::finish(const LocalFrame& frame, std::vector<TreeRecord>& trees,
                            std::vector<TreeRowRecord>& rows) {
  for (TreeRecord& tree : m_trees) tree.position = frame.toLocal2d(tree.position.x, tree.position.y);
  for (TreeRowRecord& row : m_rows)
    for (glm::dvec2& p : row.points) p = frame.toLocal2d(p.x, p.y);
  trees = std::move(m_trees);
  rows = std::move(m_rows);
}

}  // namespace polis
