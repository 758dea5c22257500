#pragma once
// glTF 2.0 (.glb / .gltf) -> one flat triangle mesh with per-vertex colours, for instanced
// props such as trees. Textures are not kept: the base-colour texture is sampled once per vertex
// at TEXCOORD_0 and multiplied into the colour, which reproduces palette-textured models
// (Kenney's kits) exactly enough without texturing in the renderer.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "importers/diagnostics.hpp"

namespace polis {

struct ModelMesh {
  std::vector<glm::vec3> positions;  // model units, node transforms applied
  std::vector<glm::vec3> normals;    // unit, same count as positions
  std::vector<glm::vec3> colours;    // linear RGB albedo, same count as positions
  std::vector<uint32_t> indices;     // triangles, counter-clockwise seen from outside
  glm::vec3 bounds_min{0}, bounds_max{0};
  // Some material blends or masks by alpha: the shape lives in the texture (billboard cards,
  // like Kenney's trees), which per-vertex colours cannot reproduce.
  bool uses_alpha = false;
};

// Every triangle primitive of every node of the default scene. A missing or unreadable file, or
// one without triangles, is one "bad-model" warning and std::nullopt.
std::optional<ModelMesh> loadGltfModel(const std::filesystem::path& file,
                                       Diagnostics& diagnostics);

// glTF is Y-up: rotates into the local frame's Z-up (glTF +Z, the model's front, becomes -Y),
// scales uniformly to a height of 1 and moves the base's centre to the origin.
void normalizeModelUpright(ModelMesh& mesh);

// glTF 2.0 text of `mesh` as it stands (glTF's Y-up, front +Z), buffer embedded as base64, one
// primitive and material per distinct colour (baseColorFactor, linear): loadGltfModel reads
// the same positions, normals and colours back. Deterministic: the same mesh, the same bytes.
std::string modelMeshGltf(const ModelMesh& mesh, std::string_view name,
                          std::string_view generator);

}  // namespace polis
