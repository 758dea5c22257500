#include "importers/gltf_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

namespace polis {
namespace {

// An accessor whose index, buffer view and buffer exist (tinygltf checks the index accessor
// only; attribute indices and views are ours to check). An empty reason: usable.
std::string accessorProblem(const tinygltf::Model& model, int index, const char* what) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    return std::string(what) + " accessor " + std::to_string(index) + " does not exist";
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.bufferView < 0) return {};  // all zeros by the spec: readElement returns defaults
  if (a.bufferView >= static_cast<int>(model.bufferViews.size()))
    return std::string(what) + " accessor " + std::to_string(index) + " names buffer view " +
           std::to_string(a.bufferView) + ", which does not exist";
  const tinygltf::BufferView& v = model.bufferViews[a.bufferView];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(model.buffers.size()))
    return std::string(what) + " accessor " + std::to_string(index) + ": buffer view " +
           std::to_string(a.bufferView) + " names buffer " + std::to_string(v.buffer) +
           ", which does not exist";
  return {};
}

// Reads element `i` of a float or normalised-integer accessor as up to 4 floats.
glm::vec4 readElement(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                      std::size_t i) {
  glm::vec4 out(0, 0, 0, 1);
  if (accessor.bufferView < 0) return out;
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  const tinygltf::Buffer& buffer = model.buffers[view.buffer];
  const int components = tinygltf::GetNumComponentsInType(accessor.type);
  const int component_size = tinygltf::GetComponentSizeInBytes(accessor.componentType);
  if (components <= 0 || component_size <= 0) return out;
  const std::size_t stride =
      view.byteStride ? view.byteStride : static_cast<std::size_t>(components * component_size);
  const std::size_t base = view.byteOffset + accessor.byteOffset + i * stride;
  if (base + static_cast<std::size_t>(components * component_size) > buffer.data.size()) return out;
  const unsigned char* p = buffer.data.data() + base;
  for (int c = 0; c < std::min(components, 4); ++c) {
    const unsigned char* q = p + c * component_size;
    switch (accessor.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, q, 4);
        out[c] = f;
        break;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[c] = *q / 255.0f; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, q, 2);
        out[c] = v / 65535.0f;
        break;
      }
      default: break;
    }
  }
  return out;
}

uint32_t readIndex(const tinygltf::Model& model, const tinygltf::Accessor& accessor, std::size_t i) {
  if (accessor.bufferView < 0) return 0;
  const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
  const tinygltf::Buffer& buffer = model.buffers[view.buffer];
  const int size = tinygltf::GetComponentSizeInBytes(accessor.componentType);
  const std::size_t at = view.byteOffset + accessor.byteOffset + i * (view.byteStride ? view.byteStride : size);
  if (size <= 0 || at + size > buffer.data.size()) return 0;
  const unsigned char* p = buffer.data.data() + at;
  if (size == 1) return *p;
  if (size == 2) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Nearest texel of an 8-bit RGB(A) image, wrapped (glTF's default sampler repeats).
glm::vec3 sampleTexture(const tinygltf::Image& image, glm::vec2 uv) {
  if (image.width <= 0 || image.height <= 0 || image.component < 3 || image.bits != 8)
    return glm::vec3(1);
  const float u = uv.x - std::floor(uv.x), v = uv.y - std::floor(uv.y);
  const int x = std::clamp(static_cast<int>(u * image.width), 0, image.width - 1);
  const int y = std::clamp(static_cast<int>(v * image.height), 0, image.height - 1);
  const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * image.component;
  if (at + 3 > image.image.size()) return glm::vec3(1);
  // Base-colour textures are sRGB-encoded; the factor is already linear.
  return {srgbToLinear(image.image[at] / 255.0f), srgbToLinear(image.image[at + 1] / 255.0f),
          srgbToLinear(image.image[at + 2] / 255.0f)};
}

glm::mat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(node.matrix[i]);
    return m;
  }
  glm::mat4 m(1);
  if (node.translation.size() == 3)
    m[3] = glm::vec4(node.translation[0], node.translation[1], node.translation[2], 1);
  if (node.rotation.size() == 4) {
    const glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                      static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    m = m * glm::mat4_cast(q);
  }
  if (node.scale.size() == 3)
    m = m * glm::mat4(glm::vec4(node.scale[0], 0, 0, 0), glm::vec4(0, node.scale[1], 0, 0),
                      glm::vec4(0, 0, node.scale[2], 0), glm::vec4(0, 0, 0, 1));
  return m;
}

void appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                     const glm::mat4& transform, ModelMesh& out, std::vector<std::string>& problems) {
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES) return;
  const auto position_it = primitive.attributes.find("POSITION");
  if (position_it == primitive.attributes.end()) return;
  // A primitive with a dangling reference is skipped whole, with the reason kept for the
  // model's warning; the others still load.
  std::string problem = accessorProblem(model, position_it->second, "POSITION");
  for (const char* name : {"NORMAL", "TEXCOORD_0"})
    if (const auto it = primitive.attributes.find(name); problem.empty() && it != primitive.attributes.end())
      problem = accessorProblem(model, it->second, name);
  if (problem.empty() && primitive.indices >= 0)
    problem = accessorProblem(model, primitive.indices, "index");
  if (!problem.empty()) {
    problems.push_back(problem);
    return;
  }
  const tinygltf::Accessor& positions = model.accessors[position_it->second];
  auto accessorOf = [&](const char* name) -> const tinygltf::Accessor* {
    const auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? nullptr : &model.accessors[it->second];
  };
  const tinygltf::Accessor* normals = accessorOf("NORMAL");
  const tinygltf::Accessor* uvs = accessorOf("TEXCOORD_0");

  glm::vec3 factor(1);
  const tinygltf::Image* texture = nullptr;
  if (primitive.material >= 0 && primitive.material < static_cast<int>(model.materials.size())) {
    const tinygltf::Material& material = model.materials[primitive.material];
    if (material.alphaMode == "BLEND" || material.alphaMode == "MASK") out.uses_alpha = true;
    const auto& pbr = material.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() >= 3)
      factor = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
    const int t = pbr.baseColorTexture.index;
    if (t >= 0 && t < static_cast<int>(model.textures.size())) {
      const int source = model.textures[t].source;
      if (source >= 0 && source < static_cast<int>(model.images.size()))
        texture = &model.images[source];
    }
  }

  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
  // A mirroring transform flips the winding; swap two corners to keep triangles CCW.
  const bool mirrored = glm::determinant(glm::mat3(transform)) < 0;
  const auto base = static_cast<uint32_t>(out.positions.size());
  for (std::size_t i = 0; i < positions.count; ++i) {
    out.positions.push_back(glm::vec3(transform * glm::vec4(glm::vec3(readElement(model, positions, i)), 1)));
    glm::vec3 n = normals ? glm::vec3(readElement(model, *normals, i)) : glm::vec3(0, 1, 0);
    n = normal_matrix * n;
    out.normals.push_back(glm::length(n) > 0 ? glm::normalize(n) : glm::vec3(0, 1, 0));
    glm::vec3 colour = factor;
    if (texture && uvs) colour *= sampleTexture(*texture, glm::vec2(readElement(model, *uvs, i)));
    out.colours.push_back(colour);
  }
  const std::size_t count =
      primitive.indices >= 0 ? model.accessors[primitive.indices].count : positions.count;
  for (std::size_t i = 0; i + 2 < count; i += 3) {
    uint32_t tri[3];
    for (int k = 0; k < 3; ++k) {
      tri[k] = primitive.indices >= 0
                   ? readIndex(model, model.accessors[primitive.indices], i + k)
                   : static_cast<uint32_t>(i + k);
    }
    if (tri[0] >= positions.count || tri[1] >= positions.count || tri[2] >= positions.count)
      continue;
    if (mirrored) std::swap(tri[1], tri[2]);
    for (uint32_t v : tri) out.indices.push_back(base + v);
  }
}

void appendNode(const tinygltf::Model& model, int node_index, const glm::mat4& parent,
                ModelMesh& out, int depth, std::vector<std::string>& problems) {
  // Node graphs are trees by the spec; the depth limit guards against cyclic files.
  if (node_index < 0 || node_index >= static_cast<int>(model.nodes.size()) || depth > 64) return;
  const tinygltf::Node& node = model.nodes[node_index];
  const glm::mat4 transform = parent * localTransform(node);
  if (node.mesh >= 0 && node.mesh < static_cast<int>(model.meshes.size()))
    for (const auto& primitive : model.meshes[node.mesh].primitives)
      appendPrimitive(model, primitive, transform, out, problems);
  for (int child : node.children) appendNode(model, child, transform, out, depth + 1, problems);
}

}  // namespace

std::optional<ModelMesh> loadGltfModel(const std::filesystem::path& file,
                                       Diagnostics& diagnostics) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool binary = file.extension() == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file.string())
                         : loader.LoadASCIIFromFile(&model, &error, &warning, file.string());
  if (!ok) {
    diagnostics.warn("bad-model", file.string(), error.empty() ? "cannot read glTF" : error);
    return std::nullopt;
  }
  ModelMesh mesh;
  std::vector<std::string> problems;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (scene < static_cast<int>(model.scenes.size())) {
    for (int node : model.scenes[scene].nodes) appendNode(model, node, glm::mat4(1), mesh, 0, problems);
  } else {
    for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i)
      appendNode(model, i, glm::mat4(1), mesh, 0, problems);
  }
  if (!problems.empty())
    diagnostics.warn("bad-model", file.string(),
                     std::to_string(problems.size()) + " primitive(s) skipped; first: " + problems.front());
  if (mesh.indices.empty()) {
    diagnostics.warn("bad-model", file.string(), "no triangles in the default scene");
    return std::nullopt;
  }
  mesh.bounds_min = mesh.bounds_max = mesh.positions.front();
  for (const glm::vec3& p : mesh.positions) {
    mesh.bounds_min = glm::min(mesh.bounds_min, p);
    mesh.bounds_max = glm::max(mesh.bounds_max, p);
  }
  return mesh;
}

void normalizeModelUpright(ModelMesh& mesh) {
  if (mesh.positions.empty()) return;
  // (x, y, z) Y-up -> (x, -z, y) Z-up: a rotation about +X, so the winding is kept.
  auto toZUp = [](glm::vec3 v) { return glm::vec3(v.x, -v.z, v.y); };
  for (glm::vec3& p : mesh.positions) p = toZUp(p);
  for (glm::vec3& n : mesh.normals) n = toZUp(n);
  glm::vec3 lo = mesh.positions.front(), hi = lo;
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float height = hi.z - lo.z;
  const float scale = height > 0 ? 1.0f / height : 1.0f;
  const glm::vec3 base((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, lo.z);
  for (glm::vec3& p : mesh.positions) p = (p - base) * scale;
  mesh.bounds_min = (lo - base) * scale;
  mesh.bounds_max = (hi - base) * scale;
}

}  // namespace polis
