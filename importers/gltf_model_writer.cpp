// ModelMesh -> glTF 2.0 text, for the models Polis authors itself (assets/furniture/). Colours
// become materials (one primitive per distinct colour, baseColorFactor linear as glTF defines
// it), which is what loadGltfModel reads back: every viewer shows the same colours.
#include <tiny_gltf.h>

#include <cstring>
#include <glm/common.hpp>
#include <map>
#include <sstream>
#include <tuple>

#include "importers/gltf_model.hpp"
#include "importers/gltf_writing.hpp"

namespace polis {
namespace {

using gltf_writing::appendBytes;
using gltf_writing::addBufferAccessor;

using ColourKey = std::tuple<float, float, float>;

}  // namespace

std::string modelMeshGltf(const ModelMesh& mesh, std::string_view name,
                          std::string_view generator) {
  // Triangles grouped by the colour of their first corner, groups in first-seen order.
  std::vector<ColourKey> colours;
  std::map<ColourKey, std::size_t> group_of;
  std::vector<std::vector<uint32_t>> groups;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 c = mesh.colours[mesh.indices[t]];
    const ColourKey key{c.x, c.y, c.z};
    auto [it, added] = group_of.try_emplace(key, groups.size());
    if (added) {
      colours.push_back(key);
      groups.emplace_back();
    }
    groups[it->second].insert(groups[it->second].end(), mesh.indices.begin() + t,
                              mesh.indices.begin() + t + 3);
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string(generator);
  model.buffers.emplace_back();
  std::vector<unsigned char>& bytes = model.buffers[0].data;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = std::string(name);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    // The group's own vertices, renumbered in first-use order.
    std::map<uint32_t, uint32_t> local;
    std::vector<uint32_t> used, indices;
    for (uint32_t i : groups[g]) {
      auto [it, added] = local.try_emplace(i, static_cast<uint32_t>(used.size()));
      if (added) used.push_back(i);
      indices.push_back(it->second);
    }
    const std::size_t n = used.size(), start = bytes.size();
    glm::vec3 lo = mesh.positions[used[0]], hi = lo;
    for (uint32_t i : used) {
      const glm::vec3 p = mesh.positions[i];
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      for (int c = 0; c < 3; ++c) appendBytes(bytes, p[c]);
    }
    for (uint32_t i : used)
      for (int c = 0; c < 3; ++c) appendBytes(bytes, mesh.normals[i][c]);
    for (uint32_t i : indices) appendBytes(bytes, i);
    const int positions = addBufferAccessor(model, start, 12 * n, TINYGLTF_TARGET_ARRAY_BUFFER,
                                      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    // glTF requires POSITION bounds.
    model.accessors[positions].minValues = {lo.x, lo.y, lo.z};
    model.accessors[positions].maxValues = {hi.x, hi.y, hi.z};
    const int normals = addBufferAccessor(model, start + 12 * n, 12 * n, TINYGLTF_TARGET_ARRAY_BUFFER,
                                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    const int index_accessor =
        addBufferAccessor(model, start + 24 * n, 4 * indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

    tinygltf::Material material;
    material.name = std::string(name) + "-" + std::to_string(g);
    const auto& [r, gr, b] = colours[g];
    material.pbrMetallicRoughness.baseColorFactor = {r, gr, b, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    model.materials.push_back(material);

    tinygltf::Primitive primitive;
    primitive.attributes = {{"POSITION", positions}, {"NORMAL", normals}};
    primitive.indices = index_accessor;
    primitive.material = static_cast<int>(g);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    gltf_mesh.primitives.push_back(primitive);
  }
  return gltf_writing::writeSingleMeshGltf(model, std::move(gltf_mesh), name);
}

}  // namespace polis
