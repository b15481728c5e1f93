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

struct AssertionFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class AnimTest : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = set_assert_handler([](const std::string& message) { throw AssertionFailure(message); });
  }
  void TearDown() override { set_assert_handler(previous_); }

  // The assertion message `f` raised, or "" if it raised none.
  template <class F>
  static std::string assert_message(F&& f) {
    try {
      f();
    } catch (const AssertionFailure& e) {
      return e.what();
    }
    return "";
  }

 private:
  AssertHandler previous_ = nullptr;
};

}  // namespace penumbra::anim::test_support
