#pragma once
// The scene's components: plain structs, stored densely by the ECS. The CPU
// systems of render/systems.h transform them; the Render-phase systems of
// frame/render_systems.h turn the frame packet into frame-graph passes.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/result.h"
#include "lights/area_light.h"
#include "points/sets/point_character.h"
#include "points/vir_settings.h"
#include "render/mesh_shapes.h"
#include "shared/shadow_types.h"
#include "shared/shared_types.h"

namespace penumbra::render {

struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
};

struct WorldMatrix {
  glm::mat4 value{1.0f};
};

// Which of the renderer's meshes to draw, and in what colour.
struct MeshInstance {
  uint32_t mesh = 0;
  glm::vec4 base_color{0.8f, 0.8f, 0.8f, 1.0f};
  Bounds local_bounds;  // of the mesh, for fitting the shadow map to the scene
};

// Turns the entity about `axis` at a constant rate (the built-in scene's motion).
struct Spin {
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float radians_per_second = 0.5f;
};

struct Camera {
  glm::vec3 position{6.0f, 5.0f, 8.0f};
  glm::vec3 target{0.0f, 0.5f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};      // the image's up (a file camera's roll); need not be square to the view
  float vertical_fov_radians = 0.87f;  // about 50 degrees
  float near_plane = 0.1f;
  float far_plane = 100.0f;
  float aspect = 16.0f / 9.0f;
};

// A hard-shadow light for the first frame (area lights come with the shadow techniques).
struct DirectionalLight {
  glm::vec3 direction_to_light{-0.45f, 1.0f, -0.35f};
  glm::vec3 color{1.0f, 0.97f, 0.9f};
  float ambient = 0.18f;
  bool casts_shadow = true;
  uint32_t shadow_resolution = 1024;
  float depth_bias = 0.0015f;  // in NDC depth, subtracted from the reference
  float normal_offset = 0.03f;  // world units along the receiver normal
};

// How an area light's shadow is made (docs/ARCHITECTURE.md, "Area-light shadows").
enum class ShadowTechnique : uint8_t {
  Off,         // no shadow: nothing reads a shadow map, the graph culls every shadow pass
  Mvr,         // V depth-only passes, one per light sample, averaged (the accurate baseline)
  MvrLayered,  // the same V maps from one pass: a geometry shader routes each instance to its layer
  MvrMultiview,  // the same V maps from one multiview render pass (V <= maxMultiviewViewCount)
  Pcss,        // one map from the light's centre, blocker search and variable-radius PCF
  Vir,         // V maps splatted from one VIR point set (docs/ARCHITECTURE.md, "VIR points")
};

// VIR's own settings live with it (engine/points).
using points::PointGenerator;
using points::SplatMethod;
using points::SplatRead;
using points::VirSettings;

// A rectangular light: lights::AreaLightShape (emits along its local -Z).
struct AreaLight {
  lights::AreaLightShape shape;
  glm::vec3 color{1.0f, 0.97f, 0.9f};
  float ambient = 0.18f;  // fraction of the light's colour every surface gets unshadowed
};

// On the light: how its shadow is made. Biases: `raster_constant_bias` and
// `slope_bias` are the rasterizer's depth-bias factors when the maps are
// drawn; `depth_bias` is subtracted from the receiver's shadow-map depth
// (0..1) in the test; `normal_offset_texels` moves the receiver along its
// normal by that many shadow-map texels (at the receiver's depth) first.
struct ShadowSettings {
  ShadowTechnique technique = ShadowTechnique::Mvr;
  uint32_t views = 32;        // V, MVR; PCSS uses one view
  uint32_t resolution = 1024; // R x R per view
  float raster_constant_bias = 1.25f;
  float slope_bias = 1.75f;
  float depth_bias = 0.001f;
  float normal_offset_texels = 1.0f;
  bool pcf = true;            // MVR: bilinear PCF (one hardware 2x2 tap) per map
  uint32_t pcss_blocker_samples = 16;
  uint32_t pcss_filter_samples = 16;
  uint64_t seed = 1;
  bool rotate_per_frame = false;
  // MVR and PCSS rasterize each mesh's outline (render/mesh_outline.h: the
  // same surface within 1e-5 of its extent, a gridded plane as two
  // triangles) instead of its triangles: the raster side of VIR's hybrid,
  // given to the baseline so that comparisons stay fair (bench: mvr_outline).
  bool mvr_outlines = false;
  VirSettings vir;
};

// The number of light-sample views the settings make: V (at least one), or
// one, the centre, for PCSS. The one place V is derived from the settings:
// the light sampling, the limits check and everything after read the views
// the samples made.
inline uint32_t effective_view_count(const ShadowSettings& settings) {
  return settings.technique == ShadowTechnique::Pcss ? 1u : std::max(settings.views, 1u);
}

// The game's request for new shadow settings, on the light. The
// apply_shadow_settings_requests system (Input phase) checks it against the
// settings table's ranges (render/shadow_settings_schema.h) and the device
// (ShadowSettingsCheck), then applies it or refuses it naming the limit
// (ShadowSettingsRefusal); the request is gone either way.
struct ShadowSettingsRequest {
  ShadowSettings wanted;
};
struct ShadowSettingsRefusal {
  std::string reason;  // "views: 300 is outside 1..256"
};
// What the device allows, as the renderer checks it (AreaShadows::check_settings),
// put on the light by the frame loop.
struct ShadowSettingsCheck {
  std::function<Status(const ShadowSettings&)> fits;
};

// Written by the light-sampling system: this frame's sample positions.
struct LightSamples {
  std::vector<glm::vec3> positions;
};

// One draw of the frame, in world space.
struct DrawItem {
  uint32_t mesh = 0;                // index range in the renderer's tables
  int32_t skinned_vertices = -1;    // GpuSkinning mesh whose output holds the vertices; -1: the static buffer
  glm::mat4 model{1.0f};
  glm::vec4 base_color{1.0f};
  Bounds world_bounds;
  int32_t character = -1;           // skinned draws: index into FramePacket::characters; -1: none
};

// What the Extract phase hands to the Render phase: everything the GPU
// passes need, packed, so rendering reads no other component. Lives on the
// frame's singleton entity.
// The area light's shadow for this frame, packed by Extract.
struct AreaShadowPacket {
  ShadowTechnique technique = ShadowTechnique::Off;
  ShadowSettings settings;
  lights::AreaLightShape shape;
  std::vector<glm::vec3> samples;          // the V positions (PCSS: the centre)
  std::vector<shader::ShadowView> views;   // one per sample, fitted to the scene bounds
};

// The frame's camera and light in world coordinates, for CPU users (image
// checks, the ground truth). What the GPU gets is relative to the camera.
struct WorldFrame {
  glm::mat4 camera_view_proj{1.0f};
  glm::vec3 camera_position{0.0f};
  glm::vec4 light{0.0f, 1.0f, 0.0f, 0.0f};  // as FrameUniforms::light_direction: w = 1 a position, 0 a direction
};

// Draws, bounds, light samples and the light's shape are in world
// coordinates. `uniforms`, the shadow views and (when drawn) the model
// matrices are relative to the camera: the GPU works with world minus the
// camera position, formed in double on the CPU, so a scene far from the
// origin keeps its precision (float matrices carrying a 1 km translation put
// edges and receivers centimetres off).
struct FramePacket {
  std::vector<DrawItem> draws;
  // Every skinned character of the scene this frame, hidden ones with the
  // reason (cull_hidden_characters); DrawItem::character indexes them.
  std::vector<points::PointCharacter> characters;
  shader::FrameUniforms uniforms{};
  WorldFrame world;
  bool shadows = false;  // the directional light's hard shadow (built-in scene)
  uint32_t shadow_resolution = 1024;
  Bounds scene_bounds;      // what the shadow views are fitted to (render::shadow_receiver_bounds)
  bool draws_seen = false;  // scene_bounds holds an earlier frame's box
  bool area_light = false;  // lit by an AreaLight (then `area` holds its shadow)
  AreaShadowPacket area;
};

}  // namespace penumbra::render
