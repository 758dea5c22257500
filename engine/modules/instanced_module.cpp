#include "engine/modules/instanced_module.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/device.hpp"
#include "engine/gpu_cull.hpp"
#include "engine/mesh_lod.hpp"
#include "engine/modules/mesh_buffers.hpp"
#include "engine/staging.hpp"

namespace polis {
namespace {

// Instance bounds grow by this much before the GPU's float frustum test.
constexpr float kBoundsMarginM = 0.25f;
constexpr uint32_t kInstanceWords = sizeof(gpu::InstanceData) / 4;

struct ModelDraw {
  MeshBuffers mesh;  // every level's indices (MeshLods), one vertex buffer
  std::vector<MeshLodLevel> levels;
  Buffer instances;  // this model's instances, also the cull pass's source
  uint32_t instance_count = 0;
  CullBatch cull;  // one object per instance, one compacted list per level
};

// The normalised model's extent: horizontal radius about +Z and the height range (units).
struct ModelExtent {
  float radius = 0, z_lo = 0, z_hi = 1;
};

ModelExtent modelExtent(std::span<const MeshVertex> vertices) {
  ModelExtent e{0, std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()};
  for (const MeshVertex& v : vertices) {
    e.radius = std::max(e.radius, std::hypot(v.position.x, v.position.y));
    e.z_lo = std::min(e.z_lo, v.position.z);
    e.z_hi = std::max(e.z_hi, v.position.z);
  }
  return e;
}

// Box around every rotation of the model as instanced.vert places it (a pitched one reaches
// up and down by its half length times the pitch's sine).
gpu::CullObject instanceBounds(const InstancePlacement& p, const ModelExtent& e) {
  const float r = e.radius * std::abs(p.horizontal_scale_m) + kBoundsMarginM;
  const float tilt = e.radius * std::abs(p.horizontal_scale_m) * std::abs(std::sin(p.pitch_rad));
  const float z0 = p.position.z + std::min(e.z_lo * p.height_m, e.z_hi * p.height_m) - kBoundsMarginM - tilt;
  const float z1 = p.position.z + std::max(e.z_lo * p.height_m, e.z_hi * p.height_m) + kBoundsMarginM + tilt;
  return {glm::vec4(p.position.x - r, p.position.y - r, z0, 0),
          glm::vec4(p.position.x + r, p.position.y + r, z1, 0)};
}

class InstancedDraws final : public RenderModule {
 public:
  InstancedDraws(GpuContext& gpu, const char* name, std::span<const InstancedMesh> meshes)
      : gpu_(gpu), name_(name), cull_pipeline_(createCullPipeline(gpu.device.device)) {
    for (const InstancedMesh& mesh : meshes) {
      if (mesh.indices.empty() || mesh.vertices.empty() || mesh.instances.empty()) continue;
      draws_.push_back(upload(mesh));
    }
    if (!draws_.empty()) pipelines_ = createPipelines();
  }

  ~InstancedDraws() override {
    for (ModelDraw& draw : draws_) {
      destroyMeshBuffers(gpu_.allocator, draw.mesh);
      destroyBuffer(gpu_.allocator, draw.instances);
      destroyCullBatch(gpu_.allocator, gpu_.device.device, draw.cull);
    }
    if (pipelines_.depth) destroyPassPipelines(gpu_.device.device, pipelines_);
    destroyCullPipeline(gpu_.device.device, cull_pipeline_);
  }

  const char* name() const override { return name_; }

  // One cull pass for both passes: they draw the same instances at the same levels.
  void prepare(FrameContext& frame) override {
    culled_ = frame.options.cull;
  }

  void cull(FrameContext& frame) override {
    if (!culled_) return;
    std::vector<const CullBatch*> batches;
    for (const ModelDraw& draw : draws_) batches.push_back(&draw.cull);
    CullView view = cullView(frame.uniforms.view_proj, frame.camera.position);
    view.lod = frame.options.lod;
    recordCull(frame.command_buffer, cull_pipeline_, batches, view);
  }

  uint32_t passes() const override { return kOpaquePasses | kPassCull; }
  void depth(PassContext& pass) override { draw(pass); }
  void color(PassContext& pass) override { draw(pass); }

  void reportCulling(std::vector<CullCount>& counts) const override {
    CullCount count{name_};
    for (const ModelDraw& draw : draws_) {
      count.total += draw.instance_count;
      const glm::uvec4 drawn = culled_ ? readCullCounts(draw.cull)
                                       : glm::uvec4(draw.instance_count, 0, 0, 0);
      for (int l = 0; l < 3; ++l) count.drawn_per_level[l] += drawn[l];
      count.drawn += drawn.x + drawn.y + drawn.z;
    }
    counts.push_back(count);
  }

 private:
  ModelDraw upload(const InstancedMesh& mesh) {
    ModelDraw draw;
    const MeshLods lods = buildMeshLods(mesh.vertices, mesh.indices);
    draw.mesh = uploadMesh(gpu_, mesh.vertices, lods.indices);
    draw.levels = lods.levels;
    draw.instance_count = static_cast<uint32_t>(mesh.instances.size());
    const ModelExtent extent = modelExtent(mesh.vertices);
    std::vector<gpu::InstanceData> instances;
    std::vector<gpu::CullObject> bounds;
    instances.reserve(mesh.instances.size());
    bounds.reserve(mesh.instances.size());
    for (const InstancePlacement& p : mesh.instances) {
      instances.push_back({glm::vec4(p.position, p.height_m),
                           glm::vec4(p.horizontal_scale_m, p.rotation_rad, p.pitch_rad, 0)});
      bounds.push_back(instanceBounds(p, extent));
    }
    const VkDeviceSize bytes = instances.size() * sizeof(gpu::InstanceData);
    // Storage too: the cull pass copies the visible instances out of it.
    draw.instances = createBuffer(gpu_.allocator, bytes,
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  MemoryUsage::DeviceLocal);
    stageBufferUpload(gpu_.staging, draw.instances.buffer, 0, instances.data(), bytes);
    // Per level one VkDrawIndexedIndirectCommand; the pass writes its instance count.
    std::vector<uint32_t> commands;
    for (const MeshLodLevel& level : draw.levels)
      commands.insert(commands.end(), {level.index_count, 0u, level.first_index, 0u, 0u});
    CullBatchDesc desc;
    desc.objects = bounds;
    desc.payload_words = kInstanceWords;
    desc.mode = gpu::kCullModeInstances;
    desc.levels = static_cast<uint32_t>(std::min<std::size_t>(draw.levels.size(), gpu::kCullMaxLods));
    desc.lod_distances_m = {mesh.lod_distances_m[0], mesh.lod_distances_m[1]};
    desc.command_templates = commands;
    desc.source = draw.instances.buffer;
    desc.output_usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    draw.cull = createCullBatch(gpu_, cull_pipeline_, desc);
    return draw;
  }

  PassPipelines createPipelines() {
    VkDevice device = gpu_.device.device;
    GraphicsPipelineDesc desc;
    desc.vertex = createShaderModule(device, "instanced.vert");
    desc.fragment = createShaderModule(device, "mesh.frag");
    desc.layout = gpu_.frame_layout;
    desc.vertex_input = instancedVertexInput();
    desc.color_format = gpu_.color_format;
    desc.depth_format = gpu_.depth_format;
    PassPipelines pipelines = createPassPipelines(device, desc);
    vkDestroyShaderModule(device, desc.vertex, nullptr);
    vkDestroyShaderModule(device, desc.fragment, nullptr);
    return pipelines;
  }

  void draw(PassContext& pass) {
    if (draws_.empty()) return;
    VkCommandBuffer cb = pass.command_buffer;
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.select(pipelines_));
    for (const ModelDraw& draw : draws_) {
      bindMesh(cb, draw.mesh);
      if (!culled_ || !pass.viewCulled()) {
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cb, gpu::kInstanceBinding, 1, &draw.instances.buffer, &offset);
        vkCmdDrawIndexed(cb, draw.levels[0].index_count, draw.instance_count, 0, 0, 0);
        continue;
      }
      for (uint32_t level = 0; level < draw.cull.levels; ++level) {
        const VkDeviceSize offset = draw.cull.levelOffset(level);
        vkCmdBindVertexBuffers(cb, gpu::kInstanceBinding, 1, &draw.cull.output.buffer, &offset);
        vkCmdDrawIndexedIndirectCount(cb, draw.cull.state.buffer, CullBatch::commandOffset(level),
                                      draw.cull.state.buffer, CullBatch::kSingleDrawCountOffset, 1,
                                      5 * sizeof(uint32_t));
      }
    }
  }

  GpuContext& gpu_;
  const char* name_;
  CullPipeline cull_pipeline_;
  std::vector<ModelDraw> draws_;
  PassPipelines pipelines_;
  bool culled_ = false;  // this frame draws the cull pass's output
};

}  // namespace

std::unique_ptr<RenderModule> createInstancedModule(GpuContext& gpu, const char* name,
                                                    std::span<const InstancedMesh> meshes) {
  return std::make_unique<InstancedDraws>(gpu, name, meshes);
}

void InstancesModule::set(std::span<const InstancedMesh> meshes) {
  const MemoryKindScope kind(gpu_.allocator, MemoryKind::Instances);
  replace(meshes.empty() ? nullptr : createInstancedModule(gpu_, name(), meshes));
}

}  // namespace polis
