#pragma once
// Ray-traced visibility of a rectangular area light, per pixel of a camera
// grid: the reference the shadow-map techniques are measured against.
//
// Conventions. view_projection maps world to Vulkan clip space (NDC x right,
// y DOWN, depth in [0,1]); pixel (px, py) is the NDC point
// ((px + 0.5) / W * 2 - 1, (py + 0.5) / H * 2 - 1) and row 0 is the top. The
// primary ray starts at the camera position and goes through that point
// unprojected at NDC depth 0.5, which is finite for standard, reversed and
// infinite-far depth alike (so: perspective cameras). Its first hit is the
// receiver point; the geometric normal, turned towards the camera, is the
// receiver normal. Pixels without a hit are not receivers (mask 0).
//
// Visibility(p) = the fraction of shadow rays from p to light sample points
// that nothing blocks. Rays start at p + ray_offset * n with tnear =
// ray_offset and stop at (1 - 1e-4) of the distance to the sample. Samples
// below the receiver's tangent plane are not special-cased: the receiver
// itself (or the geometry behind it) blocks them, as it would light.
//
// Results depend on the inputs only, never on the thread count: each pixel's
// random numbers come from a hash of (seed, pixel index), and sums run in row order.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "groundtruth/embree_scene.h"
#include "metrics/visibility_image.h"

namespace penumbra::groundtruth {

struct Camera {
  glm::mat4 view_projection{1.0f};  // world -> Vulkan clip space
  glm::vec3 position{0.0f};         // world-space eye
  uint32_t width = 480;
  uint32_t height = 270;
};

// A rectangle, emitting uniformly over its area (from both faces). axis_u and
// axis_v are unit length and orthogonal (asserted). Half sizes 0: a point light.
struct RectLight {
  glm::vec3 center{0.0f};
  glm::vec3 axis_u{1.0f, 0.0f, 0.0f};
  glm::vec3 axis_v{0.0f, 0.0f, 1.0f};
  float half_width = 0.0f;   // along axis_u
  float half_height = 0.0f;  // along axis_v

  // (u, v) in [0,1]^2 over the rectangle; (0.5, 0.5) is the centre.
  glm::vec3 point(float u, float v) const {
    return center + axis_u * ((2.0f * u - 1.0f) * half_width) + axis_v * ((2.0f * v - 1.0f) * half_height);
  }
  bool is_point() const { return half_width == 0.0f && half_height == 0.0f; }
};

// Receiver points of a camera grid, row 0 at the top.
struct Receivers {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec3> positions;  // (0,0,0) where mask is 0
  std::vector<glm::vec3> normals;    // unit, facing the camera
  std::vector<uint8_t> mask;
};

struct ConvergedOptions {
  uint32_t strata_per_axis = 64;  // N: N x N jittered strata over the light
  uint64_t seed = 0;
  uint32_t threads = 0;  // 0: std::thread::hardware_concurrency()
};

// The converged estimate's own noise. The strata are split like a
// checkerboard into halves A and B (each covering the whole light), each
// giving a visibility estimate per pixel.
struct NoiseFloor {
  // RMSE over receivers of (A - B): what the raw data shows.
  double half_vs_half_rmse = 0.0;
  // half_vs_half_rmse / 2: the standard error of the full estimate (A + B) / 2,
  // since Var(A - B) = 2 s^2 and Var((A + B) / 2) = s^2 / 2 for independent
  // halves of variance s^2. Compare test-vs-reference errors with this one.
  // Caveat: the halves are only independent for occluders without structure
  // at the stratum scale; a blocker pattern whose projection onto the light
  // lines up with the checkerboard makes A and B disagree systematically and
  // inflates (overstates) this figure, while the full estimate stays fine.
  double full_estimate_error = 0.0;
};

struct TraceStats {
  uint64_t primary_rays = 0;
  uint64_t shadow_rays = 0;
  // Wall clock; includes the primary rays only when the call traced them
  // (the Camera overloads).
  double seconds = 0.0;
  double shadow_rays_per_second() const { return seconds > 0.0 ? static_cast<double>(shadow_rays) / seconds : 0.0; }
};

struct GroundTruth {
  metrics::VisibilityImage image;
  NoiseFloor noise;  // all zero in matched mode and for point lights: nothing random
  TraceStats stats;
};

Receivers trace_receivers(const EmbreeScene& scene, const Camera& camera, uint32_t threads = 0);

// Clears the mask of pixels on a depth discontinuity: where a 4-neighbour is
// a non-receiver or its receiver lies off this receiver's tangent plane by
// more than `relative_jump` times this receiver's distance to the camera. There a
// rasterizer and a ray through the pixel centre may well pick different
// surfaces, so a comparison would measure coverage, not shadows. Returns how
// many pixels it excluded.
size_t exclude_silhouettes(Receivers& receivers, const glm::vec3& camera_position, float relative_jump = 0.02f);

// Converged mode: N x N stratified jittered samples per pixel. A point light
// traces one ray per pixel (exact hard shadows, zero noise).
GroundTruth render_converged(const EmbreeScene& scene, const Receivers& receivers, const RectLight& light,
                             const ConvergedOptions& options = {});
GroundTruth render_converged(const EmbreeScene& scene, const Camera& camera, const RectLight& light,
                             const ConvergedOptions& options = {});

// Matched mode: the given light sample positions (at least one), the same for
// every pixel, e.g. exactly those a shadow-map technique rendered from.
GroundTruth render_matched(const EmbreeScene& scene, const Receivers& receivers,
                           std::span<const glm::vec3> light_samples, uint32_t threads = 0);
GroundTruth render_matched(const EmbreeScene& scene, const Camera& camera, std::span<const glm::vec3> light_samples,
                           uint32_t threads = 0);

// Visibility of one surface point (normal n, unit) for spot checks.
float point_visibility(const EmbreeScene& scene, const glm::vec3& position, const glm::vec3& normal,
                       std::span<const glm::vec3> light_samples);

}  // namespace penumbra::groundtruth
