#include "anim/sampler.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/assert.h"

namespace penumbra::anim {
namespace {

using scene::AnimationSampler;
using scene::Interpolation;

// Number of floats per key in `values`: CUBICSPLINE stores three elements.
size_t key_stride(const AnimationSampler& s) {
  return s.interpolation == Interpolation::CubicSpline ? 3u * s.components : s.components;
}

// Pointer to the value v_k of key k (skipping the in-tangent for CUBICSPLINE).
const float* key_value(const AnimationSampler& s, size_t k) {
  const size_t offset = s.interpolation == Interpolation::CubicSpline ? s.components : 0u;
  return s.values.data() + k * key_stride(s) + offset;
}

void check_sampler(const AnimationSampler& s, std::span<float> out) {
  PENUMBRA_ASSERT(!s.times.empty(), "anim::sample: sampler has no keys");
  PENUMBRA_ASSERT(s.components > 0, "anim::sample: sampler has 0 components");
  PENUMBRA_ASSERT(s.values.size() == s.times.size() * key_stride(s),
                  "anim::sample: " + std::to_string(s.values.size()) + " values for " +
                      std::to_string(s.times.size()) + " keys of " + std::to_string(s.components) +
                      " components");
  PENUMBRA_ASSERT(out.size() == s.components, "anim::sample: output span has " + std::to_string(out.size()) +
                                                  " floats, sampler has " + std::to_string(s.components));
}

void copy_key(const AnimationSampler& s, size_t k, std::span<float> out) {
  const float* v = key_value(s, k);
  std::copy(v, v + s.components, out.begin());
}

void normalize_quat(std::span<float> q) {
  const float len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (len > 0.0f)
    for (float& c : q) c /= len;
}

}  // namespace

size_t find_key_interval(std::span<const float> times, float t) {
  if (times.size() < 2) return 0;
  // upper_bound: first key strictly after t; the interval starts one before.
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const size_t after = static_cast<size_t>(it - times.begin());
  if (after == 0) return 0;
  return std::min(after - 1, times.size() - 2);
}

glm::quat slerp_shortest(glm::quat a, glm::quat b, float s) {
  a = glm::normalize(a);
  b = glm::normalize(b);
  float d = glm::dot(a, b);
  if (d < 0.0f) {  // q and -q are the same rotation: take the shorter arc
    b = -b;
    d = -d;
  }
  if (d > 0.9995f) return glm::normalize(a * (1.0f - s) + b * s);
  const float theta0 = std::acos(std::min(d, 1.0f));
  const float theta = s * theta0;
  const float sin_theta = std::sin(theta);
  const float sin_theta0 = std::sin(theta0);
  const float scale_a = std::cos(theta) - d * sin_theta / sin_theta0;
  const float scale_b = sin_theta / sin_theta0;
  return glm::normalize(a * scale_a + b * scale_b);
}

void sample(const AnimationSampler& s, float t, bool is_rotation, std::span<float> out) {
  check_sampler(s, out);
  PENUMBRA_ASSERT(!is_rotation || s.components == 4, "anim::sample: rotation sampler needs 4 components");
  const size_t n = s.times.size();
  // Clamp: before the first key the first value, after the last the last.
  if (n == 1 || t <= s.times.front()) {
    copy_key(s, 0, out);
  } else if (t >= s.times.back()) {
    copy_key(s, n - 1, out);
  } else {
    const size_t k = find_key_interval(s.times, t);
    const float t0 = s.times[k];
    const float td = s.times[k + 1] - t0;
    const float u = (t - t0) / td;
    const uint32_t c = s.components;
    switch (s.interpolation) {
      case scene::Interpolation::Step:
        copy_key(s, k, out);
        break;
      case scene::Interpolation::Linear: {
        const float* v0 = key_value(s, k);
        const float* v1 = key_value(s, k + 1);
        if (is_rotation) {
          const glm::quat q = slerp_shortest(quat_from_xyzw(v0), quat_from_xyzw(v1), u);
          out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        } else {
          for (uint32_t i = 0; i < c; ++i) out[i] = v0[i] + u * (v1[i] - v0[i]);
        }
        break;
      }
      case scene::Interpolation::CubicSpline: {
        // Appendix C: p(t) = (2s^3-3s^2+1)v_k + td(s^3-2s^2+s)b_k
        //                  + (-2s^3+3s^2)v_{k+1} + td(s^3-s^2)a_{k+1}
        const float* v0 = key_value(s, k);
        const float* b0 = v0 + c;                   // out-tangent of key k
        const float* v1 = key_value(s, k + 1);
        const float* a1 = v1 - c;                   // in-tangent of key k+1
        const float u2 = u * u, u3 = u2 * u;
        const float h00 = 2.0f * u3 - 3.0f * u2 + 1.0f;
        const float h10 = td * (u3 - 2.0f * u2 + u);
        const float h01 = -2.0f * u3 + 3.0f * u2;
        const float h11 = td * (u3 - u2);
        for (uint32_t i = 0; i < c; ++i) out[i] = h00 * v0[i] + h10 * b0[i] + h01 * v1[i] + h11 * a1[i];
        break;
      }
    }
  }
  if (is_rotation) normalize_quat(out);
}

glm::vec3 sample_vec3(const AnimationSampler& s, float t) {
  PENUMBRA_ASSERT(s.components == 3, "anim::sample_vec3: sampler has " + std::to_string(s.components) +
                                         " components, translation/scale need 3");
  float v[3];
  sample(s, t, false, std::span<float>(v, 3));
  return glm::vec3(v[0], v[1], v[2]);
}

glm::quat sample_rotation(const AnimationSampler& s, float t) {
  PENUMBRA_ASSERT(s.components == 4, "anim::sample_rotation: sampler has " + std::to_string(s.components) +
                                         " components, rotation needs 4");
  float v[4];
  sample(s, t, true, std::span<float>(v, 4));
  return quat_from_xyzw(v);
}

void sample_weights(const AnimationSampler& s, float t, std::vector<float>& out) {
  out.resize(s.components);
  sample(s, t, false, out);
}

}  // namespace penumbra::anim
