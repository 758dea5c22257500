#pragma once
// Shared pieces of the glTF writers Polis uses for the models it authors (facade assets,
// furniture): raw bytes into the one buffer, a view + accessor per attribute, and the single
// node scene written as text with the buffer embedded. Include after <tiny_gltf.h>.
#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace polis::gltf_writing {

template <typename T>
void appendBytes(std::vector<unsigned char>& out, const T& value) {
  const auto* p = reinterpret_cast<const unsigned char*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

// A view over bytes [offset, offset + length) of buffer 0 and an accessor reading it; returns
// the accessor index.
inline int addBufferAccessor(tinygltf::Model& model, std::size_t offset, std::size_t length,
                             int target, int component_type, int type, std::size_t count) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = length;
  view.target = target;
  model.bufferViews.push_back(view);
  tinygltf::Accessor accessor;
  accessor.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

// Adds `mesh` under one node named `name` in the default scene and writes the model as glTF
// text with its buffer embedded as base64. Deterministic: the same model gives the same bytes.
inline std::string writeSingleMeshGltf(tinygltf::Model& model, tinygltf::Mesh mesh,
                                       std::string_view name) {
  model.meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  node.name = std::string(name);
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  writer.WriteGltfSceneToStream(&model, out, true, false);
  return out.str();
}

}  // namespace polis::gltf_writing
