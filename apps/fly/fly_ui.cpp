#include "apps/fly/fly_ui.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "apps/image_output.hpp"
#include "engine/vk_check.hpp"
#include "engine/vulkan_context.hpp"
#include "engine/window_surface.hpp"

namespace polis {
namespace {

void checkImGuiVk(VkResult result) {
  if (result != VK_SUCCESS) vkCheckFailed(__FILE__, __LINE__, "imgui_impl_vulkan", result);
}

// One line per control.
void drawEnvironment(FlyUiState& s) {
  FrameOptions& o = *s.options;
  ImGui::SliderFloat("local hour", &o.local_hour, 0.0f, 24.0f, "%.1f h");
  ImGui::SliderFloat("night", &o.night, 0.0f, 1.0f, "%.2f");
  ImGui::Checkbox("grammar facades", &s.grammar_facades);
  ImGui::Checkbox("depth prepass", &o.prepass);
}

void drawNavigation(FlyUiState& s) {
  ImGui::Checkbox("walk (eye 1.7 m above the terrain)", &s.walk);
  if (s.speed_mps) {
    float speed = static_cast<float>(*s.speed_mps);
    if (ImGui::SliderFloat("speed m/s", &speed, 0.1f, 5000.0f, "%.1f",
                           ImGuiSliderFlags_Logarithmic))
      *s.speed_mps = speed;
  }
  if (s.view_names && !s.view_names->empty()) {
    ImGui::TextUnformatted("views (keys 1-9):");
    for (std::size_t i = 0; i < s.view_names->size(); ++i) {
      if (i % 4) ImGui::SameLine();
      if (ImGui::Button((*s.view_names)[i].c_str())) s.view_clicked = static_cast<int>(i);
    }
  }
}

void drawOverlay(const FlyUiState& s) {
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoInputs;
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.45f);
  if (ImGui::Begin("##stats", nullptr, flags)) {
    ImGui::Text("%.1f fps", s.fps);
    if (s.last_frame)
      for (const PassTiming& t : s.last_frame->timings)
        ImGui::Text("%-12s %7.2f ms", t.name.c_str(), t.ms);
    const Camera& c = s.camera;
    ImGui::Text("x %.1f  y %.1f  z %.1f m", c.position.x, c.position.y, c.position.z);
    ImGui::Text("heading %.0f  pitch %.0f", c.heading_deg, c.pitch_deg);
    if (s.recording) ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "recording (R stops)");
  }
  ImGui::End();
  // The credit the PNGs carry, shown in the window as well.
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 10, size.y - 10), ImGuiCond_Always, ImVec2(1, 1));
  ImGui::SetNextWindowBgAlpha(0.6f);
  if (ImGui::Begin("##credit", nullptr, flags)) ImGui::TextUnformatted(kOsmAttribution);
  ImGui::End();
}

}  // namespace

FlyUi::FlyUi(GLFWwindow* window, Renderer& renderer, WindowSurface& sink) {
  VulkanContext& context = renderer.vulkanContext();
  device_ = context.device.device;
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window, true);

  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pool.maxSets = 1;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  VK_CHECK(vkCreateDescriptorPool(device_, &pool, nullptr, &descriptor_pool_));

  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context.instance.instance;
  info.PhysicalDevice = context.device.physical;
  info.Device = device_;
  info.QueueFamily = context.device.queue_family;
  info.Queue = context.device.queue;
  info.DescriptorPool = descriptor_pool_;
  info.MinImageCount = std::max(2u, sink.minImageCount());
  info.ImageCount = std::max(info.MinImageCount, sink.imageCount());
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  ImGui_ImplVulkan_Init(&info, sink.overlayPass());
  sink.submitOnce([](VkCommandBuffer cb) { ImGui_ImplVulkan_CreateFontsTexture(cb); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

FlyUi::~FlyUi() {
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
}

void FlyUi::build(FlyUiState& state) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  drawOverlay(state);
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 10, 10), ImGuiCond_FirstUseEver, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.75f);
  if (ImGui::Begin("Polis")) {
    ImGui::PushItemWidth(-130);  // room for the labels right of the sliders
    if (ImGui::CollapsingHeader("Environment", ImGuiTreeNodeFlags_DefaultOpen))
      drawEnvironment(state);
    if (ImGui::CollapsingHeader("Navigation", ImGuiTreeNodeFlags_DefaultOpen))
      drawNavigation(state);
    ImGui::TextUnformatted("F12 screenshot   R record path");
    ImGui::TextUnformatted("Tab walk/fly   H hide   Esc quit");
    if (!state.status.empty()) ImGui::TextWrapped("%s", state.status.c_str());
    ImGui::PopItemWidth();
  }
  ImGui::End();
  ImGui::Render();
}

void FlyUi::record(VkCommandBuffer command_buffer) const {
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), command_buffer);
}

bool FlyUi::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }
bool FlyUi::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }

}  // namespace polis
