#pragma once
// What the player controls, in one place: keys, the overlay's widgets and
// --script events all edit a DemoControls; apply_controls (controls.cpp)
// turns the edits into the frame loop's camera, light, animation and shadow
// settings once per frame. Nothing here touches Vulkan.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/components.h"
#include "render/debug_view.h"

namespace penumbra::game {

// What the frame shows instead of the shaded image (the debug views, F1 to F5).
using render::DebugView;

// The fly camera: position plus yaw (about +y, 0 looks along -z) and pitch.
struct FlyCamera {
  glm::vec3 position{6.0f, 5.0f, 8.0f};
  float yaw_radians = 0.0f;
  float pitch_radians = 0.0f;
  float speed = 3.0f;  // world units per second; shift multiplies it by 4
};

// The area light: where it is, which way it faces, how big it is.
struct LightControls {
  glm::vec3 center{0.0f, 6.0f, 0.0f};
  float yaw_degrees = 0.0f;    // about +y
  float pitch_degrees = -90.0f;  // -90: straight down
  glm::vec2 size{2.0f, 2.0f};  // full width, height (world units)
};

struct DemoControls {
  FlyCamera camera;
  LightControls light;
  bool animation_paused = false;
  float animation_speed = 1.0f;
  render::ShadowTechnique technique = render::ShadowTechnique::Vir;
  uint32_t views = 16;       // V
  uint32_t resolution = 512;  // R
  uint32_t lod = 0;          // VIR level the views splat
  bool hybrid = false;       // VIR: raster or points per mesh (VirSettings::hybrid; --vir-hybrid)
  DebugView debug_view = DebugView::Shaded;
  uint32_t shadow_map_layer = 0;  // DebugView::ShadowMap: which of the V maps
  uint32_t sampling_view_mode = 0;  // VirSettings::sampling_view outside DebugView::SamplingRate (--sampling-view)
  bool overlay_visible = true;   // H; screenshots show what the window shows
  // Requests the loop acts on once and clears.
  bool screenshot_requested = false;
  std::string screenshot_path;  // where the requested screenshot goes; empty: a numbered file
  uint32_t trace_frames_requested = 0;  // capture a trace of the next N frames
  bool quit_requested = false;
  std::optional<glm::uvec2> resize_request;  // a script's "resize W H": the window, or headless the frame
  // Any shadow setting as "name=value" (render/shadow_settings_schema.h:
  // a script's "set", the overlay's settings panel), requested with the rest
  // on the next apply_controls.
  std::vector<std::string> shadow_assignments;
};

}  // namespace penumbra::game
