#include "traffic/net_edges.hpp"

#include <charconv>
#include <cstring>

#include <expat.h>
#include <zlib.h>

namespace polis {
namespace fs = std::filesystem;
namespace {

const char* attribute(const XML_Char** attrs, const char* name) {
  for (int i = 0; attrs[i]; i += 2)
    if (std::strcmp(attrs[i], name) == 0) return attrs[i + 1];
  return nullptr;
}

bool hasWord(const char* list, std::string_view word) {
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == word) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

std::vector<glm::dvec2> parseShape(const char* text, std::vector<double>& heights) {
  std::vector<glm::dvec2> points;
  const char* p = text;
  const char* end = text + std::strlen(text);
  while (p < end) {
    glm::dvec2 v;
    auto [x_end, ex] = std::from_chars(p, end, v.x);
    if (ex != std::errc() || x_end >= end || *x_end != ',') break;
    auto [y_end, ey] = std::from_chars(x_end + 1, end, v.y);
    if (ey != std::errc()) break;
    points.push_back(v);
    p = y_end;
    if (p < end && *p == ',') {
      double z = 0;
      const auto [z_end, ez] = std::from_chars(p + 1, end, z);
      if (ez == std::errc()) heights.push_back(z), p = z_end;
    }
    while (p < end && *p != ' ') ++p;
    while (p < end && *p == ' ') ++p;
  }
  return points;
}

std::vector<int64_t> parseIds(const char* text) {
  std::vector<int64_t> ids;
  const char* p = text;
  const char* end = text + std::strlen(text);
  while (p < end) {
    int64_t id = 0;
    auto [next, ec] = std::from_chars(p, end, id);
    if (ec == std::errc()) ids.push_back(id);
    p = next;
    while (p < end && *p != ' ') ++p;  // an id netconvert made up ("123#2" keeps 123)
    while (p < end && *p == ' ') ++p;
  }
  return ids;
}

struct Parser {
  NetEdges net;
  NetEdge* edge = nullptr;  // the normal edge being read
  NetLane* lane = nullptr;
};

void onStart(void* data, const XML_Char* name, const XML_Char** attrs) {
  auto& p = *static_cast<Parser*>(data);
  if (std::strcmp(name, "edge") == 0) {
    p.edge = nullptr;
    p.lane = nullptr;
    const char* id = attribute(attrs, "id");
    const char* function = attribute(attrs, "function");
    if (!id || (function && std::strcmp(function, "normal") != 0)) return;
    NetEdge& e = p.net.edges[id];
    e.id = id;
    e.against_way = id[0] == '-';
    if (const char* spread = attribute(attrs, "spreadType")) e.spread = spread;
    p.edge = &e;
  } else if (std::strcmp(name, "lane") == 0 && p.edge) {
    NetLane lane;
    if (const char* id = attribute(attrs, "id")) lane.id = id;
    if (const char* allow = attribute(attrs, "allow"))
      lane.road = hasWord(allow, "passenger") || hasWord(allow, "bus") || hasWord(allow, "delivery");
    if (const char* disallow = attribute(attrs, "disallow"))
      lane.road = !hasWord(disallow, "passenger") || !hasWord(disallow, "bus");
    if (const char* width = attribute(attrs, "width")) {
      double w = 0;
      if (std::from_chars(width, width + std::strlen(width), w).ec == std::errc() && w > 0) lane.width_m = w;
    }
    if (const char* shape = attribute(attrs, "shape")) lane.shape = parseShape(shape, lane.shape_z);
    if (lane.shape_z.size() != lane.shape.size()) lane.shape_z.clear();
    p.edge->lanes.push_back(std::move(lane));
    p.lane = &p.edge->lanes.back();
  } else if (std::strcmp(name, "param") == 0 && p.edge && p.edge->osm_ways.empty()) {
    const char* key = attribute(attrs, "key");
    const char* value = attribute(attrs, "value");
    if (key && value && std::strcmp(key, "origId") == 0) p.edge->osm_ways = parseIds(value);
  } else if (std::strcmp(name, "junction") == 0) {
    const char* id = attribute(attrs, "id");
    if (id && (std::strncmp(id, "cluster", 7) == 0 || std::strncmp(id, "joined", 6) == 0)) ++p.net.joined_junctions;
  }
}

void onEnd(void* data, const XML_Char* name) {
  auto& p = *static_cast<Parser*>(data);
  if (std::strcmp(name, "edge") == 0) p.edge = nullptr;
}

}  // namespace

int NetEdge::roadLanes() const {
  int n = 0;
  for (const NetLane& l : lanes) n += l.road ? 1 : 0;
  return n;
}

std::optional<int> NetEdge::roadLaneIndex(int lane_index) const {
  if (lane_index < 0 || lane_index >= int(lanes.size()) || !lanes[lane_index].road) return std::nullopt;
  int index = 0;
  for (int i = 0; i < lane_index; ++i) index += lanes[i].road ? 1 : 0;
  return index;
}

std::optional<NetEdges> readNetEdges(const fs::path& net_file, std::string& error) {
  gzFile in = gzopen(net_file.c_str(), "rb");  // reads plain files too
  if (!in) {
    error = net_file.string() + ": cannot open";
    return std::nullopt;
  }
  Parser p;
  XML_Parser parser = XML_ParserCreate(nullptr);
  XML_SetUserData(parser, &p);
  XML_SetElementHandler(parser, onStart, onEnd);
  std::vector<char> buffer(1 << 16);
  bool ok = true;
  for (;;) {
    const int n = gzread(in, buffer.data(), unsigned(buffer.size()));
    if (n < 0) {
      error = net_file.string() + ": read error";
      ok = false;
      break;
    }
    if (XML_Parse(parser, buffer.data(), n, n == 0) == XML_STATUS_ERROR) {
      error = net_file.string() + ":" + std::to_string(XML_GetCurrentLineNumber(parser)) + ":" +
              std::to_string(XML_GetCurrentColumnNumber(parser)) + ": " +
              XML_ErrorString(XML_GetErrorCode(parser));
      ok = false;
      break;
    }
    if (n == 0) break;
  }
  XML_ParserFree(parser);
  gzclose(in);
  if (!ok) return std::nullopt;
  if (p.net.edges.empty()) {
    error = net_file.string() + ": no edges (not a SUMO network)";
    return std::nullopt;
  }
  return std::move(p.net);
}

}  // namespace polis
