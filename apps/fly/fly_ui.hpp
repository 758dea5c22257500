#pragma once
// The viewer's Dear ImGui layer: GLFW input and a Vulkan overlay drawn in the window sink's
// overlay pass. The panel edits a FlyUiState the viewer reads each frame; the overlay shows
// frame rate and the GPU time of every pass of the last frame.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "engine/renderer.hpp"

struct GLFWwindow;

namespace polis {

class WindowSurface;
enum class FlyMode;

// What the panel shows and edits. Adding a control: one line in drawEnvironment() (fly_ui.cpp)
// over a field here or in FrameOptions.
struct FlyUiState {
  FrameOptions* options = nullptr;  // time of day, night, ...: edited in place
  bool grammar_facades = true;      // edited; the viewer applies a change
  bool walk = false;                // edited; the viewer switches FlyMode on a change
  double* speed_mps = nullptr;      // the current mode's speed
  const std::vector<std::string>* view_names = nullptr;
  int view_clicked = -1;   // set by the panel for one frame: index into view_names
  bool recording = false;  // shown
  std::string status;      // last screenshot / recording message, shown
  // Shown in the overlay.
  double fps = 0;
  const FrameResult* last_frame = nullptr;
  Camera camera;
};

class FlyUi {
 public:
  // Installs ImGui's GLFW callbacks after the window's own (ImGui chains to them).
  FlyUi(GLFWwindow* window, Renderer& renderer, WindowSurface& sink);
  ~FlyUi();
  FlyUi(const FlyUi&) = delete;
  FlyUi& operator=(const FlyUi&) = delete;

  // Builds this frame's panel and overlay from `state` (which the panel may change).
  void build(FlyUiState& state);
  // Records the built frame into the sink's overlay pass.
  void record(VkCommandBuffer command_buffer) const;
  bool wantsKeyboard() const;
  bool wantsMouse() const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;  // the font texture's descriptor set
};

}  // namespace polis
