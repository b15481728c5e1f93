#pragma once
// The "native bound" for the GPU point splat: a multithreaded CPU atomic-min splat of points into
// many depth buffers. The GPU compute splat's throughput is compared against this in the same run,
// against the factored form, which does the arithmetic vir_splat.comp does.

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace penumbra::tools {

struct NativeSplatInput {
  std::span<const glm::vec4> points;     // xyz: position in the views' space (what view_proj multiplies); w ignored
  std::span<const glm::mat4> view_proj;  // one per view (Vulkan clip space: x,y in [-1,1], depth z/w in [0,1])
  uint32_t resolution = 0;               // R: each view is R x R
};

// The cleared depth value: +inf as float bits.
inline constexpr uint32_t kNativeSplatClearDepth = 0x7F800000u;

// Depths are float bits in uint32 (non-negative floats order like their bits), layer-major:
// depth[(v * R + y) * R + x]. clear_depths fills every texel with +inf (0x7F800000).
void clear_depths(std::span<uint32_t> depth);

// One worker per thread takes a contiguous chunk of points; every point loops over all views.
// clip = view_proj[v] * vec4(p.xyz, 1); skipped unless clip.w > 0; ndc = clip.xyz / clip.w;
// x = (ndc.x * 0.5 + 0.5) * R, y = (ndc.y * 0.5 + 0.5) * R (y not flipped), texel (floor(x), floor(y));
// skipped unless x, y in [0, R) and ndc.z in [0, 1] (NaN fails). Atomic min of the depth bits.
// threads == 0 means std::thread::hardware_concurrency(). Throws std::invalid_argument when
// depth.size() != views * R * R.
void native_splat(const NativeSplatInput& input, std::span<uint32_t> depth, uint32_t threads);

// The same splat through a light frame all views share (shader::ShadowView's factored projection,
// what the GPU's vir_splat.comp computes): q = (p.right, p.up, p.axis) once per point, then per view
// e = q - eye.xyz, skipped unless e.z > 0; u = e.x / e.z * map.x + map.y, v = e.y / e.z * map.z +
// map.w; x = u * R, y = v * R; depth = eye.w - depth_offset / e.z; the same bounds and atomic min.
struct FactoredView {
  glm::vec4 eye;          // xyz: the eye in the frame; w: f / (f - n)
  glm::vec4 tangent_map;  // image u, v from the tangents x / d, y / d (see above)
  float depth_offset = 0.0f;  // f n / (f - n)
};

struct FactoredSplatInput {
  std::span<const glm::vec4> points;  // xyz: position in the views' space; w ignored
  glm::vec3 right{1.0f, 0.0f, 0.0f}, up{0.0f, 1.0f, 0.0f}, axis{0.0f, 0.0f, 1.0f};  // the frame
  std::span<const FactoredView> views;
  uint32_t resolution = 0;
  // > 0: also leave out a view's texel when the point is farther than
  // sqrt(1/2) / near_centre_density texels from its centre, as vir_splat.comp's
  // one-texel path does (splat_common.glsl, near_texel_centre; the density of
  // the points). 0: every texel a point lands in (the bound as timed).
  float near_centre_density = 0.0f;
};

void native_splat(const FactoredSplatInput& input, std::span<uint32_t> depth, uint32_t threads);

}  // namespace penumbra::tools
