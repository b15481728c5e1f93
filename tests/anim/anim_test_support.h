#pragma once
// Shared by the animation tests: builders for tiny hand-made samplers and
// assets, vector comparisons, and a fixture that turns PENUMBRA_ASSERT into an
// exception so misuse can be tested.
#include <gtest/gtest.h>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/assert.h"
#include "support/assert_capture.h"
#include "scene/asset.h"

namespace penumbra::anim::test_support {

inline scene::AnimationSampler make_sampler(scene::Interpolation mode, uint32_t components,
                                            std::vector<float> times, std::vector<float> values) {
  scene::AnimationSampler s;
  s.interpolation = mode;
  s.components = components;
  s.times = std::move(times);
  s.values = std::move(values);
  return s;
}

// A rotation of `degrees` about +Z as glTF stores it: x, y, z, w.
inline std::vector<float> z_rotation_xyzw(float degrees) {
  const float half = glm::radians(degrees) * 0.5f;
  return {0.0f, 0.0f, std::sin(half), std::cos(half)};
}

#define EXPECT_VEC3_NEAR(actual, ex, ey, ez, tol)        \
  do {                                                   \
    const glm::vec3 a_ = (actual);                       \
    EXPECT_NEAR(a_.x, (ex), (tol)) << "x of " #actual;   \
    EXPECT_NEAR(a_.y, (ey), (tol)) << "y of " #actual;   \
    EXPECT_NEAR(a_.z, (ez), (tol)) << "z of " #actual;   \
  } while (false)

using ::penumbra::test_support::AssertionFailure;
using AnimTest = ::penumbra::test_support::AssertCaptureTest;

}  // namespace penumbra::anim::test_support
