#pragma once
// Input to DemoControls, and DemoControls to the frame loop. Keys are the
// demo's own names (Key), so the window (GLFW), --script and tests all speak
// the same language; windowed.cpp maps GLFW's codes onto them.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/result.h"
#include "game/demo_controls.h"
#include "frame/frame_loop.h"

namespace penumbra::game {

enum class Key : uint8_t {
  W, A, S, D, Q, E,          // fly: forward, left, back, right, down, up
  Shift,                     // fly faster
  Left, Right, Up, Down,     // move the light along x and z
  PageUp, PageDown,          // move the light up and down
  Comma, Period,             // turn the light (yaw)
  Semicolon, Apostrophe,     // tilt the light (pitch)
  LeftBracket, RightBracket, // shrink and grow the light
  Num1, Num2, Num3, Num4,    // technique: VIR, MVR, PCSS, off
  V, R, L,                   // double V, R (with shift: halve), next LoD
  P, Minus, Equal,           // pause animation; slower, faster
  F1, F2, F3, F4, F5,        // debug views: shaded, visibility, point cloud, sampling rate, shadow map
  N,                         // next shadow-map layer (debug view 5)
  F12,                       // screenshot
  T,                         // trace the next 60 frames
  H,                         // hide or show the overlay
  Escape,                    // quit
  Count,
};

std::string_view key_name(Key key);
std::optional<Key> key_from_name(std::string_view name);

// What is held and how the mouse moved since the last frame.
struct InputState {
  std::array<bool, static_cast<size_t>(Key::Count)> held{};
  bool look = false;         // right mouse button held: the mouse turns the camera
  glm::vec2 mouse_delta{0.0f};  // pixels since the last frame
  bool held_key(Key key) const { return held[static_cast<size_t>(key)]; }
};

inline constexpr float kLookRadiansPerPixel = 0.003f;
inline constexpr float kFastFactor = 4.0f;
inline constexpr uint32_t kTraceFrames = 60;

// Moves and turns the fly camera by one frame of held keys and mouse motion.
void update_fly_camera(FlyCamera& camera, const InputState& input, float dt_s);
// The camera's unit view direction.
glm::vec3 fly_forward(const FlyCamera& camera);
// Held keys that move the light, per frame.
void update_light(LightControls& light, const InputState& input, float dt_s);
// The orientation yaw and pitch give (no roll: a file's light keeps its own
// until the player turns it, apply_controls).
glm::quat light_orientation(const LightControls& light);
// A key press (not hold): technique, V, R, LoD, debug views, requests.
void press_key(DemoControls& controls, Key key, bool shift);

// The scene's camera, light and shadow settings as controls.
DemoControls controls_from_loop(render::FrameLoop& loop);

// Applies the controls to the loop: what differs from `applied` (the
// controls last applied; nullopt: everything). Changed shadow settings go as
// a request that the frame's apply_shadow_settings_requests system applies
// or refuses; a light placed at non-finite numbers is refused here.
Status apply_controls(DemoControls& controls, const std::optional<DemoControls>& applied, render::FrameLoop& loop);
// After the frame: the reason its settings request was refused, if it was,
// with the controls set back to the loop's current settings.
std::optional<std::string> take_refused_settings(DemoControls& controls, render::FrameLoop& loop);

}  // namespace penumbra::game
