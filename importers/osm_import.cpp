#include "importers/osm_import.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <glm/common.hpp>
#include <limits>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <utility>

// GCC 12 misreads osmium's in-buffer object layout when inlining AreaBuilder::set_user (a
// known false positive of -Wstringop-overread); the strings are always NUL-terminated.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif
#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "importers/building_parts.hpp"
#include "importers/osm_building_handler.hpp"
#include "importers/osm_facade_tags.hpp"
#include "importers/osm_street_handler.hpp"
#include "importers/osm_furniture_handler.hpp"
#include "importers/osm_tree_handler.hpp"
#include "importers/osm_tags.hpp"

namespace polis {
namespace {

// Share of the progress range given to the first pass (relations only): it decodes the whole
// file but does almost nothing else, so it is the cheaper of the two.
constexpr double kFirstPassShare = 0.3;

using LocationIndex =
    osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
// Negative ids come from editor files (JOSM) that were never uploaded.
using LocationHandler = osmium::handler::NodeLocationsForWays<LocationIndex, LocationIndex>;
using BuildingManager = osmium::area::MultipolygonManager<osmium::area::Assembler>;

// Closed ways and multipolygons worth assembling: buildings and everything with a ground kind
// (areaKindOf decides the details; this only keeps the assembler off irrelevant objects).
osmium::TagsFilter areaFilter() {
  osmium::TagsFilter filter{false};
  filter.add_rule(false, "building", "no");
  filter.add_rule(true, "building");
  filter.add_rule(false, "building:part", "no");
  filter.add_rule(true, "building:part");
  for (const char* key : {"landuse", "natural", "leisure", "water", "area:highway"}) {
    filter.add_rule(true, key);
  }
  filter.add_rule(true, "waterway", "riverbank");
  filter.add_rule(true, "waterway", "dock");
  filter.add_rule(true, "amenity", "parking");
  filter.add_rule(true, "amenity", "grave_yard");
  filter.add_rule(true, "area", "yes");  // highway=pedestrian + area=yes and similar squares
  filter.add_rule(true, "highway", "pedestrian");  // pedestrian squares as multipolygons
  return filter;
}

// Reads `reader` buffer by buffer, giving each to `consume`. A reader error (truncated or
// corrupt data) ends the loop and is returned; data read up to then has been consumed.
template <typename Consume>
std::optional<std::string> readAll(osmium::io::Reader& reader, double progress_begin,
                                   double progress_end, const OsmImportOptions& options,
                                   Consume&& consume) {
  const double size = static_cast<double>(std::max<std::size_t>(reader.file_size(), 1));
  // Where a read stopped, for the warning: what was read, the last element and how far into
  // the file the reader had got (it reads ahead of the parser, so that is an upper bound).
  uint64_t elements = 0;
  osmium::item_type last_type = osmium::item_type::undefined;
  osmium::object_id_type last_id = 0;
  auto lost = [&](const char* what) {
    const std::size_t offset = reader.offset(), total = reader.file_size();
    std::string where = std::string(what) + " after " + std::to_string(elements) + " elements";
    if (last_type != osmium::item_type::undefined)
      where += " (the last read: " + std::string(osmium::item_type_to_name(last_type)) + " " +
               std::to_string(last_id) + ")";
    if (total > 0)
      where += ", the reader at byte " + std::to_string(offset) + " of " + std::to_string(total) +
               " (" + std::to_string(int(100.0 * double(total - std::min(offset, total)) / double(total))) +
               " % of the file not reached)";
    return where;
  };
  while (true) {
    osmium::memory::Buffer buffer;
    try {
      buffer = reader.read();
    } catch (const std::exception& e) {
      return std::string(e.what()) + "; " + lost("stopped");
    }
    if (!buffer) break;
    for (const osmium::OSMObject& object : buffer.select<osmium::OSMObject>()) {
      ++elements;
      last_type = object.type();
      last_id = object.id();
    }
    consume(buffer);
    if (options.progress) {
      const double share = std::min(1.0, static_cast<double>(reader.offset()) / size);
      options.progress(progress_begin + share * (progress_end - progress_begin));
    }
  }
  try {
    reader.close();
  } catch (const std::exception& e) {
    return std::string(e.what()) + "; " + lost("stopped at the end");
  }
  return std::nullopt;
}

// Outer member ways of building multipolygon relations, collected in the first pass.
class RelationOuterWays : public osmium::handler::Handler {
 public:
  void relation(const osmium::Relation& relation) {
    const char* type = relation.tags().get_value_by_key("type");
    if (!type || std::strcmp(type, "multipolygon") != 0 || !isBuildingOrPart(relation.tags())) {
      return;
    }
    for (const auto& member : relation.members()) {
      if (member.type() == osmium::item_type::way &&
          (std::strcmp(member.role(), "outer") == 0 || member.role()[0] == '\0')) {
        m_relation_of_way.emplace(member.ref(), relation.id());
      }
    }
  }

  // Removes outline ways that are also the outer ring of an imported building relation:
  // mappers sometimes tag both, and drawing both would put two volumes in one place.
  void removeDuplicateOutlines(std::vector<BuildingRecord>& buildings,
                               const OsmBuildingHandler& handler, Diagnostics& diagnostics) const {
    if (m_relation_of_way.empty()) return;
    std::unordered_set<int64_t> imported_relations;
    for (const auto& record : buildings) {
      if (record.osm_type == OsmType::Relation) imported_relations.insert(record.osm_id);
    }
    std::erase_if(buildings, [&](const BuildingRecord& record) {
      if (record.osm_type != OsmType::Way || record.is_part) return false;
      const auto it = m_relation_of_way.find(record.osm_id);
      if (it == m_relation_of_way.end() || !imported_relations.count(it->second)) return false;
      diagnostics.warn("duplicate-building", handler.where(true, record.osm_id),
                       "also the outer ring of building relation " + std::to_string(it->second) +
                           "; the relation is kept");
      return true;
    });
  }

 private:
  std::unordered_map<int64_t, int64_t> m_relation_of_way;
};

// Tile streaming (osm_stream.hpp): the bounds of every node read, and the hand-over of the
// buildings assembled since the last call.
class BuildingStreamer : public osmium::handler::Handler {
 public:
  BuildingStreamer(const OsmBuildingStream& stream, OsmBuildingHandler& handler)
      : m_stream(stream), m_handler(handler) {}

  void node(const osmium::Node& node) {
    if (m_stream && node.location().valid()) m_box.extend(node.location());
  }

  void handOver(bool last) {
    if (!m_stream) return;
    const std::vector<BuildingRecord>& built = m_handler.buildings();
    const std::optional<GeoPoint> origin = m_handler.origin();
    if ((built.size() == m_handed && !last) || (!origin && !last)) return;
    OsmBuildingBatch batch;
    batch.origin = origin.value_or(GeoPoint{});
    if (origin && m_box.valid()) {
      const LocalFrame frame(*origin);
      const osmium::Location lo = m_box.bottom_left(), hi = m_box.top_right();
      batch.node_bounds = {glm::dvec2(std::numeric_limits<double>::max()),
                           glm::dvec2(-std::numeric_limits<double>::max())};
      // Corners and edge midpoints: a lat/lon box is not a rectangle in the local frame.
      for (double t : {0.0, 0.5, 1.0})
        for (double u : {0.0, 0.5, 1.0}) {
          const glm::dvec2 p = frame.toLocal2d(lo.lat() + t * (hi.lat() - lo.lat()),
                                               lo.lon() + u * (hi.lon() - lo.lon()));
          batch.node_bounds.min = glm::min(batch.node_bounds.min, p);
          batch.node_bounds.max = glm::max(batch.node_bounds.max, p);
        }
    }
    batch.records = std::span<const BuildingRecord>(built.data() + m_handed, built.size() - m_handed);
    batch.last = last;
    m_handed = built.size();
    m_stream(batch);
  }

 private:
  const OsmBuildingStream& m_stream;
  OsmBuildingHandler& m_handler;
  osmium::Box m_box;
  std::size_t m_handed = 0;
};

}  // namespace

OsmImportResult importOsm(const std::filesystem::path& file,
                                   const OsmImportOptions& options, Diagnostics& diagnostics) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw OsmImportError(file, "no such file");

  const osmium::io::File input{file.string()};
  if (input.format() == osmium::io::file_format::unknown) {
    throw OsmImportError(file, "unknown file format (expected .osm, .osm.pbf, .osm.bz2, ...)");
  }
  const std::string label = file.filename().string();

  OsmImportResult result;
  auto onReaderError = [&](const std::string& message) {
    if (!result.truncated) {
      diagnostics.warn("truncated-input", label,
                       message + "; keeping the buildings read before the error");
    }
    result.truncated = true;
  };

  AreaProblemCollector problems(label, diagnostics);
  osmium::area::AssemblerConfig assembler_config;
  assembler_config.problem_reporter = &problems;
  // Roles that contradict the geometry are reported (the rings are still taken as the geometry
  // has them), so a mapper's inner/outer mix-up is said instead of drawn silently.
  assembler_config.check_roles = true;
  // An empty area still reaches the handler, which can then name the way or relation that failed.
  assembler_config.create_empty_areas = true;
  BuildingManager manager{assembler_config, areaFilter()};
  RelationOuterWays outer_ways;

  // Pass 1: multipolygon relations, so the manager knows which member ways to keep in pass 2.
  std::optional<GeoPoint> origin = options.origin;
  {
    std::unique_ptr<osmium::io::Reader> reader;
    try {
      reader = std::make_unique<osmium::io::Reader>(input, osmium::osm_entity_bits::relation);
      const osmium::io::Header header = reader->header();
      const osmium::Box box = header.box();
      if (!origin && box.valid()) {
        origin = GeoPoint{0.5 * (box.bottom_left().lat() + box.top_right().lat()),
                          0.5 * (box.bottom_left().lon() + box.top_right().lon()), 0.0};
      }
    } catch (const std::exception& e) {
      // Nothing readable at all: not an OSM file of the format its name claims.
      throw OsmImportError(file, std::string("cannot read OSM data: ") + e.what());
    }
    if (auto error = readAll(
            *reader, 0.0, kFirstPassShare, options,
            [&](osmium::memory::Buffer& buffer) { osmium::apply(buffer, manager, outer_ways); })) {
      onReaderError(*error);
    }
    manager.prepare_for_lookup();
  }

  // Pass 2: node locations, building ways and relation member ways; areas come out of the
  // manager's buffer into the same handler.
  OsmBuildingHandler handler(label, origin, problems, diagnostics);
  OsmStreetHandler streets(label, problems, diagnostics);
  OsmTreeHandler trees(label, diagnostics);
  OsmFurnitureHandler furniture;
  OsmFacadeHandler facades;  // entrances, shops and use tags for the facades
  {
    LocationIndex positive_ids;
    LocationIndex negative_ids;
    LocationHandler locations{positive_ids, negative_ids};
    // Missing nodes are reported per way by the handler instead of aborting the whole read.
    locations.ignore_errors();
    BuildingStreamer streamer(options.on_buildings, handler);
    auto areas = manager.handler([&](osmium::memory::Buffer&& buffer) {
      osmium::apply(buffer, handler, streets, facades);
    });

    std::optional<std::string> error;
    try {
      osmium::io::Reader reader{input,
                                osmium::osm_entity_bits::node | osmium::osm_entity_bits::way};
      error = readAll(reader, kFirstPassShare, 1.0, options, [&](osmium::memory::Buffer& buffer) {
        osmium::apply(buffer, locations, streamer, handler, streets, trees, furniture, facades,
                      areas);
        if (options.on_buildings) {
          // Streaming: this block's areas now, not when the manager's buffer fills.
          manager.flush_output();
          streamer.handOver(false);
        }
      });
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (error) onReaderError(*error);
    manager.flush_output();
    streamer.handOver(true);
  }

  manager.for_each_incomplete_relation([&](const osmium::relations::RelationHandle& relation) {
    diagnostics.warn("incomplete-relation", handler.where(false, relation->id()),
                     "member ways are missing from the input; skipped");
  });

  result.buildings = std::move(handler.buildings());
  outer_ways.removeDuplicateOutlines(result.buildings, handler, diagnostics);
  std::vector<BuildingRecord> replaced_outlines;
  result.outlines_replaced_by_parts =
      removeOutlinesReplacedByParts(result.buildings, &replaced_outlines);
  result.origin = handler.origin().value_or(streets.firstLocation().value_or(GeoPoint{}));
  facades.finish(LocalFrame(result.origin), result.buildings, replaced_outlines,
                 result.facade_counts);
  streets.finish(LocalFrame(result.origin), result);
  trees.finish(LocalFrame(result.origin), result.trees, result.tree_rows);
  furniture.finish(LocalFrame(result.origin), result.furniture);
  result.parse_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress) options.progress(1.0);
  return result;
}

std::string importSummary(const OsmImportResult& result, const Diagnostics& diagnostics) {
  std::size_t parts = 0;
  std::map<std::string, std::size_t> roof_shapes;
  for (const auto& record : result.buildings) {
    parts += record.is_part;
    ++roof_shapes[record.roof_shape.empty() ? "untagged" : record.roof_shape];
  }
  std::vector<std::pair<std::string, std::size_t>> shapes(roof_shapes.begin(), roof_shapes.end());
  std::stable_sort(shapes.begin(), shapes.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });

  char line[256];
  std::string out;
  std::snprintf(line, sizeof line, "buildings: %zu (parts %zu, outlines replaced by parts %zu)\n",
                result.buildings.size(), parts, result.outlines_replaced_by_parts);
  out += line;
  std::size_t signals = 0, crossings = 0;
  for (const auto& node : result.street_nodes) {
    signals += node.traffic_signals;
    crossings += node.crossing != CrossingKind::None;
  }
  std::snprintf(line, sizeof line,
                "streets: %zu ways, %zu nodes (%zu signals, %zu crossings); areas: %zu; "
                "waterways: %zu\n",
                result.streets.size(), result.street_nodes.size(), signals, crossings,
                result.areas.size(), result.waterways.size());
  out += line;
  out += facadeSummary(result.facade_counts);
  out += "roof shapes:";
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    out += (i == 0 ? " " : ", ") + shapes[i].first + " " + std::to_string(shapes[i].second);
  }
  out += "\n";
  std::snprintf(line, sizeof line, "origin: lat %.7f, lon %.7f\nparse: %.3f s%s\n",
                result.origin.lat_deg, result.origin.lon_deg, result.parse_seconds,
                result.truncated ? " (input truncated)" : "");
  out += line;
  out += "warnings: " + std::to_string(diagnostics.count()) + "\n";
  for (const auto& [kind, n] : diagnostics.countsByKind()) {
    out += "  " + kind + ": " + std::to_string(n) + "\n";
  }
  return out;
}

}  // namespace polis
