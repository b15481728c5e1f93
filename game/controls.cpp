#include "game/controls.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "anim/animation_systems.h"
#include "render/components.h"
#include "render/shadow_settings_schema.h"
#include "shared/point_types.h"

namespace penumbra::game {
namespace {

constexpr std::array<std::string_view, static_cast<size_t>(Key::Count)> kKeyNames = {
    "W",  "A",  "S",  "D",  "Q",  "E",  "Shift", "Left", "Right", "Up", "Down", "PageUp", "PageDown", "Comma",
    "Period", "Semicolon", "Apostrophe", "LeftBracket", "RightBracket", "1", "2", "3", "4", "V", "R", "L", "P",
    "Minus", "Equal", "F1", "F2", "F3", "F4", "F5", "N", "F12", "T", "H", "Escape"};

constexpr float kMaxPitch = 1.55f;  // just short of straight up or down: the view basis stays defined
constexpr float kLightMetresPerSecond = 2.0f;
constexpr float kLightDegreesPerSecond = 45.0f;
constexpr float kLightGrowthPerSecond = 1.5f;  // size factor per second
constexpr uint32_t kMaxViews = 256;
constexpr uint32_t kMinResolution = 64, kMaxResolution = 4096;

float axis(const InputState& input, Key negative, Key positive) {
  return (input.held_key(positive) ? 1.0f : 0.0f) - (input.held_key(negative) ? 1.0f : 0.0f);
}

// The settings the controls show, as `settings` has them.
void show_settings(DemoControls& controls, const render::ShadowSettings& settings) {
  controls.technique = settings.technique;
  controls.views = settings.views;
  controls.resolution = settings.resolution;
  controls.lod = settings.vir.lod;
  controls.hybrid = settings.vir.hybrid;
}

render::ShadowSettings settings_with(const render::ShadowSettings& current, const DemoControls& controls) {
  render::ShadowSettings settings = current;
  settings.technique = controls.technique;
  settings.views = controls.views;
  settings.resolution = controls.resolution;
  settings.vir.lod = controls.lod;
  settings.vir.hybrid = controls.hybrid;
  // The sampling-rate view costs a pass of its own: only while it is shown.
  const bool sampling_shown = controls.debug_view == DebugView::SamplingRate;
  settings.vir.sampling_view = sampling_shown ? std::max(1u, controls.sampling_view_mode) : controls.sampling_view_mode;
  return settings;
}

}  // namespace

// The light shines along its local -Z: yaw about +y, then pitch about x.
glm::quat light_orientation(const LightControls& light) {
  return glm::angleAxis(glm::radians(light.yaw_degrees), glm::vec3(0.0f, 1.0f, 0.0f)) *
         glm::angleAxis(glm::radians(light.pitch_degrees), glm::vec3(1.0f, 0.0f, 0.0f));
}

std::string_view key_name(Key key) { return kKeyNames[static_cast<size_t>(key)]; }

std::optional<Key> key_from_name(std::string_view name) {
  for (size_t i = 0; i < kKeyNames.size(); ++i) {
    if (kKeyNames[i] == name) return static_cast<Key>(i);
  }
  return std::nullopt;
}

glm::vec3 fly_forward(const FlyCamera& camera) {
  const float c = std::cos(camera.pitch_radians);
  return {-std::sin(camera.yaw_radians) * c, std::sin(camera.pitch_radians), -std::cos(camera.yaw_radians) * c};
}

void update_fly_camera(FlyCamera& camera, const InputState& input, float dt_s) {
  if (input.look) {
    camera.yaw_radians -= input.mouse_delta.x * kLookRadiansPerPixel;
    camera.pitch_radians = std::clamp(camera.pitch_radians - input.mouse_delta.y * kLookRadiansPerPixel,
                                      -kMaxPitch, kMaxPitch);
  }
  const glm::vec3 forward = fly_forward(camera);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 move = forward * axis(input, Key::S, Key::W) + right * axis(input, Key::A, Key::D) +
                         glm::vec3(0.0f, 1.0f, 0.0f) * axis(input, Key::Q, Key::E);
  if (glm::dot(move, move) == 0.0f) return;
  const float speed = camera.speed * (input.held_key(Key::Shift) ? kFastFactor : 1.0f);
  camera.position += glm::normalize(move) * speed * dt_s;
}

void update_light(LightControls& light, const InputState& input, float dt_s) {
  light.center += glm::vec3(axis(input, Key::Left, Key::Right), axis(input, Key::PageDown, Key::PageUp),
                            axis(input, Key::Up, Key::Down)) *
                  kLightMetresPerSecond * dt_s;
  light.yaw_degrees += axis(input, Key::Period, Key::Comma) * kLightDegreesPerSecond * dt_s;
  light.pitch_degrees = std::clamp(
      light.pitch_degrees + axis(input, Key::Semicolon, Key::Apostrophe) * kLightDegreesPerSecond * dt_s, -179.0f,
      -1.0f);
  const float grow = axis(input, Key::LeftBracket, Key::RightBracket);
  if (grow != 0.0f) {
    light.size = glm::clamp(light.size * std::pow(kLightGrowthPerSecond, grow * dt_s), glm::vec2(0.01f),
                            glm::vec2(50.0f));
  }
}

void press_key(DemoControls& controls, Key key, bool shift) {
  switch (key) {
    case Key::Num1: controls.technique = render::ShadowTechnique::Vir; break;
    case Key::Num2: controls.technique = render::ShadowTechnique::Mvr; break;
    case Key::Num3: controls.technique = render::ShadowTechnique::Pcss; break;
    case Key::Num4: controls.technique = render::ShadowTechnique::Off; break;
    case Key::V:
      controls.views = shift ? std::max(1u, controls.views / 2) : std::min(kMaxViews, controls.views * 2);
      break;
    case Key::R:
      controls.resolution = shift ? std::max(kMinResolution, controls.resolution / 2)
                                  : std::min(kMaxResolution, controls.resolution * 2);
      break;
    case Key::L: controls.lod = controls.lod + 1; break;  // wrapped by apply_controls (PENUMBRA_MAX_POINT_LEVELS)
    case Key::P: controls.animation_paused = !controls.animation_paused; break;
    case Key::Minus: controls.animation_speed = std::max(0.125f, controls.animation_speed / 2.0f); break;
    case Key::Equal: controls.animation_speed = std::min(8.0f, controls.animation_speed * 2.0f); break;
    case Key::F1: controls.debug_view = DebugView::Shaded; break;
    case Key::F2: controls.debug_view = DebugView::Visibility; break;
    case Key::F3: controls.debug_view = DebugView::PointCloud; break;
    case Key::F4: controls.debug_view = DebugView::SamplingRate; break;
    case Key::F5: controls.debug_view = DebugView::ShadowMap; break;
    case Key::N: controls.shadow_map_layer = (controls.shadow_map_layer + 1) % std::max(1u, controls.views); break;
    case Key::F12: controls.screenshot_requested = true; break;
    case Key::T: controls.trace_frames_requested = kTraceFrames; break;
    case Key::H: controls.overlay_visible = !controls.overlay_visible; break;
    case Key::Escape: controls.quit_requested = true; break;
    default: break;  // held keys: the camera and the light
  }
}

DemoControls controls_from_loop(render::FrameLoop& loop) {
  DemoControls controls;
  ecs::Registry& registry = loop.registry();
  const render::Camera& camera = registry.get<render::Camera>(loop.scene().camera);
  const glm::vec3 forward = glm::normalize(camera.target - camera.position);
  controls.camera.position = camera.position;
  controls.camera.pitch_radians = std::clamp(std::asin(forward.y), -kMaxPitch, kMaxPitch);
  controls.camera.yaw_radians = std::atan2(-forward.x, -forward.z);
  if (const auto* light = registry.try_get<render::AreaLight>(loop.scene().light)) {
    const glm::vec3 n = light->shape.normal();
    controls.light.center = light->shape.center;
    controls.light.pitch_degrees = glm::degrees(std::asin(std::clamp(n.y, -1.0f, 1.0f)));
    controls.light.yaw_degrees = glm::degrees(std::atan2(-n.x, -n.z));
    controls.light.size = {light->shape.width, light->shape.height};
  }
  if (const auto* settings = registry.try_get<render::ShadowSettings>(loop.scene().light)) {
    controls.technique = settings->technique;
    controls.views = settings->views;
    controls.resolution = settings->resolution;
    controls.lod = settings->vir.lod;
    controls.hybrid = settings->vir.hybrid;
    controls.sampling_view_mode = settings->vir.sampling_view;
  }
  registry.view<const anim::AnimationPlayback>().each([&](ecs::Entity, const anim::AnimationPlayback& playback) {
    controls.animation_paused = !playback.playing;
    controls.animation_speed = playback.speed_scale;
  });
  return controls;
}

Status apply_controls(DemoControls& controls, const std::optional<DemoControls>& applied, render::FrameLoop& loop) {
  ecs::Registry& registry = loop.registry();
  render::Camera& camera = registry.get<render::Camera>(loop.scene().camera);
  // The file's camera keeps its direction and roll until the player turns it
  // (the fly camera's yaw and pitch say neither a roll nor straight down).
  const bool camera_turned = !applied || applied->camera.yaw_radians != controls.camera.yaw_radians ||
                             applied->camera.pitch_radians != controls.camera.pitch_radians;
  const glm::vec3 forward = camera_turned ? fly_forward(controls.camera) : camera.target - camera.position;
  if (camera_turned) camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.position = controls.camera.position;
  camera.target = controls.camera.position + forward;

  auto* light = registry.try_get<render::AreaLight>(loop.scene().light);
  // A value typed into the overlay may be anything: the light keeps its place and size.
  const glm::vec3& c = controls.light.center;
  const glm::vec2& size = controls.light.size;
  const bool finite = std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(size.x) &&
                      std::isfinite(size.y);
  if (light && !finite) {
    controls.light.center = light->shape.center;
    controls.light.size = {light->shape.width, light->shape.height};
    return Error{"area light: position and size must be finite numbers; the light stays where it was"};
  }
  if (light) {
    // Only what changed: the scene's own orientation (its roll about the
    // normal) stays until the player turns the light.
    const bool turned = !applied || applied->light.yaw_degrees != controls.light.yaw_degrees ||
                        applied->light.pitch_degrees != controls.light.pitch_degrees;
    if (turned) light->shape.orientation = light_orientation(controls.light);
    light->shape.center = controls.light.center;
    light->shape.width = controls.light.size.x;
    light->shape.height = controls.light.size.y;
  }

  registry.view<anim::AnimationPlayback>().each([&](ecs::Entity, anim::AnimationPlayback& playback) {
    playback.playing = !controls.animation_paused;
    playback.speed_scale = controls.animation_speed;
  });

  auto* settings = registry.try_get<render::ShadowSettings>(loop.scene().light);
  if (!settings) return Ok{};
  controls.lod = controls.lod % PENUMBRA_MAX_POINT_LEVELS;
  controls.shadow_map_layer = std::min(controls.shadow_map_layer, std::max(1u, controls.views) - 1);
  loop.set_debug_view(controls.debug_view, controls.shadow_map_layer);
  render::ShadowSettings wanted = settings_with(*settings, controls);
  const std::vector<std::string> assignments = std::exchange(controls.shadow_assignments, {});
  for (const std::string& assignment : assignments)
    if (Status set = render::apply_shadow_assignment(wanted, assignment); !set) return set;
  if (!assignments.empty()) show_settings(controls, wanted);  // an assignment may set what the controls show
  if (assignments.empty() && wanted.technique == settings->technique && wanted.views == settings->views &&
      wanted.resolution == settings->resolution && wanted.vir.lod == settings->vir.lod &&
      wanted.vir.hybrid == settings->vir.hybrid && wanted.vir.sampling_view == settings->vir.sampling_view) {
    return Ok{};
  }
  // Applied or refused by this frame's apply_shadow_settings_requests
  // (take_refused_settings shows a refusal).
  return loop.request_shadow_settings(wanted);
}

std::optional<std::string> take_refused_settings(DemoControls& controls, render::FrameLoop& loop) {
  auto refusal = loop.take_shadow_settings_refusal();
  if (!refusal) return std::nullopt;
  // The controls show what is rendered.
  if (const auto* settings = loop.registry().try_get<render::ShadowSettings>(loop.scene().light))
    show_settings(controls, *settings);
  return refusal->reason;
}

}  // namespace penumbra::game
