#include "apps/fly/fly_command.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <optional>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "scene/baked_city.hpp"
#include "scene/facade_shader.hpp"
#include "apps/fly/camera_path.hpp"
#include "apps/fly/fly_controls.hpp"
#include "apps/fly/fly_ui.hpp"
#include "scene/gpu_city.hpp"
#include "apps/image_output.hpp"
#include "engine/vulkan_context.hpp"
#include "engine/window_surface.hpp"

namespace polis {
namespace {

using Clock = std::chrono::steady_clock;

// Events the callbacks collect between frames; the loop consumes them.
struct WindowEvents {
  double wheel_steps = 0;
  bool screenshot = false;
  bool toggle_record = false;
  bool toggle_walk = false;
  bool toggle_ui = false;
  int view_key = -1;  // 0-based, from keys 1-9
  bool ui_wants_keyboard = false;
  bool ui_wants_mouse = false;
};

void onKey(GLFWwindow* window, int key, int, int action, int) {
  auto* events = static_cast<WindowEvents*>(glfwGetWindowUserPointer(window));
  if (action != GLFW_PRESS || events->ui_wants_keyboard) return;
  if (key == GLFW_KEY_F12) events->screenshot = true;
  if (key == GLFW_KEY_R) events->toggle_record = true;
  if (key == GLFW_KEY_TAB) events->toggle_walk = true;
  if (key == GLFW_KEY_H) events->toggle_ui = true;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) events->view_key = key - GLFW_KEY_1;
}

void onScroll(GLFWwindow* window, double, double dy) {
  auto* events = static_cast<WindowEvents*>(glfwGetWindowUserPointer(window));
  if (!events->ui_wants_mouse) events->wheel_steps += dy;
}

void onGlfwError(int code, const char* message) {
  std::fprintf(stderr, "glfw error %d: %s\n", code, message);
}

double axis(GLFWwindow* window, int positive, int negative) {
  return (glfwGetKey(window, positive) == GLFW_PRESS ? 1.0 : 0.0) -
         (glfwGetKey(window, negative) == GLFW_PRESS ? 1.0 : 0.0);
}

// Keyboard axes and mouse look (right button held: cursor captured, movement turns).
class InputReader {
 public:
  explicit InputReader(GLFWwindow* window) : window_(window) {}

  FlyInput read(WindowEvents& events) {
    FlyInput input;
    if (!events.ui_wants_keyboard) {
      input.forward = axis(window_, GLFW_KEY_W, GLFW_KEY_S);
      input.right = axis(window_, GLFW_KEY_D, GLFW_KEY_A);
      input.up = axis(window_, GLFW_KEY_E, GLFW_KEY_Q);
      input.fast = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                   glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    }
    const bool looking = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS &&
                         (looking_ || !events.ui_wants_mouse);
    double x = 0, y = 0;
    glfwGetCursorPos(window_, &x, &y);
    if (looking && looking_) {
      input.look_dx_px = x - last_x_;
      input.look_dy_px = y - last_y_;
    }
    if (looking != looking_)
      glfwSetInputMode(window_, GLFW_CURSOR, looking ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
    looking_ = looking;
    last_x_ = x;
    last_y_ = y;
    input.wheel_steps = events.wheel_steps;
    events.wheel_steps = 0;
    return input;
  }

 private:
  GLFWwindow* window_;
  bool looking_ = false;
  double last_x_ = 0, last_y_ = 0;
};

// With the overlay drawn the credit is already in the image (its corner); otherwise it is
// stamped as polis render stamps it, so --no-ui images equal polis render's.
bool writeScreenshot(const std::string& file, PresentResult& image, bool credit_drawn,
                     std::string& message) {
  if (image.width == 0) {
    message = "error: the window's images cannot be read back (format or usage): " + file;
    return false;
  }
  if (!credit_drawn) stampAttribution(image.rgba, image.width, image.height, kOsmAttribution);
  std::string error;
  if (!writePng(file, image.rgba, image.width, image.height, kOsmAttribution, error)) {
    message = "error: " + error;
    return false;
  }
  message = "wrote " + file + " (" + std::to_string(image.width) + "x" +
            std::to_string(image.height) + ", from the window) - " + kOsmAttribution;
  return true;
}

// Frames per second over the last frames' wall-clock intervals (the first interval, from
// before the loop, is left out).
class FrameRate {
 public:
  void add(double dt_s) {
    if (!started_) {
      started_ = true;
      return;
    }
    intervals_[next_++ % intervals_.size()] = dt_s;
    count_ = std::min(count_ + 1, intervals_.size());
  }
  double fps() const {
    double sum = 0;
    for (std::size_t i = 0; i < count_; ++i) sum += intervals_[i];
    return sum > 0 ? double(count_) / sum : 0;
  }

 private:
  std::array<double, 30> intervals_{};
  std::size_t next_ = 0, count_ = 0;
  bool started_ = false;
};

struct GlfwLibrary {
  bool ok = glfwInit() == GLFW_TRUE;
  ~GlfwLibrary() {
    if (ok) glfwTerminate();
  }
};

struct WindowHandle {
  GLFWwindow* window = nullptr;
  ~WindowHandle() {
    if (window) glfwDestroyWindow(window);
  }
};

}  // namespace

int runFly(const FlyArgs& args) {
  const auto size = parseSize(args.size);
  if (!size) {
    std::fprintf(stderr, "error: --size '%s' is not WxH with both in [16, 16384]\n",
                 args.size.c_str());
    return kExitUnusable;
  }
  // {0, 0}: no resize pending.
  std::pair<uint32_t, uint32_t> resize_to{0, 0};
  if (!args.resize_to.empty()) {
    const auto size = parseSize(args.resize_to);
    if (!size || args.frames < 2) {
      std::fprintf(stderr, "error: --resize-to wants WxH in [16, 16384] and --frames 2 or more\n");
      return kExitUnusable;
    }
    resize_to = *size;
  }
  std::optional<CameraPath> path;
  if (!args.path.empty()) {
    try {
      path = loadCameraPath(args.path);
    } catch (const CameraPathError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return kExitUnusable;
    }
  }

  glfwSetErrorCallback(onGlfwError);
  GlfwLibrary glfw;
  if (!glfw.ok) {
    std::fprintf(stderr,
                 "error: polis fly needs a display (X11 or Wayland); on a machine without one "
                 "run it under xvfb-run, or render offscreen with polis render\n");
    return kExitUnusable;
  }
  if (!glfwVulkanSupported()) {
    std::fprintf(stderr, "error: GLFW finds no Vulkan loader able to present to a window\n");
    return kExitUnusable;
  }
  uint32_t extension_count = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&extension_count);
  DeviceOptions device{args.device.validate, args.device.gpu, {}};
  for (uint32_t i = 0; i < extension_count; ++i)
    device.window_extensions.emplace_back(extensions[i]);

  // The device first, so the city streams into it while it is generated (as polis render).
  auto renderer = Renderer::create(device);
  int exit_code = kExitOk;
  // --tiles: a baked city; its building tiles load by distance from the camera each frame.
  std::unique_ptr<BakedCity> baked;
  std::unique_ptr<Session> session;
  if (args.source.tiles.empty())
    session = loadCityOnGpu(*renderer, args.source, {args.flat_facades, args.quiet, false}, exit_code);
  else if ((baked = loadBakedCityOnGpu(*renderer, args.source, {args.flat_facades, args.quiet}, exit_code)))
    session = std::move(baked->session);
  if (!session) return exit_code;
  std::string view_name;
  const auto start_camera = baked ? resolveBakedCamera(args.source, *session, baked->manifest, &view_name)
                                  : resolveCamera(args.source, *session, &view_name);
  if (!start_camera) return kExitUnusable;
  Camera camera = path ? path->cameraAt(0) : *start_camera;

  std::vector<std::string> view_names;
  std::vector<Camera> view_cameras;
  for (const auto& [name, geo] : session->scene.views) {
    view_names.push_back(name);
    view_cameras.push_back(toLocalCamera(geo, *session->frame, session->city.terrain.get()));
    const glm::dvec3 p = view_cameras.back().position;
    if (baked) view_cameras.back().position.z += bakedGroundHeight(session->city.terrain_chunks, p.x, p.y);
  }
  const Terrain* terrain = session->city.terrain.get();
  const std::vector<TerrainChunk>* baked_terrain = baked ? &session->city.terrain_chunks : nullptr;
  const GroundHeight ground = [terrain, baked_terrain](double x, double y) {
    if (baked_terrain) return bakedGroundHeight(*baked_terrain, x, y);
    return terrain ? terrain->surfaceHeightAt(x, y) : 0.0;
  };

  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  const std::string title = "Polis - " + session->scene.name;
  WindowHandle window{
      glfwCreateWindow(int(size->first), int(size->second), title.c_str(), nullptr, nullptr)};
  if (!window.window) {
    std::fprintf(stderr, "error: the window could not be created\n");
    return kExitUnusable;
  }
  WindowEvents events;
  glfwSetWindowUserPointer(window.window, &events);
  glfwSetKeyCallback(window.window, onKey);
  glfwSetScrollCallback(window.window, onScroll);

  VulkanContext& context = renderer->vulkanContext();
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  if (glfwCreateWindowSurface(context.instance.instance, window.window, nullptr, &surface) !=
      VK_SUCCESS) {
    std::fprintf(stderr, "error: no Vulkan surface for the window\n");
    return kExitUnusable;
  }
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window.window, &fb_width, &fb_height);
  WindowSurface sink(context, surface, {uint32_t(fb_width), uint32_t(fb_height)});
  std::unique_ptr<FlyUi> ui;
  if (!args.no_ui) ui = std::make_unique<FlyUi>(window.window, *renderer, sink);
  bool ui_visible = ui != nullptr;

  FlyController controller;
  if (args.walk && !path) controller.setMode(FlyMode::Walk, camera, ground);
  FrameOptions options;
  options.night = args.night ? 1.0f : 0.0f;
  options.local_hour = static_cast<float>(args.hour);
  options.shadows = args.shadows;
  bool grammar_facades = !args.flat_facades;
  InputReader input_reader(window.window);

  std::optional<CameraPath> recording;
  const std::string record_file =
      args.record.empty() ? args.screenshot_dir + "/fly-path.json" : args.record;
  const auto recording_began = Clock::now();
  if (!args.record.empty()) recording = CameraPath{session->scene.file.string(), {}};
  auto finishRecording = [&](std::string& message) {
    try {
      saveCameraPath(record_file, *recording);
      message =
          "recorded " + std::to_string(recording->poses.size()) + " frames into " + record_file;
    } catch (const CameraPathError& e) {
      message = std::string("error: ") + e.what();
    }
    recording.reset();
  };

  FlyUiState ui_state;
  ui_state.options = &options;
  ui_state.view_names = &view_names;
  FrameResult frame_result;
  int screenshots = 0;
  FrameRate frame_rate;
  auto last = Clock::now();
  int result = kExitOk;
  const auto loop_began = Clock::now();
  for (std::size_t frame = 0; !glfwWindowShouldClose(window.window);) {
    if (resize_to.first > 0 && frame == std::size_t(args.frames / 2)) {
      glfwSetWindowSize(window.window, int(resize_to.first), int(resize_to.second));
      resize_to = {0, 0};
    }
    glfwPollEvents();
    glfwGetFramebufferSize(window.window, &fb_width, &fb_height);
    if (fb_width == 0 || fb_height == 0) {  // minimised: nothing to draw, wait for the window
      glfwWaitEvents();
      last = Clock::now();
      continue;
    }
    const auto now = Clock::now();
    const double dt_s = std::chrono::duration<double>(now - last).count();
    last = now;
    frame_rate.add(dt_s);

    events.ui_wants_keyboard = ui_visible && ui->wantsKeyboard();
    events.ui_wants_mouse = ui_visible && ui->wantsMouse();
    const FlyInput input = input_reader.read(events);
    if (events.toggle_ui && ui) ui_visible = !ui_visible;
    if (events.toggle_walk)
      ui_state.walk = controller.mode != FlyMode::Walk;
    else
      ui_state.walk = controller.mode == FlyMode::Walk;
    std::string status;
    if (events.toggle_record) {
      if (recording)
        finishRecording(status);
      else
        recording = CameraPath{session->scene.file.string(), {}};
    }
    int view = events.view_key;
    const bool screenshot_key = events.screenshot;
    events.toggle_ui = events.toggle_walk = events.toggle_record = events.screenshot = false;
    events.view_key = -1;

    if (ui_visible) {
      ui_state.grammar_facades = grammar_facades;
      ui_state.speed_mps = &controller.speed();
      ui_state.recording = recording.has_value();
      if (!status.empty()) ui_state.status = status;
      ui_state.fps = frame_rate.fps();
      ui_state.last_frame = frame_result.timings.empty() ? nullptr : &frame_result;
      ui_state.camera = camera;
      ui_state.view_clicked = -1;
      ui->build(ui_state);
      if (ui_state.view_clicked >= 0) view = ui_state.view_clicked;
      if (ui_state.grammar_facades != grammar_facades) {
        grammar_facades = ui_state.grammar_facades;
        if (grammar_facades)
          useFacadeGrammars(*renderer, {}, session->scene.file.parent_path(), session->diagnostics,
                            true);
        else
          renderer->setFacadeShader({});
      }
    } else if (!status.empty() && !args.quiet) {
      std::fprintf(stderr, "%s\n", status.c_str());
    }
    const FlyMode wanted_mode = ui_state.walk ? FlyMode::Walk : FlyMode::BirdsEye;
    if (wanted_mode != controller.mode) controller.setMode(wanted_mode, camera, ground);

    // Scripted runs hold the last pose; interactive ones hand the camera back when it ends.
    if (path && (args.frames > 0 || frame < path->poses.size())) {
      camera = path->cameraAt(frame);  // by frame number: the same frames at any speed
    } else {
      if (view >= 0 && std::size_t(view) < view_cameras.size()) {
        camera = view_cameras[std::size_t(view)];
        if (controller.mode == FlyMode::Walk) controller.setMode(FlyMode::Walk, camera, ground);
      }
      applyWheel(controller, input.wheel_steps);
      controller.update(camera, input, dt_s, ground);
    }

    // A new size makes the next render() destroy its targets, which the last frame's blit may
    // still be reading.
    if (options.width != uint32_t(fb_width) || options.height != uint32_t(fb_height))
      sink.waitIdle();
    options.width = uint32_t(fb_width);
    options.height = uint32_t(fb_height);
    const bool last_frame = args.frames > 0 && frame + 1 == std::size_t(args.frames);
    // Tiles stream in over the frames; a scripted run's screenshot shows the city settled for
    // its camera, as polis render would draw it.
    if (baked && last_frame && !args.screenshot.empty()) baked->loader->settle(camera.position);
    else if (baked) baked->loader->update(camera.position);
    frame_result = renderer->render(camera, options);

    const bool want_file = (last_frame && !args.screenshot.empty()) || screenshot_key;
    PresentRequest request;
    request.source = &renderer->renderTargets();
    request.window_extent = {uint32_t(fb_width), uint32_t(fb_height)};
    if (ui_visible) request.overlay = [&ui](VkCommandBuffer cb) { ui->record(cb); };
    request.read_back = want_file;
    PresentResult presented = sink.present(request);
    if (!presented.presented) continue;  // resized or out of date: this frame again

    if (recording)
      recording->poses.push_back(
          {std::chrono::duration<double>(Clock::now() - recording_began).count(), camera});
    if (want_file) {
      const std::string file =
          last_frame && !args.screenshot.empty()
              ? args.screenshot
              : args.screenshot_dir + "/fly-" + std::to_string(++screenshots) + ".png";
      std::string message;
      if (!writeScreenshot(file, presented, ui_visible, message) && last_frame)
        result = kExitUnusable;
      if (!args.quiet || message.rfind("error", 0) == 0)
        std::fprintf(stderr, "%s\n", message.c_str());
      ui_state.status = message;
    }
    ++frame;
    if (args.frames > 0 && frame >= std::size_t(args.frames)) {
      const double seconds = std::chrono::duration<double>(Clock::now() - loop_began).count();
      if (!args.quiet)
        std::fprintf(stderr, "fly: %zu frames in %.2f s (%.1f ms per frame, %ux%u, on %s)\n", frame,
                     seconds, 1000 * seconds / double(frame), options.width, options.height,
                     renderer->deviceName().c_str());
      break;
    }
  }
  sink.waitIdle();
  if (recording) {
    std::string message;
    finishRecording(message);
    std::fprintf(stderr, "%s\n", message.c_str());
  }
  ui.reset();
  if (baked && !args.quiet)
    std::fprintf(stderr, "%s\n", tileLoaderSummary(baked->loader->stats(), tileLoaderOptions(args.source)).c_str());
  if (session->diagnostics.count() && !args.quiet) session->diagnostics.print(stderr);
  const uint32_t validation = renderer->validationMessageCount();
  if (validation) std::fprintf(stderr, "vulkan validation: %u messages\n", validation);
  if (result == kExitOk && args.strict && (session->diagnostics.count() || validation))
    return kExitWarnings;
  return result;
}

}  // namespace polis
