// Facade asset meshes as glTF 2.0: writing the generated assets, reading them back strictly.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <sstream>

#include "grammar/terminal_info.hpp"
#include "importers/facade_assets.hpp"
#include "importers/gltf_writing.hpp"

namespace polis {
namespace {

using gltf_writing::addBufferAccessor;
using gltf_writing::appendBytes;

constexpr const char* kMaterialAttribute = "_MATERIAL";
// Asset space allows a hair of rounding outside the unit cell, no more.
constexpr float kCellSlack = 1e-4f;

// Elements of one accessor, bounds-checked against its view and buffer.
struct ElementView {
  const unsigned char* data = nullptr;
  std::size_t stride = 0;
  std::size_t count = 0;
  int component_type = 0;
  int components = 0;
};

bool viewAccessor(const tinygltf::Model& model, int index, ElementView& out, std::string& why) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
    why = "accessor " + std::to_string(index) + " does not exist";
    return false;
  }
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.sparse.isSparse || a.bufferView < 0 ||
      a.bufferView >= static_cast<int>(model.bufferViews.size())) {
    why = "accessor " + std::to_string(index) + " has no plain buffer view";
    return false;
  }
  const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(model.buffers.size())) {
    why = "buffer view " + std::to_string(a.bufferView) + " has no buffer";
    return false;
  }
  const std::vector<unsigned char>& data = model.buffers[v.buffer].data;
  const int components = tinygltf::GetNumComponentsInType(a.type);
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (components <= 0 || size <= 0) {
    why = "accessor " + std::to_string(index) + " has an unknown type";
    return false;
  }
  const std::size_t element = static_cast<std::size_t>(components) * size;
  const std::size_t stride = v.byteStride ? v.byteStride : element;
  const std::size_t start = v.byteOffset + a.byteOffset;
  const std::size_t end = std::min(v.byteOffset + v.byteLength, data.size());
  if (a.count > 0 && start + (a.count - 1) * stride + element > end) {
    why = "accessor " + std::to_string(index) + " runs past its buffer";
    return false;
  }
  out = {data.data() + start, stride, a.count, a.componentType, components};
  return true;
}

// Component c of element i as a double (integers unnormalised).
double component(const ElementView& v, std::size_t i, int c) {
  const unsigned char* p = v.data + i * v.stride;
  switch (v.component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p + 4 * c, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return p[c];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t s;
      std::memcpy(&s, p + 2 * c, 2);
      return s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t u;
      std::memcpy(&u, p + 4 * c, 4);
      return u;
    }
    default:
      return NAN;
  }
}

// Appends one triangle primitive to `mesh`; false with `why` when it breaks the contract.
bool appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                     FacadeAssetMesh& mesh, std::string& why) {
  auto attribute = [&](const char* name) {
    const auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
  };
  ElementView pos, nrm, mat;
  if (!viewAccessor(model, attribute("POSITION"), pos, why) ||
      !viewAccessor(model, attribute("NORMAL"), nrm, why))
    return false;
  if (pos.components != 3 || nrm.components != 3 ||
      pos.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT ||
      nrm.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT || nrm.count != pos.count) {
    why = "POSITION and NORMAL must be float VEC3 of the same count";
    return false;
  }
  // Without _MATERIAL a hand-made file may name its glTF material like a grammar material.
  bool per_vertex = attribute(kMaterialAttribute) >= 0;
  grammar::Material fallback = grammar::Material::Wall;
  if (per_vertex) {
    if (!viewAccessor(model, attribute(kMaterialAttribute), mat, why)) return false;
    if (mat.components != 1 || mat.count != pos.count) {
      why = "_MATERIAL must be SCALAR with one value per vertex";
      return false;
    }
  } else {
    const bool named =
        primitive.material >= 0 && primitive.material < static_cast<int>(model.materials.size()) &&
        grammar::materialFromName(model.materials[primitive.material].name, fallback);
    if (!named) {
      why = "no _MATERIAL attribute and no material named like a grammar material";
      return false;
    }
  }
  const auto base = static_cast<uint32_t>(mesh.vertices.size());
  for (std::size_t i = 0; i < pos.count; ++i) {
    FacadeAssetVertex v;
    for (int c = 0; c < 3; ++c) {
      v.position[c] = static_cast<float>(component(pos, i, c));
      v.normal[c] = static_cast<float>(component(nrm, i, c));
    }
    const double m = per_vertex ? component(mat, i, 0) : static_cast<double>(fallback);
    const bool finite = std::isfinite(v.position.x + v.position.y + v.position.z + v.normal.x +
                                      v.normal.y + v.normal.z);
    if (!finite || glm::length(v.normal) < 1e-6f) {
      why = "vertex " + std::to_string(i) + " is not finite or has no normal";
      return false;
    }
    if (!(m >= 0 && m < grammar::kMaterialCount && m == std::floor(m))) {
      why = "vertex " + std::to_string(i) + " has material " + std::to_string(m) +
            ", not a grammar material id";
      return false;
    }
    if (v.position.x < -kCellSlack || v.position.x > 1 + kCellSlack || v.position.y < -kCellSlack ||
        v.position.y > 1 + kCellSlack) {
      why = "vertex " + std::to_string(i) + " leaves the cell (x, y must stay in [0, 1])";
      return false;
    }
    v.normal = glm::normalize(v.normal);
    v.material = static_cast<uint32_t>(m);
    mesh.vertices.push_back(v);
  }
  if (primitive.indices < 0) {
    for (uint32_t i = 0; i + 2 < pos.count; i += 3)
      mesh.indices.insert(mesh.indices.end(), {base + i, base + i + 1, base + i + 2});
    return true;
  }
  ElementView idx;
  if (!viewAccessor(model, primitive.indices, idx, why)) return false;
  if (idx.components != 1 || idx.count % 3 != 0 ||
      idx.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    why = "indices must be an integer SCALAR list of whole triangles";
    return false;
  }
  for (std::size_t i = 0; i < idx.count; ++i) {
    const double k = component(idx, i, 0);
    if (!(k >= 0 && k < static_cast<double>(pos.count))) {
      why = "index " + std::to_string(i) + " points past the vertices";
      return false;
    }
    mesh.indices.push_back(base + static_cast<uint32_t>(k));
  }
  return true;
}

}  // namespace

std::string facadeAssetGltf(const FacadeAssetMesh& mesh, std::string_view name) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "polis assets facades";
  tinygltf::Value::Object space;
  space["polis_asset_space"] = tinygltf::Value(std::string(
      "x, y in [0, 1] across and up the cell, z metres out of the wall; _MATERIAL holds "
      "grammar::Material ids; see importers/facade_assets.hpp"));
  model.asset.extras = tinygltf::Value(space);

  tinygltf::Buffer buffer;
  std::vector<unsigned char>& bytes = buffer.data;
  const std::size_t n = mesh.vertices.size();
  for (const FacadeAssetVertex& v : mesh.vertices)
    for (int c = 0; c < 3; ++c) appendBytes(bytes, v.position[c]);
  for (const FacadeAssetVertex& v : mesh.vertices)
    for (int c = 0; c < 3; ++c) appendBytes(bytes, v.normal[c]);
  for (const FacadeAssetVertex& v : mesh.vertices)
    appendBytes(bytes, static_cast<float>(v.material));
  for (uint32_t i : mesh.indices) appendBytes(bytes, i);
  model.buffers.push_back(std::move(buffer));

  const int positions = addBufferAccessor(model, 0, 12 * n, TINYGLTF_TARGET_ARRAY_BUFFER,
                                          TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  const int normals = addBufferAccessor(model, 12 * n, 12 * n, TINYGLTF_TARGET_ARRAY_BUFFER,
                                        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  const int materials = addBufferAccessor(model, 24 * n, 4 * n, TINYGLTF_TARGET_ARRAY_BUFFER,
                                          TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, n);
  const int indices = addBufferAccessor(
      model, 28 * n, 4 * mesh.indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
  // glTF requires POSITION bounds.
  model.accessors[positions].minValues = {mesh.bounds_min.x, mesh.bounds_min.y, mesh.bounds_min.z};
  model.accessors[positions].maxValues = {mesh.bounds_max.x, mesh.bounds_max.y, mesh.bounds_max.z};

  tinygltf::Primitive primitive;
  primitive.attributes = {
      {"POSITION", positions}, {"NORMAL", normals}, {kMaterialAttribute, materials}};
  primitive.indices = indices;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = std::string(name);
  gltf_mesh.primitives.push_back(primitive);
  return gltf_writing::writeSingleMeshGltf(model, std::move(gltf_mesh), name);
}

std::optional<FacadeAssetMesh> loadFacadeAssetGltf(const std::filesystem::path& file,
                                                   Diagnostics& diagnostics) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    diagnostics.warn("bad-asset", file.string(), "no such file; the asset is left out");
    return std::nullopt;
  }
  const bool binary = file.extension() == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file.string())
                         : loader.LoadASCIIFromFile(&model, &error, &warning, file.string());
  if (!ok) {
    diagnostics.warn(
        "bad-asset", file.string(),
        (error.empty() ? std::string("cannot read glTF") : error) + "; the asset is left out");
    return std::nullopt;
  }
  FacadeAssetMesh mesh;
  for (const tinygltf::Mesh& m : model.meshes)
    for (const tinygltf::Primitive& p : m.primitives) {
      if (p.mode != TINYGLTF_MODE_TRIANGLES) continue;
      std::string why;
      if (!appendPrimitive(model, p, mesh, why)) {
        diagnostics.warn("bad-asset", file.string(),
                         "mesh '" + m.name + "': " + why + "; the asset is left out");
        return std::nullopt;
      }
    }
  if (mesh.indices.empty()) {
    diagnostics.warn("bad-asset", file.string(), "no triangles; the asset is left out");
    return std::nullopt;
  }
  mesh.bounds_min = mesh.bounds_max = mesh.vertices.front().position;
  for (const FacadeAssetVertex& v : mesh.vertices) {
    mesh.bounds_min = glm::min(mesh.bounds_min, v.position);
    mesh.bounds_max = glm::max(mesh.bounds_max, v.position);
  }
  return mesh;
}

}  // namespace polis
