#pragma once
// Sampling one glTF animation sampler at a time t (glTF 2.0 §3.11 and
// Appendix C, "Animation Sampler Interpolation Modes").
//
// The sampler's values are flattened as scene/asset.h describes: `components`
// floats per element (3 for translation/scale, 4 for rotation stored x,y,z,w,
// the morph-target count for weights); CUBICSPLINE stores (in-tangent a_k,
// value v_k, out-tangent b_k) per key. Times outside [times.front(),
// times.back()] are clamped to it.
#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/asset.h"

namespace penumbra::anim {

// Index k of the key interval [times[k], times[k+1]] that holds t, found by
// binary search: the last k with times[k] <= t, limited to [0, size-2]. For a
// single key it returns 0. t is not clamped here (t before the first key gives
// 0, after the last gives size-2).
size_t find_key_interval(std::span<const float> times, float t);

// Samples any path into `out` (out.size() == sampler.components). When
// `is_rotation` LINEAR slerps along the shortest path and every mode returns a
// unit quaternion (x,y,z,w). Weights and vectors are returned as computed.
void sample(const scene::AnimationSampler& sampler, float t, bool is_rotation, std::span<float> out);

// Typed wrappers. Asserts that components is 3 (vec3) or 4 (rotation).
glm::vec3 sample_vec3(const scene::AnimationSampler& sampler, float t);
glm::quat sample_rotation(const scene::AnimationSampler& sampler, float t);
// Resizes `out` to components and samples the morph weights.
void sample_weights(const scene::AnimationSampler& sampler, float t, std::vector<float>& out);

// Appendix C's slerp: shortest path (negates b when dot(a, b) < 0), linear
// interpolation when nearly parallel, result normalized. s in [0, 1].
glm::quat slerp_shortest(glm::quat a, glm::quat b, float s);

// glm::quat from the file's x,y,z,w order (glm's constructor takes w first).
inline glm::quat quat_from_xyzw(const float* v) { return glm::quat(v[3], v[0], v[1], v[2]); }

}  // namespace penumbra::anim
