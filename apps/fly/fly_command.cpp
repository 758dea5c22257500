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
#include "engine/modules/facade_module.hpp"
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

// What runFly checks before it opens anything; nullopt (with the reason printed) when the
// arguments are unusable.
struct FlyPlan {
  std::pair<uint32_t, uint32_t> size{0, 0};
  std::pair<uint32_t, uint32_t> resize_to{0, 0};  // {0, 0}: no resize pending
  std::optional<CameraPath> path;
};

std::optional<FlyPlan> planFly(const FlyArgs& args) {
  FlyPlan plan;
  const auto size = parseSize(args.size);
  if (!size) {
    std::fprintf(stderr, "error: --size '%s' is not WxH with both in [16, 16384]\n",
                 args.size.c_str());
    return std::nullopt;
  }
  plan.size = *size;
  if (!args.resize_to.empty()) {
    const auto resize = parseSize(args.resize_to);
    if (!resize || args.frames < 2) {
      std::fprintf(stderr, "error: --resize-to wants WxH in [16, 16384] and --frames 2 or more\n");
      return std::nullopt;
    }
    plan.resize_to = *resize;
  }
  if (!args.path.empty()) {
    try {
      plan.path = loadCameraPath(args.path);
    } catch (const CameraPathError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return std::nullopt;
    }
  }
  return plan;
}

// GLFW with a Vulkan loader that can present, and the instance extensions it needs.
bool openGlfw(GlfwLibrary& glfw, DeviceOptions& device) {
  if (!glfw.ok) {
    std::fprintf(stderr,
                 "error: polis fly needs a display (X11 or Wayland); on a machine without one "
                 "run it under xvfb-run, or render offscreen with polis render\n");
    return false;
  }
  if (!glfwVulkanSupported()) {
    std::fprintf(stderr, "error: GLFW finds no Vulkan loader able to present to a window\n");
    return false;
  }
  uint32_t extension_count = 0;
  const char** extensions = glfwGetRequiredInstanceExtensions(&extension_count);
  for (uint32_t i = 0; i < extension_count; ++i)
    device.window_extensions.emplace_back(extensions[i]);
  return true;
}

// The city on the renderer (generated, or baked tiles streaming by distance) and the cameras
// it offers: the start, the scene's views (keys 1-9) and the ground walk mode stands on.
struct FlyCity {
  std::unique_ptr<BakedCity> baked;
  std::unique_ptr<Session> session;
  Camera start;
  std::vector<std::string> view_names;
  std::vector<Camera> view_cameras;
  GroundHeight ground;
};

std::unique_ptr<FlyCity> loadFlyCity(Renderer& renderer, const FlyArgs& args, int& exit_code) {
  auto city = std::make_unique<FlyCity>();
  if (args.source.tiles.empty())
    city->session =
        loadCityOnGpu(renderer, args.source, {args.flat_facades, args.quiet, false}, exit_code);
  else if ((city->baked = loadBakedCityOnGpu(renderer, args.source, {args.flat_facades, args.quiet},
                                             exit_code)))
    city->session = std::move(city->baked->session);
  if (!city->session) return nullptr;
  const Session& session = *city->session;
  const auto start = city->baked
                         ? resolveBakedCamera(args.source, session, city->baked->manifest, nullptr)
                         : resolveCamera(args.source, session, nullptr);
  if (!start) {
    exit_code = kExitUnusable;
    return nullptr;
  }
  city->start = *start;
  for (const auto& [name, geo] : session.scene.views) {
    city->view_names.push_back(name);
    city->view_cameras.push_back(toLocalCamera(geo, *session.frame, session.city.terrain.get()));
    const glm::dvec3 p = city->view_cameras.back().position;
    if (city->baked)
      city->view_cameras.back().position.z += bakedGroundHeight(session.city.terrain_chunks, p.x, p.y);
  }
  const Terrain* terrain = session.city.terrain.get();
  const std::vector<TerrainChunk>* baked_terrain =
      city->baked ? &city->session->city.terrain_chunks : nullptr;
  city->ground = [terrain, baked_terrain](double x, double y) {
    if (baked_terrain) return bakedGroundHeight(*baked_terrain, x, y);
    return terrain ? terrain->surfaceHeightAt(x, y) : 0.0;
  };
  return city;
}

// The camera path recorded with R (or --record from the first frame), written when stopped.
class PathRecorder {
 public:
  PathRecorder(const FlyArgs& args, std::string scene_file)
      : file_(args.record.empty() ? args.screenshot_dir + "/fly-path.json" : args.record),
        scene_file_(std::move(scene_file)) {
    if (!args.record.empty()) start();
  }
  bool active() const { return path_.has_value(); }
  void start() { path_ = CameraPath{scene_file_, {}}; }
  void add(const Camera& camera) {
    if (path_)
      path_->poses.push_back({std::chrono::duration<double>(Clock::now() - began_).count(), camera});
  }
  // Writes the path and stops; the message says where, or why not.
  std::string finish() {
    std::string message;
    try {
      saveCameraPath(file_, *path_);
      message = "recorded " + std::to_string(path_->poses.size()) + " frames into " + file_;
    } catch (const CameraPathError& e) {
      message = std::string("error: ") + e.what();
    }
    path_.reset();
    return message;
  }

 private:
  std::string file_;
  std::string scene_file_;
  Clock::time_point began_ = Clock::now();
  std::optional<CameraPath> path_;
};

// The frame loop: input, the panel, the camera, render, present, screenshots.
class FlyLoop {
 public:
  FlyLoop(const FlyArgs& args, const FlyPlan& plan, Renderer& renderer, FlyCity& city,
          GLFWwindow* window, WindowEvents& events, WindowSurface& sink, FlyUi* ui)
      : args_(args), plan_(plan), renderer_(renderer), city_(city), window_(window),
        events_(events), sink_(sink), ui_(ui), ui_visible_(ui != nullptr),
        input_reader_(window), recorder_(args, city.session->scene.file.string()),
        resize_to_(plan.resize_to) {
    camera_ = plan.path ? plan.path->cameraAt(0) : city.start;
    if (args.walk && !plan.path) controller_.setMode(FlyMode::Walk, camera_, city.ground);
    options_.night = args.night ? 1.0f : 0.0f;
    options_.local_hour = static_cast<float>(args.hour);
    options_.shadows = args.shadows;
    grammar_facades_ = !args.flat_facades;
    ui_state_.options = &options_;
    ui_state_.view_names = &city.view_names;
  }

  // Runs until the window closes or --frames frames were shown; the exit code.
  int run() {
    const auto loop_began = Clock::now();
    last_ = Clock::now();
    while (!glfwWindowShouldClose(window_)) {
      if (!step()) continue;
      ++frame_;
      if (args_.frames > 0 && frame_ >= std::size_t(args_.frames)) {
        const double seconds = std::chrono::duration<double>(Clock::now() - loop_began).count();
        if (!args_.quiet)
          std::fprintf(stderr, "fly: %zu frames in %.2f s (%.1f ms per frame, %ux%u, on %s)\n",
                       frame_, seconds, 1000 * seconds / double(frame_), options_.width,
                       options_.height, renderer_.deviceName().c_str());
        break;
      }
    }
    sink_.waitIdle();
    if (recorder_.active()) std::fprintf(stderr, "%s\n", recorder_.finish().c_str());
    return result_;
  }

 private:
  // One frame; false when nothing was shown (minimised, or the swapchain was out of date).
  bool step() {
    if (resize_to_.first > 0 && frame_ == std::size_t(args_.frames / 2)) {
      glfwSetWindowSize(window_, int(resize_to_.first), int(resize_to_.second));
      resize_to_ = {0, 0};
    }
    glfwPollEvents();
    glfwGetFramebufferSize(window_, &fb_width_, &fb_height_);
    if (fb_width_ == 0 || fb_height_ == 0) {  // minimised: nothing to draw, wait for the window
      glfwWaitEvents();
      last_ = Clock::now();
      return false;
    }
    const auto now = Clock::now();
    const double dt_s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    frame_rate_.add(dt_s);

    int view = -1;
    bool screenshot_key = false;
    const FlyInput input = readEvents(view, screenshot_key);
    moveCamera(input, view, dt_s);
    return renderAndPresent(screenshot_key);
  }

  // The keys and the panel: mode, recording, views, facades.
  FlyInput readEvents(int& view, bool& screenshot_key) {
    events_.ui_wants_keyboard = ui_visible_ && ui_->wantsKeyboard();
    events_.ui_wants_mouse = ui_visible_ && ui_->wantsMouse();
    const FlyInput input = input_reader_.read(events_);
    if (events_.toggle_ui && ui_) ui_visible_ = !ui_visible_;
    if (events_.toggle_walk)
      ui_state_.walk = controller_.mode != FlyMode::Walk;
    else
      ui_state_.walk = controller_.mode == FlyMode::Walk;
    std::string status;
    if (events_.toggle_record) {
      if (recorder_.active())
        status = recorder_.finish();
      else
        recorder_.start();
    }
    view = events_.view_key;
    screenshot_key = events_.screenshot;
    events_.toggle_ui = events_.toggle_walk = events_.toggle_record = events_.screenshot = false;
    events_.view_key = -1;

    if (ui_visible_) {
      ui_state_.grammar_facades = grammar_facades_;
      ui_state_.speed_mps = &controller_.speed();
      ui_state_.recording = recorder_.active();
      if (!status.empty()) ui_state_.status = status;
      ui_state_.fps = frame_rate_.fps();
      ui_state_.last_frame = frame_result_.timings.empty() ? nullptr : &frame_result_;
      ui_state_.camera = camera_;
      ui_state_.view_clicked = -1;
      ui_->build(ui_state_);
      if (ui_state_.view_clicked >= 0) view = ui_state_.view_clicked;
      if (ui_state_.grammar_facades != grammar_facades_) switchFacades(ui_state_.grammar_facades);
    } else if (!status.empty() && !args_.quiet) {
      std::fprintf(stderr, "%s\n", status.c_str());
    }
    return input;
  }

  void switchFacades(bool grammar) {
    grammar_facades_ = grammar;
    Session& session = *city_.session;
    if (grammar)
      useFacadeGrammars(renderer_, {}, session.scene.file.parent_path(), session.diagnostics, true);
    else
      renderer_.module<FacadeModule>().setColorShader({});
  }

  void moveCamera(const FlyInput& input, int view, double dt_s) {
    const FlyMode wanted_mode = ui_state_.walk ? FlyMode::Walk : FlyMode::BirdsEye;
    if (wanted_mode != controller_.mode) controller_.setMode(wanted_mode, camera_, city_.ground);
    // Scripted runs hold the last pose; interactive ones hand the camera back when it ends.
    if (plan_.path && (args_.frames > 0 || frame_ < plan_.path->poses.size())) {
      camera_ = plan_.path->cameraAt(frame_);  // by frame number: the same frames at any speed
      return;
    }
    if (view >= 0 && std::size_t(view) < city_.view_cameras.size()) {
      camera_ = city_.view_cameras[std::size_t(view)];
      if (controller_.mode == FlyMode::Walk) controller_.setMode(FlyMode::Walk, camera_, city_.ground);
    }
    applyWheel(controller_, input.wheel_steps);
    controller_.update(camera_, input, dt_s, city_.ground);
  }

  bool renderAndPresent(bool screenshot_key) {
    // A new size makes the next render() destroy its targets, which the last frame's blit may
    // still be reading.
    if (options_.width != uint32_t(fb_width_) || options_.height != uint32_t(fb_height_))
      sink_.waitIdle();
    options_.width = uint32_t(fb_width_);
    options_.height = uint32_t(fb_height_);
    const bool last_frame = args_.frames > 0 && frame_ + 1 == std::size_t(args_.frames);
    // Tiles stream in over the frames; a scripted run's screenshot shows the city settled for
    // its camera, as polis render would draw it.
    if (city_.baked && last_frame && !args_.screenshot.empty())
      city_.baked->loader->settle(camera_.position);
    else if (city_.baked)
      city_.baked->loader->update(camera_.position);
    frame_result_ = renderer_.render(camera_, options_);

    const bool want_file = (last_frame && !args_.screenshot.empty()) || screenshot_key;
    PresentRequest request;
    request.source = &renderer_.renderTargets();
    request.window_extent = {uint32_t(fb_width_), uint32_t(fb_height_)};
    FlyUi* ui = ui_;
    if (ui_visible_) request.overlay = [ui](VkCommandBuffer cb) { ui->record(cb); };
    request.read_back = want_file;
    PresentResult presented = sink_.present(request);
    if (!presented.presented) return false;  // resized or out of date: this frame again

    recorder_.add(camera_);
    if (want_file) saveScreenshot(presented, last_frame);
    return true;
  }

  void saveScreenshot(PresentResult& presented, bool last_frame) {
    const std::string file = last_frame && !args_.screenshot.empty()
                                 ? args_.screenshot
                                 : args_.screenshot_dir + "/fly-" + std::to_string(++screenshots_) + ".png";
    std::string message;
    if (!writeScreenshot(file, presented, ui_visible_, message) && last_frame) result_ = kExitUnusable;
    if (!args_.quiet || message.rfind("error", 0) == 0) std::fprintf(stderr, "%s\n", message.c_str());
    ui_state_.status = message;
  }

  const FlyArgs& args_;
  const FlyPlan& plan_;
  Renderer& renderer_;
  FlyCity& city_;
  GLFWwindow* window_;
  WindowEvents& events_;
  WindowSurface& sink_;
  FlyUi* ui_;
  bool ui_visible_;
  InputReader input_reader_;
  PathRecorder recorder_;
  std::pair<uint32_t, uint32_t> resize_to_;
  FlyController controller_;
  FrameOptions options_;
  bool grammar_facades_ = true;
  Camera camera_;
  FlyUiState ui_state_;
  FrameResult frame_result_;
  FrameRate frame_rate_;
  Clock::time_point last_;
  std::size_t frame_ = 0;
  int fb_width_ = 0, fb_height_ = 0;
  int screenshots_ = 0;
  int result_ = kExitOk;
};

}  // namespace

int runFly(const FlyArgs& args) {
  const std::optional<FlyPlan> plan = planFly(args);
  if (!plan) return kExitUnusable;
  glfwSetErrorCallback(onGlfwError);
  GlfwLibrary glfw;
  DeviceOptions device{args.device.validate, args.device.gpu, {}, args.device.memory_limit_mib << 20};
  if (!openGlfw(glfw, device)) return kExitUnusable;

  // The device first, so the city streams into it while it is generated (as polis render).
  auto renderer = Renderer::create(device);
  int exit_code = kExitOk;
  const std::unique_ptr<FlyCity> city = loadFlyCity(*renderer, args, exit_code);
  if (!city) return exit_code;

  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  const std::string title = "Polis - " + city->session->scene.name;
  WindowHandle window{glfwCreateWindow(int(plan->size.first), int(plan->size.second),
                                       title.c_str(), nullptr, nullptr)};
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

  FlyLoop loop(args, *plan, *renderer, *city, window.window, events, sink, ui.get());
  const int result = loop.run();
  ui.reset();
  const Session& session = *city->session;
  if (city->baked && !args.quiet)
    std::fprintf(stderr, "%s\n",
                 tileLoaderSummary(city->baked->loader->stats(), tileLoaderOptions(args.source)).c_str());
  if (session.diagnostics.count() && !args.quiet) session.diagnostics.print(stderr);
  const uint32_t validation = renderer->validationMessageCount();
  if (validation) std::fprintf(stderr, "vulkan validation: %u messages\n", validation);
  if (result == kExitOk && args.strict && (session.diagnostics.count() || validation))
    return kExitWarnings;
  return result;
}

}  // namespace polis
