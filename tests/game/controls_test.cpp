#include "game/controls.h"

#include <cmath>

#include <gtest/gtest.h>

namespace penumbra::game {
namespace {

InputState holding(std::initializer_list<Key> keys) {
  InputState input;
  for (Key k : keys) input.held[static_cast<size_t>(k)] = true;
  return input;
}

TEST(FlyCamera, WMovesAlongTheViewAndShiftIsFaster) {
  FlyCamera camera;
  camera.position = glm::vec3(0.0f);
  camera.yaw_radians = 0.0f;  // looks along -z
  update_fly_camera(camera, holding({Key::W}), 0.5f);
  EXPECT_NEAR(camera.position.z, -0.5f * camera.speed, 1e-5f);
  EXPECT_NEAR(camera.position.x, 0.0f, 1e-5f);
  const glm::vec3 slow = camera.position;
  update_fly_camera(camera, holding({Key::W, Key::Shift}), 0.5f);
  EXPECT_NEAR(glm::length(camera.position - slow), 0.5f * camera.speed * kFastFactor, 1e-4f);
  FlyCamera strafe;
  strafe.position = glm::vec3(0.0f);
  update_fly_camera(strafe, holding({Key::D, Key::E}), 1.0f);
  EXPECT_GT(strafe.position.x, 0.0f);  // right of -z is +x
  EXPECT_GT(strafe.position.y, 0.0f);
  EXPECT_NEAR(glm::length(strafe.position), strafe.speed, 1e-4f);  // diagonal is not faster
}

TEST(FlyCamera, MouseTurnsOnlyWhileLookingAndPitchIsClamped) {
  FlyCamera camera;
  InputState input;
  input.mouse_delta = {100.0f, 0.0f};
  update_fly_camera(camera, input, 0.016f);
  EXPECT_EQ(camera.yaw_radians, 0.0f);
  input.look = true;
  update_fly_camera(camera, input, 0.016f);
  EXPECT_NEAR(camera.yaw_radians, -100.0f * kLookRadiansPerPixel, 1e-6f);
  input.mouse_delta = {0.0f, -1e6f};
  update_fly_camera(camera, input, 0.016f);
  EXPECT_LT(camera.pitch_radians, 1.5708f);
  EXPECT_TRUE(std::isfinite(fly_forward(camera).x));
  EXPECT_NEAR(glm::length(fly_forward(camera)), 1.0f, 1e-5f);
}

TEST(Controls, KeyPressesChangeTechniqueViewsAndRequests) {
  DemoControls c;
  c.views = 16;
  c.resolution = 512;
  press_key(c, Key::Num2, false);
  EXPECT_EQ(c.technique, render::ShadowTechnique::Mvr);
  press_key(c, Key::Num4, false);
  EXPECT_EQ(c.technique, render::ShadowTechnique::Off);
  press_key(c, Key::V, false);
  EXPECT_EQ(c.views, 32u);
  press_key(c, Key::V, true);
  press_key(c, Key::V, true);
  EXPECT_EQ(c.views, 8u);
  press_key(c, Key::R, true);
  EXPECT_EQ(c.resolution, 256u);
  for (int i = 0; i < 10; ++i) press_key(c, Key::R, true);
  EXPECT_EQ(c.resolution, 64u);  // floor
  press_key(c, Key::P, false);
  EXPECT_TRUE(c.animation_paused);
  press_key(c, Key::F5, false);
  EXPECT_EQ(c.debug_view, DebugView::ShadowMap);
  press_key(c, Key::F12, false);
  EXPECT_TRUE(c.screenshot_requested);
  press_key(c, Key::T, false);
  EXPECT_EQ(c.trace_frames_requested, kTraceFrames);
  press_key(c, Key::Escape, false);
  EXPECT_TRUE(c.quit_requested);
}

TEST(Controls, LightKeysMoveTurnAndResizeTheLight) {
  LightControls light;
  const LightControls before = light;
  update_light(light, holding({Key::Right, Key::PageUp}), 0.5f);
  EXPECT_GT(light.center.x, before.center.x);
  EXPECT_GT(light.center.y, before.center.y);
  update_light(light, holding({Key::Comma, Key::RightBracket}), 1.0f);
  EXPECT_GT(light.yaw_degrees, before.yaw_degrees);
  EXPECT_GT(light.size.x, before.size.x);
  for (int i = 0; i < 100; ++i) update_light(light, holding({Key::Apostrophe}), 1.0f);
  EXPECT_LE(light.pitch_degrees, -1.0f);  // never turns to shine upwards past the horizon
}

TEST(Controls, KeyNamesRoundTrip) {
  for (size_t i = 0; i < static_cast<size_t>(Key::Count); ++i) {
    const Key key = static_cast<Key>(i);
    ASSERT_EQ(key_from_name(key_name(key)), key) << key_name(key);
  }
  EXPECT_FALSE(key_from_name("NoSuchKey"));
}

}  // namespace
}  // namespace penumbra::game
