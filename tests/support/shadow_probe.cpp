#include "support/shadow_probe.h"

#include <algorithm>
#include <cmath>

namespace penumbra::render {
namespace {

constexpr float kGroundEpsilon = 1e-3f;

// Slab test: does the ray origin + t * dir, t > 0, hit the box?
bool ray_hits_box(const glm::vec3& origin, const glm::vec3& dir, const Bounds& box, float max_t = 1e30f) {
  float t_min = 1e-4f, t_max = max_t;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(dir[axis]) < 1e-8f) {
      if (origin[axis] < box.min[axis] || origin[axis] > box.max[axis]) return false;
      continue;
    }
    float t0 = (box.min[axis] - origin[axis]) / dir[axis];
    float t1 = (box.max[axis] - origin[axis]) / dir[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_min = std::max(t_min, t0);
    t_max = std::min(t_max, t1);
    if (t_min > t_max) return false;
  }
  return true;
}

bool is_occluder(const DrawItem& draw) { return draw.world_bounds.max.y - draw.world_bounds.min.y > 0.1f; }

bool occluded(const FramePacket& packet, const glm::vec3& origin, const glm::vec3& dir, float max_t = 1e30f) {
  for (const DrawItem& draw : packet.draws)
    if (is_occluder(draw) && ray_hits_box(origin, dir, draw.world_bounds, max_t)) return true;
  return false;
}

std::optional<glm::vec2> to_pixel(const glm::mat4& view_proj, const glm::vec3& p, uint32_t width, uint32_t height) {
  const glm::vec4 clip = view_proj * glm::vec4(p, 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  // The projection already flips y, so ndc.y grows downwards like framebuffer rows.
  const glm::vec2 pixel{(ndc.x * 0.5f + 0.5f) * static_cast<float>(width),
                        (ndc.y * 0.5f + 0.5f) * static_cast<float>(height)};
  const float margin = 8.0f;
  if (pixel.x < margin || pixel.y < margin || pixel.x > static_cast<float>(width) - margin ||
      pixel.y > static_cast<float>(height) - margin)
    return std::nullopt;
  return pixel;
}

// A directional light (FrameUniforms::light_direction.w = 0) or a light at a
// position (w = 1: the area light's centre).
struct ProbeLight {
  glm::vec4 source;
  glm::vec3 direction_from(const glm::vec3& p) const {
    return source.w > 0.5f ? glm::normalize(glm::vec3(source) - p) : glm::normalize(glm::vec3(source));
  }
  float distance_from(const glm::vec3& p) const { return source.w > 0.5f ? glm::length(glm::vec3(source) - p) : 1e30f; }
  bool blocked(const FramePacket& packet, const glm::vec3& p) const {
    return occluded(packet, p, direction_from(p), distance_from(p));
  }
  // Where the ray from the light through `inside` meets the ground (y = 0).
  std::optional<glm::vec3> ground_below(const glm::vec3& inside) const {
    if (source.w > 0.5f) {
      const glm::vec3 l(source);
      if (l.y <= inside.y + 1e-3f) return std::nullopt;
      return l + (inside - l) * (l.y / (l.y - inside.y));
    }
    const glm::vec3 to_light = glm::normalize(glm::vec3(source));
    if (to_light.y <= 0.05f) return std::nullopt;
    return inside - to_light * (inside.y / to_light.y);
  }
};

// Lit with a margin: the ground point and a ring of neighbours all see the light.
bool clearly_lit(const FramePacket& packet, const glm::vec3& ground, const ProbeLight& light) {
  for (float dx : {-0.4f, 0.0f, 0.4f}) {
    for (float dz : {-0.4f, 0.0f, 0.4f}) {
      if (light.blocked(packet, ground + glm::vec3(dx, kGroundEpsilon, dz))) return false;
    }
  }
  return true;
}

// Surely shadowed: the point and its near neighbours all have an occluder
// between them and the light, and the camera sees the point (it is not behind
// an occluder, where the pixel would show the occluder instead).
bool clearly_shadowed_and_visible(const FramePacket& packet, const glm::vec3& ground, const ProbeLight& light) {
  for (float dx : {-0.1f, 0.0f, 0.1f})
    for (float dz : {-0.1f, 0.0f, 0.1f})
      if (!light.blocked(packet, ground + glm::vec3(dx, kGroundEpsilon, dz))) return false;
  const glm::vec3 eye = packet.world.camera_position;
  const glm::vec3 origin = ground + glm::vec3(0.0f, kGroundEpsilon, 0.0f);
  const float distance = glm::length(eye - origin);
  return !occluded(packet, origin, (eye - origin) / distance, distance);
}

}  // namespace

std::optional<ShadowProbe> find_shadow_probe(const FramePacket& packet, uint32_t width, uint32_t height,
                                             std::optional<size_t> caster) {
  const ProbeLight light{packet.world.light};
  const glm::mat4& view_proj = packet.world.camera_view_proj;
  std::optional<glm::vec2> shadowed, lit;
  // Ground points straight below points inside each occluder, along the light.
  for (size_t d = 0; d < packet.draws.size(); ++d) {
    const DrawItem& draw = packet.draws[d];
    if (!is_occluder(draw) || (caster && *caster != d)) continue;
    const Bounds& b = draw.world_bounds;
    for (float fx : {0.5f, 0.25f, 0.75f}) {
      for (float fz : {0.5f, 0.25f, 0.75f}) {
        for (float fy : {0.5f, 0.25f, 0.75f}) {
          if (shadowed) break;
          const glm::vec3 inside = b.min + (b.max - b.min) * glm::vec3(fx, fy, fz);
          const std::optional<glm::vec3> ground = light.ground_below(inside);
          if (ground && clearly_shadowed_and_visible(packet, *ground, light))
            shadowed = to_pixel(view_proj, *ground, width, height);
        }
      }
    }
  }
  // Candidates on a ring around the scene's centre, nearest first.
  const glm::vec3 middle = 0.5f * (packet.scene_bounds.min + packet.scene_bounds.max);
  for (float radius = 1.5f; radius < 6.0f && !lit; radius += 0.5f) {
    for (int step = 0; step < 16 && !lit; ++step) {
      const float angle = 6.2831853f * static_cast<float>(step) / 16.0f;
      const glm::vec3 ground{middle.x + radius * std::cos(angle), 0.0f, middle.z + radius * std::sin(angle)};
      if (ground.x < packet.scene_bounds.min.x || ground.x > packet.scene_bounds.max.x ||
          ground.z < packet.scene_bounds.min.z || ground.z > packet.scene_bounds.max.z)
        continue;
      if (clearly_lit(packet, ground, light)) lit = to_pixel(view_proj, ground, width, height);
    }
  }
  if (!shadowed || !lit) return std::nullopt;
  return ShadowProbe{*shadowed, *lit};
}

ShadowContrast measure_shadow_contrast(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height,
                                       const ShadowProbe& probe, int radius) {
  auto mean_luminance = [&](glm::vec2 centre) {
    double sum = 0.0;
    int count = 0;
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = std::clamp(static_cast<int>(centre.x) + dx, 0, static_cast<int>(width) - 1);
        const int y = std::clamp(static_cast<int>(centre.y) + dy, 0, static_cast<int>(height) - 1);
        const uint8_t* p = &rgba[(static_cast<size_t>(y) * width + static_cast<size_t>(x)) * 4];
        sum += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
        ++count;
      }
    }
    return static_cast<float>(sum / count);
  };
  return {mean_luminance(probe.shadowed_pixel), mean_luminance(probe.lit_pixel)};
}

}  // namespace penumbra::render
