#pragma once
// `polis fly`: the city in a window (GLFW + Vulkan swapchain), flown through with the keyboard
// and mouse, with an ImGui panel and overlay; scripted runs (--frames N [--path FILE]) render N
// frames in the window and exit, writing the last image as it was presented (--screenshot).
// docs/fly.md describes the controls and the camera path format.
#include <string>

#include "apps/commands.hpp"

namespace polis {

struct FlyArgs {
  SourceArgs source;
  DeviceArgs device;
  std::string size = "1280x720";  // the window's initial size
  // With frames: resize the window to WxH halfway through (tests the swapchain recreation).
  std::string resize_to;
  int frames = 0;                      // > 0: render this many frames, then exit; 0: until closed
  std::string screenshot;              // with frames: the last frame's PNG
  std::string path;                    // camera path to play back, one pose per frame
  std::string record;                  // record a camera path from the first frame into this file
  std::string screenshot_dir = "out";  // F12's PNGs: fly-0001.png, ...
  bool no_ui = false;                  // no panel or overlay (images equal polis render's)
  bool walk = false;                   // start in walk mode
  bool flat_facades = false;
  bool night = false;
  double hour = 21.5;
  ShadowOptions shadows;  // --shadows on|off, --shadow-size N
  bool strict = false;  // exit 1 when any warning or validation message was reported
  bool quiet = false;
};

// Exit codes as commands.hpp: 2 when there is no display, no usable device or no city.
int runFly(const FlyArgs& args);

}  // namespace polis
